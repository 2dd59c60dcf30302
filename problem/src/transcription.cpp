#include "stride/problem/transcription.hpp"

#include <algorithm>
#include <stdexcept>

namespace stride::problem {

std::vector<double> parameter_vector(const ProblemConfig& c) {
  const std::size_t n = c.q_initial.size(), m = c.u_max.size();
  std::vector<double> p(generalized_force_parameter(m, n), 0.0);
  const auto set = [&](Param which, double value) { p[parameter_index(which)] = value; };
  set(Param::kStep, c.step());
  set(Param::kGravity, c.gravity);
  set(Param::kSlope, c.slope);
  set(Param::kF0, c.contact.f0);
  set(Param::kKappa, c.contact.kappa);
  set(Param::kMu, c.contact.mu);
  set(Param::kVhat, c.contact.vhat);
  set(Param::kWeightControl, c.weights.control);
  set(Param::kWeightAcceleration, c.weights.acceleration);
  set(Param::kWeightSliding, c.weights.sliding);
  set(Param::kWeightControlRate, c.weights.control_rate);
  set(Param::kWeightForceRate, c.weights.force_rate);
  for (std::size_t j = 0; j < m; ++j) p[u_max_parameter(j)] = c.u_max[j];
  if (c.generalized_force) {
    for (std::size_t i = 0; i < n; ++i)
      p[generalized_force_parameter(m, i)] = (*c.generalized_force)[i];
  }
  return p;
}

std::vector<double> final_cost_parameters(const ProblemConfig& c) {
  const std::size_t n = c.q_initial.size();
  std::vector<double> p = c.final_configuration();
  p.insert(p.end(), c.qd_final.begin(), c.qd_final.end());
  const std::vector<double> none(n, 0.0);
  const std::vector<double>& wq = c.q_final_weight.value_or(none);
  const std::vector<double>& wqd = c.qd_final_weight.value_or(none);
  p.insert(p.end(), wq.begin(), wq.end());
  p.insert(p.end(), wqd.begin(), wqd.end());
  return p;
}

std::vector<std::uint32_t> coupling_inputs(const Layout& layout, std::size_t k) {
  const CouplingWindow w(layout.actuated(), layout.contacts());
  std::vector<std::uint32_t> inputs(w.size());
  for (std::size_t side = 0; side < 2; ++side) {
    for (std::size_t j = 0; j < layout.actuated(); ++j) {
      inputs[w.u(side, j)] = static_cast<std::uint32_t>(layout.u(k + side, j));
    }
    for (std::size_t c = 0; c < layout.contacts(); ++c) {
      inputs[w.ft(side, c)] = static_cast<std::uint32_t>(layout.ft(k + side, c));
      inputs[w.fn(side, c)] = static_cast<std::uint32_t>(layout.fn(k + side, c));
    }
  }
  return inputs;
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
