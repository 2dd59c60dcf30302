#pragma once
// Moving a plan in time: the solution of one horizon, [t0, t0 + T0] on its intervals, onto a later
// one, [t1, t1 + T1] on intervals of its own: what each MPC step starts from. Node
// variables (q, qd) are interpolated linearly in time; interval variables (u, ft, fn) and the
// constraint rows of an interval are taken from the old interval holding the new interval's
// midpoint. Times past the old horizon take its last node or interval.

#include <span>
#include <vector>

#include "stride/problem/transcription.hpp"

namespace stride::mpc {

/// A horizon in absolute time.
struct Horizon {
  double start = 0, length = 0;
  double step(const problem::Layout& l) const {
    return length / static_cast<double>(l.intervals());
  }
};

/// A solution and where it lies: its grid and its horizon.
struct Trajectory {
  const problem::Layout& layout;
  std::span<const double> x;
  Horizon horizon;
};

/// The variables of `from` moved onto the grid `to` over `horizon`; also for bound multipliers,
/// which belong to variables. Where `horizon` runs past the end of `from`, `beyond` (when given:
/// a longer trajectory, e.g. the reference a receding horizon tracks) fills it in.
std::vector<double> shift_variables(const Trajectory& from, const problem::Layout& to,
                                    const Horizon& horizon, const Trajectory* beyond = nullptr);

/// Constraint multipliers (from.x holding them) moved onto `to` and rescaled by the ratio of the
/// steps (strategies::rescale_multipliers); `beyond` as above.
std::vector<double> shift_constraints(const Trajectory& from, const problem::Layout& to,
                                      const Horizon& horizon, const Trajectory* beyond = nullptr);

/// The state (q, qd) of a trajectory at absolute time t, interpolated linearly between nodes
/// (the first node before the horizon, the last after it).
void state_at(const Trajectory& from, double t, std::vector<double>& q, std::vector<double>& qd);

/// The plan's control at absolute time t: that of the interval holding t (the first before the
/// horizon, the last after it).
std::vector<double> control_at(const Trajectory& plan, double t);

}  // namespace stride::mpc
