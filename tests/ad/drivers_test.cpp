// The derivative drivers on functions mixing many operations and on the PRR-like stage:
// sparse Jacobian and Lagrangian Hessian against dense central differences (values, and every
// finite-difference non-zero inside the declared pattern), the interpreted and recorded
// second-order drivers against each other, products against the dense matrices, and the
// Jacobian of the gradient against the Hessian.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "finite_differences.hpp"
#include "prr_like_stage.hpp"
#include "stride/ad/derivatives.hpp"
#include "stride/ad/recorder.hpp"

namespace stride::ad {
namespace {

namespace st = stride::testing;

template <class T>
std::vector<T> mixed(const std::vector<T>& x, const std::vector<T>& p) {
  using std::atan2;
  using std::cosh;
  using std::exp;
  using std::expm1;
  using std::log;
  using std::log1p;
  using std::max;
  using std::pow;
  using std::sin;
  using std::sqrt;
  using std::tanh;
  using stride::ad::greater;
  using stride::ad::if_else;
  using stride::ad::softplus2;
  std::vector<T> y(5);
  y[0] = sin(x[0] * x[1]) + exp(x[2]) * x[3] / (1.0 + x[4] * x[4]);
  y[1] = tanh(x[5] / p[0]) * softplus2(x[6] - x[7]);
  y[2] = sqrt(1.0 + x[0] * x[0]) * pow(x[1] * x[1] + 1.0, 1.5) + atan2(x[2], 2.0 + x[3]);
  y[3] = log1p(x[4] * x[4]) * cosh(x[5]) - log(2.0 + sin(x[6])) * x[7] * p[1];
  y[4] =
      if_else(greater(x[0], x[1]), x[0] * x[1] * x[2], expm1(x[3]) * x[4]) + max(x[5], x[6]) * x[7];
  return y;
}

struct Problem {
  std::string name;
  Tape tape;
  std::vector<double> params;
  st::VectorFunction f;
  double scale;  // of the random points
};

void PrintTo(const Problem& p, std::ostream* os) { *os << p.name; }

std::vector<Problem> problems() {
  std::vector<Problem> out;
  const std::vector<double> pm{0.7, 1.3};
  out.push_back(
      {"mixed",
       record(8, 2,
              [](const std::vector<Var>& x, const std::vector<Var>& p) { return mixed(x, p); }),
       pm, [pm](const std::vector<double>& x) { return mixed(x, pm); }, 1.0});
  const auto pp = st::prr_like_params();
  // Softer contact so that finite differences resolve the curvature at random points.
  std::vector<double> soft = pp;
  soft[1] = 200.0;
  soft[4] = 0.5;
  out.push_back({"prr_like_stage",
                 record(16, 6,
                        [](const std::vector<Var>& z, const std::vector<Var>& p) {
                          return st::prr_like_stage(z, p);
                        }),
                 soft, [soft](const std::vector<double>& z) { return st::prr_like_stage(z, soft); },
                 0.5});
  return out;
}

std::vector<double> dense_jacobian(const SparsityPattern& p, const std::vector<double>& v) {
  std::vector<double> d(p.rows * p.cols, 0.0);
  std::size_t e = 0;
  for (const auto& [i, j] : p.entries()) d[i * p.cols + j] = v[e++];
  return d;
}

std::vector<double> dense_symmetric(const SparsityPattern& lower, const std::vector<double>& v) {
  const std::size_t n = lower.rows;
  std::vector<double> d(n * n, 0.0);
  std::size_t e = 0;
  for (const auto& [i, j] : lower.entries()) d[i * n + j] = d[j * n + i] = v[e++];
  return d;
}

class Drivers : public ::testing::TestWithParam<Problem> {};

TEST_P(Drivers, SparseJacobianMatchesFiniteDifferencesAndHoldsEveryNonzero) {
  const Problem& pb = GetParam();
  SparseJacobian jac(pb.tape);
  SparseJacobian fwd(pb.tape, JacobianMode::kForward);
  SparseJacobian rev(pb.tape, JacobianMode::kReverse);
  auto ws = jac.make_workspace();
  auto wf = fwd.make_workspace();
  auto wr = rev.make_workspace();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-pb.scale, pb.scale);
  const std::size_t n = pb.tape.num_inputs(), m = pb.tape.num_outputs();
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> x(n);
    for (auto& v : x) v = d(rng);
    std::vector<double> vals(jac.pattern().nnz()), vf(vals.size()), vr(vals.size());
    ASSERT_TRUE(jac.evaluate(x, pb.params, vals, ws).ok);
    ASSERT_TRUE(fwd.evaluate(x, pb.params, vf, wf).ok);
    ASSERT_TRUE(rev.evaluate(x, pb.params, vr, wr).ok);
    const auto dense = dense_jacobian(jac.pattern(), vals);
    const auto fd = st::fd_jacobian(pb.f, x);
    auto cmp = st::compare(dense, fd, 1e-6, 1e-7);
    EXPECT_TRUE(cmp.ok) << pb.name << ": " << cmp.message();
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (std::fabs(fd[i * n + j]) > 1e-7) {
          EXPECT_TRUE(jac.pattern().contains(i, j))
              << pb.name << " missing (" << i << "," << j << ")";
        }
      }
    }
    EXPECT_TRUE(st::compare(vf, vals, 1e-14, 1e-15).ok);
    EXPECT_TRUE(st::compare(vr, vals, 1e-14, 1e-15).ok);
    // Products against the dense matrix.
    Sweeps sw(pb.tape);
    std::vector<double> xdot(n), ydot(m), ybar(m), xbar(n);
    for (auto& v : xdot) v = d(rng);
    for (auto& v : ybar) v = d(rng);
    ASSERT_TRUE(sw.jvp(x, pb.params, xdot, ydot).ok);
    ASSERT_TRUE(sw.vjp(x, pb.params, ybar, xbar).ok);
    std::vector<double> jv(m, 0.0), vj(n, 0.0);
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        jv[i] += dense[i * n + j] * xdot[j];
        vj[j] += ybar[i] * dense[i * n + j];
      }
    }
    EXPECT_TRUE(st::compare(ydot, jv, 1e-12, 1e-13).ok);
    EXPECT_TRUE(st::compare(xbar, vj, 1e-12, 1e-13).ok);
  }
}

