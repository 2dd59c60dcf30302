#pragma once
// The experiment `stride mpc` runs, without printing: the offline plan, the closed loop from it
// on the simulated plant (mpc/), and the open-loop baselines replayed on the same plant; then
// its files written (the plant's samples, every step's log, summary.json, the picture). The
// command adds its progress lines, verdicts and exit codes.

#include <atomic>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stride/backends/solver.hpp"
#include "stride/config/run_config.hpp"
#include "stride/mpc/closed_loop.hpp"

namespace stride::io {

/// An open-loop baseline: a plan on a grid of N intervals, replayed on the plant.
struct MpcBaseline {
  int N = 0;
  backends::SolveResult plan;
  mpc::ClosedLoopResult replay;
};

/// What the experiment ran: the configuration, its tasks and every loop's result.
struct MpcRun {
  config::RunConfig rc;
  problem::ProblemConfig task;
  /// The task whose plan the controller tracks (mpc.reference), and the two open-loop
  /// baselines' grids: the controller's own (the fair one), and problem.N.
  problem::ProblemConfig tracked, fine;
  backends::SolveResult plan;
  bool plan_fits = false;   // the plan came back on its grid
  bool closed_ran = false;  // the plan converged and no stop came during it
  mpc::ClosedLoopResult closed;
  std::vector<MpcBaseline> baselines;
  bool stopped = false;  // the stop flag was set when the experiment ended
};

/// Where the experiment is, for a caller that shows it; each may be empty.
struct MpcRunObserver {
  std::function<void(const std::string&)> on_warning;  // mpc::check_options's, before solving
  /// A plan starts: "the offline plan (N = 40, --strategy auto)", "the open-loop baseline's
  /// plan (N = 200)".
  std::function<void(const std::string&)> on_plan;
  std::function<void(const mpc::StepLog&)> on_step;  // each closed-loop step, as it ends
};

struct MpcRunOptions {
  const std::atomic<bool>* stop = nullptr;  // polled between iterations and loops (null: never)
  MpcRunObserver observer = {};
};

/// Runs `rc`'s MPC experiment. A plan refused for its options ends it at once: the run's plan
/// has status kInvalidOption and its message, nothing else ran.
MpcRun run_mpc_experiment(const config::RunConfig& rc, const MpcRunOptions& options = {});

/// What write_mpc_run wrote: summary.json's content, and why the picture was not drawn (empty:
/// it was).
struct MpcWritten {
  nlohmann::json summary;
  std::string skipped_pictures;
};

/// The run's files in `root` (an existing directory): config.yaml, plan.csv, the baselines',
/// closed_loop.csv and steps.csv, animation.html, summary.json and, with `pictures`, mpc.png.
MpcWritten write_mpc_run(const std::filesystem::path& root, const MpcRun& run, bool pictures);

}  // namespace stride::io
