#include <stdexcept>
#include <string>

#include "stride/problem/transcription.hpp"

namespace stride::problem {

void project_contact_forces(const ProblemConfig& config, std::span<double> x) {
  const Layout layout(config);
  if (x.size() != layout.num_variables()) {
    throw std::invalid_argument("stride::problem::project_contact_forces: x has " +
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

}  // namespace stride::problem
