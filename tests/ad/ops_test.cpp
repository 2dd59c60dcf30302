// Every operation of the tape: value, first and second derivatives against closed forms and
// central finite differences at seeded random points, through every driver; then the domain
// edges (log near 0, sqrt at 0, pow with a negative base, tanh saturation, softplus at +-1000).

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "finite_differences.hpp"
#include "stride/ad/derivatives.hpp"
#include "stride/ad/recorder.hpp"

namespace stride::ad {
namespace {

namespace m {
using std::atan2;
using std::cos;
using std::cosh;
using std::exp;
using std::exp2;
using std::expm1;
using std::log;
using std::log1p;
using std::log2;
using std::max;
using std::min;
using std::pow;
using std::sin;
using std::sinh;
using std::sqrt;
using std::tan;
using std::tanh;
using stride::ad::greater;
using stride::ad::if_else;
using stride::ad::sigmoid2;
using stride::ad::sign;
using stride::ad::softplus2;
using stride::ad::square;
inline double abs(double x) { return std::fabs(x); }

struct Case {
  std::string name;
  int arity;
  std::function<Var(const std::vector<Var>&)> on_var;
  std::function<double(const std::vector<double>&)> on_double;
  std::function<std::vector<double>(const std::vector<double>&)> gradient;
  std::function<std::vector<double>(const std::vector<double>&)> hessian;  // dense n x n
  double lo, hi;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

#define STRIDE_CASE(NAME, ARITY, EXPR, GRAD, HESS, LO, HI) \
  Case {                                                   \
    NAME, ARITY,                                           \
        [](const std::vector<Var>& v) {                    \
          const auto& x = v[0];                            \
          const auto& y = v[ARITY - 1];                    \
          (void)y;                                         \
          return EXPR;                                     \
        },                                                 \
        [](const std::vector<double>& v) {                 \
          const double x = v[0], y = v[ARITY - 1];         \
          (void)y;                                         \
          return EXPR;                                     \
        },                                                 \
        [](const std::vector<double>& v) {                 \
          const double x = v[0], y = v[ARITY - 1];         \
          (void)x;                                         \
          (void)y;                                         \
          return std::vector<double> GRAD;                 \
        },                                                 \
        [](const std::vector<double>& v) {                 \
          const double x = v[0], y = v[ARITY - 1];         \
          (void)x;                                         \
          (void)y;                                         \
          return std::vector<double> HESS;                 \
        },                                                 \
        LO, HI                                             \
  }

const double ln2 = std::log(2.0);

std::vector<Case> cases() {
  return {
      STRIDE_CASE("neg", 1, -x, ({-1}), ({0}), -3, 3),
      STRIDE_CASE("square", 1, square(x), ({2 * x}), ({2}), -3, 3),
      STRIDE_CASE("sin", 1, sin(x), ({std::cos(x)}), ({-std::sin(x)}), -3, 3),
      STRIDE_CASE("cos", 1, cos(x), ({-std::sin(x)}), ({-std::cos(x)}), -3, 3),
      STRIDE_CASE("tan", 1, tan(x), ({1 + std::tan(x) * std::tan(x)}),
                  ({2 * std::tan(x) * (1 + std::tan(x) * std::tan(x))}), -1.2, 1.2),
      STRIDE_CASE("exp", 1, exp(x), ({std::exp(x)}), ({std::exp(x)}), -3, 3),
      STRIDE_CASE("log", 1, log(x), ({1 / x}), ({-1 / (x * x)}), 0.1, 5),
      STRIDE_CASE("log2", 1, log2(x), ({1 / (x * ln2)}), ({-1 / (x * x * ln2)}), 0.1, 5),
      STRIDE_CASE("exp2", 1, exp2(x), ({ln2 * std::exp2(x)}), ({ln2 * ln2 * std::exp2(x)}), -3, 3),
      STRIDE_CASE("log1p", 1, log1p(x), ({1 / (1 + x)}), ({-1 / ((1 + x) * (1 + x))}), -0.9, 3),
      STRIDE_CASE("expm1", 1, expm1(x), ({std::exp(x)}), ({std::exp(x)}), -3, 3),
      STRIDE_CASE("sqrt", 1, sqrt(x), ({0.5 / std::sqrt(x)}), ({-0.25 * std::pow(x, -1.5)}), 0.1,
                  4),
      STRIDE_CASE("tanh", 1, tanh(x), ({1 - std::tanh(x) * std::tanh(x)}),
                  ({-2 * std::tanh(x) * (1 - std::tanh(x) * std::tanh(x))}), -3, 3),
      STRIDE_CASE("sinh", 1, sinh(x), ({std::cosh(x)}), ({std::sinh(x)}), -3, 3),
      STRIDE_CASE("cosh", 1, cosh(x), ({std::sinh(x)}), ({std::cosh(x)}), -3, 3),
      STRIDE_CASE("abs", 1, abs(x), ({x > 0 ? 1.0 : -1.0}), ({0}), -3, 3),
      STRIDE_CASE("softplus2", 1, softplus2(x), ({1 / (1 + std::exp2(-x))}),
                  ({ln2 / (1 + std::exp2(-x)) * (1 - 1 / (1 + std::exp2(-x)))}), -6, 6),
      STRIDE_CASE("sigmoid2", 1, sigmoid2(x),
                  ({ln2 / (1 + std::exp2(-x)) * (1 - 1 / (1 + std::exp2(-x)))}),
                  ({ln2 * ln2 / (1 + std::exp2(-x)) * (1 - 1 / (1 + std::exp2(-x))) *
                    (1 - 2 / (1 + std::exp2(-x)))}),
                  -6, 6),
      STRIDE_CASE("pow_int_negative_base", 1, pow(x, 3), ({3 * x * x}), ({6 * x}), -2, 2),
      STRIDE_CASE("pow_real", 1, pow(x, 2.5), ({2.5 * std::pow(x, 1.5)}),
                  ({3.75 * std::pow(x, 0.5)}), 0.1, 3),
      STRIDE_CASE("pow_negative_exponent", 1, pow(x, -1.5), ({-1.5 * std::pow(x, -2.5)}),
                  ({3.75 * std::pow(x, -3.5)}), 0.2, 3),
      STRIDE_CASE("reciprocal", 1, 1.0 / x, ({-1 / (x * x)}), ({2 / (x * x * x)}), 0.2, 3),
      STRIDE_CASE("add", 2, x + y, ({1, 1}), ({0, 0, 0, 0}), -3, 3),
      STRIDE_CASE("sub", 2, x - y, ({1, -1}), ({0, 0, 0, 0}), -3, 3),
      STRIDE_CASE("mul", 2, x * y, ({y, x}), ({0, 1, 1, 0}), -3, 3),
      STRIDE_CASE("div", 2, x / y, ({1 / y, -x / (y * y)}),
                  ({0, -1 / (y * y), -1 / (y * y), 2 * x / (y * y * y)}), 0.3, 3),
      STRIDE_CASE("pow_variable", 2, pow(x, y),
                  ({y * std::pow(x, y - 1), std::pow(x, y) * std::log(x)}),
                  ({y * (y - 1) * std::pow(x, y - 2), std::pow(x, y - 1) * (1 + y * std::log(x)),
                    std::pow(x, y - 1) * (1 + y * std::log(x)),
                    std::pow(x, y) * std::log(x) * std::log(x)}),
                  0.3, 3),
      STRIDE_CASE(
          "atan2", 2, atan2(x, y), ({y / (x * x + y * y), -x / (x * x + y * y)}),
          ({-2 * x * y / std::pow(x * x + y * y, 2), (x * x - y * y) / std::pow(x * x + y * y, 2),
            (x * x - y * y) / std::pow(x * x + y * y, 2), 2 * x * y / std::pow(x * x + y * y, 2)}),
          0.2, 3),
      STRIDE_CASE("min", 2, min(x, y), ({x <= y ? 1.0 : 0.0, x <= y ? 0.0 : 1.0}), ({0, 0, 0, 0}),
                  -3, 3),
      STRIDE_CASE("max", 2, max(x, y), ({x >= y ? 1.0 : 0.0, x >= y ? 0.0 : 1.0}), ({0, 0, 0, 0}),
                  -3, 3),
      STRIDE_CASE(
          "if_else", 2, if_else(greater(x, y), x * x * y, sin(y)),
          (x > y ? std::vector<double>{2 * x * y, x * x} : std::vector<double>{0, std::cos(y)}),
          (x > y ? std::vector<double>{2 * y, 2 * x, 2 * x, 0}
                 : std::vector<double>{0, 0, 0, -std::sin(y)}),
          -3, 3),
  };
}

}  // namespace m

std::vector<double> dense_from_lower(const SparsityPattern& lower, const std::vector<double>& v) {
  const std::size_t n = lower.rows;
  std::vector<double> h(n * n, 0.0);
  std::size_t e = 0;
  for (const auto& [i, j] : lower.entries()) {
    h[i * n + j] = h[j * n + i] = v[e++];
  }
  return h;
}

class OperationTest : public ::testing::TestWithParam<m::Case> {};

TEST_P(OperationTest, ValueAndDerivativesMatchClosedFormsAndFiniteDifferences) {
  const m::Case& c = GetParam();
  const std::size_t n = static_cast<std::size_t>(c.arity);
  const Tape tape = record(n, 0, [&](const std::vector<Var>& x, const std::vector<Var>&) {
    return std::vector<Var>{c.on_var(x)};
  });
  Sweeps sweeps(tape);
  SparseHessian hessian(tape);
  InterpretedHessian interpreted(tape);
  SparseJacobian jacobian(tape);
  auto hws = hessian.make_workspace();
  auto jws = jacobian.make_workspace();
  const stride::testing::VectorFunction f = [&](const std::vector<double>& x) {
    return std::vector<double>{c.on_double(x)};
  };

  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> dist(c.lo, c.hi);
  for (int trial = 0; trial < 25; ++trial) {
    std::vector<double> x(n);
    for (auto& xi : x) xi = dist(rng);
    std::vector<double> y(1);
    ASSERT_TRUE(tape.evaluate(x, {}, y).ok);
    EXPECT_DOUBLE_EQ(y[0], c.on_double(x)) << c.name;

    const std::vector<double> grad_exact = c.gradient(x);
    std::vector<double> grad(n);
    ASSERT_TRUE(sweeps.gradient(x, {}, 0, grad).ok);
    auto cmp = stride::testing::compare(grad, grad_exact, 1e-12, 1e-14);
    EXPECT_TRUE(cmp.ok) << c.name << " gradient vs closed form: " << cmp.message();
    cmp = stride::testing::compare(grad, stride::testing::fd_jacobian(f, x), 1e-6, 1e-8);
    EXPECT_TRUE(cmp.ok) << c.name << " gradient vs FD: " << cmp.message();

    std::vector<double> jac(jacobian.pattern().nnz());
    ASSERT_TRUE(jacobian.evaluate(x, {}, jac, jws).ok);
    std::vector<double> jac_dense(n, 0.0);
    for (std::size_t e = 0; e < jac.size(); ++e) jac_dense[jacobian.pattern().col[e]] = jac[e];
    cmp = stride::testing::compare(jac_dense, grad_exact, 1e-12, 1e-14);
    EXPECT_TRUE(cmp.ok) << c.name << " sparse Jacobian: " << cmp.message();

    const std::vector<double> hess_exact = c.hessian(x);
    std::vector<double> hv(hessian.pattern().nnz()), hv2(hessian.pattern().nnz());
    const std::vector<double> w{1.7};
    ASSERT_TRUE(hessian.evaluate(x, {}, w, hv, hws).ok);
    ASSERT_TRUE(interpreted.evaluate(x, {}, w, hv2).ok);
    std::vector<double> scaled(hess_exact);
    for (auto& v : scaled) v *= w[0];
    const auto dense = dense_from_lower(hessian.pattern(), hv);
    cmp = stride::testing::compare(dense, scaled, 1e-11, 1e-13);
    EXPECT_TRUE(cmp.ok) << c.name << " Hessian (derivative tape) vs closed form: " << cmp.message();
    cmp = stride::testing::compare(dense_from_lower(interpreted.pattern(), hv2), scaled, 1e-11,
                                   1e-13);
    EXPECT_TRUE(cmp.ok) << c.name << " Hessian (interpreted) vs closed form: " << cmp.message();
    cmp = stride::testing::compare(dense, stride::testing::fd_hessian(f, w, x), 1e-5, 1e-6);
    EXPECT_TRUE(cmp.ok) << c.name << " Hessian vs FD: " << cmp.message();
  }
}

INSTANTIATE_TEST_SUITE_P(AllOperations, OperationTest, ::testing::ValuesIn(m::cases()),
                         [](const auto& info) { return info.param.name; });

// --- Domain edges ---------------------------------------------------------------------------

Tape unary_tape(Var (*f)(const Var&)) {
  return record(1, 0, [&](const std::vector<Var>& x, const std::vector<Var>&) {
    return std::vector<Var>{f(x[0])};
  });
}

TEST(DomainEdges, LogNearZeroIsExactAndLogAtZeroIsReported) {
  const Tape tape = unary_tape([](const Var& x) { return log(x); });
  SparseHessian hess(tape);
  auto ws = hess.make_workspace();
  std::vector<double> y(1), h(1), g(1);
  Sweeps sweeps(tape);
  const std::vector<double> x{1e-8};
  ASSERT_TRUE(tape.evaluate(x, {}, y).ok);
  ASSERT_TRUE(sweeps.gradient(x, {}, 0, g).ok);
  ASSERT_TRUE(hess.evaluate(x, {}, std::vector<double>{1.0}, h, ws).ok);
  EXPECT_DOUBLE_EQ(y[0], std::log(1e-8));
  EXPECT_DOUBLE_EQ(g[0], 1e8);
  EXPECT_DOUBLE_EQ(h[0], -1e16);

  const EvalStatus st = tape.evaluate(std::vector<double>{0.0}, {}, y);
  EXPECT_FALSE(st.ok);
  EXPECT_EQ(st.output, 0);
  EXPECT_EQ(st.op, Op::kLog);
  EXPECT_EQ(st.node, static_cast<std::int64_t>(tape.first_operation()));
  EXPECT_NE(st.message().find("log"), std::string::npos);
}

TEST(DomainEdges, SqrtAtZeroHasValueZeroAndReportsItsInfiniteSlope) {
  const Tape tape = unary_tape([](const Var& x) { return sqrt(x); });
  std::vector<double> y(1), g(1);
  ASSERT_TRUE(tape.evaluate(std::vector<double>{0.0}, {}, y).ok);
  EXPECT_EQ(y[0], 0.0);
  Sweeps sweeps(tape);
  const EvalStatus st = sweeps.gradient(std::vector<double>{0.0}, {}, 0, g);
  EXPECT_FALSE(st.ok);
  EXPECT_TRUE(std::isinf(g[0]));
}

TEST(DomainEdges, PowWithNegativeBase) {
  // Integer exponent: well defined, as for std::pow.
  const Tape cube = unary_tape([](const Var& x) { return pow(x, 3); });
  SparseHessian hess(cube);
  auto ws = hess.make_workspace();
  std::vector<double> y(1), h(1), g(1);
  Sweeps sweeps(cube);
  const std::vector<double> x{-2.0};
  ASSERT_TRUE(cube.evaluate(x, {}, y).ok);
  ASSERT_TRUE(sweeps.gradient(x, {}, 0, g).ok);
  ASSERT_TRUE(hess.evaluate(x, {}, std::vector<double>{1.0}, h, ws).ok);
  EXPECT_DOUBLE_EQ(y[0], -8.0);
  EXPECT_DOUBLE_EQ(g[0], 12.0);
  EXPECT_DOUBLE_EQ(h[0], -12.0);
  // Fractional exponent: NaN, reported with the operation.
  const Tape root = unary_tape([](const Var& x) { return pow(x, 2.5); });
  const EvalStatus st = root.evaluate(x, {}, y);
  EXPECT_FALSE(st.ok);
  EXPECT_EQ(st.op, Op::kPowConst);
  // Variable exponent: the value exists, the derivative in the exponent (log of a negative
  // base) does not, and is reported rather than hidden.
  const Tape var_pow = record(2, 0, [](const std::vector<Var>& v, const std::vector<Var>&) {
    return std::vector<Var>{pow(v[0], v[1])};
  });
  std::vector<double> g2(2);
  ASSERT_TRUE(var_pow.evaluate(std::vector<double>{-2.0, 3.0}, {}, y).ok);
  EXPECT_DOUBLE_EQ(y[0], -8.0);
  Sweeps vs(var_pow);
  EXPECT_FALSE(vs.gradient(std::vector<double>{-2.0, 3.0}, {}, 0, g2).ok);
  EXPECT_DOUBLE_EQ(g2[0], 12.0);
}

TEST(DomainEdges, TanhSaturatesWithoutNaN) {
  const Tape tape = unary_tape([](const Var& x) { return tanh(x); });
  SparseHessian hess(tape);
  auto ws = hess.make_workspace();
  Sweeps sweeps(tape);
  for (double x0 : {-1000.0, -40.0, 40.0, 1000.0}) {
    std::vector<double> y(1), g(1), h(1);
    const std::vector<double> x{x0};
    ASSERT_TRUE(tape.evaluate(x, {}, y).ok);
    ASSERT_TRUE(sweeps.gradient(x, {}, 0, g).ok);
    ASSERT_TRUE(hess.evaluate(x, {}, std::vector<double>{1.0}, h, ws).ok);
    EXPECT_EQ(y[0], x0 > 0 ? 1.0 : -1.0);
    EXPECT_NEAR(g[0], 0.0, 1e-30);
    EXPECT_NEAR(h[0], 0.0, 1e-30);
  }
}

TEST(DomainEdges, SoftplusAtPlusMinus1000DoesNotOverflow) {
  const Tape tape = unary_tape([](const Var& x) { return softplus2(x); });
  SparseHessian hess(tape);
  auto ws = hess.make_workspace();
  Sweeps sweeps(tape);
  std::vector<double> y(1), g(1), h(1);
  ASSERT_TRUE(tape.evaluate(std::vector<double>{1000.0}, {}, y).ok);
  ASSERT_TRUE(sweeps.gradient(std::vector<double>{1000.0}, {}, 0, g).ok);
  ASSERT_TRUE(hess.evaluate(std::vector<double>{1000.0}, {}, std::vector<double>{1.0}, h, ws).ok);
  EXPECT_DOUBLE_EQ(y[0], 1000.0);
  EXPECT_DOUBLE_EQ(g[0], 1.0);
  EXPECT_EQ(h[0], 0.0);
  ASSERT_TRUE(tape.evaluate(std::vector<double>{-1000.0}, {}, y).ok);
  ASSERT_TRUE(sweeps.gradient(std::vector<double>{-1000.0}, {}, 0, g).ok);
  ASSERT_TRUE(hess.evaluate(std::vector<double>{-1000.0}, {}, std::vector<double>{1.0}, h, ws).ok);
  // log2(1 + 2^-1000) = 2^-1000 / ln 2 to full precision; slope 2^-1000.
  EXPECT_NEAR(y[0] / (std::exp2(-1000.0) / std::log(2.0)), 1.0, 1e-14);
  EXPECT_NEAR(g[0] / std::exp2(-1000.0), 1.0, 1e-14);
  EXPECT_GE(h[0], 0.0);
  EXPECT_TRUE(std::isfinite(h[0]));
}

TEST(DomainEdges, UntakenBranchWithNaNLeavesDerivativesClean) {
  // if x > 0 then sqrt(x) else -x: at x = -1 the untaken sqrt is NaN.
  const Tape tape = record(1, 0, [](const std::vector<Var>& v, const std::vector<Var>&) {
    return std::vector<Var>{if_else(greater(v[0], Var(0.0)), sqrt(v[0]), -v[0])};
  });
  std::vector<double> y(1), g(1), h(1);
  const std::vector<double> x{-1.0};
  ASSERT_TRUE(tape.evaluate(x, {}, y).ok);
  EXPECT_EQ(y[0], 1.0);
  Sweeps sweeps(tape);
  ASSERT_TRUE(sweeps.gradient(x, {}, 0, g).ok);
  EXPECT_EQ(g[0], -1.0);
  SparseHessian hess(tape);
  auto ws = hess.make_workspace();
  ASSERT_TRUE(hess.evaluate(x, {}, std::vector<double>{1.0}, h, ws).ok);
  EXPECT_EQ(h[0], 0.0);
  InterpretedHessian ih(tape);
  ASSERT_TRUE(ih.evaluate(x, {}, std::vector<double>{1.0}, h).ok);
  EXPECT_EQ(h[0], 0.0);
}

}  // namespace
}  // namespace stride::ad
