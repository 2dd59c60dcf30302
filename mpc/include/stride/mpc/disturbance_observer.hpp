#pragma once
// What the controller's model is missing, estimated as a constant generalized force per
// coordinate (offset-free MPC): between two measurements the model is simulated from the first
// through the controls the plant was commanded, and the force that would have made its velocities
// the measured ones moves the estimate by a share of itself. The model the steps plan with
// carries the estimate (ProblemConfig::generalized_force), so a plant on another slope, or with
// another friction or masses, is planned for as the force it behaves like. Why: re-planning from
// the measured state alone corrects where the plant is, not where the model will take it, and a
// persistent mismatch drifts it off the plan again every period (docs/experiments.md, MPC off its
// table).

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "stride/mpc/plant.hpp"
#include "stride/problem/config.hpp"

namespace stride::mpc {

class DisturbanceObserver {
 public:
  /// `model`: the controller's (its own generalized_force, if any, is the estimate's start);
  /// `step`: the simulation's (the plant's step, or finer); `gain` in (0, 1]: the share of each
  /// measurement's force the estimate moves by (1: it explains the last measurement alone).
  DisturbanceObserver(const problem::ProblemConfig& model, double step, double gain);

  /// The plant holds `u` from t on (what the controller commanded), until the next command.
  void commanded(double t, std::span<const double> u);

  /// The state measured at t: the estimate updated from the model's prediction since the last
  /// measurement (none at the first, or when the model's simulation failed).
  void measured(double t, std::span<const double> q, std::span<const double> qd);

  /// The estimated generalized force per coordinate (the model's own included).
  const std::vector<double>& estimate() const { return estimate_; }

 private:
  Plant model_;
  double gain_;
  std::vector<double> estimate_;
  struct Measurement {
    double t;
    PlantState state;
  };
  std::optional<Measurement> last_;
  /// The commands since the last measurement (the one in force then first), by time.
  std::vector<std::pair<double, std::vector<double>>> commands_;
};

}  // namespace stride::mpc
