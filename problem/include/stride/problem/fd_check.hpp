#pragma once
// An NLP's derivatives against fourth-order central differences, entry by entry, with names:
// the Jacobian and gradient from values, the Lagrangian Hessian from Lagrangian gradients, and
// the sparsity patterns (a difference where the pattern has no entry is reported too). Used by
// `stride check-derivatives`, `stride ad-demo` and the transcription's derivative tests.

#include <cstddef>
#include <span>
#include <string>

#include "stride/problem/nlp.hpp"

namespace stride::problem {

struct FdWorst {
  /// |AD - FD| / (floor + |AD|), or |FD| for an entry outside the pattern; a NaN anywhere is
  /// INFINITY.
  double error = 0;
  std::string where;
  double ad = 0, fd = 0;
};

struct FdOptions {
  /// The floor of the relative errors' denominators: entries that vanish analytically meet
  /// the differences' noise, which a floor of 1 absorbs; tests use smaller ones.
  double first_order_floor = 1.0;   // Jacobian and gradient
  double second_order_floor = 1.0;  // Hessian
  std::size_t column_stride = 1;    // check every column_stride-th column
};

struct FdReport {
  FdWorst jacobian, gradient, hessian;
  FdWorst jacobian_outside, hessian_outside;  // the largest |FD| where the pattern has no entry
  std::string failed_evaluation;  // the first evaluation that failed (NaN/Inf), if one did
  /// Every error small and finite (a NaN anywhere fails), and no evaluation failed.
  bool ok() const {
    return failed_evaluation.empty() && jacobian.error < 1e-6 && gradient.error < 1e-6 &&
           hessian.error < 1e-5 && jacobian_outside.error < 1e-6 && hessian_outside.error < 1e-5;
  }
};

/// Checks the columns of `options` at x, the Hessian for (sigma, lambda).
FdReport check_with_finite_differences(Nlp& nlp, std::span<const double> x, double sigma,
                                       std::span<const double> lambda,
                                       const FdOptions& options = {});

}  // namespace stride::problem
