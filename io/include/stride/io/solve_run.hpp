#pragma once
// A configuration solved and its outputs written, as `stride solve` does, without printing: the
// command adds its progress lines and exit codes, a study's in-process cells call it as it is.

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "stride/backends/solver.hpp"
#include "stride/config/run_config.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::io {

/// The configuration's warm start (`warm_start`: a trajectory.csv), or none; ConfigError when the
/// file cannot be read as one for this model and horizon.
std::optional<strategies::StartPoint> read_warm_start(const config::RunConfig& rc);

/// The options of each of the run's solves: the configuration's backend options, option file and
/// solver log, with `stop` (may be null) polled between iterations. The caller adds its own
/// iteration callback.
backends::SolveOptions solve_options_of(const config::RunConfig& rc,
                                        const std::atomic<bool>* stop = nullptr);

/// A run's outputs in `root` (an existing directory): config.yaml (what the run used, in full:
/// `stride solve root/config.yaml` runs it again), then a single solve's files at the top or, for
/// a strategy of several solves, a directory per solve (write_strategy). `recordings` holds the
/// grids the run recorded.
void write_run(const std::filesystem::path& root, const config::RunConfig& rc,
               const strategies::StrategyRun& run, problem::RecordingPool& recordings,
               bool pictures);

/// Whether the run ended before solving anything because of its input (an option the backend
/// refused, a problem it cannot take): nothing is written for such a run.
bool refused(const strategies::StrategyRun& run);

/// What a solve runs on, read and checked before anything is solved.
struct SolveJob {
  config::RunConfig rc;
  std::optional<strategies::StartPoint> warm;  // rc.warm_start read, or none
  std::filesystem::path out;                   // checked: it may be written
};

/// `rc` and `out` checked for a solve: the output directory may be written and the warm start
/// is read. Throws ConfigError naming what is wrong; a refusal comes before any solving.
SolveJob prepare_solve(config::RunConfig rc, const std::filesystem::path& out);

struct SolveIntoOptions {
  const std::atomic<bool>* stop = nullptr;  // polled between iterations (null: never stops)
  bool pictures = true;                     // trajectory.png, frames.png
  /// Each iteration of each solve (may be empty), and each stage's start (a race's entrants
  /// apart).
  std::function<void(const backends::IterationInfo&)> on_iteration = {};
  strategies::StrategyCallbacks callbacks = {};
};

/// What solve_into did: the run, and whether its outputs were written.
struct SolveInto {
  strategies::StrategyRun run;
  bool written = false;  // false: refused (the run's answer says why), nothing written
};

/// Solves the job by its strategy and writes its outputs into job.out as `stride solve --out`
/// does (an OutputDir: whole or not at all). Throws ConfigError when the output directory cannot
/// be made after all.
SolveInto solve_into(const SolveJob& job, const SolveIntoOptions& options = {});

/// solve_into(prepare_solve(rc, out), options).
SolveInto solve_into(const config::RunConfig& rc, const std::filesystem::path& out,
                     const SolveIntoOptions& options = {});

}  // namespace stride::io
