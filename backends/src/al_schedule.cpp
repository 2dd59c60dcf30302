#include "al_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::backends {

AlSchedule::AlSchedule(const Settings& s) : s_(s), rho_(s.rho_init) {
  if (!(s.rho_init > 0) || !(s.rho_factor > 1) || !(s.rho_max >= s.rho_init) ||
      !(s.eta_target > 0) || !(s.omega_target > 0)) {
    throw std::invalid_argument(
        "AlSchedule: rho_init > 0, rho_factor > 1, rho_max >= rho_init and positive targets "
        "needed (rho_init " +
        std::to_string(s.rho_init) + ", rho_factor " + std::to_string(s.rho_factor) + ", rho_max " +
        std::to_string(s.rho_max) + ")");
  }
  tighten_after_penalty();
}

void AlSchedule::tighten_after_penalty() {
  eta_ = std::max(s_.eta_target, 1 / std::pow(rho_, 0.1));
  omega_ = std::max(s_.omega_target, 1 / rho_);
}

AlSchedule::Step AlSchedule::next(double violation, double projected_gradient, bool stagnated) {
  if (violation <= eta_) {
    const bool optimal =
        projected_gradient <= s_.omega_target || (stagnated && omega_ <= s_.omega_target);
    if (violation <= s_.eta_target && optimal) {
      return Step::kConverged;
    }
    eta_ = std::max(s_.eta_target, eta_ / std::pow(rho_, 0.9));
    omega_ = std::max(s_.omega_target, omega_ / rho_);
    return Step::kUpdateMultipliers;
  }
  if (rho_ * s_.rho_factor > s_.rho_max) return Step::kPenaltyAtLimit;
  rho_ *= s_.rho_factor;
  tighten_after_penalty();
  return Step::kRaisePenalty;
}

}  // namespace stride::backends
