#pragma once
// Ipopt's gradient-based scaling (its nlp_scaling_method = gradient-based), for the backends
// that have none of their own: at the start point, the objective and each constraint row whose
// largest gradient entry exceeds `max_gradient` are scaled down to it, once, and never changed.
// Why: SLSQP's quasi-Newton model and an augmented Lagrangian's penalty both weigh every row
// alike, so one row with gradients of 1e3 next to rows of 1e-1 dominates their steps.

#include <span>
#include <vector>

#include "stride/problem/nlp.hpp"

namespace stride::backends {

struct GradientScaling {
  double objective = 1;
  std::vector<double> constraints;  // one factor per constraint row, in (0, 1]
};

/// The factors at `x`: min(1, max_gradient / max_i |d/dx_i|), floored at `min_value` (Ipopt's
/// nlp_scaling_min_value). A row without entries, or an evaluation that fails, keeps 1.
/// `max_gradient` <= 0: no scaling (every factor 1).
GradientScaling gradient_scaling(problem::Nlp& nlp, std::span<const double> x, double max_gradient,
                                 double min_value = 1e-8);

}  // namespace stride::backends
