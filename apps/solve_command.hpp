#pragma once
// `stride solve` and `stride check-derivatives`.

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
/// `stride check-derivatives` (check_derivatives_command.cpp): the configuration's NLP against
/// finite differences; 0 when every derivative agrees.
int run_check_derivatives(const SolveCommandOptions& options);

}  // namespace stride::apps
