#pragma once
// The standard test functions of stride_bench_ad, written once as templates on the scalar so
// that stride and the competitor tape exactly the same arithmetic.

#include <cmath>
#include <vector>

namespace stride::bench {

/// Chained Rosenbrock: f(x) = sum_i 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2.
template <class T>
T rosenbrock(const std::vector<T>& x) {
  T f = T(0.0);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const T a = x[i + 1] - x[i] * x[i];
    const T b = 1.0 - x[i];
    f += 100.0 * (a * a) + b * b;
  }
  return f;
}

/// Its least-squares residuals r_{2i} = 10 (x_{i+1} - x_i^2), r_{2i+1} = 1 - x_i (for Jacobians).
template <class T>
std::vector<T> rosenbrock_residuals(const std::vector<T>& x) {
  std::vector<T> r;
  r.reserve(2 * x.size());
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    r.push_back(10.0 * (x[i + 1] - x[i] * x[i]));
    r.push_back(1.0 - x[i]);
  }
  return r;
}

/// Banded trigonometric: y_i = sin(x_i + x_{i+1}) cos(x_{i+2} - x_i) + (i+1) (1 - cos x_i).
template <class T>
std::vector<T> banded_trig(const std::vector<T>& x) {
  using std::cos;
  using std::sin;
  std::vector<T> y;
  y.reserve(x.size());
  for (std::size_t i = 0; i + 2 < x.size(); ++i) {
    y.push_back(sin(x[i] + x[i + 1]) * cos(x[i + 2] - x[i]) +
                static_cast<double>(i + 1) * (1.0 - cos(x[i])));
  }
  return y;
}

}  // namespace stride::bench
