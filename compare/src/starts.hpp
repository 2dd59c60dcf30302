#pragma once
// The starts of `stride compare`: the same point, made once per instance and kind, for every
// solver (suite.hpp names the kinds). A start other than the naive guess is an Ipopt
// optimum of a related problem; the solve that made it is not counted, and a start whose solve
// did not converge is still used but says so in every row that starts from it.

#include <cmath>
#include <string>

#include "stride/backends/solver.hpp"
#include "stride/config/run_config.hpp"

namespace stride::compare {

struct Start {
  backends::WarmStart warm;  // empty x: the NLP's own initial point (the naive guess)
  /// The making solve's status ("converged", ...), or "naive guess".
  std::string status;
  /// The start carries Ipopt's multipliers (the near starts): a barrier method is then told the
  /// point is near a solution (SolveOptions::warm_start_near_solution), as Ipopt's warm-start
  /// documentation advises.
  bool primal_dual = false;
  /// The start's own max violation of the instance's constraints and bounds (NaN for the naive
  /// guess).
  double violation = NAN;
  /// The instance's KKT residual at the start (backends::kkt_check; NaN for the naive guess) and
  /// whether the start already passes the common test: a problem solved at its start, which no
  /// solver's figures should count (a neighbour whose optimum the change did not move).
  double kkt_residual = NAN;
  bool solved_at_start = false;
};

/// The problem whose Ipopt optimum starts `kind` on `config`'s problem (the naive and
/// coarse kinds: the problem itself, the coarse one on N/2 intervals).
problem::ProblemConfig neighbour_problem(const std::string& kind,
                                         const problem::ProblemConfig& config);

/// Makes the start of `kind` for the instance `config` (its Ipopt options apply to the making
/// solve, which gets `time_limit` seconds). The coarse start is moved onto the instance's grid
/// the way stride's continuation moves a stage: states interpolated, controls piecewise
/// constant, the contact forces recomputed from the moved motion (the stiff contact laws would
/// otherwise start violated by the interpolation alone), the contact-law multipliers scaled
/// with the interval.
Start make_start(const std::string& kind, const config::RunConfig& config, double time_limit);

}  // namespace stride::compare
