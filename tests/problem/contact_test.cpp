// The contact model against the spec's sanity values, and its behaviour at the extremes.

#include "stride/problem/contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "stride/ad/derivatives.hpp"
#include "stride/ad/recorder.hpp"

namespace stride::problem {
namespace {

const ContactParams kSpec;

double fn(double gap) { return normal_force(gap, kSpec.f0, kSpec.kappa); }

TEST(Contact, NormalForceMatchesTheSpecSanityValues) {
  EXPECT_NEAR(fn(-5e-3), 54.7, 0.05);   // 5 mm penetration
  EXPECT_DOUBLE_EQ(fn(0.0), 20.0);      // f0 at zero gap
  EXPECT_NEAR(fn(10e-3), 0.89, 0.005);  // force at a distance, < 1 N at 10 mm
  EXPECT_LT(fn(10e-3), 1.0);
  EXPECT_LT(fn(0.1), 1e-13);  // vanishes quickly: 2^-50 f0 / ln 2
}

TEST(Contact, NormalForceIsFiniteWithFiniteDerivativesAtAMetreOfPenetration) {
  EXPECT_NEAR(fn(-1.0), kSpec.kappa * 1.0, 1e-9);  // asymptote -kappa gn
  const ad::Tape tape =
      ad::record(1, 2, [](const std::vector<ad::Var>& x, const std::vector<ad::Var>& p) {
        return std::vector<ad::Var>{normal_force(x[0], p[0], p[1])};
      });
  ad::SparseHessian hess(tape);
  auto ws = hess.make_workspace();
  ad::Sweeps sweeps(tape);
  const std::vector<double> params{kSpec.f0, kSpec.kappa};
  for (double gap : {-1.0, -1e3, 1.0, 1e3}) {
    std::vector<double> y(1), g(1), h(1);
    ASSERT_TRUE(tape.evaluate(std::vector<double>{gap}, params, y).ok) << gap;
    ASSERT_TRUE(sweeps.gradient(std::vector<double>{gap}, params, 0, g).ok) << gap;
    ASSERT_TRUE(hess.evaluate(std::vector<double>{gap}, params, std::vector<double>{1.0}, h, ws).ok)
        << gap;
    if (gap < 0) {
      EXPECT_NEAR(g[0], -kSpec.kappa, 1e-6);
    } else {
      EXPECT_LT(y[0], 1e-100);
    }
  }
}

TEST(Contact, FrictionIsOddAnd76PercentAtTheReferenceSpeed) {
  const double n = 37.0;
  for (double v : {1e-4, 2e-3, 5e-3, 0.1, 3.0}) {
    EXPECT_DOUBLE_EQ(friction_force(n, v, kSpec.mu, kSpec.vhat),
                     -friction_force(n, -v, kSpec.mu, kSpec.vhat));
    EXPECT_LT(friction_force(n, v, kSpec.mu, kSpec.vhat), 0.0);  // opposes sliding
  }
  EXPECT_EQ(friction_force(n, 0.0, kSpec.mu, kSpec.vhat), 0.0);
  const double ratio = -friction_force(n, kSpec.vhat, kSpec.mu, kSpec.vhat) / (kSpec.mu * n);
  EXPECT_NEAR(ratio, 0.76, 0.005);
  EXPECT_NEAR(-friction_force(n, 1.0, kSpec.mu, kSpec.vhat), kSpec.mu * n, 1e-9);  // saturates
}

}  // namespace
}  // namespace stride::problem
