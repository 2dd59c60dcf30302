// The first-order test every backend's point is judged by (kkt_check.hpp), on hand-made NLPs
// whose KKT points are known: an optimum, a feasible point that is not stationary, an active
// bound and an active row with the right and the wrong sign, a point near a bound, degenerate
// constraints, the scaling, a point that cannot be evaluated; then on the PRR at Ipopt's optimum.

#include "stride/backends/kkt_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dense_nlp.hpp"
#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace stride::backends {
namespace {

using testing::DenseNlp;
using testing::kInf;
using Vec = DenseNlp::Vec;

/// min c (x - target)^2 on lower <= x <= upper (one variable, no rows).
DenseNlp bounded_parabola(double target, double lower, double upper, double c = 1) {
  DenseNlp::Functions fn;
  fn.f = [=](const Vec& x) { return c * (x[0] - target) * (x[0] - target); };
  fn.grad = [=](const Vec& x) { return Vec{2 * c * (x[0] - target)}; };
  fn.g = [](const Vec&) { return Vec{}; };
  fn.jac = [](const Vec&) { return Vec{}; };
  fn.hess = [=](const Vec&, double s, const Vec&) { return Vec{2 * c * s}; };
  return DenseNlp(1, 0, fn, {0}, {lower}, {upper}, {}, {});
}

/// min slope_sign * x subject to the row x <= 1 (x free).
DenseNlp linear_under_a_row(double slope_sign) {
  DenseNlp::Functions fn;
  fn.f = [=](const Vec& x) { return slope_sign * x[0]; };
  fn.grad = [=](const Vec&) { return Vec{slope_sign}; };
  fn.g = [](const Vec& x) { return Vec{x[0]}; };
  fn.jac = [](const Vec&) { return Vec{1}; };
  fn.hess = [](const Vec&, double, const Vec&) { return Vec{0}; };
  return DenseNlp(1, 1, fn, {0}, {-kInf}, {kInf}, {-kInf}, {1});
}

/// min c (x1^2 + x2^2) subject to x1 + x2 = 1 and, when `twice`, 2 x1 + 2 x2 = 2 as well.
DenseNlp circle_on_a_line(double c, bool twice, Vec x0 = {1, 1}) {
  DenseNlp::Functions fn;
  fn.f = [=](const Vec& x) { return c * (x[0] * x[0] + x[1] * x[1]); };
  fn.grad = [=](const Vec& x) { return Vec{2 * c * x[0], 2 * c * x[1]}; };
  fn.g = [=](const Vec& x) {
    Vec g{x[0] + x[1]};
    if (twice) g.push_back(2 * x[0] + 2 * x[1]);
    return g;
  };
  fn.jac = [=](const Vec&) { return twice ? Vec{1, 1, 2, 2} : Vec{1, 1}; };
  fn.hess = [=](const Vec&, double s, const Vec&) { return Vec{2 * c * s, 0, 2 * c * s}; };
  const std::size_t m = twice ? 2 : 1;
  Vec b(m, 1.0);
  if (twice) b[1] = 2;
  return DenseNlp(2, m, fn, x0, {-kInf, -kInf}, {kInf, kInf}, b, b);
}

TEST(KktCheck, AnOptimumPassesWithTheMultipliersOfItsKktSystem) {
  const std::vector<double> sol = testing::equality_qp_solution();  // x, then lambda
  auto nlp = testing::equality_qp();
  const Vec x(sol.begin(), sol.begin() + 4);
  const KktReport r = kkt_check(nlp, x);
  ASSERT_TRUE(r.evaluated) << r.message;
  EXPECT_TRUE(r.passed());
  EXPECT_LT(r.stationarity, 1e-12);
  EXPECT_EQ(r.complementarity, 0);  // no inequalities
  EXPECT_LT(r.violation, 1e-14);
  ASSERT_EQ(r.lambda.size(), 2u);
  // The gradient's largest entry at x0 = 0 is 1 (< 100): no scaling, the multipliers as they are.
  EXPECT_NEAR(r.lambda[0], sol[4], 1e-10);
  EXPECT_NEAR(r.lambda[1], sol[5], 1e-10);
}

TEST(KktCheck, AFeasiblePointThatIsNotStationaryFails) {
  auto nlp = testing::equality_qp();
  const Vec x{0.5, 0.5, 0, 0};  // meets both rows
  const KktReport r = kkt_check(nlp, x);
  ASSERT_TRUE(r.evaluated);
  EXPECT_LT(r.violation, 1e-15);
  EXPECT_GT(r.stationarity, 0.1);
  EXPECT_FALSE(r.passed());
}

TEST(KktCheck, AnInfeasiblePointNamesItsMostViolatedRowOrVariable) {
  auto nlp = circle_on_a_line(1, true);  // x1 + x2 = 1 and 2 x1 + 2 x2 = 2
  const KktReport rows = kkt_check(nlp, Vec{1, 1});
  EXPECT_FALSE(rows.passed());
  EXPECT_DOUBLE_EQ(rows.violation, 2);  // the second row, 4 against 2
  EXPECT_EQ(rows.most_violated, "g2");
  auto box = bounded_parabola(2, 0, 1);
  const KktReport bound = kkt_check(box, Vec{1.5});
  EXPECT_DOUBLE_EQ(bound.violation, 0.5);
  EXPECT_EQ(bound.most_violated, "x1");
  EXPECT_EQ(kkt_check(box, Vec{1}).most_violated, "");  // nothing violated
  EXPECT_EQ(kkt_check(box, Vec{NAN}).violation, INFINITY);
}

TEST(KktCheck, AnActiveBoundPassesOnlyWithTheRightSign) {
  // min (x - 2)^2 on [0, 1]: x = 1, pushed up against its upper bound, z_upper = 2.
  auto pushed = bounded_parabola(2, 0, 1);
  const KktReport good = kkt_check(pushed, Vec{1});
  EXPECT_TRUE(good.passed()) << good.stationarity << " " << good.complementarity;
  EXPECT_NEAR(good.z_upper[0], 2, 1e-10);
  EXPECT_EQ(good.z_lower[0], 0);
  // min (x + 1)^2 on [0, 1] at x = 1: the gradient points into the box, so only a negative
  // bound multiplier would balance it. Not a KKT point, though feasible and on a bound.
  auto pulled = bounded_parabola(-1, 0, 1);
  const KktReport bad = kkt_check(pulled, Vec{1});
  EXPECT_FALSE(bad.passed());
  EXPECT_EQ(bad.z_upper[0], 0);
  // The gradient 4 can only be cancelled by the lower bound's multiplier, one slack (1) away:
  // the least-squares trade, (4 - z)^2 + (1 z)^2, leaves 2 in each residual.
  EXPECT_NEAR(bad.stationarity, 2, 1e-10);
  EXPECT_NEAR(bad.complementarity, 2, 1e-10);
  // ... and its optimum, on the lower bound.
  const KktReport lower = kkt_check(pulled, Vec{0});
  EXPECT_TRUE(lower.passed());
  EXPECT_NEAR(lower.z_lower[0], 2, 1e-10);
}

TEST(KktCheck, AnActiveInequalityRowPassesOnlyWithTheRightSign) {
  auto climbing = linear_under_a_row(-1);  // min -x, x <= 1: lambda = 1 at x = 1
  const KktReport good = kkt_check(climbing, Vec{1});
  EXPECT_TRUE(good.passed());
  EXPECT_NEAR(good.lambda[0], 1, 1e-10);
  auto falling = linear_under_a_row(1);  // min x, x <= 1: x = 1 is no optimum
  const KktReport bad = kkt_check(falling, Vec{1});
  EXPECT_FALSE(bad.passed());
  EXPECT_NEAR(bad.stationarity, 1, 1e-10);
}

TEST(KktCheck, APointShortOfItsBoundFailsOnComplementarity) {
  auto pushed = bounded_parabola(2, 0, 1);
  // 1e-3 short of the bound: balancing the gradient needs z ~ 2 on a slack of 1e-3.
  const KktReport near = kkt_check(pushed, Vec{1 - 1e-3});
  EXPECT_FALSE(near.passed());
  EXPECT_GT(near.residual(), 1e-4);
  // 1e-9 short: an interior point's distance, complementarity 2e-9.
  const KktReport close = kkt_check(pushed, Vec{1 - 1e-9});
  EXPECT_TRUE(close.passed()) << close.stationarity << " " << close.complementarity;
  EXPECT_NEAR(close.complementarity, 2e-9, 1e-10);
  // Beyond far_slack a bound gets no multiplier at all.
  const KktReport far = kkt_check(pushed, Vec{0.5}, {.far_slack = 0.1});
  EXPECT_EQ(far.columns, 0);
}

TEST(KktCheck, DegenerateRowsStillHaveMultipliers) {
  // The same row twice (scaled by 2): a rank-deficient Jacobian, yet (0.5, 0.5) is a KKT point.
  auto twice = circle_on_a_line(1, true);
  const KktReport r = kkt_check(twice, Vec{0.5, 0.5});
  ASSERT_TRUE(r.evaluated);
  EXPECT_TRUE(r.passed()) << r.stationarity;
  EXPECT_NEAR(r.lambda[0] + 2 * r.lambda[1], -1, 1e-8);  // only their combination is determined
  // min x subject to x^2 = 0: x = 0 is the optimum, but the row's gradient vanishes there, so no
  // multiplier balances the objective's: a minimum that is not a KKT point, and the test says so.
  DenseNlp::Functions fn;
  fn.f = [](const Vec& x) { return x[0]; };
  fn.grad = [](const Vec&) { return Vec{1}; };
  fn.g = [](const Vec& x) { return Vec{x[0] * x[0]}; };
  fn.jac = [](const Vec& x) { return Vec{2 * x[0]}; };
  fn.hess = [](const Vec&, double, const Vec& l) { return Vec{2 * l[0]}; };
  DenseNlp cusp(1, 1, fn, {1}, {-kInf}, {kInf}, {0}, {0});
  const KktReport c = kkt_check(cusp, Vec{0});
  EXPECT_EQ(c.violation, 0);
  EXPECT_FALSE(c.passed());
  EXPECT_NEAR(c.stationarity, 1, 1e-9);
}

TEST(KktCheck, TheScalingIsTheProblemsOwn) {
  // An objective a thousand or a million times larger, scaled at x0 to the same largest
  // gradient (100): the same residuals at the same point.
  const Vec x{0.5 + 1e-7, 0.5 - 1e-7};
  auto a = circle_on_a_line(1e3, false);
  auto b = circle_on_a_line(1e6, false);
  const KktReport ra = kkt_check(a, x), rb = kkt_check(b, x);
  EXPECT_NEAR(ra.stationarity, rb.stationarity, 1e-9 * ra.stationarity);
  // Scaled at x0 = (1, 1) (largest gradient 2e3 down to 100), the gradient at x is 100 x: the
  // residual 100 (1e-7, -1e-7) is what no multiplier of the row (1, 1) cancels. Had the scaling
  // been taken at x (largest gradient 1e3), it would read 2e-5.
  EXPECT_NEAR(ra.stationarity, 1e-5, 1e-8);
  EXPECT_FALSE(ra.passed());
}

TEST(KktCheck, APointThatCannotBeEvaluatedSaysWhere) {
  DenseNlp::Functions fn;
  fn.f = [](const Vec& x) { return std::sqrt(x[0]); };
  fn.grad = [](const Vec& x) { return Vec{0.5 / std::sqrt(x[0])}; };
  fn.g = [](const Vec&) { return Vec{}; };
  fn.jac = [](const Vec&) { return Vec{}; };
  fn.hess = [](const Vec&, double, const Vec&) { return Vec{0}; };
  DenseNlp root(1, 0, fn, {1}, {-kInf}, {kInf}, {}, {});
  const KktReport r = kkt_check(root, Vec{-1});
  EXPECT_FALSE(r.evaluated);
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.message.find("gradient"), std::string::npos) << r.message;
  EXPECT_TRUE(std::isinf(r.residual()));
  EXPECT_THROW((void)kkt_check(root, Vec{1, 2}), std::invalid_argument);
}

TEST(KktCheck, IpoptsOptimumOfTheReferenceProblemPassesAndItsStartDoesNot) {
  problem::ProblemConfig config;
  config.N = 10;
  problem::CollocationNlp nlp(config);
  const KktReport start = kkt_check(nlp, nlp.initial_point());
  ASSERT_TRUE(start.evaluated) << start.message;
  EXPECT_FALSE(start.passed());
  const SolveResult r = make_ipopt_solver()->solve(nlp, {});
  ASSERT_TRUE(r.converged()) << r.message;
  const KktReport end = kkt_check(nlp, r.x);
  EXPECT_TRUE(end.passed()) << "stationarity " << end.stationarity << ", complementarity "
                            << end.complementarity << ", violation " << end.violation;
  EXPECT_GT(end.columns, 0);
  // Moved off the optimum along a free variable's direction, it is no longer stationary.
  std::vector<double> moved = r.x;
  for (double& v : moved) v += 1e-3;
  EXPECT_FALSE(kkt_check(nlp, moved).passed());
}

}  // namespace
}  // namespace stride::backends
