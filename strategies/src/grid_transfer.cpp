#include "stride/strategies/grid_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "stride/problem/contact.hpp"

namespace stride::strategies {

using namespace problem;  // the transcription's layout, chain and contact model

std::vector<double> interpolate(const Layout& from, std::span<const double> x, const Layout& to) {
  if (from.dof() != to.dof() || from.actuated() != to.actuated() ||
      from.contacts() != to.contacts()) {
    throw std::invalid_argument(
        "stride::strategies::interpolate: the two grids belong to different models");
  }
  if (x.size() != from.num_variables()) {
    throw std::invalid_argument("stride::strategies::interpolate: x has " +
                                std::to_string(x.size()) + " entries, the source grid " +
                                std::to_string(from.num_variables()));
  }
  const std::size_t n = from.dof(), w = from.actuated() + 2 * from.contacts();
  const double Nf = static_cast<double>(from.intervals()), Nt = static_cast<double>(to.intervals());
  std::vector<double> y(to.num_variables(), 0.0);
  for (std::size_t k = 0; k <= to.intervals(); ++k) {
    // Target node k at the fraction k / Nt of the horizon: source interval j, weight theta.
    const double s = static_cast<double>(k) * Nf / Nt;
    std::size_t j = static_cast<std::size_t>(s);
    if (j >= from.intervals()) j = from.intervals() - 1;
    const double theta = s - static_cast<double>(j);
    for (std::size_t i = 0; i < 2 * n; ++i) {
      const double a = x[from.q(j, i)], b = x[from.q(j + 1, i)];
      y[to.q(k, i)] = k == to.intervals() ? b * theta + a * (1 - theta) : a + theta * (b - a);
    }
  }
  for (std::size_t k = 0; k < to.intervals(); ++k) {
    const double mid = (static_cast<double>(k) + 0.5) * Nf / Nt;
    const std::size_t j = std::min(static_cast<std::size_t>(mid), from.intervals() - 1);
    for (std::size_t i = 0; i < w; ++i) y[to.u(k, i)] = x[from.u(j, i)];
  }
  return y;
}

std::vector<double> interpolate_constraints(const Layout& from, std::span<const double> lambda,
                                            const Layout& to) {
  if (from.constraints_per_stage() != to.constraints_per_stage()) {
    throw std::invalid_argument(
        "stride::strategies::interpolate_constraints: the two grids belong to different models");
  }
  if (lambda.size() != from.num_constraints()) {
    throw std::invalid_argument("stride::strategies::interpolate_constraints: lambda has " +
                                std::to_string(lambda.size()) + " entries, the source grid " +
                                std::to_string(from.num_constraints()));
  }
  const std::size_t cps = to.constraints_per_stage();
  const double Nf = static_cast<double>(from.intervals()), Nt = static_cast<double>(to.intervals());
  std::vector<double> out(to.num_constraints());
  for (std::size_t k = 0; k < to.intervals(); ++k) {
    const double mid = (static_cast<double>(k) + 0.5) * Nf / Nt;
    const std::size_t j = std::min(static_cast<std::size_t>(mid), from.intervals() - 1);
    for (std::size_t r = 0; r < cps; ++r) out[k * cps + r] = lambda[j * cps + r];
  }
  // A periodic problem's boundary rows do not depend on the grid: taken as they are.
  if (from.periodic() && to.periodic()) {
    std::copy(lambda.begin() + static_cast<std::ptrdiff_t>(from.stage_constraints()), lambda.end(),
              out.begin() + static_cast<std::ptrdiff_t>(to.stage_constraints()));
  }
  return out;
}

void rescale_multipliers(const Layout& layout, double ratio, std::span<double> lambda) {
  if (lambda.size() != layout.num_constraints()) {
    throw std::invalid_argument(
        "stride::strategies::rescale_multipliers: " + std::to_string(lambda.size()) +
        " multipliers for " + std::to_string(layout.num_constraints()) + " constraints");
  }
  const std::size_t per_stage = layout.constraints_per_stage(), defects = 2 * layout.dof();
  for (std::size_t r = 0; r < layout.stage_constraints(); ++r) {
    if (r % per_stage >= defects) lambda[r] *= ratio;
  }
}

void project_contact_forces(const ProblemConfig& config, std::span<double> x) {
  const Layout layout(config);
  if (x.size() != layout.num_variables()) {
    throw std::invalid_argument("stride::strategies::project_contact_forces: x has " +
                                std::to_string(x.size()) + " entries, the grid " +
                                std::to_string(layout.num_variables()));
  }
  const PlanarChain& chain = config.model;
  const std::size_t n = layout.dof();
  const ContactParams& contact = config.contact;
  std::vector<double> qbar(n), qdbar(n);
  for (std::size_t k = 0; k < layout.intervals(); ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      qbar[i] = 0.5 * (x[layout.q(k, i)] + x[layout.q(k + 1, i)]);
      qdbar[i] = 0.5 * (x[layout.qd(k, i)] + x[layout.qd(k + 1, i)]);
    }
    const ChainPose<double> pose = chain_pose<double>(chain, qbar);
    for (std::size_t c = 0; c < layout.contacts(); ++c) {
      const ContactState<double> cs = contact_state(chain, pose, chain.contacts[c], qdbar);
      const double fn = normal_force(cs.gap, contact.f0, contact.kappa);
      x[layout.fn(k, c)] = fn;
      x[layout.ft(k, c)] = friction_force(fn, cs.slip_velocity, contact.mu, contact.vhat);
    }
  }
}

}  // namespace stride::strategies
