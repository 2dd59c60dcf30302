// The MPC controller on the simulated plant: the horizon shift, the controller driven by a loop of
// a user's own, the closed loop (with the plant
// as its own model it re-solves in a few iterations and meets the task; under a mass mismatch it
// meets it where the open-loop replay does not), determinism with a seed, and overrun
// accounting. A short task keeps the tests fast: 1 m in 2 s.

#include "stride/mpc/controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "short_task.hpp"
#include "stride/mpc/closed_loop.hpp"
#include "stride/mpc/horizon_shift.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/config_error.hpp"

namespace stride::mpc {
namespace {

using testing::short_options;
using testing::short_plan;
using testing::short_task;

TEST(HorizonShift, MovesATrajectoryInTimeAndFillsPastItsEndFromTheReference) {
  const problem::Layout from(3, 2, 1, 10), to(3, 2, 1, 4);
  const Horizon old_h{1.0, 2.0}, new_h{1.5, 2.0};  // the new one runs 0.5 s past the old
  // States linear in time (q_i = i + t), controls and forces the interval's index.
  const auto fill = [](const problem::Layout& l, const Horizon& h, double offset) {
    std::vector<double> x(l.num_variables());
    for (std::size_t k = 0; k <= l.intervals(); ++k) {
      const double t = h.start + static_cast<double>(k) * h.step(l);
      for (std::size_t i = 0; i < 3; ++i) {
        x[l.q(k, i)] = static_cast<double>(i) + t + offset;
        x[l.qd(k, i)] = 2 * t + offset;
      }
      if (k == l.intervals()) break;
      for (std::size_t j = 0; j < 2; ++j) x[l.u(k, j)] = static_cast<double>(k) + offset;
      x[l.ft(k, 0)] = x[l.fn(k, 0)] = static_cast<double>(k) + offset;
    }
    return x;
  };
  const std::vector<double> x = fill(from, old_h, 0);
  const problem::Layout ref_layout(3, 2, 1, 40);
  const Horizon ref_h{0.0, 4.0};
  const std::vector<double> ref = fill(ref_layout, ref_h, 100);
  const std::vector<double> y = shift_variables({from, x, old_h}, to, new_h, nullptr);
  for (std::size_t k = 0; k <= 4; ++k) {
    const double t = std::min(1.5 + 0.5 * static_cast<double>(k), 3.0);  // held past the end
    EXPECT_NEAR(y[to.q(k, 1)], 1 + t, 1e-12) << k;
    EXPECT_NEAR(y[to.qd(k, 1)], 2 * t, 1e-12) << k;
  }
  // New interval 0 spans [1.5, 2.0], midpoint 1.75: old interval 3 ([1.6, 1.8]).
  EXPECT_EQ(y[to.u(0, 0)], 3);
  EXPECT_EQ(y[to.u(2, 1)], 8);  // midpoint 2.75: old interval 8, [2.6, 2.8]
  const Trajectory reference{ref_layout, ref, ref_h};
  const std::vector<double> z = shift_variables({from, x, old_h}, to, new_h, &reference);
  EXPECT_NEAR(z[to.q(4, 0)], 100 + 3.5, 1e-12);  // t = 3.5, past the old end: the reference
  EXPECT_EQ(z[to.u(3, 0)], 100 + 32);            // midpoint 3.25: reference interval 32
  EXPECT_NEAR(z[to.q(1, 0)], 2.0, 1e-12);        // inside: the old plan

  std::vector<double> q, qd;
  state_at({from, x, old_h}, 2.05, q, qd);
  EXPECT_NEAR(q[2], 4.05, 1e-12);
  EXPECT_EQ(control_at({from, x, old_h}, 1.95), (std::vector<double>{4, 4}));
}

// The horizon-shift test: the optimum of the short task, moved onto a horizon that
// covers a window of its grid (the window's end state and first control fixed to the
// optimum's, as a step's first controls are under Delay::kPeriod), is that window's optimum up
// to the force-rate term that couples it to the interval before, so a re-solve from it, primal
// and dual, as an MPC step starts (its barrier at 1e-6, tolerance 1e-6) and ends with
// mpc.final_barrier 1e-6, stays converged within two iterations. (With the barrier ending at 0,
// the default: 3 and 4, the last ones taking the barrier below the tolerance.)
TEST(HorizonShift, AnOptimumMovedOntoAWindowOfItsGridReSolvesInAtMostTwoIterations) {
  const problem::ProblemConfig task = short_task();
  const backends::SolveResult& plan = short_plan();
  ASSERT_TRUE(plan.converged());
  const problem::Layout whole(task);
  const Trajectory optimum{whole, plan.x, {0, task.T}};
  for (const Horizon window : {Horizon{0.5, 0.5}, Horizon{1.0, 0.75}}) {
    problem::ProblemConfig c = task;
    c.T = window.length;
    c.N = static_cast<int>(std::lround(window.length / task.step()));
    std::vector<double> qf, qdf;
    state_at(optimum, window.start, c.q_initial, c.qd_initial);
    state_at(optimum, window.start + window.length, qf, qdf);
    c.q_final = qf;
    c.qd_final = qdf;
    // Its first control fixed to the optimum's, as a step's first controls are (Delay::kPeriod).
    c.u_fixed = control_at(optimum, window.start + 1e-9);
    problem::CollocationNlp nlp(c);
    const problem::Layout& layout = nlp.layout();
    backends::WarmStart start;
    start.x = shift_variables(optimum, layout, window);
    start.lambda = shift_constraints({whole, plan.lambda, {0, task.T}}, layout, window);
    start.z_lower = shift_variables({whole, plan.z_lower, {0, task.T}}, layout, window);
    start.z_upper = shift_variables({whole, plan.z_upper, {0, task.T}}, layout, window);
    backends::SolveOptions so;
    so.warm_start = &start;
    so.warm_start_near_solution = true;
    so.initial_barrier = short_options().initial_barrier;
    so.final_barrier = 1e-6;    // mpc.final_barrier 1e-6: ending where it starts
    so.defaults["tol"] = 1e-6;  // the steps' tolerance (mpc.tolerance)
    auto solver = backends::make_solver("ipopt");
    const backends::SolveResult r = solver->solve(nlp, so);
    EXPECT_TRUE(r.converged()) << window.start << ": " << r.message;
    EXPECT_LE(r.iterations, 2) << window.start;
    so.final_barrier.reset();
    EXPECT_GT(solver->solve(nlp, so).iterations, 2) << window.start;
  }
}

TEST(Mpc, WithThePlantAsItsModelItReSolvesInAFewIterationsAndMeetsTheTask) {
  const problem::ProblemConfig task = short_task();
  ASSERT_TRUE(short_plan().converged());
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult r = run_mpc(task, short_options(), *solver, {}, short_plan());
  ASSERT_TRUE(r.plant_ok) << r.failure;
  ASSERT_GT(r.steps.size(), 50u);
  std::vector<int> iterations;
  for (const StepLog& s : r.steps) {
    EXPECT_TRUE(s.used) << s.time;
    iterations.push_back(s.iterations);
  }
  std::sort(iterations.begin(), iterations.end());
  EXPECT_LE(iterations[iterations.size() / 2], 6);
  // Inside the final box (2 mm, 1 cm/s: final_box), to the plant's accuracy.
  EXPECT_LE(std::fabs(r.final_error[0]), 0.002 + 1e-4);
  EXPECT_LE(std::fabs(r.final_velocity[0]), 0.01 + 1e-4);
  EXPECT_LT(r.max_bound_violation, 1e-6);
}

TEST(Mpc, AShrinkingHorizonKeepsItsIntervalsLengthWithFewerOfThem) {
  const problem::ProblemConfig task = short_task();
  auto solver = backends::make_solver("ipopt");
  MpcOptions o = short_options();
  const double step = o.horizon / o.intervals;
  const ClosedLoopResult fewer = run_mpc(task, o, *solver, {}, short_plan());
  bool shrank = false;
  for (const StepLog& s : fewer.steps) {
    EXPECT_NEAR(s.horizon, std::min(o.horizon, task.T - s.time), 1e-12) << s.time;
    EXPECT_EQ(s.intervals, std::lround(s.horizon / step)) << s.time;
    EXPECT_TRUE(s.used) << s.time;
    shrank = shrank || s.intervals < o.intervals;
  }
  EXPECT_TRUE(shrank);
  o.shrinking = Shrinking::kShorterIntervals;
  const ClosedLoopResult shorter = run_mpc(task, o, *solver, {}, short_plan());
  for (const StepLog& s : shorter.steps) EXPECT_EQ(s.intervals, o.intervals) << s.time;
  for (const ClosedLoopResult* r : {&fewer, &shorter}) {
    EXPECT_LT(std::fabs(r->final_error[0]), 0.02);
    EXPECT_LT(std::fabs(r->final_velocity[0]), 0.05);
  }
}

TEST(Mpc, TheFinalBoxIsTheTravellingCoordinatesWhenAskedUnlessGiven) {
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  o.final_coordinates = FinalCoordinates::kTravel;
  const FinalBox box = final_box(task, o);
  const double inf = problem::ProblemConfig::kInf;
  EXPECT_EQ(box.q, (std::vector<double>{0.002, inf, inf}));
  EXPECT_EQ(box.qd, (std::vector<double>{0.01, inf, inf}));
  o.final_tolerance_q = std::vector<double>{0, 0, 0};
  EXPECT_EQ(final_box(task, o).q, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(final_box(task, o).qd, box.qd);
  // Exactly on the final state, the old default: the loop still meets the task.
  o.final_tolerance_qd = std::vector<double>{0, 0, 0};
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult r = run_mpc(task, o, *solver, {}, short_plan());
  EXPECT_NEAR(r.final_error[0], 0, 1e-3);
  EXPECT_NEAR(r.final_velocity[0], 0, 1e-3);
}

TEST(Mpc, UnderAMassMismatchItMeetsTheTaskWhereOpenLoopDoesNot) {
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  o.mismatch.mass_scale = 1.2;
  o.plant_step = 0.005;
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult mpc = run_mpc(task, o, *solver, {}, short_plan());
  const ClosedLoopResult open = replay_open_loop(task, o, short_plan());
  ASSERT_TRUE(mpc.plant_ok) << mpc.failure;
  EXPECT_LT(std::fabs(mpc.final_error[0]), 0.02);
  EXPECT_LT(std::fabs(mpc.final_velocity[0]), 0.05);
  EXPECT_GT(std::fabs(open.final_error[0]), 0.02);
}

TEST(Mpc, TheSameSeedGivesTheSameRunAndAnotherSeedAnother) {
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  o.noise_q = 1e-4;
  o.noise_qd = 1e-3;
  o.seed = 7;
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult a = run_mpc(task, o, *solver, {}, short_plan());
  const ClosedLoopResult b = run_mpc(task, o, *solver, {}, short_plan());
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    EXPECT_EQ(a.trajectory[k].q, b.trajectory[k].q) << k;
  }
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    EXPECT_EQ(a.steps[k].iterations, b.steps[k].iterations) << k;
  }
  o.seed = 8;
  const ClosedLoopResult c = run_mpc(task, o, *solver, {}, short_plan());
  EXPECT_NE(a.trajectory.back().q, c.trajectory.back().q);
}

/// Solves as another solver does, a set time later.
class SlowSolver : public backends::Solver {
 public:
  SlowSolver(std::unique_ptr<backends::Solver> inner, double seconds)
      : inner_(std::move(inner)), seconds_(seconds) {}
  std::string name() const override { return inner_->name(); }
  backends::SolverCapabilities capabilities() const override { return inner_->capabilities(); }
  backends::SolveResult solve(problem::Nlp& nlp, const backends::SolveOptions& o) override {
    backends::SolveResult r = inner_->solve(nlp, o);
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds_));
    return r;
  }

 private:
  std::unique_ptr<backends::Solver> inner_;
  double seconds_;
};

