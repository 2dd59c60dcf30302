#pragma once
// A warm start without defects: the states of a horizon's starting point re-simulated from its
// (measured) initial state through its own controls, on the controller's model and grid. Why: a
// plan moved onto the next horizon meets the measured state with a jump its first interval's
// dynamics and contact laws cannot make (violations of 5-100 under a model mismatch,
// docs/experiments.md), so a capped step's iterate inherits it; a rollout satisfies every
// defect, and with a cost in place of the bound on the end (MpcOptions::terminal_weight) it is a
// feasible point of the step's problem.

#include <span>
#include <vector>

#include "stride/mpc/plant.hpp"
#include "stride/problem/config.hpp"
#include "stride/problem/transcription.hpp"

namespace stride::mpc {

struct RolloutReport {
  /// Intervals re-simulated: all of them, or those before the first whose step did not converge
  /// or left the configuration's bounds (where the rest of x is kept).
  std::size_t intervals = 0;
};

/// Re-simulates x (on `layout`, of horizon `config`) from config's initial state (node 0): node k +
/// 1 and interval k's contact forces from node k and interval k's controls (clamped to their
/// bounds), by `model`, a Plant of the controller's model whose step is the horizon's interval.
RolloutReport roll_out(Plant& model, const problem::ProblemConfig& config,
                       const problem::Layout& layout, std::span<double> x);

}  // namespace stride::mpc