TEST_P(Drivers, LagrangianHessianMatchesFiniteDifferencesWithRandomMultipliers) {
  const Problem& pb = GetParam();
  SparseHessian hess(pb.tape);
  InterpretedHessian interp(pb.tape);
  auto ws = hess.make_workspace();
  EXPECT_EQ(hess.pattern(), interp.pattern());
  EXPECT_TRUE(is_star_coloring(hess.pattern(), hess.coloring()));
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> d(-pb.scale, pb.scale);
  const std::size_t n = pb.tape.num_inputs(), m = pb.tape.num_outputs();
  const SparsityPattern full = symmetric_from_lower(hess.pattern());
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> x(n), w(m);
    for (auto& v : x) v = d(rng);
    for (auto& v : w) v = 2 * d(rng) / pb.scale;
    std::vector<double> h(hess.pattern().nnz()), hi(h.size());
    ASSERT_TRUE(hess.evaluate(x, pb.params, w, h, ws).ok);
    ASSERT_TRUE(interp.evaluate(x, pb.params, w, hi).ok);
    EXPECT_TRUE(st::compare(hi, h, 1e-12, 1e-12).ok) << st::compare(hi, h, 1e-12, 1e-12).message();
    const auto dense = dense_symmetric(hess.pattern(), h);
    const auto fd = st::fd_hessian(pb.f, w, x);
    const auto cmp = st::compare(dense, fd, 2e-5, 2e-5);
    EXPECT_TRUE(cmp.ok) << pb.name << ": " << cmp.message();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (std::fabs(fd[i * n + j]) > 1e-4) {
          EXPECT_TRUE(full.contains(i, j)) << pb.name << " missing (" << i << "," << j << ")";
        }
      }
    }
    // Hessian-vector product against the dense matrix.
    Sweeps sw(pb.tape);
    std::vector<double> v(n), hv(n), expect(n, 0.0);
    for (auto& vi : v) vi = d(rng);
    ASSERT_TRUE(sw.hvp(x, pb.params, w, v, hv).ok);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) expect[i] += dense[i * n + j] * v[j];
    }
    EXPECT_TRUE(st::compare(hv, expect, 1e-11, 1e-12).ok);
  }
}