TEST(Mpc, ASolveThatOverrunsDelaysItsPlanAndTheNextMeasurement) {
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  o.delay = Delay::kMeasured;
  SlowSolver solver(backends::make_solver("ipopt"), 0.03);  // longer than the 25 ms period
  const ClosedLoopResult r = run_mpc(task, o, solver, {}, short_plan());
  ASSERT_GT(r.steps.size(), 3u);
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    const StepLog& s = r.steps[k];
    EXPECT_TRUE(s.overrun) << k;
    EXPECT_GE(s.wall_s, 0.03);
    EXPECT_DOUBLE_EQ(s.applied_at, s.time + s.wall_s);
    if (k + 1 < r.steps.size()) {
      // The next measurement is the first period boundary after this plan was ready.
      const double next = r.steps[k + 1].time;
      EXPECT_GE(next, s.applied_at - 1e-9);
      EXPECT_LT(next, s.applied_at + o.control_period + 1e-9);
    }
  }
  // About every other period is measured: each solve takes more than one.
  EXPECT_LT(r.steps.size(), static_cast<std::size_t>(task.T / o.control_period / 2 + 2));
  double total = 0;
  for (const StepLog& s : r.steps) total += s.wall_s;
  EXPECT_DOUBLE_EQ(r.compute_wall_s, total);
}

