// The controller's levers against a model mismatch: a joint feedback around the plan in force
// (MpcOptions::feedback_kp, kd), a step started from a rollout on the model (StepStart::kRollout)
// and the horizon's end as a cost (MpcOptions::terminal_weight). What each computes, checked
// against its definition; what each buys is measured in bench/ (docs/experiments.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "short_task.hpp"
#include "stride/mpc/closed_loop.hpp"
#include "stride/mpc/controller.hpp"
#include "stride/mpc/horizon_shift.hpp"
#include "stride/mpc/rollout.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/config_error.hpp"

namespace stride::mpc {
namespace {

using testing::short_options;
using testing::short_plan;
using testing::short_task;

TEST(Feedback, AddsThePdTermAroundThePlanInForceWithinTheLimits) {
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  auto solver = backends::make_solver("ipopt");
  o.feedback_frequency = 0;
  Controller plain(task, o, *solver, {});
  plain.prepare(short_plan());
  EXPECT_FALSE(plain.has_feedback());
  o.feedback_kp = std::vector<double>{100, 40};
  o.feedback_kd = std::vector<double>{5, 2};
  Controller fed(task, o, *solver, {});
  fed.prepare(short_plan());
  ASSERT_TRUE(fed.has_feedback());
  const double t = 0.6125;  // inside an interval
  std::vector<double> q_plan, qd_plan;
  const problem::Layout layout(task);
  state_at({layout, short_plan().x, {0, task.T}}, t, q_plan, qd_plan);
  std::vector<double> q = q_plan, qd = qd_plan;
  q[1] += 0.01, q[2] -= 0.02, qd[1] -= 0.1, qd[2] += 0.3, q[0] += 5;  // the carriage: no joint
  const Command nominal = plain.command(t);
  const Command c = fed.command(t, q, qd);
  EXPECT_EQ(plain.command(t, q, qd).u, nominal.u);  // no feedback: the plan's control
  EXPECT_DOUBLE_EQ(c.until, t);                     // for this state only
  const double want[2] = {nominal.u[0] + 100 * -0.01 + 5 * 0.1,
                          nominal.u[1] + 40 * 0.02 + 2 * -0.3};
  for (std::size_t j = 0; j < 2; ++j) EXPECT_NEAR(c.u[j], want[j], 1e-9) << j;
  // Within the limits, whatever the error.
  q[1] -= 100;
  EXPECT_DOUBLE_EQ(fed.command(t, q, qd).u[0], task.u_max[0]);
  EXPECT_THROW(fed.command(t, std::vector<double>(2), qd), std::invalid_argument);
}

TEST(Feedback, ItsDefaultGainsGiveEachJointItsFrequencyAndDamping) {
  // The PRR at its initial pose (hip pi/4, knee -pi/2; links of 3 kg and 0.5 m, inertia m l^2/12
  // about their centres): the knee moves the shank about its end, m l^2 / 3 = 0.25 kg m^2; the
  // hip moves the thigh (0.25) and the shank, whose centre is sqrt(l^2 + (l/2)^2) from it:
  // m l^2/12 + m (l^2 + l^2/4) = 1.0 kg m^2, 1.25 in all.
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  EXPECT_EQ(feedback_gains(task, MpcOptions{}).kp.size(), 2u);  // on by default
  EXPECT_TRUE(feedback_gains(task, o).kp.empty());              // off at frequency 0
  o.feedback_frequency = 10;
  o.feedback_damping = 0.5;
  const FeedbackGains g = feedback_gains(task, o);
  ASSERT_EQ(g.kp.size(), 2u);
  EXPECT_NEAR(g.kp[0], 100 * 1.25, 1e-9);
  EXPECT_NEAR(g.kp[1], 100 * 0.25, 1e-9);
  EXPECT_NEAR(g.kd[0], 2 * 0.5 * 10 * 1.25, 1e-9);
  EXPECT_NEAR(g.kd[1], 2 * 0.5 * 10 * 0.25, 1e-9);
  o.feedback_kd = std::vector<double>{1, 2};  // given: in place of the frequency's
  EXPECT_EQ(feedback_gains(task, o).kd, (std::vector<double>{1, 2}));
  EXPECT_NEAR(feedback_gains(task, o).kp[0], 125, 1e-9);
}

TEST(Feedback, BadGainsAreRefusedNamingTheKey) {
  const problem::ProblemConfig task = short_task();
  const auto refused_key = [&](const MpcOptions& o) { return testing::refused_key(task, o); };
  MpcOptions o = short_options();
  o.feedback_kp = std::vector<double>{1, 2, 3};
  EXPECT_EQ(refused_key(o), "mpc.feedback.kp");
  o.feedback_kp = std::vector<double>{1, -2};
  EXPECT_EQ(refused_key(o), "mpc.feedback.kp[1]");
  o.feedback_kp.reset();
  o.feedback_kd = std::vector<double>{1};
  EXPECT_EQ(refused_key(o), "mpc.feedback.kd");
  o.feedback_kd = std::vector<double>{0, 0};
  EXPECT_EQ(refused_key(o), "(accepted)");
  o.feedback_frequency = -1;
  EXPECT_EQ(refused_key(o), "mpc.feedback.frequency");
}

TEST(Feedback, UnderAMassMismatchTheClosedLoopStaysNearerThePlan) {
  // The same run with and without the feedback: the plant's largest joint error from the plan
  // in force at the measurements (the steps' start violation is its trace) is smaller with it.
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  o.mismatch.mass_scale = 1.3;
  o.plant_step = 0.005;
  o.max_iterations = 3;  // capped steps: the plant drifts between them
  o.feedback_frequency = 0;
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult without = run_mpc(task, o, *solver, {}, short_plan());
  o.feedback_frequency = 15;
  const ClosedLoopResult with = run_mpc(task, o, *solver, {}, short_plan());
  ASSERT_TRUE(without.plant_ok && with.plant_ok);
  const auto median_start = [](const ClosedLoopResult& r) {
    std::vector<double> v;
    for (const StepLog& s : r.steps) v.push_back(s.start_violation);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  EXPECT_LT(median_start(with), median_start(without));
}

TEST(Rollout, ReSimulatesTheStatesFromTheMeasurementWithNoDefect) {
  // A plan's controls from a perturbed initial state: every defect and contact law holds at the
  // rolled-out point (to the plant's Newton tolerance), and the controls are the plan's.
  problem::ProblemConfig c = short_task();
  c.N = 20;
  c.T = 0.5;
  c.q_initial[1] += 0.02;
  c.qd_initial = {0.1, -0.2, 0.3};
  c.q_final_tolerance = std::vector<double>(3, problem::ProblemConfig::kInf);
  c.qd_final_tolerance = std::vector<double>(3, problem::ProblemConfig::kInf);
  problem::CollocationNlp nlp(c);
  const problem::Layout& layout = nlp.layout();
  std::vector<double> x(layout.num_variables(), 0.0);
  const problem::Layout ref(short_task());
  for (std::size_t k = 0; k < layout.intervals(); ++k) {
    for (std::size_t j = 0; j < layout.actuated(); ++j) {
      x[layout.u(k, j)] = short_plan().x[ref.u(k, j)];
    }
  }
  Plant model(c, c.step());
  const RolloutReport r = roll_out(model, c, layout, x);
  ASSERT_EQ(r.intervals, layout.intervals());
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(x[layout.q(0, i)], c.q_initial[i]);
    EXPECT_EQ(x[layout.qd(0, i)], c.qd_initial[i]);
  }
  std::vector<double> g(nlp.num_constraints());
  ASSERT_TRUE(nlp.constraints(x, g).ok);
  double worst = 0;
  for (double v : g) worst = std::max(worst, std::fabs(v));
  EXPECT_LT(worst, 1e-7);
  for (std::size_t k = 0; k < layout.intervals(); ++k) {
    EXPECT_EQ(x[layout.u(k, 0)], short_plan().x[ref.u(k, 0)]) << k;
  }
}

TEST(Rollout, StopsWhereTheStateLeavesTheBoundsKeepingTheRest) {
  problem::ProblemConfig c = short_task();
  c.N = 20;
  c.T = 0.5;
  c.q_upper[1] = c.q_initial[1] + 1e-3;  // the hip's limit just above it
  c.qd_initial[1] = 2;                   // and moving towards it
  problem::CollocationNlp nlp(c);
  const problem::Layout& layout = nlp.layout();
  std::vector<double> x(layout.num_variables(), 7.0);
  for (std::size_t k = 0; k < layout.intervals(); ++k) {
    for (std::size_t j = 0; j < layout.actuated(); ++j) x[layout.u(k, j)] = 0;
  }
  Plant model(c, c.step());
  const RolloutReport r = roll_out(model, c, layout, x);
  EXPECT_LT(r.intervals, layout.intervals());
  EXPECT_EQ(x[layout.q(layout.intervals(), 0)], 7.0);  // past the stop: kept
}

TEST(TerminalWeight, EveryHorizonEndsInACostAndTheLoopStillMeetsTheTask) {
  // With the plant as the model the soft ends change little: the task is met as with bounds.
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  o.terminal_weight = 1;
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult r = run_mpc(task, o, *solver, {}, short_plan());
  ASSERT_TRUE(r.plant_ok) << r.failure;
  for (const StepLog& s : r.steps) EXPECT_TRUE(s.used) << s.time;
  EXPECT_LT(std::fabs(r.final_error[0]), 0.02);
  EXPECT_LT(std::fabs(r.final_velocity[0]), 0.05);
  // Both set: the box is moot, and the check says so.
  o.terminal_box = 5;
  const std::vector<std::string> w = check_options(task, o);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("mpc.terminal_box"), std::string::npos) << w[0];
}

TEST(Rollout, TheClosedLoopFromRolloutsMeetsTheTask) {
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  o.step_start = StepStart::kRollout;
  o.terminal_weight = 1;
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult r = run_mpc(task, o, *solver, {}, short_plan());
  ASSERT_TRUE(r.plant_ok) << r.failure;
  int rolled = 0;
  for (const StepLog& s : r.steps) rolled += s.rollout_intervals > 0;
  EXPECT_GT(rolled, static_cast<int>(r.steps.size()) / 2);
  EXPECT_LT(std::fabs(r.final_error[0]), 0.02);
}

}  // namespace
}  // namespace stride::mpc
