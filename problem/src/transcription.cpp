#include "stride/problem/transcription.hpp"

#include <algorithm>
#include <stdexcept>

namespace stride::problem {

std::vector<double> parameter_vector(const ProblemConfig& c) {
  std::vector<double> p(u_max_parameter(c.u_max.size()));
  p[kStep] = c.step();
  p[kGravity] = c.gravity;
  p[kSlope] = c.slope;
  p[kF0] = c.contact.f0;
  p[kKappa] = c.contact.kappa;
  p[kMu] = c.contact.mu;
  p[kVhat] = c.contact.vhat;
  p[kWeightControl] = c.weights.control;
  p[kWeightAcceleration] = c.weights.acceleration;
  p[kWeightSliding] = c.weights.sliding;
  p[kWeightControlRate] = c.weights.control_rate;
  p[kWeightForceRate] = c.weights.force_rate;
  for (std::size_t j = 0; j < c.u_max.size(); ++j) p[u_max_parameter(j)] = c.u_max[j];
  return p;
}

std::vector<double> naive_guess(const ProblemConfig& config) {
  const Layout lay(config);
  std::vector<double> x(lay.num_variables(), 0.0);
  const std::vector<double> qf = config.final_configuration();
  const std::size_t N = lay.intervals();
  for (std::size_t k = 0; k <= N; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(N);
    const double blend = s * s * (3.0 - 2.0 * s);
    for (std::size_t i = 0; i < lay.dof(); ++i) {
      const double q0 = config.q_initial[i];
      x[lay.q(k, i)] = q0 == qf[i] ? q0 : q0 + (qf[i] - q0) * blend;
    }
  }
  return x;
}

}  // namespace stride::problem
