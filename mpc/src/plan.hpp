#pragma once
// A plan as the controller holds it (a solution, its grid, its horizon), and the control it
// commands at a time: shared by the controller and the simulations that replay plans.

#include <vector>

#include "stride/mpc/controller.hpp"
#include "stride/mpc/horizon_shift.hpp"

namespace stride::mpc {

/// Times closer than this (s) are the same instant.
inline constexpr double kSameTime = 1e-9;

struct Plan {
  problem::Layout layout;
  std::vector<double> x, lambda, z_lower, z_upper;
  Horizon horizon;
  Trajectory trajectory() const { return {layout, x, horizon}; }
};

/// The plan's control at t (zero-order hold on its intervals) and when it next changes: the end
/// of the interval holding t, or never after its last interval starts.
Command command_of(const Plan& plan, double t);

/// The warm start of horizon `to` (of `layout`, configured as `config`): the last plan moved onto
/// it, primal and dual, the reference filling in past the last plan's end (a receding horizon
/// moved on).
backends::WarmStart moved_onto(const Plan& last, const Plan& reference,
                               const problem::ProblemConfig& config, const problem::Layout& layout,
                               const Horizon& to);

}  // namespace stride::mpc
