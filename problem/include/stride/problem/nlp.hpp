#pragma once
// `Nlp`: a smooth nonlinear program, solver-independent.
//
//   minimise f(x)  subject to  g_lower <= g(x) <= g_upper,  x_lower <= x <= x_upper
//
// Sparse derivatives come with fixed patterns: the constraint Jacobian (rows = constraints,
// CSR) and the lower triangle of the Hessian of the Lagrangian sigma f + lambda^T g. Values are
// written in pattern order. Evaluations return an ad::EvalStatus: a NaN or Inf anywhere is a
// failed evaluation, never a silent one; `describe` turns it into a message with names.
// Evaluations are not const (they reuse buffers and caches) and not thread-safe.

#include <span>
#include <string>

#include "stride/ad/sparsity.hpp"
#include "stride/ad/tape.hpp"

namespace stride::problem {

using ad::EvalStatus;
using ad::SparsityPattern;

/// An objective written as a sum of squares, f(x) = 1/2 |r(x)|^2 wherever the constraints hold
/// (least-squares solvers use it; see problem/least_squares.hpp).
class LeastSquaresObjective {
 public:
  virtual ~LeastSquaresObjective() = default;
  virtual std::size_t num_residuals() const = 0;
  virtual const SparsityPattern& residual_jacobian_pattern() const = 0;
  virtual EvalStatus residuals(std::span<const double> x, std::span<double> r) = 0;
  virtual EvalStatus residual_jacobian(std::span<const double> x, std::span<double> values) = 0;
};

class Nlp {
 public:
  virtual ~Nlp() = default;

  virtual std::size_t num_variables() const = 0;
  virtual std::size_t num_constraints() const = 0;
  virtual std::span<const double> variable_lower() const = 0;
  virtual std::span<const double> variable_upper() const = 0;
  virtual std::span<const double> constraint_lower() const = 0;
  virtual std::span<const double> constraint_upper() const = 0;
  virtual std::span<const double> initial_point() const = 0;

  virtual EvalStatus objective(std::span<const double> x, double& f) = 0;
  virtual EvalStatus gradient(std::span<const double> x, std::span<double> grad) = 0;
  virtual EvalStatus constraints(std::span<const double> x, std::span<double> g) = 0;
  virtual const SparsityPattern& jacobian_pattern() const = 0;
  virtual EvalStatus jacobian(std::span<const double> x, std::span<double> values) = 0;
  virtual const SparsityPattern& hessian_pattern() const = 0;
  virtual EvalStatus hessian(std::span<const double> x, double sigma,
                             std::span<const double> lambda, std::span<double> values) = 0;

  /// Human-readable names for messages, e.g. "q2[17]" and "dyn_q1[45]".
  virtual std::string variable_name(std::size_t i) const = 0;
  virtual std::string constraint_name(std::size_t j) const = 0;
  /// The objective as least squares, when the problem knows one (nullptr: it does not).
  virtual LeastSquaresObjective* least_squares() { return nullptr; }

  /// A failed evaluation in words.
  virtual std::string describe(const EvalStatus& status) const { return status.message(); }
};

}  // namespace stride::problem
