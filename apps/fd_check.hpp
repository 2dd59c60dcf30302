#pragma once
// An NLP's derivatives against fourth-order central differences, entry by entry, with names:
// the Jacobian and gradient from values, the Lagrangian Hessian from Lagrangian gradients.

#include <span>
#include <string>

#include "stride/problem/nlp.hpp"

namespace stride::apps {

struct FdWorst {
  double error = 0;  // |AD - FD| / (1 + |AD|): entries that vanish analytically meet FD noise
  std::string where;
  double ad = 0, fd = 0;
};

struct FdReport {
  FdWorst jacobian, gradient, hessian;
  std::string failed_evaluation;  // the first evaluation that failed (NaN/Inf), if one did
  /// Every error small and finite (a NaN anywhere fails), and no evaluation failed.
  bool ok() const {
    return failed_evaluation.empty() && jacobian.error < 1e-6 && gradient.error < 1e-6 &&
           hessian.error < 1e-5;
  }
};

/// Checks every `column_stride`-th column at x, the Hessian for (sigma, lambda).
FdReport check_with_finite_differences(problem::Nlp& nlp, std::span<const double> x, double sigma,
                                       std::span<const double> lambda,
                                       std::size_t column_stride = 1);

}  // namespace stride::apps
