// The disturbance observer (disturbance_observer.hpp) against what it estimates: nothing when
// the plant is the model; a constant generalized force the plant has and the model lacks,
// whatever the controls; a slope the model has wrong, as the weight's component along it on the
// carriage (the total mass times g times the change of sin(slope)); and the controller planning
// with its estimate (StepLog::disturbance).

#include "stride/mpc/disturbance_observer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "short_task.hpp"
#include "stride/mpc/closed_loop.hpp"
#include "stride/mpc/controller.hpp"
#include "stride/mpc/plant.hpp"
#include "stride/problem/transcription.hpp"

namespace stride::mpc {
namespace {

using testing::short_options;
using testing::short_plan;
using testing::short_task;

constexpr double kPeriod = 0.025, kPlantStep = 1e-3;

/// The short plan's controls replayed on `plant_task` for `periods` control periods (held over
/// each of its intervals, which are the period), the observer of `model` told every command and
/// every period's state; its estimate at the end.
std::vector<double> observe(const problem::ProblemConfig& model,
                            const problem::ProblemConfig& plant_task, double gain, int periods) {
  const problem::ProblemConfig task = short_task();
  const problem::Layout layout(task);
  const std::vector<double>& x = short_plan().x;
  Plant plant(plant_task, kPlantStep);
  PlantState s = plant.at_rest(task.q_initial);
  DisturbanceObserver observer(model, kPlantStep, gain);
  std::vector<double> u(layout.actuated());
  for (int k = 0; k < periods; ++k) {
    const double t = k * kPeriod;
    observer.measured(t, s.q, s.qd);
    for (std::size_t j = 0; j < u.size(); ++j) u[j] = x[layout.u(static_cast<std::size_t>(k), j)];
    observer.commanded(t, u);
    EXPECT_TRUE(plant.advance(s, u, kPeriod).ok) << "t = " << t;
  }
  observer.measured(periods * kPeriod, s.q, s.qd);
  return observer.estimate();
}

double total_mass(const problem::ProblemConfig& c) {
  double m = 0;
  for (const problem::Link& l : c.model.links) m += l.mass;
  return m;
}

TEST(DisturbanceObserver, EstimatesNothingWhenThePlantIsTheModel) {
  const problem::ProblemConfig task = short_task();
  const std::vector<double> d = observe(task, task, 0.5, 40);
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(d[i], 0.0, 1e-6) << i;
}

TEST(DisturbanceObserver, EstimatesAConstantGeneralizedForceTheModelLacks) {
  const problem::ProblemConfig task = short_task();
  problem::ProblemConfig plant = task;
  const std::vector<double> f{-3.0, 0.8, -0.4};
  plant.generalized_force = f;
  // Gain 0.5: the estimate's error halves, about, every period; 40 periods (1 s) of the plan.
  const std::vector<double> d = observe(task, plant, 0.5, 40);
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(d[i], f[i], 0.01 * std::fabs(f[i])) << i;
  // A model that has part of it already: the estimate is the whole force.
  problem::ProblemConfig part = task;
  part.generalized_force = std::vector<double>{-1.0, 0.0, 0.0};
  const std::vector<double> whole = observe(part, plant, 0.5, 40);
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_NEAR(whole[i], f[i], 0.01 * std::fabs(f[i])) << i;
  }
}

TEST(DisturbanceObserver, EstimatesAWrongSlopeAsTheWeightAlongItOnTheCarriage) {
  const problem::ProblemConfig task = short_task();
  Mismatch m;
  m.slope_offset = 0.04;
  const problem::ProblemConfig plant = plant_config(task, m);
  const std::vector<double> d = observe(task, plant, 0.5, 40);
  // The carriage moves along the slope: gravity's component along it changes by
  // -M g (sin(slope + offset) - sin(slope)), whatever the legs do.
  const double want =
      -total_mass(task) * task.gravity * (std::sin(task.slope + 0.04) - std::sin(task.slope));
  EXPECT_NEAR(d[0], want, 0.01 * std::fabs(want));
}

TEST(DisturbanceObserver, RefusesABadGainAndAStateOfAnotherSize) {
  const problem::ProblemConfig task = short_task();
  EXPECT_THROW(DisturbanceObserver(task, kPlantStep, 0), std::invalid_argument);
  EXPECT_THROW(DisturbanceObserver(task, kPlantStep, 1.5), std::invalid_argument);
  DisturbanceObserver observer(task, kPlantStep, 0.5);
  EXPECT_THROW(observer.measured(0, std::vector<double>(2), std::vector<double>(3)),
               std::invalid_argument);
  MpcOptions o = short_options();
  o.disturbance_gain = 1.5;
  EXPECT_EQ(testing::refused_key(task, o), "mpc.disturbance.gain");
  o.disturbance_gain = -0.1;
  EXPECT_EQ(testing::refused_key(task, o), "mpc.disturbance.gain");
  Plant plant(task, kPlantStep);
  EXPECT_THROW(plant.set_generalized_force(std::vector<double>(2)), std::invalid_argument);
}

TEST(DisturbanceObserver, TheControllerPlansWithItsEstimate) {
  // The closed loop on a steeper plant: each step's log holds the force it planned with, none at
  // the first measurement, then one that explains the motion.
  const problem::ProblemConfig task = short_task();
  MpcOptions o = short_options();
  o.plant_step = kPlantStep;
  o.mismatch.slope_offset = 0.04;
  o.disturbance_gain = 0.5;
  auto solver = backends::make_solver("ipopt");
  const ClosedLoopResult r = run_mpc(task, o, *solver, {}, short_plan());
  ASSERT_GT(r.steps.size(), 20u);
  for (const StepLog& s : r.steps) ASSERT_EQ(s.disturbance.size(), 3u) << s.time;
  EXPECT_EQ(r.steps.front().disturbance, std::vector<double>(3, 0.0));
  const double want =
      -total_mass(task) * task.gravity * (std::sin(task.slope + 0.04) - std::sin(task.slope));
  // In the first stance the foot sticks, and a force on the carriage or one on the hip moves the
  // robot alike (the contact carries the difference): the estimate is one that explains the
  // motion, -3.75 N on the carriage. Once the foot has slid (0.95 s) only the slope's explains it.
  EXPECT_LT(r.steps[20].disturbance[0], 0.8 * want);
  for (const StepLog& s : r.steps) {
    if (s.time >= 1.1) {
      EXPECT_NEAR(s.disturbance[0], want, 0.01 * std::fabs(want)) << s.time;
    }
  }
  // Without an observer the log has none.
  o.disturbance_gain = 0;
  o.mismatch = {};
  Controller plain(task, o, *solver, {});
  plain.prepare(short_plan());
  EXPECT_TRUE(plain.step(0.025, task.q_initial, task.qd_initial).disturbance.empty());
}

}  // namespace
}  // namespace stride::mpc
