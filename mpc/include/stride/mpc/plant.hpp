#pragma once
// The simulated robot an MPC controller drives: the same chain, integrated on its own fine grid
// by the implicit midpoint rule, each step solved by Newton's method on the exact Jacobian of
// its residual. The residual is the transcription's stage function (problem/transcription.hpp)
// at the plant's step, its contact forces unknowns solved with the state, so the contact laws
// hold at every step; the plant's configuration may differ from the controller's (masses, slope,
// friction, stiffness: plant_config), and pushes change its velocities at an instant.

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "stride/ad/derivatives.hpp"
#include "stride/ad/tape.hpp"
#include "stride/problem/config.hpp"
#include "stride/problem/transcription.hpp"

namespace stride::mpc {

/// The plant's state: configuration, velocities, and the contact forces (ft, fn per contact) of
/// the last step, Newton's first guess for the next.
struct PlantState {
  std::vector<double> q, qd, forces;
};

/// What the real robot differs by from the controller's model.
struct Mismatch {
  double mass_scale = 1;    // every link's mass and inertia
  double slope_offset = 0;  // rad, added to the ground slope
  double mu_scale = 1;      // friction coefficient
  double kappa_scale = 1;   // contact stiffness
  double vhat_scale = 1;    // friction's smoothing speed
};

/// The controller's problem as the plant sees it.
problem::ProblemConfig plant_config(const problem::ProblemConfig& model, const Mismatch& m);

/// An impulse (N s, world frame) applied at the origin of a link's frame.
struct Push {
  double time = 0;  // s
  std::size_t link = 0;
  double impulse_x = 0, impulse_y = 0;
};

/// How a call to Plant::advance went.
struct AdvanceReport {
  bool ok = true;
  int steps = 0;  // integration steps taken (halved ones count)
  int newton_iterations = 0;
  int halvings = 0;     // steps Newton did not converge on, retried as two halves
  std::string failure;  // when not ok: where and why
};

class Plant {
 public:
  /// `step`: the integration step (s), well below the controller's; config.N and config.T are
  /// not used (the plant has no horizon).
  Plant(const problem::ProblemConfig& config, double step);
  ~Plant();
  Plant(Plant&&) noexcept;

  const problem::ProblemConfig& config() const { return config_; }
  double step() const { return step_; }

  /// The state at rest at `q` (velocities zero, forces of the contact laws there).
  PlantState at_rest(std::span<const double> q) const;

  /// Integrates `duration` seconds with the controls `u` held (zero-order hold): steps of
  /// step() (the last one shorter), a step whose Newton iteration fails halved up to 6 times.
  /// On failure the state is left at the last step that converged.
  AdvanceReport advance(PlantState& s, std::span<const double> u, double duration);

  /// An instantaneous impulse: qd += M(q)^-1 J(q)^T impulse, J the Jacobian of the link's origin.
  void push(PlantState& s, const Push& p) const;

  /// The constant generalized force on each coordinate (ProblemConfig::generalized_force) from
  /// now on: what an observer estimates the model is missing. Throws std::invalid_argument
  /// unless it holds one entry per coordinate.
  void set_generalized_force(std::span<const double> force);

  /// Mass matrix M(q), row-major n x n.
  std::vector<double> mass_matrix(std::span<const double> q) const;
  /// Kinetic plus gravitational potential energy (the contact's elastic energy not included).
  double energy(const PlantState& s) const;

 private:
  /// One implicit-midpoint step of length h; false (s unchanged) when Newton did not converge.
  bool try_step(PlantState& s, std::span<const double> u, double h, int& iterations);

  problem::ProblemConfig config_;
  double step_;
  problem::Layout window_;  // one interval: the stage function's inputs and rows
  ad::Tape tape_;
  std::unique_ptr<ad::SparseJacobian> jacobian_;
  ad::DerivativeWorkspace jacobian_ws_;
  ad::Workspace values_ws_;
  std::vector<std::size_t> unknowns_;  // window inputs Newton solves for: q1, qd1, ft, fn
  std::vector<int> unknown_of_;        // window input -> its place in unknowns_, or -1
  std::vector<double> params_;         // the parameter vector; its step set per step
};

}  // namespace stride::mpc
