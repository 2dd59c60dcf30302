#pragma once
// The transcription tests' check of an NLP's derivatives at a point: every Jacobian, gradient and
// Lagrangian-Hessian entry against fourth-order central differences, for multipliers drawn with a
// fixed seed, and nothing outside the patterns.

#include <gtest/gtest.h>

#include <random>
#include <span>
#include <vector>

#include "stride/problem/fd_check.hpp"
#include "stride/problem/nlp.hpp"

namespace stride::testing {

inline void expect_exact_derivatives(problem::Nlp& nlp, std::span<const double> x,
                                     unsigned lambda_seed) {
  std::mt19937 rng(lambda_seed);
  std::uniform_real_distribution<double> d(-1, 1);
  std::vector<double> lambda(nlp.num_constraints());
  for (double& l : lambda) l = d(rng);
  // The spec's contact is stiff (tanh(Vt / 5e-3)): third derivatives near 1e9. Fourth-order
  // central differences keep both the truncation and the round-off error far below the
  // tolerance. Every column; relative errors with small floors, so entries near zero count too.
  const problem::FdReport r = problem::check_with_finite_differences(
      nlp, x, 0.7, lambda, {.first_order_floor = 1e-4, .second_order_floor = 1e-3});
  EXPECT_TRUE(r.failed_evaluation.empty()) << r.failed_evaluation;
  EXPECT_LT(r.jacobian.error, 1e-5) << r.jacobian.where;
  EXPECT_LT(r.gradient.error, 1e-5) << r.gradient.where;
  EXPECT_LT(r.hessian.error, 1e-4) << r.hessian.where;
  EXPECT_LT(r.jacobian_outside.error, 1e-6) << r.jacobian_outside.where;
  EXPECT_LT(r.hessian_outside.error, 1e-5) << r.hessian_outside.where;
}

}  // namespace stride::testing