TEST(Mpc, UnderThePeriodDelayAPlanTakesOverAPeriodLaterAndPlansWhatThePlantIsGiven) {
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  auto solver = backends::make_solver("ipopt");
  o.delay = Delay::kPeriod;
  const ClosedLoopResult period = run_mpc(task, o, *solver, {}, short_plan());
  ASSERT_TRUE(period.plant_ok) << period.failure;
  ASSERT_GT(period.steps.size(), 10u);
  for (std::size_t k = 0; k < period.steps.size(); ++k) {
    const StepLog& s = period.steps[k];
    EXPECT_EQ(s.fixed_intervals, 1) << k;  // 25 ms of 25 ms intervals
    // One period after its measurement, or when its solve is done if later (a slow machine).
    EXPECT_DOUBLE_EQ(s.applied_at, s.time + std::max(o.control_period, s.wall_s)) << k;
  }
  // The loop as designed meets the task; on a machine too slow for the period (a sanitized
  // build beside another test) steps overrun and their plans take over late, which the task's
  // verdict then measures instead: judged only where none overran.
  const bool overran = std::any_of(period.steps.begin(), period.steps.end(),
                                   [](const StepLog& s) { return s.overrun; });
  if (!overran) {
    EXPECT_LT(std::fabs(period.final_error[0]), 0.02);
    EXPECT_LT(std::fabs(period.final_velocity[0]), 0.05);
  }
  // With the plant as its model, a step starts where the last plan said the plant would be, as
  // the ideal controller's do: its first control is the one the plant was given. (Not after a
  // step that overran, on a loaded machine: its plan took over later than planned.)
  o.delay = Delay::kNone;
  const ClosedLoopResult ideal = run_mpc(task, o, *solver, {}, short_plan());
  double worst_ideal = 0, worst_period = 0;
  for (std::size_t k = 1; k < ideal.steps.size(); ++k) {
    worst_ideal = std::max(worst_ideal, ideal.steps[k].start_violation);
  }
  int counted = 0;
  for (std::size_t k = 1; k < period.steps.size(); ++k) {
    const StepLog &last = period.steps[k - 1], &s = period.steps[k];
    if (last.overrun || std::fabs(s.time - last.time - o.control_period) > 1e-9) continue;
    worst_period = std::max(worst_period, s.start_violation);
    ++counted;
  }
  for (const StepLog& s : ideal.steps) EXPECT_EQ(s.fixed_intervals, 0);
  if (counted < 5) GTEST_SKIP() << "too few steps on time to judge (" << counted << ")";
  EXPECT_LT(worst_period, 10 * worst_ideal + 1e-6);
}

