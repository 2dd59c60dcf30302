#include "plan.hpp"

#include <cmath>
#include <limits>

#include "stride/strategies/grid_transfer.hpp"

namespace stride::mpc {

/// The warm start of horizon `to` (of `layout`, configured as `config`): the last plan moved onto
/// it, primal and dual, the reference filling in past the last plan's end (a receding horizon
/// moved on).
backends::WarmStart moved_onto(const Plan& last, const Plan& reference,
                               const problem::ProblemConfig& config, const problem::Layout& layout,
                               const Horizon& to) {
  backends::WarmStart start;
  const Trajectory ref = reference.trajectory();
  const Trajectory ref_lambda{reference.layout, reference.lambda, reference.horizon};
  const Trajectory ref_zl{reference.layout, reference.z_lower, reference.horizon};
  const Trajectory ref_zu{reference.layout, reference.z_upper, reference.horizon};
  const bool ref_duals = reference.lambda.size() == reference.layout.num_constraints() &&
                         reference.z_lower.size() == reference.layout.num_variables() &&
                         reference.z_upper.size() == reference.layout.num_variables();
  start.x = shift_variables(last.trajectory(), layout, to, &ref);
  strategies::project_contact_forces(config, start.x);
  if (last.lambda.size() == last.layout.num_constraints()) {
    start.lambda = shift_constraints({last.layout, last.lambda, last.horizon}, layout, to,
                                     ref_duals ? &ref_lambda : nullptr);
  }
  if (last.z_lower.size() == last.layout.num_variables() &&
      last.z_upper.size() == last.layout.num_variables()) {
    start.z_lower = shift_variables({last.layout, last.z_lower, last.horizon}, layout, to,
                                    ref_duals ? &ref_zl : nullptr);
    start.z_upper = shift_variables({last.layout, last.z_upper, last.horizon}, layout, to,
                                    ref_duals ? &ref_zu : nullptr);
  }
  return start;
}

Command command_of(const Plan& plan, double t) {
  Command c;
  c.u = control_at(plan.trajectory(), t + kSameTime);
  c.until = std::numeric_limits<double>::infinity();
  const Horizon& h = plan.horizon;
  const double step = h.step(plan.layout);
  const double k = std::floor((t + kSameTime - h.start) / step);
  if (k >= 0 && k + 1 < static_cast<double>(plan.layout.intervals())) {
    c.until = h.start + (k + 1) * step;
  }
  return c;
}

}  // namespace stride::mpc
