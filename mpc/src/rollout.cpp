#include "stride/mpc/rollout.hpp"

#include <algorithm>

namespace stride::mpc {

RolloutReport roll_out(Plant& model, const problem::ProblemConfig& config,
                       const problem::Layout& layout, std::span<double> x) {
  const std::size_t n = layout.dof(), m = layout.actuated(), c = layout.contacts();
  const std::size_t N = layout.intervals();
  PlantState s{config.q_initial, config.qd_initial, std::vector<double>(2 * c)};
  for (std::size_t a = 0; a < c; ++a) {
    s.forces[2 * a] = x[layout.ft(0, a)];
    s.forces[2 * a + 1] = x[layout.fn(0, a)];
  }
  for (std::size_t i = 0; i < n; ++i) {
    x[layout.q(0, i)] = config.q_initial[i];
    x[layout.qd(0, i)] = config.qd_initial[i];
  }
  RolloutReport report;
  std::vector<double> u(m);
  for (std::size_t k = 0; k < N; ++k) {
    const bool fixed = (k + 1) * m <= config.u_fixed.size();
    for (std::size_t j = 0; j < m; ++j) {
      u[j] = fixed ? config.u_fixed[k * m + j]
                   : std::clamp(x[layout.u(k, j)], -config.u_max[j], config.u_max[j]);
    }
    PlantState next = s;
    if (!model.advance(next, u, config.step()).ok) break;
    bool inside = true;
    for (std::size_t i = 0; i < n; ++i) {
      inside = inside && next.q[i] >= config.q_lower[i] && next.q[i] <= config.q_upper[i] &&
               std::abs(next.qd[i]) <= config.qd_max[i];
    }
    if (!inside) break;
    for (std::size_t j = 0; j < m; ++j) x[layout.u(k, j)] = u[j];
    for (std::size_t a = 0; a < c; ++a) {
      x[layout.ft(k, a)] = next.forces[2 * a];
      x[layout.fn(k, a)] = next.forces[2 * a + 1];
    }
    for (std::size_t i = 0; i < n; ++i) {
      x[layout.q(k + 1, i)] = next.q[i];
      x[layout.qd(k + 1, i)] = next.qd[i];
    }
    s = std::move(next);
    report.intervals = k + 1;
  }
  return report;
}

}  // namespace stride::mpc
