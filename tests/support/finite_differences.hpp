#pragma once
// Central finite differences and a comparison with explicit tolerances: the independent check
// every derivative driver in stride is tested against.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace stride::testing {

using VectorFunction = std::function<std::vector<double>(const std::vector<double>&)>;

inline double fd_step(double x, double h) { return h * (1.0 + std::fabs(x)); }

/// Dense m x n Jacobian, row-major, by central differences (error O(h^2)).
inline std::vector<double> fd_jacobian(const VectorFunction& f, std::vector<double> x,
                                       double h = 1e-6) {
  const std::size_t n = x.size();
  const std::size_t m = f(x).size();
  std::vector<double> jac(m * n);
  for (std::size_t j = 0; j < n; ++j) {
    const double xj = x[j], hj = fd_step(xj, h);
    x[j] = xj + hj;
    const auto fp = f(x);
    x[j] = xj - hj;
    const auto fm = f(x);
    x[j] = xj;
    for (std::size_t i = 0; i < m; ++i) jac[i * n + j] = (fp[i] - fm[i]) / (2 * hj);
  }
  return jac;
}

/// Dense n x n Hessian of phi(x) = sum_i w_i f_i(x), by central second differences.
inline std::vector<double> fd_hessian(const VectorFunction& f, const std::vector<double>& w,
                                      std::vector<double> x, double h = 1e-4) {
  const std::size_t n = x.size();
  auto phi = [&](const std::vector<double>& z) {
    const auto y = f(z);
    double s = 0;
    for (std::size_t i = 0; i < y.size(); ++i) s += w[i] * y[i];
    return s;
  };
  std::vector<double> hess(n * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      const double xi = x[i], xj = x[j], hi = fd_step(xi, h), hj = fd_step(xj, h);
      auto at = [&](double si, double sj) {
        x[i] = xi;
        x[j] = xj;
        x[i] += si * hi;
        x[j] += sj * hj;
        const double v = phi(x);
        x[i] = xi;
        x[j] = xj;
        return v;
      };
      const double v = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4 * hi * hj);
      hess[i * n + j] = hess[j * n + i] = v;
    }
  }
  return hess;
}

struct Comparison {
  bool ok = true;
  std::size_t worst = 0;
  double worst_error = 0, worst_got = 0, worst_expected = 0;
  std::string message() const {
    std::ostringstream os;
    os << (ok ? "match" : "MISMATCH") << ": worst entry " << worst << " got " << worst_got
       << " expected " << worst_expected << " (error " << worst_error << ")";
    return os.str();
  }
};

/// |got - expected| <= abs_tol + rel_tol * |expected| for every entry.
inline Comparison compare(const std::vector<double>& got, const std::vector<double>& expected,
                          double rel_tol, double abs_tol) {
  Comparison c;
  if (got.size() != expected.size()) {
    c.ok = false;
    c.worst_error = INFINITY;
    return c;
  }
  double worst_ratio = -1;
  for (std::size_t k = 0; k < got.size(); ++k) {
    const double err = std::fabs(got[k] - expected[k]);
    const double allowed = abs_tol + rel_tol * std::fabs(expected[k]);
    const double ratio = err / allowed;
    if (!(ratio <= 1.0)) c.ok = false;
    if (!(ratio <= worst_ratio)) {
      worst_ratio = std::isnan(ratio) ? INFINITY : ratio;
      c.worst = k;
      c.worst_error = err;
      c.worst_got = got[k];
      c.worst_expected = expected[k];
    }
  }
  return c;
}

}  // namespace stride::testing
