#pragma once
// Small NLPs with known solutions, written densely by hand, for backend tests: every backend
// must solve them (or say why not) the same way.

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "stride/problem/nlp.hpp"

namespace stride::testing {

/// An Nlp from dense callbacks: the Jacobian pattern is full, the Hessian pattern the full lower
/// triangle.
class DenseNlp final : public problem::Nlp {
 public:
  using Vec = std::vector<double>;
  struct Functions {
    std::function<double(const Vec&)> f;
    std::function<Vec(const Vec&)> grad;
    std::function<Vec(const Vec&)> g;
    std::function<Vec(const Vec&)> jac;  // row-major m x n
    // Lower triangle, row-major (i >= j), of sigma * Hf + sum lambda_k Hg_k.
    std::function<Vec(const Vec&, double, const Vec&)> hess;
  };
  DenseNlp(std::size_t n, std::size_t m, Functions fn, Vec x0, Vec xl, Vec xu, Vec gl, Vec gu)
      : n_(n), m_(m), fn_(std::move(fn)), x0_(x0), xl_(xl), xu_(xu), gl_(gl), gu_(gu) {
    jac_.rows = m;
    jac_.cols = n;
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = 0; j < n; ++j) jac_.col.push_back(static_cast<std::uint32_t>(j));
      jac_.row_begin.push_back(static_cast<std::uint32_t>(jac_.col.size()));
    }
    hess_.rows = hess_.cols = n;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j <= i; ++j) hess_.col.push_back(static_cast<std::uint32_t>(j));
      hess_.row_begin.push_back(static_cast<std::uint32_t>(hess_.col.size()));
    }
  }
  std::size_t num_variables() const override { return n_; }
  std::size_t num_constraints() const override { return m_; }
  std::span<const double> variable_lower() const override { return xl_; }
  std::span<const double> variable_upper() const override { return xu_; }
  std::span<const double> constraint_lower() const override { return gl_; }
  std::span<const double> constraint_upper() const override { return gu_; }
  std::span<const double> initial_point() const override { return x0_; }
  problem::EvalStatus objective(std::span<const double> x, double& f) override {
    f = fn_.f(Vec(x.begin(), x.end()));
    return ok(std::isfinite(f));
  }
  problem::EvalStatus gradient(std::span<const double> x, std::span<double> out) override {
    return copy(fn_.grad(Vec(x.begin(), x.end())), out);
  }
  problem::EvalStatus constraints(std::span<const double> x, std::span<double> out) override {
    return copy(fn_.g(Vec(x.begin(), x.end())), out);
  }
  const problem::SparsityPattern& jacobian_pattern() const override { return jac_; }
  problem::EvalStatus jacobian(std::span<const double> x, std::span<double> out) override {
    return copy(fn_.jac(Vec(x.begin(), x.end())), out);
  }
  const problem::SparsityPattern& hessian_pattern() const override { return hess_; }
  problem::EvalStatus hessian(std::span<const double> x, double sigma,
                              std::span<const double> lambda, std::span<double> out) override {
    return copy(fn_.hess(Vec(x.begin(), x.end()), sigma, Vec(lambda.begin(), lambda.end())), out);
  }
  std::string variable_name(std::size_t i) const override { return "x" + std::to_string(i + 1); }
  std::string constraint_name(std::size_t j) const override { return "g" + std::to_string(j + 1); }

 private:
  static problem::EvalStatus ok(bool good) {
    problem::EvalStatus s;
    s.ok = good;
    return s;
  }
  static problem::EvalStatus copy(const Vec& v, std::span<double> out) {
    bool good = true;
    for (std::size_t i = 0; i < v.size(); ++i) {
      out[i] = v[i];
      good = good && std::isfinite(v[i]);
    }
    return ok(good);
  }
  std::size_t n_, m_;
  Functions fn_;
  Vec x0_, xl_, xu_, gl_, gu_;
  problem::SparsityPattern jac_, hess_;
};

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Hock-Schittkowski 71: min x1 x4 (x1 + x2 + x3) + x3, x1 x2 x3 x4 >= 25, |x|^2 = 40,
/// 1 <= x <= 5, from (1, 5, 5, 1). Solution f* = 17.0140173, x* = (1, 4.7429994, 3.8211503,
/// 1.3794082): x1 sits on its lower bound.
inline DenseNlp hs71() {
  using Vec = DenseNlp::Vec;
  DenseNlp::Functions fn;
  fn.f = [](const Vec& x) { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; };
  fn.grad = [](const Vec& x) {
    return Vec{x[3] * (2 * x[0] + x[1] + x[2]), x[0] * x[3], x[0] * x[3] + 1,
               x[0] * (x[0] + x[1] + x[2])};
  };
  fn.g = [](const Vec& x) {
    return Vec{x[0] * x[1] * x[2] * x[3], x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3]};
  };
  fn.jac = [](const Vec& x) {
    return Vec{x[1] * x[2] * x[3], x[0] * x[2] * x[3], x[0] * x[1] * x[3], x[0] * x[1] * x[2],
               2 * x[0],           2 * x[1],           2 * x[2],           2 * x[3]};
  };
  fn.hess = [](const Vec& x, double s, const Vec& l) {
    // Lower triangle rows: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3)
    return Vec{s * 2 * x[3] + l[1] * 2,
               s * x[3] + l[0] * x[2] * x[3],
               l[1] * 2,
               s * x[3] + l[0] * x[1] * x[3],
               l[0] * x[0] * x[3],
               l[1] * 2,
               s * (2 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2],
               s * x[0] + l[0] * x[0] * x[2],
               s * x[0] + l[0] * x[0] * x[1],
               l[1] * 2};
  };
  return DenseNlp(4, 2, fn, {1, 5, 5, 1}, {1, 1, 1, 1}, {5, 5, 5, 5}, {25, 40}, {kInf, 40});
}

