#pragma once
// `stride solve` and `stride check-derivatives`.

#include <filesystem>
#include <string>
#include <vector>

namespace stride::apps {

struct SolveCommandOptions {
  std::string config;             // YAML file, empty: the spec's reference problem
  std::vector<std::string> sets;  // key=value overrides
  std::string out = "out/solve";
  bool quiet = false;  // no per-iteration lines
  /// With `quiet`: a line saying where a long solve is, every this many seconds (0: never).
  double report_every_s = 10;
  std::string strategy;       // --strategy: overrides strategy.type
  bool pictures = true;       // trajectory.png and frames.png (--no-pictures: without)
  bool print_config = false;  // --print-config: print the effective configuration, solve nothing
};

/// Exit codes: 0 converged, 1 solver did not converge (results written), 2 bad input,
/// 130 interrupted (last iterate written); main adds 3 for an internal error (a bug).
int run_solve(const SolveCommandOptions& options);
/// Runs an embedded plotting script on `dir` with Debian's python3 and matplotlib (STRIDE_PYTHON
/// overrides the interpreter). Empty on success, else why nothing was drawn.
std::string run_plot_script(const char* script_text, const std::filesystem::path& dir);
int run_check_derivatives(const SolveCommandOptions& options);

}  // namespace stride::apps