TEST_P(Drivers, JacobianOfTheGradientIsTheSymmetricHessian) {
  const Problem& pb = GetParam();
  const Tape grad = make_vjp_tape(pb.tape);  // (x; p, w) -> w^T J
  SparseJacobian jac_of_grad(grad);
  SparseHessian hess(pb.tape);
  auto wj = jac_of_grad.make_workspace();
  auto wh = hess.make_workspace();
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> d(-pb.scale, pb.scale);
  const std::size_t n = pb.tape.num_inputs(), m = pb.tape.num_outputs();
  std::vector<double> x(n), w(m);
  for (auto& v : x) v = d(rng);
  for (auto& v : w) v = d(rng);
  std::vector<double> pw = pb.params;
  pw.insert(pw.end(), w.begin(), w.end());
  std::vector<double> jv(jac_of_grad.pattern().nnz()), hv(hess.pattern().nnz());
  ASSERT_TRUE(jac_of_grad.evaluate(x, pw, jv, wj).ok);
  ASSERT_TRUE(hess.evaluate(x, pb.params, w, hv, wh).ok);
  const auto a = dense_jacobian(jac_of_grad.pattern(), jv);
  const auto b = dense_symmetric(hess.pattern(), hv);
  EXPECT_TRUE(st::compare(a, b, 1e-12, 1e-12).ok) << st::compare(a, b, 1e-12, 1e-12).message();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) EXPECT_NEAR(a[i * n + j], a[j * n + i], 1e-12);
  }
  EXPECT_EQ(symmetric_from_lower(hess.pattern()), jac_of_grad.pattern());
}

INSTANTIATE_TEST_SUITE_P(Functions, Drivers, ::testing::ValuesIn(problems()),
                         [](const auto& info) { return info.param.name; });

TEST(FiniteDifferenceChecker, FailsOnADeliberatelyWrongDerivative) {
  const st::VectorFunction f = [](const std::vector<double>& x) {
    return std::vector<double>{std::sin(x[0]) * x[1]};
  };
  const std::vector<double> x{0.3, 1.7};
  const std::vector<double> right{std::cos(0.3) * 1.7, std::sin(0.3)};
  std::vector<double> wrong = right;
  wrong[0] *= 1.001;  // a 0.1 % error in one entry
  EXPECT_TRUE(st::compare(right, st::fd_jacobian(f, x), 1e-6, 1e-8).ok);
  const auto bad = st::compare(wrong, st::fd_jacobian(f, x), 1e-6, 1e-8);
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.worst, 0u);
  std::vector<double> wrong_h{-std::sin(0.3) * 1.7, std::cos(0.3), std::cos(0.3), 1e-3};
  EXPECT_FALSE(st::compare(wrong_h, st::fd_hessian(f, {1.0}, x), 1e-5, 1e-5).ok);
  // A NaN never passes.
  EXPECT_FALSE(st::compare({NAN, right[1]}, right, 1.0, 1.0).ok);
}

TEST(DerivativeTapes, AreSmallAfterSimplification) {
  const Tape stage = record(16, 6, [](const std::vector<Var>& z, const std::vector<Var>& p) {
    return st::prr_like_stage(z, p);
  });
  SparseHessian hess(stage);
  SparseJacobian jac(stage);
  // Far below a coloured sweep's cost (colours x ~10 operations per taped operation).
  EXPECT_LT(hess.derivative_tape().num_operations(),
            static_cast<std::size_t>(hess.num_colors()) * 10 * stage.num_operations() / 4);
  EXPECT_LT(jac.derivative_tape().num_operations(), 4 * stage.num_operations());
}

}  // namespace
}  // namespace stride::ad
