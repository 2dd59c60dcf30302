#pragma once
// Every parameter of the problem, with docs/problem.md as the defaults.

#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "stride/problem/config_error.hpp"
#include "stride/problem/contact.hpp"
#include "stride/problem/multibody.hpp"

namespace stride::problem {

/// The five objective terms (paper sec. 3.2), each scaled to be O(1):
/// J = sum_k h [w_u |u/umax|^2 + w_a |dqd/h|^2 + w_s P] + sum_k h [w_du |du/h/umax|^2 +
///     w_df |dfC/h|^2 / f0^2], with P = -sum_contacts ft Vt the power dissipated by sliding.
struct ObjectiveWeights {
  double control = 1.0;        // w_u
  double acceleration = 1e-3;  // w_a
  double sliding = 1e-2;       // w_s
  double control_rate = 1e-3;  // w_du
  double force_rate = 1e-4;    // w_df
  bool operator==(const ObjectiveWeights&) const = default;
};

struct ProblemConfig {
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  /// The most intervals a problem may have: its sparsity patterns index non-zeros with 32 bits
  /// (a few hundred per interval), and memory runs out long before (apps check that first).
  static constexpr int kMaxIntervals = 1'000'000;

  PlanarChain model = prr_chain();
  int N = 200;                           // intervals
  double T = 6.0;                        // horizon (s)
  double slope = std::numbers::pi / 30;  // rad
  double gravity = 9.81;                 // m/s^2
  ContactParams contact;
  ObjectiveWeights weights;
  std::size_t travel_joint = 0;  // the coordinate that travels `distance`
  double distance = 3.0;         // m (or rad)
  std::vector<double> q_initial{0.0, std::numbers::pi / 4, -std::numbers::pi / 2};
  std::vector<double> qd_initial{0.0, 0.0, 0.0};
  std::optional<std::vector<double>> q_final;  // default: q_initial + distance on travel_joint
  std::vector<double> qd_final{0.0, 0.0, 0.0};
  /// Half-widths of a box around the final state in place of its equality, per coordinate
  /// (absent: exact; .inf: free within the bounds). Why: a controller re-planning to the task's
  /// end (mpc/) needs the end its criterion asks for, not a whole pose to machine precision.
  std::optional<std::vector<double>> q_final_tolerance;
  std::optional<std::vector<double>> qd_final_tolerance;
  /// Weights of a quadratic cost on the final state's distance from q_final and qd_final, added
  /// to J: sum_i wq_i (q_i(T) - q_final_i)^2 + wqd_i (qd_i(T) - qd_final_i)^2 (absent: none).
  /// Why: a controller re-planning under a model mismatch meets states from which the final
  /// equality (or box) cannot be reached; a cost in its place keeps every step solvable, as
  /// close to the final state as the plant can get (a soft terminal set, mpc/).
  std::optional<std::vector<double>> q_final_weight;
  std::optional<std::vector<double>> qd_final_weight;
  /// A constant generalized force on each coordinate (N on a prismatic one, N m on a revolute
  /// one), added to the dynamics beside the controls and the contact forces (absent: none).
  /// Why: a controller's model estimates what it does not model (a slope, a friction, a mass it
  /// has wrong) as such a force and plans with it (offset-free MPC, mpc/).
  std::optional<std::vector<double>> generalized_force;
  std::vector<double> q_lower{-kInf, -std::numbers::pi / 2, -std::numbers::pi + 0.05};
  std::vector<double> q_upper{kInf, std::numbers::pi / 2, 0.0};
  std::vector<double> qd_max{20.0, 20.0, 20.0};  // |qd_i| <= qd_max_i
  std::vector<double> u_max{50.0, 50.0};         // |u_j| <= u_max_j, per actuated joint
  double fn_min = 0.0;                           // lower bound of the normal-force variables
  /// The controls of the first intervals, fixed: interval 0's u, then interval 1's, ... (a
  /// multiple of the actuated joints, at most N intervals). Why: a controller's plan takes over
  /// after its solve, and until then the plant gets the controls already sent (mpc/).
  std::vector<double> u_fixed{};
  /// A gait cycle instead of travel-and-stop: the final state equals the initial one but for
  /// travel_joint, moved by distance (q(T) - q(0) = distance on it, qd(T) = qd(0)); the initial
  /// state is free within the bounds but for travel_joint, held at q_initial's (q_initial is
  /// then the guess's pose). Why: a walk is a cycle repeated; travel-and-stop lets a walker
  /// shuffle to a stop, a cycle must carry every foot forward and come back to where it began.
  bool periodic = false;

  std::vector<double> final_configuration() const;
  /// Whether J has the final-state cost (q_final_weight or qd_final_weight given).
  bool has_final_cost() const { return q_final_weight.has_value() || qd_final_weight.has_value(); }
  double step() const { return T / N; }
  /// Throws ConfigError for the first value out of range.
  void validate() const;
  bool operator==(const ProblemConfig&) const = default;
};

}  // namespace stride::problem
