#pragma once
// The outer loop of a bound-constrained augmented Lagrangian method: when to update the
// multipliers, when to raise the penalty, how tightly to solve each subproblem. The rules of
// Conn, Gould and Toint's LANCELOT (SIAM J. Numer. Anal. 28, 1991), as Nocedal & Wright give them
// (Numerical Optimization, 2nd ed., Algorithm 17.4):
//
//   start:  rho_0 given, omega_0 = 1 / rho_0, eta_0 = 1 / rho_0^0.1
//   after the subproblem k is solved to a projected gradient <= omega_k:
//     if |c| <= eta_k   (feasible enough for this penalty)
//        if |c| <= eta* and the projected gradient <= omega*: converged
//        lambda += rho c, rho unchanged, eta <- eta / rho^0.9, omega <- omega / rho
//     else              (not feasible enough: the penalty is too weak)
//        lambda unchanged, rho <- tau rho, eta <- 1 / rho^0.1, omega <- 1 / rho
//
// Why: a multiplier update is only trusted when the subproblem's point is nearly feasible; the
// tolerances tighten superlinearly with the penalty, so the subproblems are solved loosely while
// the multipliers are poor and exactly at the end. eta and omega never go below the targets.
// The class holds the schedule only: no solver, no problem (tested alone).

namespace stride::backends {

class AlSchedule {
 public:
  struct Settings {
    double rho_init = 10;
    double rho_factor = 100;  // tau
    double rho_max = 1e12;
    double eta_target = 1e-8;    // eta*: the feasibility asked for
    double omega_target = 1e-6;  // omega*: the subproblem optimality asked for at the end
  };
  enum class Step {
    kConverged,
    kUpdateMultipliers,  // lambda += rho c; then solve again
    kRaisePenalty,       // rho raised; then solve again
    kPenaltyAtLimit,     // rho would pass rho_max: stalled
  };

  explicit AlSchedule(const Settings& s);

  double rho() const { return rho_; }
  double eta() const { return eta_; }      // the feasibility target of the current subproblem
  double omega() const { return omega_; }  // its projected-gradient tolerance

  /// After a subproblem: its max constraint violation and projected gradient norm, and whether
  /// the inner solver stopped because it could make no more progress (its function or step
  /// tolerance) rather than on the gradient test. Moves the schedule to the next subproblem and
  /// says what the caller does with the multipliers. A subproblem counts as solved to omega*
  /// when its projected gradient is at most omega*, or when it was asked for omega* and the
  /// inner solver stagnated before reaching it: a Gauss-Newton inner solver ignores the
  /// constraints' curvature and stalls at a gradient its round-off allows.
  Step next(double violation, double projected_gradient, bool stagnated = false);

 private:
  void tighten_after_penalty();
  Settings s_;
  double rho_, eta_, omega_;
};

}  // namespace stride::backends
