#include "stride/problem/transcription.hpp"

#include <algorithm>
#include <stdexcept>

namespace stride::problem {

std::vector<double> parameter_vector(const ProblemConfig& c) {
  std::vector<double> p(kUMax0 + c.u_max.size());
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
  for (std::size_t j = 0; j < c.u_max.size(); ++j) p[kUMax0 + j] = c.u_max[j];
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

std::vector<double> interpolate(const Layout& from, std::span<const double> x, const Layout& to) {
  if (from.dof() != to.dof() || from.actuated() != to.actuated() ||
      from.contacts() != to.contacts()) {
    throw std::invalid_argument(
        "stride::problem::interpolate: the two grids belong to different models");
  }
  if (x.size() != from.num_variables()) {
    throw std::invalid_argument("stride::problem::interpolate: x has " + std::to_string(x.size()) +
                                " entries, the source grid " +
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
        "stride::problem::interpolate_constraints: the two grids belong to different models");
  }
  if (lambda.size() != from.num_constraints()) {
    throw std::invalid_argument("stride::problem::interpolate_constraints: lambda has " +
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
  return out;
}

void rescale_multipliers(const Layout& layout, double ratio, std::span<double> lambda) {
  if (lambda.size() != layout.num_constraints()) {
    throw std::invalid_argument(
        "stride::problem::rescale_multipliers: " + std::to_string(lambda.size()) +
        " multipliers for " + std::to_string(layout.num_constraints()) + " constraints");
  }
  const std::size_t per_stage = layout.constraints_per_stage(), defects = 2 * layout.dof();
  for (std::size_t r = 0; r < lambda.size(); ++r) {
    if (r % per_stage >= defects) lambda[r] *= ratio;
  }
}

}  // namespace stride::problem
