// The reference re-planned beside the steps (MpcOptions::replan_period, reference_replanner.hpp):
// taken one period after its measurement while the horizon recedes; on a plant that is the model
// it converges in a few iterations and the task is still met; the closed loop is the same run
// twice (a re-plan is waited for, not raced); its options are refused or warned about as
// check_options says.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "short_task.hpp"
#include "stride/mpc/closed_loop.hpp"
#include "stride/mpc/controller.hpp"
#include "stride/mpc/task_criterion.hpp"

namespace stride::mpc {
namespace {

using testing::short_options;
using testing::short_plan;
using testing::short_task;

MpcOptions replanning(double period) {
  MpcOptions o = short_options();
  o.replan_period = period;
  return o;
}

TEST(ReferenceReplan, IsTakenOnePeriodAfterItsMeasurementWhileTheHorizonRecedes) {
  const problem::ProblemConfig task = short_task();  // T = 2 s, horizon 0.5 s
  const MpcOptions o = replanning(0.25);
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult r = run_mpc(task, o, *solver, {}, short_plan());
  // Started at 0.25, 0.5, ... while taken (one period on) before T - H = 1.5 s.
  ASSERT_EQ(r.replans.size(), 4u);
  for (std::size_t i = 0; i < r.replans.size(); ++i) {
    const ReplanLog& p = r.replans[i];
    EXPECT_NEAR(p.measured_at, 0.25 * static_cast<double>(i + 1), 1e-9);
    EXPECT_NEAR(p.taken_at, p.measured_at + 0.25, 1e-9);
    // On the controller's intervals (25 ms) from its measurement to T.
    EXPECT_EQ(p.intervals, static_cast<int>(std::lround((task.T - p.measured_at) / 0.025)));
    EXPECT_TRUE(p.used) << p.measured_at;
    EXPECT_EQ(p.status, backends::SolveStatus::kConverged);
    // The plant is the model: the offline optimum from where it is, a warm start near it.
    EXPECT_LE(p.iterations, 15) << p.measured_at;
    EXPECT_GT(p.wall_s, 0.0);
  }
}

TEST(ReferenceReplan, OnThePlantThatIsTheModelStillMeetsTheTask) {
  // Re-solved from where the plant is, the task's optimum moves a few mm and mrad along the
  // objective's flat directions (0.3 % of J); the step that first ends on such a state takes
  // its iteration cap, and the run's knee then takes another path (up to 1.9 rad from the plain
  // run's) to the same end (docs/experiments.md, MPC off its table). Both meet the task.
  const problem::ProblemConfig task = short_task();
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult plain = run_mpc(task, short_options(), *solver, {}, short_plan());
  const ClosedLoopResult replanned = run_mpc(task, replanning(0.25), *solver, {}, short_plan());
  EXPECT_TRUE(plain.replans.empty());
  EXPECT_FALSE(replanned.replans.empty());
  for (const ClosedLoopResult* r : {&plain, &replanned}) {
    ASSERT_TRUE(r->plant_ok) << r->failure;
    const Sample& end = r->trajectory.back();
    EXPECT_TRUE(judge_task(task, end.q, end.qd).met);
  }
}

TEST(ReferenceReplan, GivesTheSameRunTwiceWhateverTheThreadsTiming) {
  const problem::ProblemConfig task = short_task();
  MpcOptions o = replanning(0.2);
  o.mismatch.slope_offset = 0.03;  // the re-plans have work to do
  o.mismatch.mass_scale = 1.1;
  o.disturbance_gain = 0.3;
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult a = run_mpc(task, o, *solver, {}, short_plan());
  const ClosedLoopResult b = run_mpc(task, o, *solver, {}, short_plan());
  ASSERT_FALSE(a.replans.empty());
  ASSERT_EQ(a.replans.size(), b.replans.size());
  for (std::size_t i = 0; i < a.replans.size(); ++i) {
    EXPECT_EQ(a.replans[i].iterations, b.replans[i].iterations) << i;
    EXPECT_EQ(a.replans[i].used, b.replans[i].used) << i;
  }
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    EXPECT_EQ(a.steps[k].iterations, b.steps[k].iterations) << a.steps[k].time;
    EXPECT_EQ(a.steps[k].objective, b.steps[k].objective) << a.steps[k].time;
  }
  EXPECT_EQ(a.final_error, b.final_error);
}

TEST(ReferenceReplan, RefusesBadOptionsAndWarnsWhenItNeverRuns) {
  const problem::ProblemConfig task = short_task();
  MpcOptions o = replanning(-0.1);
  EXPECT_EQ(testing::refused_key(task, o), "mpc.replan.period");
  o.replan_period = std::nan("");
  EXPECT_EQ(testing::refused_key(task, o), "mpc.replan.period");
  o = replanning(0.25);
  o.replan_max_iterations = 0;
  EXPECT_EQ(testing::refused_key(task, o), "mpc.replan.max_iterations");
  // A period so long that no re-plan would be taken while the horizon recedes.
  o = replanning(0.8);
  bool warned = false;
  for (const std::string& w : check_options(task, o)) {
    warned = warned || w.find("mpc.replan.period") != std::string::npos;
  }
  EXPECT_TRUE(warned);
  EXPECT_TRUE(run_mpc(task, o, *backends::make_solver("ipopt"), {}, short_plan()).replans.empty());
}

}  // namespace
}  // namespace stride::mpc
