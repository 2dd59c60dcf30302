#pragma once
// The first-order test stride applies to a point, the same for every backend: the judge is not
// the judged. Ipopt's "converged" is a KKT test on its own scaled problem, SLSQP's an ftol/xtol
// stall, Ceres's a stagnated subproblem; this test reads the returned x alone.
//
// At x it finds least-squares multipliers: free ones for the equality rows and fixed variables,
// sign-constrained ones for the inequality sides and bounds near x (a row or bound whose scaled
// slack exceeds KktOptions::far_slack gets none). They minimise
//
//   |grad f~ + sum_c a_c mu_c|_2^2 + sum_c (slack_c mu_c)^2,   mu_c >= 0 for an inequality side,
//
// the squared stationarity and complementarity residuals together, where a_c is the gradient
// of row c (scaled, negated for a lower side) or +-e_i for a bound. The problem is scaled as
// Ipopt's gradient-based scaling does, at the NLP's own initial point (so the scaling belongs to
// the problem, not to where a solver started): the objective and each row whose largest gradient
// entry exceeds KktOptions::max_gradient are scaled down to it. The residuals are then scaled as
// Ipopt scales its own (s_d and s_c of its termination test, with s_max = KktOptions::s_max):
//
//   stationarity    = |grad f~ + sum_c a_c mu_c|_inf / s_d,  s_d = max(s_max, |mu|_1 / count) /
//   s_max complementarity = max_c mu_c slack_c / s_c,              s_c likewise over the signed mu
//   only
//
// The signs are enforced by an active-set loop (a column whose multiplier comes out negative is
// fixed at zero; a fixed one whose release would lower the residual is released), at most
// KktOptions::max_rounds rounds, and the best sign-feasible multipliers found are reported. So
// the test is a certificate: a point that passes is first-order optimal to the tolerance with
// the multipliers it reports; a point that fails may, on a degenerate problem the loop did not
// finish, be a false negative, never a false positive.

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "stride/problem/nlp.hpp"

namespace stride::backends {

/// The tolerance of the scaled stationarity and complementarity (Ipopt's acceptable_tol; Ipopt's
/// own tol, 1e-8 in stride, is a hundred times tighter).
inline constexpr double kKktTolerance = 1e-6;
/// The feasibility the test asks: the constraints and bounds met to this, in the problem's own
/// units (kConvergedViolation).
inline constexpr double kKktViolation = 1e-6;

struct KktOptions {
  double tolerance = kKktTolerance;
  double violation = kKktViolation;
  /// Ipopt's nlp_scaling_max_gradient.
  double max_gradient = 100;
  /// Ipopt's s_max: multipliers larger than this on average scale the residuals down.
  double s_max = 100;
  /// A row side or bound farther than this (scaled) from x gets no multiplier: one that large a
  /// slack would need a multiplier below the tolerance to pass complementarity anyway.
  double far_slack = 1;
  /// Tikhonov term on the free multipliers (in units of the identity block): a degenerate set
  /// of equality rows still has a least-squares solution.
  double regularization = 1e-12;
  int max_rounds = 30;
};

struct KktReport {
  /// False: x could not be evaluated (`message` says where); every residual is then infinite.
  bool evaluated = false;
  std::string message;
  double stationarity = std::numeric_limits<double>::infinity();
  double complementarity = std::numeric_limits<double>::infinity();
  /// Max violation of the constraint rows and of the bounds at x, in the problem's units.
  double violation = std::numeric_limits<double>::infinity();
  /// Where `violation` is: the row's or variable's name ("dyn_q2[7]", "q3[4]"); empty when
  /// nothing is violated. Why: a stalled solve's first question is which constraint it missed.
  std::string most_violated;
  double s_d = 1, s_c = 1;
  /// The multipliers found, in the scaled problem: one per constraint row (upper side minus
  /// lower side, Ipopt's sign), one per variable for each bound side.
  std::vector<double> lambda, z_lower, z_upper;
  int columns = 0;  // multipliers the least-squares problem had (rows and bounds near x)
  int rounds = 0;   // factorizations of its augmented system

  /// max(stationarity, complementarity): the KKT residual of reports and tables.
  double residual() const;
  /// Evaluated, feasible to `violation` and first-order optimal to `tolerance`.
  bool passed(const KktOptions& options = {}) const;
};

/// The test at x (std::invalid_argument when x does not have num_variables() entries).
KktReport kkt_check(problem::Nlp& nlp, std::span<const double> x, const KktOptions& options = {});

}  // namespace stride::backends
