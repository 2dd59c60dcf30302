// The final-state cost (ProblemConfig::q_final_weight, qd_final_weight): its term in J against
// the closed form, its gradient and Hessian against the closed form and against central finite
// differences with the patterns (nothing missing, nothing spurious), its recording, and its
// least-squares residuals (half their squares are the term).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "collocation_points.hpp"
#include "derivative_checks.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/fd_check.hpp"
#include "stride/problem/least_squares.hpp"

namespace stride::problem {
namespace {

using testing::random_point;

ProblemConfig with_final_cost(ProblemConfig c) {
  c.q_final_weight = std::vector<double>{2.5, 0.0, 40.0};
  c.qd_final_weight = std::vector<double>{0.5, 7.0, 0.0};
  c.q_final = std::vector<double>{2.0, 0.3, -1.0};
  c.qd_final = {0.1, -0.2, 0.3};
  c.q_final_tolerance = std::vector<double>(3, ProblemConfig::kInf);
  c.qd_final_tolerance = std::vector<double>(3, ProblemConfig::kInf);
  return c;
}

ProblemConfig small() {
  ProblemConfig c;
  c.N = 8;
  return c;
}

/// `c` with its final-state cost taken away (its box and targets kept).
ProblemConfig without_final_cost(ProblemConfig c) {
  c.q_final_weight.reset();
  c.qd_final_weight.reset();
  return c;
}

/// The closed form: sum_i wq_i (q_i[N] - qf_i)^2 + wqd_i (qd_i[N] - qdf_i)^2.
double closed_form(const ProblemConfig& c, const Layout& L, std::span<const double> x) {
  const std::size_t N = L.intervals();
  const std::vector<double> qf = c.final_configuration();
  double f = 0;
  for (std::size_t i = 0; i < L.dof(); ++i) {
    f += (*c.q_final_weight)[i] * std::pow(x[L.q(N, i)] - qf[i], 2);
    f += (*c.qd_final_weight)[i] * std::pow(x[L.qd(N, i)] - c.qd_final[i], 2);
  }
  return f;
}

TEST(FinalCost, AddsItsClosedFormToJAndNothingToTheConstraints) {
  const ProblemConfig plain = with_final_cost(small());
  const ProblemConfig without = without_final_cost(plain);
  CollocationNlp a(plain), b(without);
  ASSERT_TRUE(plain.has_final_cost());
  ASSERT_FALSE(without.has_final_cost());
  const Layout& L = a.layout();
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<double> x = random_point(a, seed);
    double fa = 0, fb = 0;
    ASSERT_TRUE(a.objective(x, fa).ok);
    ASSERT_TRUE(b.objective(x, fb).ok);
    const double term = closed_form(plain, L, x);
    EXPECT_GT(term, 0.0);
    EXPECT_NEAR(fa - fb, term, 1e-12 * (1 + std::fabs(fa))) << "seed " << seed;
    std::vector<double> ga(a.num_constraints()), gb(b.num_constraints());
    ASSERT_TRUE(a.constraints(x, ga).ok);
    ASSERT_TRUE(b.constraints(x, gb).ok);
    EXPECT_EQ(ga, gb);
    // The gradient differs by 2 w (x - target) on the final node, nowhere else.
    std::vector<double> da(x.size()), db(x.size());
    ASSERT_TRUE(a.gradient(x, da).ok);
    ASSERT_TRUE(b.gradient(x, db).ok);
    std::vector<double> want(x.size(), 0.0);
    const std::vector<double> qf = plain.final_configuration();
    for (std::size_t i = 0; i < L.dof(); ++i) {
      const std::size_t N = L.intervals();
      want[L.q(N, i)] = 2 * (*plain.q_final_weight)[i] * (x[L.q(N, i)] - qf[i]);
      want[L.qd(N, i)] = 2 * (*plain.qd_final_weight)[i] * (x[L.qd(N, i)] - plain.qd_final[i]);
    }
    for (std::size_t v = 0; v < x.size(); ++v) {
      EXPECT_NEAR(da[v] - db[v], want[v], 1e-10 * (1 + std::fabs(da[v]))) << a.variable_name(v);
    }
  }
}

TEST(FinalCost, ItsHessianIsTwiceTheWeightsOnTheFinalNodesDiagonal) {
  // With sigma = 1 and no constraint weights, the Lagrangian Hessian is J's; the difference
  // made by the cost is diag(2 w) on the final node's variables.
  const ProblemConfig plain = with_final_cost(small());
  const ProblemConfig without = without_final_cost(plain);
  CollocationNlp a(plain), b(without);
  const Layout& L = a.layout();
  const std::size_t N = L.intervals();
  const std::vector<double> x = random_point(a, 4);
  const std::vector<double> lambda(a.num_constraints(), 0.0);
  const auto dense = [&](CollocationNlp& nlp) {
    std::vector<double> values(nlp.hessian_pattern().nnz());
    EXPECT_TRUE(nlp.hessian(x, 1.0, lambda, values).ok);
    std::vector<double> d(x.size() * x.size(), 0.0);
    std::size_t e = 0;
    for (const auto& [i, j] : nlp.hessian_pattern().entries()) {
      d[i * x.size() + j] += values[e];
      if (i != j) d[j * x.size() + i] += values[e];
      ++e;
    }
    return d;
  };
  const std::vector<double> ha = dense(a), hb = dense(b);
  std::vector<double> want(x.size() * x.size(), 0.0);
  for (std::size_t i = 0; i < L.dof(); ++i) {
    want[L.q(N, i) * x.size() + L.q(N, i)] = 2 * (*plain.q_final_weight)[i];
    want[L.qd(N, i) * x.size() + L.qd(N, i)] = 2 * (*plain.qd_final_weight)[i];
  }
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_NEAR(ha[k] - hb[k], want[k], 1e-9 * (1 + std::fabs(ha[k])))
        << a.variable_name(k / x.size()) << ", " << a.variable_name(k % x.size());
  }
}

