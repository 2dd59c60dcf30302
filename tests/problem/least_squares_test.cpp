// The objective as least squares (problem/least_squares.hpp, what the Ceres backend minimises):
// the residual Jacobian against central finite differences at random points with its pattern
// (nothing missing), half the squared residuals against the NLP's own objective where no
// contact term enters, and finite derivatives where a weight is 0 or a normal force underflows.

#include <gtest/gtest.h>

#include <cmath>

#include "collocation_points.hpp"
#include "finite_differences.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace stride::problem {
namespace {

using testing::random_point;

ProblemConfig small_prr() {
  ProblemConfig c;
  c.N = 6;
  return c;
}

ProblemConfig small_cart() { return testing::short_cart(6); }

std::vector<double> residuals_at(LeastSquaresObjective& ls, const std::vector<double>& x) {
  std::vector<double> r(ls.num_residuals());
  EXPECT_TRUE(ls.residuals(x, r).ok);
  return r;
}

/// The sparse residual Jacobian scattered into a dense row-major matrix.
std::vector<double> dense_jacobian(LeastSquaresObjective& ls, const std::vector<double>& x,
                                   std::vector<bool>* in_pattern = nullptr) {
  const ad::SparsityPattern& p = ls.residual_jacobian_pattern();
  std::vector<double> values(p.nnz());
  EXPECT_TRUE(ls.residual_jacobian(x, values).ok);
  std::vector<double> dense(ls.num_residuals() * x.size(), 0.0);
  if (in_pattern) in_pattern->assign(dense.size(), false);
  for (std::size_t r = 0; r < ls.num_residuals(); ++r) {
    for (auto k = p.row_begin[r]; k < p.row_begin[r + 1]; ++k) {
      dense[r * x.size() + p.col[k]] = values[k];
      if (in_pattern) (*in_pattern)[r * x.size() + p.col[k]] = true;
    }
  }
  return dense;
}

TEST(LeastSquares, TheResidualJacobianMatchesFiniteDifferencesInsideItsPattern) {
  for (const ProblemConfig& config : {small_prr(), small_cart()}) {
    CollocationNlp nlp(config);
    LeastSquaresObjective& ls = *nlp.least_squares();
    for (unsigned seed : {1u, 2u, 3u}) {
      const std::vector<double> x = random_point(nlp, seed);
      std::vector<bool> in_pattern;
      const std::vector<double> got = dense_jacobian(ls, x, &in_pattern);
      const std::vector<double> fd = testing::fd_jacobian(
          [&](const std::vector<double>& z) { return residuals_at(ls, z); }, x);
      const testing::Comparison c = testing::compare(got, fd, 1e-5, 1e-6);
      EXPECT_TRUE(c.ok) << "seed " << seed << ": " << c.message();
      std::size_t outside = 0;
      for (std::size_t k = 0; k < fd.size(); ++k) {
        if (!in_pattern[k] && std::fabs(fd[k]) > 1e-8) ++outside;
      }
      EXPECT_EQ(outside, 0u) << "seed " << seed << ": non-zeros missing from the pattern";
    }
  }
}

TEST(LeastSquares, WithoutTheSlidingTermHalfTheSquaredResidualsIsTheObjectiveEverywhere) {
  // The sliding residual is written on the contact model, so it equals the NLP's sliding term
  // only where the contact constraints hold; every other term is the same at any point.
  for (ProblemConfig config : {small_prr(), small_cart()}) {
    config.weights.sliding = 0;
    CollocationNlp nlp(config);
    LeastSquaresObjective& ls = *nlp.least_squares();
    for (unsigned seed : {4u, 5u}) {
      const std::vector<double> x = random_point(nlp, seed);
      double half = 0;
      for (double v : residuals_at(ls, x)) half += 0.5 * v * v;
      double f = 0;
      ASSERT_TRUE(nlp.objective(x, f).ok);
      EXPECT_NEAR(half, f, 1e-12 * std::max(1.0, f)) << "seed " << seed;
      for (double v : dense_jacobian(ls, x)) ASSERT_TRUE(std::isfinite(v));
    }
  }
}

TEST(LeastSquares, AZeroWeightOrAnUnderflowedNormalForceLeavesTheJacobianFinite) {
  // Weights of 0: a feasibility problem. Every residual is 0 and so is its Jacobian (the
  // square root of 0 has an infinite derivative: it was NaN here).
  ProblemConfig zero = small_prr();
  zero.weights = {0, 0, 0, 0, 0};
  CollocationNlp feasibility(zero);
  const std::vector<double> x0 = random_point(feasibility, 6);
  for (double v : residuals_at(*feasibility.least_squares(), x0)) EXPECT_EQ(v, 0.0);
  for (double v : dense_jacobian(*feasibility.least_squares(), x0)) ASSERT_EQ(v, 0.0);

  // A stiff contact: fn(gn) = f0 log2(1 + 2^(-kappa gn / f0)) is exactly 0 once a point is
  // more than ~2 mm above the ground, and its sliding residual with it.
  ProblemConfig stiff = small_prr();
  stiff.contact.kappa = 1e7;
  CollocationNlp nlp(stiff);
  LeastSquaresObjective& ls = *nlp.least_squares();
  const Layout& L = nlp.layout();
  const std::size_t per_stage = L.actuated() + L.dof() + L.contacts();
  const std::vector<double> x = random_point(nlp, 7);
  const std::vector<double> r = residuals_at(ls, x);
  std::size_t underflowed = 0;
  for (std::size_t k = 0; k < L.intervals(); ++k) {
    for (std::size_t c = 0; c < L.contacts(); ++c) {
      if (r[k * per_stage + L.actuated() + L.dof() + c] == 0.0) ++underflowed;
    }
  }
  ASSERT_GT(underflowed, 0u) << "no contact point far enough above the ground to test";
  const std::vector<double> got = dense_jacobian(ls, x);
  for (double v : got) ASSERT_TRUE(std::isfinite(v));
  const std::vector<double> fd = testing::fd_jacobian(
      [&](const std::vector<double>& z) { return residuals_at(ls, z); }, x, 1e-7);
  const testing::Comparison c = testing::compare(got, fd, 1e-4, 1e-5);
  EXPECT_TRUE(c.ok) << c.message();
}

}  // namespace
}  // namespace stride::problem
