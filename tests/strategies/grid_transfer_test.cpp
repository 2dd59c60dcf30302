// Moving solutions between problems (strategies/grid_transfer.hpp): interpolation onto another
// grid, contact forces recomputed from the model, multipliers rescaled with the interval.

#include "stride/strategies/grid_transfer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/contact.hpp"

namespace stride::strategies {
namespace {

using namespace problem;

TEST(GridTransfer, InterpolationIsExactOnATrajectoryLinearInTime) {
  const Layout coarse(3, 2, 1, 7), fine(3, 2, 1, 20);
  std::vector<double> x(coarse.num_variables());
  auto state = [](std::size_t i, double s) { return 0.3 * static_cast<double>(i) + (1.5 - i) * s; };
  for (std::size_t k = 0; k <= 7; ++k) {
    for (std::size_t i = 0; i < 6; ++i) x[coarse.q(k, i)] = state(i, k / 7.0);
    if (k < 7) {
      for (std::size_t j = 0; j < 4; ++j) x[coarse.u(k, j)] = 10.0 * k + j;
    }
  }
  const auto y = interpolate(coarse, x, fine);
  ASSERT_EQ(y.size(), fine.num_variables());
  for (std::size_t k = 0; k <= 20; ++k) {
    for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(y[fine.q(k, i)], state(i, k / 20.0), 1e-14);
    if (k < 20) {
      const std::size_t holder = static_cast<std::size_t>((k + 0.5) / 20.0 * 7.0);
      for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(y[fine.u(k, j)], 10.0 * holder + j);
    }
  }
  // Onto the same grid: the identity.
  EXPECT_EQ(interpolate(coarse, x, coarse), x);
}

TEST(GridTransfer, ProjectedContactForcesSatisfyTheContactLawsAndTouchNothingElse) {
  ProblemConfig config;
  config.N = 30;
  CollocationNlp nlp(config);
  const Layout& L = nlp.layout();
  // A random motion near the naive guess (feet near the ground, slipping and sticking).
  std::mt19937 rng(20261213);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(nlp.initial_point().begin(), nlp.initial_point().end());
  for (std::size_t k = 0; k <= L.intervals(); ++k) {
    for (std::size_t i = 0; i < L.dof(); ++i) {
      x[L.q(k, i)] += 0.01 * noise(rng);
      x[L.qd(k, i)] += 0.05 * noise(rng);
    }
  }
  std::vector<double> y = x;
  project_contact_forces(config, y);
  std::vector<double> g(nlp.num_constraints());
  ASSERT_TRUE(nlp.constraints(y, g).ok);
  double moved_forces = 0;
  for (std::size_t k = 0; k < L.intervals(); ++k) {
    EXPECT_NEAR(g[L.normal_contact_row(k, 0)], 0.0, 1e-12) << k;
    EXPECT_NEAR(g[L.tangential_contact_row(k, 0)], 0.0, 1e-12) << k;
    moved_forces += std::abs(y[L.fn(k, 0)] - x[L.fn(k, 0)]);
  }
  EXPECT_GT(moved_forces, 1.0);  // the guess's zero forces were not the model's
  for (std::size_t i = 0; i < x.size(); ++i) {
    bool force = false;
    for (std::size_t k = 0; k < L.intervals(); ++k) {
      force = force || i == L.fn(k, 0) || i == L.ft(k, 0);
    }
    if (!force) {
      EXPECT_EQ(y[i], x[i]) << nlp.variable_name(i);
    }
  }
  std::vector<double> short_x(3);
  EXPECT_THROW(project_contact_forces(config, short_x), std::invalid_argument);
}

TEST(GridTransfer, RescaledMultipliersKeepTheDefectRowsAndScaleTheContactRows) {
  ProblemConfig config;
  config.N = 12;
  const Layout L(config);
  std::vector<double> lambda(L.num_constraints());
  for (std::size_t r = 0; r < lambda.size(); ++r) lambda[r] = 1.0 + static_cast<double>(r);
  const std::vector<double> before = lambda;
  rescale_multipliers(L, 0.25, lambda);
  for (std::size_t k = 0; k < L.intervals(); ++k) {
    for (std::size_t i = 0; i < L.dof(); ++i) {
      EXPECT_EQ(lambda[L.kinematic_row(k, i)], before[L.kinematic_row(k, i)]);
      EXPECT_EQ(lambda[L.dynamic_row(k, i)], before[L.dynamic_row(k, i)]);
    }
    for (std::size_t c = 0; c < L.contacts(); ++c) {
      EXPECT_EQ(lambda[L.normal_contact_row(k, c)], 0.25 * before[L.normal_contact_row(k, c)]);
      EXPECT_EQ(lambda[L.tangential_contact_row(k, c)],
                0.25 * before[L.tangential_contact_row(k, c)]);
    }
  }
  std::vector<double> short_lambda(5);
  EXPECT_THROW(rescale_multipliers(L, 0.5, short_lambda), std::invalid_argument);
}

TEST(GridTransfer, APeriodicProblemsBoundaryMultipliersMoveAsTheyAreAndAreNotRescaled) {
  const Layout coarse(3, 2, 1, 7, true), fine(3, 2, 1, 20, true);
  std::vector<double> lambda(coarse.num_constraints());
  for (std::size_t r = 0; r < lambda.size(); ++r) lambda[r] = 1.0 + static_cast<double>(r);
  const std::vector<double> moved = interpolate_constraints(coarse, lambda, fine);
  ASSERT_EQ(moved.size(), fine.num_constraints());
  for (std::size_t r = 0; r < coarse.boundary_rows(); ++r) {
    EXPECT_EQ(moved[fine.stage_constraints() + r], lambda[coarse.stage_constraints() + r]) << r;
  }
  std::vector<double> scaled = lambda;
  rescale_multipliers(coarse, 0.5, scaled);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(scaled[coarse.periodic_q_row(i)], lambda[coarse.periodic_q_row(i)]);
    EXPECT_EQ(scaled[coarse.periodic_qd_row(i)], lambda[coarse.periodic_qd_row(i)]);
  }
  // Onto a travel-and-stop grid the boundary rows have nowhere to go.
  EXPECT_EQ(interpolate_constraints(coarse, lambda, Layout(3, 2, 1, 20)).size(),
            Layout(3, 2, 1, 20).num_constraints());
}

}  // namespace
}  // namespace stride::strategies
