#include "stride/problem/fd_check.hpp"

#include <cmath>
#include <vector>

namespace stride::problem {
namespace {

/// Keeps the worst entry (outside the pattern: ad = 0, floor = 1, so the error is |fd|); a NaN or
/// Inf on either side is the worst there is (a comparison with NaN is false, so `err > w.error`
/// alone would pass it over).
void note(FdWorst& w, double ad, double fd, double floor, const std::string& where) {
  double err = std::fabs(ad - fd) / (floor + std::fabs(ad));
  if (!std::isfinite(err)) err = INFINITY;
  if (err > w.error || (err == INFINITY && w.where.empty())) w = {err, where, ad, fd};
}

}  // namespace

FdReport check_with_finite_differences(Nlp& nlp, std::span<const double> x0, double sigma,
                                       std::span<const double> lambda, const FdOptions& options) {
  const std::size_t n = nlp.num_variables(), m = nlp.num_constraints();
  const auto& jp = nlp.jacobian_pattern();
  const auto& hp = nlp.hessian_pattern();
  std::vector<double> x(x0.begin(), x0.end());
  std::vector<double> jac(jp.nnz()), grad(n), hess(hp.nnz()), jv(jp.nnz());
  FdReport r;
  // A failed evaluation is a failed check, with where it happened: its values mean nothing.
  const auto checked = [&](const EvalStatus& s, const char* what) {
    if (!s.ok && r.failed_evaluation.empty())
      r.failed_evaluation = std::string(what) + ": " + nlp.describe(s);
  };
  checked(nlp.jacobian(x, jac), "Jacobian");
  checked(nlp.gradient(x, grad), "gradient");
  checked(nlp.hessian(x, sigma, lambda, hess), "Hessian");
  auto lagrangian_gradient = [&](std::vector<double>& lg) {
    checked(nlp.gradient(x, lg), "gradient");
    checked(nlp.jacobian(x, jv), "Jacobian");
    for (auto& v : lg) v *= sigma;
    for (std::size_t i = 0; i < m; ++i) {
      for (auto k = jp.row_begin[i]; k < jp.row_begin[i + 1]; ++k)
        lg[jp.col[k]] += lambda[i] * jv[k];
    }
  };
  std::vector<double> gs[4], ls[4];
  double fs[4];
  for (auto& v : gs) v.resize(m);
  for (auto& v : ls) v.resize(n);
  for (std::size_t j = 0; j < n; j += options.column_stride) {
    const double xj = x[j], h = 1e-5 * (1 + std::fabs(xj));
    const double offsets[4] = {h, -h, 2 * h, -2 * h};
    for (int s = 0; s < 4; ++s) {
      x[j] = xj + offsets[s];
      checked(nlp.constraints(x, gs[s]), "constraints");
      checked(nlp.objective(x, fs[s]), "objective");
      lagrangian_gradient(ls[s]);
    }
    x[j] = xj;
    auto fd = [&](double a, double b, double c, double d) {
      return (8 * (a - b) - (c - d)) / (12 * h);
    };
    const double f1 = options.first_order_floor, f2 = options.second_order_floor;
    for (std::size_t i = 0; i < m; ++i) {
      const auto e = jp.find(i, j);
      const double d = fd(gs[0][i], gs[1][i], gs[2][i], gs[3][i]);
      const std::string where = "d " + nlp.constraint_name(i) + " / d " + nlp.variable_name(j);
      if (e >= 0) {
        note(r.jacobian, jac[static_cast<std::size_t>(e)], d, f1, where);
      } else {
        note(r.jacobian_outside, 0.0, d, 1.0, where + " (not in the pattern)");
      }
    }
    note(r.gradient, grad[j], fd(fs[0], fs[1], fs[2], fs[3]), f1,
         "d f / d " + nlp.variable_name(j));
    for (std::size_t i = 0; i < n; ++i) {
      const auto e = i >= j ? hp.find(i, j) : hp.find(j, i);
      const double d = fd(ls[0][i], ls[1][i], ls[2][i], ls[3][i]);
      const std::string where = "d2 L / d " + nlp.variable_name(i) + " d " + nlp.variable_name(j);
      if (e >= 0) {
        note(r.hessian, hess[static_cast<std::size_t>(e)], d, f2, where);
      } else {
        note(r.hessian_outside, 0.0, d, 1.0, where + " (not in the pattern)");
      }
    }
  }
  return r;
}

}  // namespace stride::problem