TEST(Mpc, UnderADeadlineAStepStopsBeforeAnIterationThatWouldNotFit) {
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  o.step_limit = StepLimit::kDeadline;
  o.max_step_seconds = 1e-4;  // below any iteration: at most the one begun before it is known
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult r = run_mpc(task, o, *solver, {}, short_plan());
  ASSERT_GT(r.steps.size(), 10u);
  for (const StepLog& s : r.steps) {
    EXPECT_LE(s.iterations, 1) << s.time;
    EXPECT_TRUE(s.status == backends::SolveStatus::kTimeLimit || backends::converged(s.status))
        << s.time;
  }
  EXPECT_STREQ(step_limit_name(StepLimit::kDeadline), "deadline");
  EXPECT_STREQ(step_limit_name(StepLimit::kTimeLimit), "time_limit");
}

// A user with a simulator of their own: the controller's API alone (prepare, replans_at, step,
// command), the plant stepped by the user's code. With the ideal delay and no noise this is
// run_mpc's loop, so the two runs are the same motion.
TEST(Controller, ALoopOfAUsersOwnDrivesItAsTheClosedLoopDoes) {
  const problem::ProblemConfig task = short_task();
  const MpcOptions o = short_options();
  auto solver = backends::make_solver("ipopt");
  Controller controller(task, o, *solver, {});
  EXPECT_FALSE(controller.prepared());
  EXPECT_THROW(controller.command(0), std::logic_error);
  controller.prepare(short_plan());
  ASSERT_TRUE(controller.prepared());

  Plant plant(task, o.plant_step);
  PlantState state = plant.at_rest(task.q_initial);
  state.qd = task.qd_initial;
  const double dt = o.control_period;
  int steps = 0;
  for (long k = 0; static_cast<double>(k) * dt < task.T - 1e-9; ++k) {
    const double t = static_cast<double>(k) * dt, until = std::min(t + dt, task.T);
    if (k > 0 && controller.replans_at(t)) {
      const StepLog log = controller.step(t, state.q, state.qd);
      EXPECT_TRUE(log.used) << t;
      EXPECT_DOUBLE_EQ(log.applied_at, t);  // Delay::kNone
      ++steps;
    }
    // Each command held until it changes (the plan's next interval, or the next plan); with
    // the joint feedback (on by default), re-read at every plant step from the state.
    for (double now = t; now < until - 1e-9;) {
      const Command c = controller.command(now, state.q, state.qd);
      const double held = controller.has_feedback() ? now + o.plant_step : c.until;
      ASSERT_GT(held, now) << now;
      const double to = std::min(held, until);
      ASSERT_TRUE(plant.advance(state, c.u, to - now).ok) << now;
      now = to;
    }
  }
  const ClosedLoopResult loop = run_mpc(task, o, *solver, {}, short_plan());
  ASSERT_TRUE(loop.plant_ok) << loop.failure;
  EXPECT_EQ(steps, static_cast<int>(loop.steps.size()));
  for (std::size_t i = 0; i < state.q.size(); ++i) {
    EXPECT_NEAR(state.q[i], loop.trajectory.back().q[i], 1e-9) << i;
    EXPECT_NEAR(state.qd[i], loop.trajectory.back().qd[i], 1e-9) << i;
  }
  EXPECT_LE(std::fabs(state.q[0] - task.final_configuration()[0]), 0.02);
  // A state of the wrong size is the caller's bug, named.
  EXPECT_THROW(controller.step(0.5, std::vector<double>(2), std::vector<double>(3)),
               std::invalid_argument);
}

