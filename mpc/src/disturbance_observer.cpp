#include "stride/mpc/disturbance_observer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "plan.hpp"

namespace stride::mpc {

DisturbanceObserver::DisturbanceObserver(const problem::ProblemConfig& model, double step,
                                         double gain)
    : model_(model, step),
      gain_(gain),
      estimate_(model.generalized_force.value_or(std::vector<double>(model.model.dof(), 0.0))) {
  if (!(gain > 0 && gain <= 1)) {
    throw std::invalid_argument("stride::mpc::DisturbanceObserver: gain " + std::to_string(gain) +
                                " outside (0, 1]");
  }
}

void DisturbanceObserver::commanded(double t, std::span<const double> u) {
  // A command at the time of the last replaces it (a caller asked twice, the last one holds).
  while (!commands_.empty() && commands_.back().first >= t - kSameTime) commands_.pop_back();
  commands_.emplace_back(t, std::vector<double>(u.begin(), u.end()));
}

void DisturbanceObserver::measured(double t, std::span<const double> q,
                                   std::span<const double> qd) {
  const std::size_t n = estimate_.size();
  if (q.size() != n || qd.size() != n) {
    throw std::invalid_argument("stride::mpc::DisturbanceObserver::measured: a state of " +
                                std::to_string(q.size()) + " + " + std::to_string(qd.size()) +
                                " entries (" + std::to_string(n) + " + " + std::to_string(n) +
                                " expected)");
  }
  // The commands before t, the last of them still in force at t.
  std::size_t before = 0;
  while (before < commands_.size() && commands_[before].first < t - kSameTime) ++before;
  if (last_ && before > 0 && t - last_->t > kSameTime) {
    PlantState predicted = last_->state;
    bool ok = true;
    for (std::size_t k = 0; k < before && ok; ++k) {
      const double from = std::max(commands_[k].first, last_->t);
      const double to = k + 1 < before ? std::min(commands_[k + 1].first, t) : t;
      if (to - from > kSameTime) ok = model_.advance(predicted, commands_[k].second, to - from).ok;
    }
    if (ok) {
      // The force that changes the model's momentum by M (qd - qd_predicted) over the interval.
      const std::vector<double> M = model_.mass_matrix(q);
      const double dt = t - last_->t;
      for (std::size_t r = 0; r < n; ++r) {
        double f = 0;
        for (std::size_t c = 0; c < n; ++c) f += M[r * n + c] * (qd[c] - predicted.qd[c]);
        estimate_[r] += gain_ * f / dt;
      }
      model_.set_generalized_force(estimate_);
    }
    last_.emplace(Measurement{t,
                              {std::vector<double>(q.begin(), q.end()),
                               std::vector<double>(qd.begin(), qd.end()), predicted.forces}});
  } else {
    last_.emplace(Measurement{t, model_.at_rest(q)});
    last_->state.qd.assign(qd.begin(), qd.end());
  }
  if (before > 1) commands_.erase(commands_.begin(), commands_.begin() + (before - 1));
}

}  // namespace stride::mpc