TEST(FinalCost, DerivativesMatchFiniteDifferencesWithThePatterns) {
  // The PRR and the cart + double pendulum, a random Lagrangian: every entry and the patterns.
  for (const ProblemConfig& base : {small(), testing::short_cart(8)}) {
    ProblemConfig c = base;
    const std::size_t n = c.model.dof();
    c.q_final_weight = std::vector<double>(n, 3.0);
    c.qd_final_weight = std::vector<double>(n, 0.25);
    c.q_final_tolerance = std::vector<double>(n, ProblemConfig::kInf);
    CollocationNlp nlp(c);
    testing::expect_exact_derivatives(nlp, random_point(nlp, 9), 10);
  }
}

TEST(FinalCost, IsARecordingOfItsOwnAndItsWeightsAndTargetsAreParameters) {
  ProblemConfig first = with_final_cost(small());
  ProblemConfig second = first;
  second.q_final_weight = std::vector<double>{1.0, 2.0, 3.0};
  second.qd_final = {0.0, 0.5, -0.5};
  second.distance = 2.0;
  second.q_final.reset();
  const ProblemConfig none = without_final_cost(first);
  EXPECT_TRUE(CollocationNlp::same_recording(first, second));
  EXPECT_FALSE(CollocationNlp::same_recording(first, none));
  CollocationNlp reused(first);
  EXPECT_THROW(reused.reconfigure(none), std::invalid_argument);
  reused.reconfigure(second);
  CollocationNlp fresh(second);
  const std::vector<double> x = random_point(fresh, 5);
  double fr = 0, ff = 0;
  ASSERT_TRUE(reused.objective(x, fr).ok);
  ASSERT_TRUE(fresh.objective(x, ff).ok);
  EXPECT_EQ(fr, ff);
  // Only one of the two lists: the other's weights are 0.
  ProblemConfig only_q = first;
  only_q.qd_final_weight.reset();
  EXPECT_TRUE(only_q.has_final_cost());
  EXPECT_TRUE(CollocationNlp::same_recording(first, only_q));
}

TEST(FinalCost, ABadWeightIsRefusedNamingItsKey) {
  ProblemConfig c = with_final_cost(small());
  c.q_final_weight = std::vector<double>{1.0, 2.0};
  try {
    c.validate();
    FAIL() << "two weights for three coordinates accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "problem.q_final_weight");
  }
  c.q_final_weight = std::vector<double>{1.0, -2.0, 0.0};
  EXPECT_THROW(c.validate(), ConfigError);
  c.q_final_weight = std::vector<double>{1.0, ProblemConfig::kInf, 0.0};
  EXPECT_THROW(c.validate(), ConfigError);
}

TEST(FinalCost, HalfItsSquaredResidualsIsTheTerm) {
  // Weights of 0 elsewhere: the least-squares objective is the final cost alone, at any point,
  // and its residual Jacobian is finite where a weight is 0 (the square root's derivative).
  ProblemConfig c = with_final_cost(small());
  c.weights = {0, 0, 0, 0, 0};
  CollocationNlp nlp(c);
  LeastSquaresObjective& ls = *nlp.least_squares();
  EXPECT_EQ(ls.num_residuals(),
            nlp.layout().intervals() * (2 + 3 + 1) + (nlp.layout().intervals() - 1) * 4 + 6);
  for (unsigned seed : {6u, 7u}) {
    const std::vector<double> x = random_point(nlp, seed);
    std::vector<double> r(ls.num_residuals());
    ASSERT_TRUE(ls.residuals(x, r).ok);
    double half = 0;
    for (double v : r) half += 0.5 * v * v;
    double f = 0;
    ASSERT_TRUE(nlp.objective(x, f).ok);
    EXPECT_NEAR(half, f, 1e-12 * std::max(1.0, f));
    EXPECT_NEAR(f, closed_form(c, nlp.layout(), x), 1e-12 * std::max(1.0, f));
    std::vector<double> jac(ls.residual_jacobian_pattern().nnz());
    ASSERT_TRUE(ls.residual_jacobian(x, jac).ok);
    for (double v : jac) ASSERT_TRUE(std::isfinite(v));
  }
}

}  // namespace
}  // namespace stride::problem