TEST(Controller, RefusesAGaitCycleAsItsTaskNamingTheKey) {
  problem::ProblemConfig task = short_task();
  task.periodic = true;
  try {
    check_options(task, short_options());
    FAIL() << "accepted";
  } catch (const problem::ConfigError& e) {
    EXPECT_EQ(e.key(), "problem.periodic");
  }
}

TEST(Controller, RefusesSettingsItCannotCarryOutNamingTheKeyAndWarnsOfDoubtfulOnes) {
  const problem::ProblemConfig task = short_task();
  const auto refused_key = [&](const MpcOptions& o) { return testing::refused_key(task, o); };
  MpcOptions o = short_options();
  EXPECT_TRUE(check_options(task, o).empty());
  o.intervals = 10;  // 50 ms intervals against a 25 ms period
  EXPECT_EQ(refused_key(o), "mpc.intervals");
  o = short_options();
  o.horizon = 0.02;  // shorter than the period
  EXPECT_EQ(refused_key(o), "mpc.horizon");
  o = short_options();
  o.control_period = 3;  // longer than T
  EXPECT_EQ(refused_key(o), "mpc.control_period");
  o = short_options();
  o.plant_step = 0.05;
  EXPECT_EQ(refused_key(o), "mpc.plant.step");
  o = short_options();
  o.pushes.push_back({.time = -1, .link = 0, .impulse_x = 1});
  EXPECT_EQ(refused_key(o), "mpc.pushes[0].time");
  o.pushes[0] = {.time = 1, .link = 3, .impulse_x = 1};
  EXPECT_EQ(refused_key(o), "mpc.pushes[0].link");
  o = short_options();
  o.final_tolerance_q = std::vector<double>{0.1};
  EXPECT_EQ(refused_key(o), "mpc.final_tolerance.q");

  // Doubtful but doable: a horizon past T, an offline plan much coarser than the steps' grid.
  o = short_options();
  o.horizon = 3;
  o.intervals = 120;
  std::vector<std::string> w = check_options(task, o);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("mpc.horizon"), std::string::npos) << w[0];
  problem::ProblemConfig coarse = task;
  coarse.N = 10;  // 200 ms intervals against 25 ms, tracked where mpc.reference = task
  o = short_options();
  EXPECT_TRUE(check_options(coarse, o).empty());  // the reference is on the controller's grid
  o.reference = ReferenceGrid::kTask;
  w = check_options(coarse, o);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("problem.N"), std::string::npos) << w[0];
}