/// min 1/2 sum d_i x_i^2 - x_i, d = (1, 2, 3, 4), subject to x1 + x2 + x3 + x4 = 1 and
/// x1 - x3 = 0.5, x free. From zero. The solution solves the KKT system (see the test).
inline DenseNlp equality_qp() {
  using Vec = DenseNlp::Vec;
  DenseNlp::Functions fn;
  fn.f = [](const Vec& x) {
    double f = 0;
    for (int i = 0; i < 4; ++i) f += 0.5 * (i + 1) * x[i] * x[i] - x[i];
    return f;
  };
  fn.grad = [](const Vec& x) {
    Vec g(4);
    for (int i = 0; i < 4; ++i) g[i] = (i + 1) * x[i] - 1;
    return g;
  };
  fn.g = [](const Vec& x) { return Vec{x[0] + x[1] + x[2] + x[3], x[0] - x[2]}; };
  fn.jac = [](const Vec&) { return Vec{1, 1, 1, 1, 1, 0, -1, 0}; };
  fn.hess = [](const Vec&, double s, const Vec&) {
    return Vec{s * 1, 0, s * 2, 0, 0, s * 3, 0, 0, 0, s * 4};
  };
  return DenseNlp(4, 2, fn, {0, 0, 0, 0}, {-kInf, -kInf, -kInf, -kInf}, {kInf, kInf, kInf, kInf},
                  {1, 0.5}, {1, 0.5});
}

/// equality_qp's solution and multipliers (L = f + lambda^T g): x1..x4, lambda1, lambda2, from
/// its KKT system [D A^T; A 0] [x; lambda] = [1; b], solved densely.
inline std::vector<double> equality_qp_solution() {
  // Gaussian elimination with partial pivoting on the 6 x 6 system.
  double K[6][7] = {};
  const double A[2][4] = {{1, 1, 1, 1}, {1, 0, -1, 0}};
  for (int i = 0; i < 4; ++i) K[i][i] = i + 1, K[i][6] = 1;
  for (int r = 0; r < 2; ++r) {
    for (int j = 0; j < 4; ++j) K[4 + r][j] = K[j][4 + r] = A[r][j];
  }
  K[4][6] = 1, K[5][6] = 0.5;
  for (int c = 0; c < 6; ++c) {
    int p = c;
    for (int r = c + 1; r < 6; ++r) {
      if (std::abs(K[r][c]) > std::abs(K[p][c])) p = r;
    }
    for (int k = 0; k < 7; ++k) std::swap(K[c][k], K[p][k]);
    for (int r = 0; r < 6; ++r) {
      if (r == c) continue;
      const double f = K[r][c] / K[c][c];
      for (int k = 0; k < 7; ++k) K[r][k] -= f * K[c][k];
    }
  }
  std::vector<double> out(6);
  for (int i = 0; i < 6; ++i) out[i] = K[i][6] / K[i][i];
  return out;
}

/// Infeasible: x1 + x2 = 3 with 0 <= x <= 1; min x1^2 + x2^2.
inline DenseNlp infeasible() {
  using Vec = DenseNlp::Vec;
  DenseNlp::Functions fn;
  fn.f = [](const Vec& x) { return x[0] * x[0] + x[1] * x[1]; };
  fn.grad = [](const Vec& x) { return Vec{2 * x[0], 2 * x[1]}; };
  fn.g = [](const Vec& x) { return Vec{x[0] + x[1]}; };
  fn.jac = [](const Vec&) { return Vec{1, 1}; };
  fn.hess = [](const Vec&, double s, const Vec&) { return Vec{2 * s, 0, 2 * s}; };
  return DenseNlp(2, 1, fn, {0.5, 0.5}, {0, 0}, {1, 1}, {3}, {3});
}

/// min 0 (a constant) subject to x1^2 + x2^2 = 1, from (3, 3). Each SLSQP line search leaves the
/// objective where it was, so NLopt 2.7.1's ftol test ends SLSQP after its second iteration
/// with the constraint still violated (stevengj/nlopt#368): the case its restarts are for.
inline DenseNlp flat_circle() {
  using Vec = DenseNlp::Vec;
  DenseNlp::Functions fn;
  fn.f = [](const Vec&) { return 0.0; };
  fn.grad = [](const Vec&) { return Vec{0, 0}; };
  fn.g = [](const Vec& x) { return Vec{x[0] * x[0] + x[1] * x[1]}; };
  fn.jac = [](const Vec& x) { return Vec{2 * x[0], 2 * x[1]}; };
  fn.hess = [](const Vec&, double, const Vec& l) { return Vec{2 * l[0], 0, 2 * l[0]}; };
  return DenseNlp(2, 1, fn, {3, 3}, {-kInf, -kInf}, {kInf, kInf}, {1}, {1});
}

}  // namespace stride::testing
