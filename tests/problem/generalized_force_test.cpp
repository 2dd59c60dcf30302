// The constant generalized force on each coordinate (ProblemConfig::generalized_force): in every
// interval's dynamic defect it is -h f_i beside the controls and contact forces, and nothing
// elsewhere; the derivatives stay exact with the same patterns (it is a parameter, not a
// variable); a reconfigured recording equals a fresh one; a bad value is refused naming its key.

#include <gtest/gtest.h>

#include <cmath>

#include "collocation_points.hpp"
#include "derivative_checks.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace stride::problem {
namespace {

using testing::random_point;

ProblemConfig small() {
  ProblemConfig c;
  c.N = 8;
  return c;
}

TEST(GeneralizedForce, IsMinusTheStepTimesItInEachDynamicDefectAndNothingElse) {
  for (const ProblemConfig& base : {small(), testing::short_cart(8)}) {
    const std::size_t n = base.model.dof();
    ProblemConfig pushed = base;
    std::vector<double> f(n);
    for (std::size_t i = 0; i < n; ++i) f[i] = 1.5 - 0.75 * static_cast<double>(i);
    pushed.generalized_force = f;
    CollocationNlp a(pushed), b(base);
    const std::vector<double> x = random_point(a, 3);
    std::vector<double> ga(a.num_constraints()), gb(b.num_constraints());
    ASSERT_TRUE(a.constraints(x, ga).ok);
    ASSERT_TRUE(b.constraints(x, gb).ok);
    std::vector<double> want(ga.size(), 0.0);
    const Layout& L = a.layout();
    for (std::size_t k = 0; k < L.intervals(); ++k) {
      for (std::size_t i = 0; i < n; ++i) want[L.dynamic_row(k, i)] = -base.step() * f[i];
    }
    for (std::size_t r = 0; r < ga.size(); ++r) {
      EXPECT_NEAR(ga[r] - gb[r], want[r], 1e-12 * (1 + std::fabs(ga[r]))) << a.constraint_name(r);
    }
    double ja = 0, jb = 0;
    ASSERT_TRUE(a.objective(x, ja).ok);
    ASSERT_TRUE(b.objective(x, jb).ok);
    EXPECT_EQ(ja, jb);
    // Absent and zeros are the same problem, to the bit.
    ProblemConfig zeros = base;
    zeros.generalized_force = std::vector<double>(n, 0.0);
    CollocationNlp z(zeros);
    std::vector<double> gz(z.num_constraints());
    ASSERT_TRUE(z.constraints(x, gz).ok);
    EXPECT_EQ(gz, gb);
  }
}

TEST(GeneralizedForce, DerivativesMatchFiniteDifferencesWithTheSamePatterns) {
  for (const ProblemConfig& base : {small(), testing::short_cart(8)}) {
    ProblemConfig c = base;
    const std::size_t n = c.model.dof();
    c.generalized_force = std::vector<double>(n, -2.0);
    CollocationNlp nlp(c), plain(base);
    EXPECT_EQ(nlp.jacobian_pattern().entries(), plain.jacobian_pattern().entries());
    EXPECT_EQ(nlp.hessian_pattern().entries(), plain.hessian_pattern().entries());
    testing::expect_exact_derivatives(nlp, random_point(nlp, 11), 12);
  }
}

TEST(GeneralizedForce, IsAParameterOfTheSameRecording) {
  ProblemConfig first = small(), second = small();
  second.generalized_force = std::vector<double>{-4.3, 0.6, 0.2};
  EXPECT_TRUE(CollocationNlp::same_recording(first, second));
  CollocationNlp reused(first);
  reused.reconfigure(second);
  CollocationNlp fresh(second);
  const std::vector<double> x = random_point(fresh, 5);
  std::vector<double> gr(fresh.num_constraints()), gf(fresh.num_constraints());
  ASSERT_TRUE(reused.constraints(x, gr).ok);
  ASSERT_TRUE(fresh.constraints(x, gf).ok);
  EXPECT_EQ(gr, gf);
}

TEST(GeneralizedForce, ABadValueIsRefusedNamingItsKey) {
  ProblemConfig c = small();
  c.generalized_force = std::vector<double>{1.0, 2.0};
  try {
    c.validate();
    FAIL() << "two forces for three coordinates accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "problem.generalized_force");
  }
  c.generalized_force = std::vector<double>{1.0, std::nan(""), 0.0};
  EXPECT_THROW(c.validate(), ConfigError);
  c.generalized_force = std::vector<double>{1.0, ProblemConfig::kInf, 0.0};
  EXPECT_THROW(c.validate(), ConfigError);
}

}  // namespace
}  // namespace stride::problem
