#pragma once
// Moving a solution from one problem onto another, the way a continuation's stages start from
// one another: onto another grid, with the contact forces recomputed, the multipliers rescaled.

#include <span>
#include <vector>

#include "stride/problem/config.hpp"
#include "stride/problem/transcription.hpp"

namespace stride::strategies {

using problem::Layout;
using problem::ProblemConfig;

/// Moves a solution from one grid onto another over the same horizon: states linearly
/// interpolated in time at the target nodes; controls and contact forces piecewise constant,
/// each target interval taking the source interval that holds its midpoint.
std::vector<double> interpolate(const Layout& from, std::span<const double> x, const Layout& to);

/// Constraint multipliers moved the way the controls are: each target interval takes the rows
/// of the source interval that holds its midpoint.
std::vector<double> interpolate_constraints(const Layout& from, std::span<const double> lambda,
                                            const Layout& to);

/// Rescales constraint multipliers moved onto a grid whose interval is `ratio` times the
/// source's (h'/h). The defect rows (5), (6) are not divided by h: their multipliers are the
/// costates, O(1) and continuous in time, and stay as they are. The contact-law rows balance
/// h-weighted terms (h Q in (6), the objective) against unit slopes: theirs scale with h'/h.
/// Bound multipliers do not shrink with h and are left alone (measured: docs/experiments.md).
void rescale_multipliers(const Layout& layout, double ratio, std::span<double> lambda);

/// Sets every interval's contact forces to what the contact model gives at that interval's
/// midpoint state (qbar, qdbar), so the contact-law rows of x are exactly zero.
///
/// Why: the contact laws are stiff (at the spec's kappa 1 mm of gap is 10 N), so forces copied
/// onto new midpoints violate them badly and the solver spends hundreds of iterations undoing
/// the copy; forces recomputed from the moved motion leave only smooth defects to repair.
void project_contact_forces(const ProblemConfig& config, std::span<double> x);

}  // namespace stride::strategies
