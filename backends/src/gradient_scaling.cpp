#include "gradient_scaling.hpp"

#include <algorithm>
#include <cmath>

namespace stride::backends {
namespace {

double factor(double largest, double max_gradient, double min_value) {
  if (!(largest > max_gradient)) return 1;  // also NaN: an unusable gradient is not scaled
  return std::max(min_value, max_gradient / largest);
}

}  // namespace

GradientScaling gradient_scaling(problem::Nlp& nlp, std::span<const double> x, double max_gradient,
                                 double min_value) {
  GradientScaling s;
  s.constraints.assign(nlp.num_constraints(), 1.0);
  if (!(max_gradient > 0)) return s;
  std::vector<double> grad(nlp.num_variables());
  if (nlp.gradient(x, grad).ok) {
    double largest = 0;
    for (const double v : grad) largest = std::max(largest, std::abs(v));
    s.objective = factor(largest, max_gradient, min_value);
  }
  const ad::SparsityPattern& p = nlp.jacobian_pattern();
  std::vector<double> jac(p.nnz());
  if (!nlp.jacobian(x, jac).ok) return s;
  for (std::size_t r = 0; r < p.rows; ++r) {
    double largest = 0;
    for (auto k = p.row_begin[r]; k < p.row_begin[r + 1]; ++k) {
      largest = std::max(largest, std::abs(jac[k]));
    }
    s.constraints[r] = factor(largest, max_gradient, min_value);
  }
  return s;
}

}  // namespace stride::backends
