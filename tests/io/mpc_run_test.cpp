// The MPC experiment as a library (io/mpc_run.hpp): what `stride mpc` runs and writes, called
// without the command. A short closed loop of the ideal controller: the observer hears the plan
// and each step, the files are written, the verdicts are in the summary; a stop set beforehand
// runs no closed loop; an option the backend refuses ends the run at once.

#include "stride/io/mpc_run.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "stride/config/run_config.hpp"
#include "temp_dir.hpp"

namespace stride::io {
namespace {

using testing::TempDir;

config::RunConfig short_loop(std::vector<std::string> sets = {}) {
  for (const char* s :
       {"problem.T=2", "problem.distance=1", "problem.N=80", "mpc.horizon=0.5", "mpc.intervals=20",
        "mpc.control_period=0.025", "mpc.delay=none", "mpc.max_iterations=50",
        "mpc.max_step_seconds=10", "mpc.plant.step=0.005"}) {
    sets.push_back(s);
  }
  config::RunConfig rc = config::load_run_config("", sets);
  rc.mpc_given = true;
  return rc;
}

TEST(MpcRun, AShortClosedLoopRunsWritesItsFilesAndTellsItsObserver) {
  std::vector<std::string> plans;
  int steps = 0;
  MpcRunOptions options;
  options.observer.on_plan = [&](const std::string& p) { plans.push_back(p); };
  options.observer.on_step = [&](const mpc::StepLog&) { ++steps; };
  const MpcRun run = run_mpc_experiment(short_loop(), options);
  ASSERT_TRUE(run.plan.converged()) << run.plan.message;
  ASSERT_TRUE(run.closed_ran);
  EXPECT_FALSE(run.stopped);
  EXPECT_EQ(plans.at(0), "the offline plan (N = 80, --strategy auto)");
  EXPECT_EQ(steps, static_cast<int>(run.closed.steps.size()));
  EXPECT_GT(steps, 60);  // T / control_period = 80 periods
  EXPECT_FALSE(run.baselines.empty());

  const TempDir dir("mpc_run");
  const MpcWritten w = write_mpc_run(dir.path(), run, /*pictures=*/false);
  EXPECT_EQ(w.skipped_pictures, "not asked for (--no-pictures)");
  for (const char* f : {"summary.json", "config.yaml", "plan.csv", "closed_loop.csv", "steps.csv",
                        "animation.html", "open_loop.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  nlohmann::json s;
  std::ifstream((dir / "summary.json").string()) >> s;
  EXPECT_EQ(s, w.summary);
  EXPECT_TRUE(s["closed_loop"]["ran"].get<bool>());
  EXPECT_EQ(s["steps"]["count"].get<int>(), steps);
  EXPECT_EQ(s["offline_plan"]["N"].get<int>(), 80);
}

TEST(MpcRun, AStopSetBeforeRunsNoClosedLoopAndSaysWhy) {
  const std::atomic<bool> stop{true};
  const MpcRun run = run_mpc_experiment(short_loop(), {&stop, {}});
  EXPECT_FALSE(run.closed_ran);
  EXPECT_TRUE(run.stopped);
  EXPECT_TRUE(run.baselines.empty());
  const TempDir dir("mpc_run_stopped");
  const MpcWritten w = write_mpc_run(dir.path(), run, false);
  EXPECT_EQ(w.summary["closed_loop"]["reason"], "interrupted during the offline plan");
}

TEST(MpcRun, AnOptionTheBackendRefusesEndsTheRunAtOnce) {
  int steps = 0;
  MpcRunOptions options;
  options.observer.on_step = [&](const mpc::StepLog&) { ++steps; };
  // The configuration refuses an unknown option when it is read: one set past it reaches the
  // backend.
  config::RunConfig rc = short_loop();
  rc.solver_options["ipopt"]["no_such_option"] = 1.0;
  const MpcRun run = run_mpc_experiment(rc, options);
  EXPECT_EQ(run.plan.status, backends::SolveStatus::kInvalidOption);
  EXPECT_NE(run.plan.message.find("no_such_option"), std::string::npos) << run.plan.message;
  EXPECT_FALSE(run.closed_ran);
  EXPECT_EQ(steps, 0);
}

}  // namespace
}  // namespace stride::io
