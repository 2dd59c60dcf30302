#pragma once
// A configuration solved and its outputs written, as `stride solve` does, without printing: the
// command adds its progress lines and exit codes, a study's in-process cells call it as it is.

#include <atomic>
#include <filesystem>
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

struct SolveIntoOptions {
  const std::atomic<bool>* stop = nullptr;  // polled between iterations (null: never stops)
  bool pictures = true;                     // trajectory.png, frames.png
};

/// What solve_into did: the run, and whether its outputs were written.
struct SolveInto {
  strategies::StrategyRun run;
  bool written = false;  // false: refused (the run's answer says why), nothing written
};

/// Solves `rc` by its strategy and writes its outputs into `out` as `stride solve --out out`
/// does (an OutputDir: whole or not at all). Throws ConfigError for an unreadable warm start or
/// an `out` that may not be written.
SolveInto solve_into(const config::RunConfig& rc, const std::filesystem::path& out,
                     const SolveIntoOptions& options = {});

}  // namespace stride::io
