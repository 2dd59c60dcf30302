// LANCELOT's outer-loop rules (backends/src/al_schedule.hpp) step by step, where the right branch
// is known from the numbers: multipliers when the violation meets eta_k, else the penalty.

#include "al_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace stride::backends {
namespace {

using Step = AlSchedule::Step;

TEST(AlSchedule, StartsFromTheTextbookTolerances) {
  const AlSchedule s({.rho_init = 10});
  EXPECT_EQ(s.rho(), 10);
  EXPECT_DOUBLE_EQ(s.eta(), std::pow(10.0, -0.1));  // 0.794
  EXPECT_DOUBLE_EQ(s.omega(), 0.1);
}

TEST(AlSchedule, UpdatesTheMultipliersOnlyWhenTheViolationMeetsEta) {
  AlSchedule s({.rho_init = 10, .rho_factor = 100, .eta_target = 1e-8, .omega_target = 1e-6});
  // 0.5 <= eta_0 = 0.794: nearly feasible for this penalty, so the multipliers are updated, rho
  // kept, and both tolerances tightened: eta / rho^0.9, omega / rho.
  EXPECT_EQ(s.next(0.5, 0.05), Step::kUpdateMultipliers);
  EXPECT_EQ(s.rho(), 10);
  EXPECT_NEAR(s.eta(), std::pow(10.0, -0.1) / std::pow(10.0, 0.9), 1e-15);  // 0.0794
  EXPECT_NEAR(s.omega(), 0.01, 1e-15);
  // 0.5 > eta_1: the penalty is too weak; rho x 100, the tolerances start again from it.
  EXPECT_EQ(s.next(0.5, 0.005), Step::kRaisePenalty);
  EXPECT_EQ(s.rho(), 1000);
  EXPECT_NEAR(s.eta(), std::pow(1000.0, -0.1), 1e-15);
  EXPECT_NEAR(s.omega(), 1e-3, 1e-15);
  // Feasible to eta* and stationary to omega*: done.
  EXPECT_EQ(s.next(1e-9, 1e-7), Step::kConverged);
}

TEST(AlSchedule, FeasibleButNotStationaryUpdatesTheMultipliersAgain) {
  AlSchedule s({.rho_init = 1e4, .eta_target = 1e-8, .omega_target = 1e-6});
  EXPECT_EQ(s.next(1e-9, 1e-2), Step::kUpdateMultipliers);
  EXPECT_GE(s.eta(), 1e-8);  // never below the targets
  EXPECT_GE(s.omega(), 1e-6);
}

TEST(AlSchedule, AnInnerSolverThatStagnatesAtOmegaStarCounts) {
  AlSchedule s({.rho_init = 1e6, .eta_target = 1e-8, .omega_target = 1e-6});
  EXPECT_EQ(s.omega(), 1e-6);  // 1 / rho: already the target
  // Feasible, gradient 1e-4 above omega*: a Gauss-Newton inner solver stopped on its function
  // tolerance, asked for omega*. Without the stagnation it would go on.
  EXPECT_EQ(s.next(1e-9, 1e-4, /*stagnated=*/false), Step::kUpdateMultipliers);
  EXPECT_EQ(s.next(1e-9, 1e-4, /*stagnated=*/true), Step::kConverged);
  // Stagnation while omega_k is still above omega* proves nothing yet.
  AlSchedule early({.rho_init = 10, .eta_target = 1e-8, .omega_target = 1e-6});
  EXPECT_EQ(early.next(1e-9, 1e-4, /*stagnated=*/true), Step::kUpdateMultipliers);
}

TEST(AlSchedule, StopsWhenThePenaltyWouldPassItsCap) {
  AlSchedule s({.rho_init = 10, .rho_factor = 100, .rho_max = 1e3});
  EXPECT_EQ(s.next(1.0, 0), Step::kRaisePenalty);  // 1000: at the cap, allowed
  EXPECT_EQ(s.next(1.0, 0), Step::kPenaltyAtLimit);
  EXPECT_EQ(s.rho(), 1000);
}

TEST(AlSchedule, RefusesSettingsThatCannotWork) {
  EXPECT_THROW(AlSchedule({.rho_init = 0}), std::invalid_argument);
  EXPECT_THROW(AlSchedule({.rho_factor = 1}), std::invalid_argument);
  EXPECT_THROW(AlSchedule({.rho_init = 10, .rho_max = 1}), std::invalid_argument);
}

}  // namespace
}  // namespace stride::backends