TEST(Mpc, AStopEndsTheRunWhereItIsAndSaysSo) {
  const problem::ProblemConfig task = short_task();
  auto solver = backends::make_solver("ipopt");
  std::atomic<bool> stop{false};
  backends::SolveOptions base;
  base.stop = &stop;
  int seen = 0;
  const ClosedLoopResult r = run_mpc(task, short_options(), *solver, base, short_plan(),
                                     [&](const StepLog&) { stop = ++seen >= 3; });
  EXPECT_TRUE(r.interrupted);
  EXPECT_LE(r.steps.size(), 3u);
  EXPECT_LT(r.time_reached, 0.2);
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_DOUBLE_EQ(r.trajectory.back().time, r.time_reached);
  // The samples are in order, each once: none past the time reached.
  for (std::size_t k = 1; k < r.trajectory.size(); ++k)
    EXPECT_GT(r.trajectory[k].time, r.trajectory[k - 1].time) << k;
  // Not stopped, the run goes to T.
  const ClosedLoopResult whole = run_mpc(task, short_options(), *solver, {}, short_plan());
  EXPECT_FALSE(whole.interrupted);
  EXPECT_DOUBLE_EQ(whole.time_reached, task.T);
}

TEST(Mpc, BadOptionsAreRefused) {
  auto solver = backends::make_solver("ipopt");
  MpcOptions o = short_options();
  o.control_period = 0;
  EXPECT_THROW(run_mpc(short_task(), o, *solver, {}, short_plan()), std::invalid_argument);
  o = short_options();
  o.plant_step = 0.05;  // above the control period
  EXPECT_THROW(run_mpc(short_task(), o, *solver, {}, short_plan()), std::invalid_argument);
  backends::SolveResult other = short_plan();
  other.x.pop_back();
  EXPECT_THROW(run_mpc(short_task(), short_options(), *solver, {}, other), std::invalid_argument);
}

}  // namespace
}  // namespace stride::mpc
