#pragma once
// The solver-neutral interface: a backend takes a problem::Nlp and options and returns a
// SolveResult. A solver's failure is a result (status, message, the last iterate), never an
// exception; only misuse of the API throws.

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "stride/problem/key_table.hpp"
#include "stride/problem/nlp.hpp"

namespace stride::backends {

enum class SolveStatus {
  kConverged,   // Ipopt: Solve_Succeeded
  kAcceptable,  // Ipopt: Solved_To_Acceptable_Level
  kMaxIterations,
  kInfeasible,       // locally infeasible (Ipopt's restoration phase converged to a point of
                     // minimal infeasibility)
  kStalled,          // stopped short of feasibility with no evidence of infeasibility: an augmented
                     // Lagrangian whose penalty reached its limit, an SLSQP stop with violated
                     // constraints
  kInterrupted,      // stopped by the user (Ctrl-C) or the stop flag
  kEvaluationError,  // the NLP could not be evaluated (NaN/Inf or an exception)
  kInvalidOption,    // an option the solver rejected
  kTimeLimit,        // the solve's time limit was reached
  kRefused,          // the backend declined the problem before starting (e.g. too large)
  kInaccurate,       // the solver's own test passed, but the point it returned violates the
                     // constraints or bounds by more than kConvergedViolation (recomputed in the
                     // problem's units; a solver tests its own scaled problem)
  kFailed,           // anything else (restoration failure, tiny steps, ...)
};

/// No backend reports a point converged (or acceptable) whose recomputed violation of the
/// constraints or of the bounds is above this: it reports kInaccurate.
inline constexpr double kConvergedViolation = 1e-6;

std::string_view status_name(SolveStatus s);
inline bool converged(SolveStatus s) {
  return s == SolveStatus::kConverged || s == SolveStatus::kAcceptable;
}

using OptionValue = std::variant<std::int64_t, double, std::string>;
/// Backend options by name (e.g. Ipopt's "mu_strategy"), in a deterministic order.
using OptionMap = std::map<std::string, OptionValue>;
/// An option's value from text: an integer if all of it reads as one, else a number, else the
/// text itself ("100" -> 100, "1e-8" -> 1e-8, "adaptive" -> "adaptive").
OptionValue parse_option_value(const std::string& text);

/// An option a backend defines (solver.<backend>.<name>): registered once with its type, range
/// and meaning (stride/problem/key_table.hpp), and its default. The backend reads its options
/// through the same table, and docs/config.md lists it.
struct BackendOption {
  problem::KeySpec spec;
  problem::KeyValue default_value;
};

/// An option a backend refuses: solver.<backend>.<option> (or solver.option_file), the value as
/// given, and what is allowed.
struct OptionProblem {
  std::string key, value, allowed;
};
/// "key = value: allowed: ..." for each, joined by ". ".
std::string option_problems_text(const std::vector<OptionProblem>& problems);

/// Starting point; multipliers optional (empty vectors: none).
/// Every backend checks the sizes (std::invalid_argument when one does not fit the NLP, never a
/// copy); Ipopt uses the multipliers only when all three are given.
struct WarmStart {
  std::vector<double> x, lambda, z_lower, z_upper;
};

struct IterationInfo {
  int iteration = 0;
  double objective = 0, primal_infeasibility = 0, dual_infeasibility = 0, mu = 0;
  double step_primal = 0, step_dual = 0, regularization = 0;
  bool restoration = false;
};

/// A KKT matrix as the linear solver received it: n x n, 0-based triplets of one triangle
/// (repeated entries are summed), values in the triplets' order.
struct KktMatrix {
  int n = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;
};

/// What the solves of one chain may share: stride's linear solver with the symbolic analysis of
/// each KKT pattern it has factorized (ordering, assembly tree, workspace), so a chain of solves
/// on one grid pays for it once (~12-17 ms per solve at N = 200, as much as the factorizations
/// of a short warm-started stage). A strategy makes one per run and gives it to each of its
/// solves: the same chain then gives the same iterates however it is scheduled, and a solve
/// given none is exactly a fresh one. Used by Ipopt with linear_solver = stride; other
/// backends ignore it. Its operations are thread-safe, but solves sharing one concurrently
/// would find trees in an order that depends on timing: give each chain its own.
class AnalysisCache;
std::shared_ptr<AnalysisCache> make_analysis_cache();

/// A guard on a solve's progress: stop after `iterations` iterations when the primal
/// infeasibility (the solver's own measure, as IterationInfo reports it) has not once been at
/// most `primal_infeasibility` by then. The solve ends as kMaxIterations: its budget, spent
/// early on a path that is not converging.
struct ProgressGuard {
  std::int64_t iterations = 0;
  double primal_infeasibility = 0;
};

struct SolveOptions {
  /// Options in the order they are applied, each later one winning: the backend's own defaults
  /// (the spec's settings), the requests below, `defaults` (stride's settings for this solve),
  /// the option file (Ipopt), then `options` (the user's).
  OptionMap defaults;

  /// Requests in solver-neutral terms, which strategies make without naming a backend. A
  /// backend maps each one it supports (Solver::capabilities) to its own options and ignores the
  /// others.
  std::optional<std::int64_t> iteration_limit;  // a guard, applied like a default
  /// The smaller of this and whatever limit the options give: a short leash that even an
  /// explicit max_iter does not lift.
  std::optional<std::int64_t> iteration_cap;
  std::optional<ProgressGuard> progress_guard;  // with iteration_limits (Solver::capabilities)
  bool adaptive_barrier = false;  // barrier methods: update the barrier parameter adaptively
  /// Barrier methods: the warm start is close to the solution, so keep it close. Use tiny
  /// pushes away from the bounds and a small initial barrier parameter.
  bool warm_start_near_solution = false;
  /// Barrier methods: the barrier parameter to start from (Ipopt's mu_init; with
  /// warm_start_near_solution it replaces that request's). A re-solve of a problem that moved
  /// little since its last solution starts near the end of that solution's path, not back at
  /// 1e-4 (measured for MPC steps: docs/experiments.md, MPC).
  std::optional<double> initial_barrier;
  /// Barrier methods: the barrier parameter a solve ends at (Ipopt's mu_target, else 0), its
  /// complementarity measured against it. An MPC step starting at a barrier of 1e-6 with a
  /// tolerance of 1e-6 otherwise spends its last iterations taking the barrier below the
  /// tolerance (docs/experiments.md, MPC).
  std::optional<double> final_barrier;
  /// Iterative refinement of each linear solve only when its residual asks for it (Ipopt's
  /// min_refinement_steps 0 instead of 1): one back-solve less per solve. Measured for MPC steps
  /// (docs/experiments.md, MPC: 1.50 ms an iteration instead of 1.71); the offline solves keep
  /// Ipopt's default.
  bool refinement_on_demand = false;
  /// A wall-time budget (s) from the solve's start (Ipopt only; SolverCapabilities::deadline):
  /// the solve stops (kTimeLimit, its iterate returned) at the first iteration boundary from
  /// which one more iteration, as long as the longest so far, would end past it. Ipopt's own
  /// time limit (max_cpu_time) is checked between iterations, so the iteration that crosses it
  /// still runs: an MPC step then ends up to one iteration late.
  std::optional<double> deadline_s;
  /// A strategy's time budget: the calling thread's CPU clock (thread_cpu_seconds) at which
  /// every solve a strategy runs with these options must have ended. Strategies (not the
  /// backends) read it: each of their solves gets what is left as its time limit (the smaller of
  /// that and the options' own), and a solve with nothing left is not started (kTimeLimit). So
  /// a strategy of many stages gets the time one solve would (stride compare's strategy
  /// entrants); a race gives each of its threads what was left when it started.
  std::optional<double> cpu_deadline_s;
  /// A time limit (s) on this solve, in the backend's own terms (BackendInfo::time_limit_option:
  /// Ipopt's max_cpu_time, SLSQP's and Ceres's max_time): the smaller of it and the options'
  /// own holds, so a caller's budget (a strategy's, a comparison's, an MPC step's) is never
  /// lifted by an option, and an option may only tighten it.
  std::optional<double> time_limit_s;
  /// The convergence tolerance, where a backend has one that means it (Ipopt's tol: the scaled
  /// NLP error it stops at; SolverCapabilities::tolerance), applied like a request: `defaults`
  /// and the options win over it. Others ignore it.
  std::optional<double> tolerance;

  OptionMap options;  // passed through to the backend
  /// Ipopt's option file (ipopt.opt format), read before `options`, which win over it; empty:
  /// none (Ipopt's own ./ipopt.opt is never read silently). Other backends reject one.
  std::string option_file;
  bool solver_log = false;  // the solver's own log instead of `on_iteration`
  std::function<void(const IterationInfo&)> on_iteration;  // progress, one call per iteration
  const WarmStart* warm_start = nullptr;                   // default: the NLP's initial point
  const std::atomic<bool>* stop = nullptr;  // becomes true: stop after this iteration
  /// Ipopt with linear_solver = stride: called with every matrix factorized (benchmarks capture
  /// real KKT matrices with it). Not called for MUMPS.
  std::function<void(const KktMatrix&)> on_kkt_matrix;
  /// Analyses earlier solves left for this one to reuse, and where this one leaves its own
  /// (null: none kept).
  std::shared_ptr<AnalysisCache> analysis_cache;
};

/// Wall time of one kind of evaluation, and how often it ran.
struct EvalTiming {
  double wall_s = 0;
  std::int64_t calls = 0;
};

/// The calling thread's CPU clock (s): what `Timings::cpu_s` and strategies' set-up times read.
double thread_cpu_seconds();

struct Timings {
  double wall_s = 0, cpu_s = 0;      // the whole solve (cpu: the solving thread's clock)
  EvalTiming f, grad, g, jac, hess;  // derivative evaluations
  double eval_wall_s() const {
    return f.wall_s + grad.wall_s + g.wall_s + jac.wall_s + hess.wall_s;
  }
  double solver_wall_s() const { return wall_s - eval_wall_s(); }  // the solver's own work
};

/// What the linear solver inside the NLP solver did (Ipopt; empty for other backends).
struct LinearSolverReport {
  std::string name;                  // "stride" or "mumps"; empty: none
  double factorization_wall_s = 0;   // Ipopt's timer; -1 for MUMPS (Ipopt does not time it)
  double backsolve_wall_s = 0;       // Ipopt's timer, whichever solver
  std::int64_t factorizations = 0;   // counted by stride's solver only (-1: not known)
  std::int64_t solves = 0;           // right-hand sides, stride's solver only
  std::int64_t singular = 0;         // factorizations that found zero pivots
  std::int64_t delayed_pivots = 0;   // summed over factorizations, stride's solver only
  std::int64_t analyses = 0;         // symbolic phases asked for (MA57AD calls), stride's only
  std::int64_t analyses_reused = 0;  // of those, served from SolveOptions::analysis_cache
  int inertia_corrections = 0;       // iterations with a Hessian perturbation (delta_w > 0)
};

struct SolveResult {
  std::string backend;
  SolveStatus status = SolveStatus::kFailed;
  std::string message;  // the solver's own status text
  std::vector<double> x, lambda, z_lower, z_upper;
  int iterations = 0;
  int outer_iterations = 0;        // penalty / augmented-Lagrangian backends: outer loops (else 0)
  int restoration_iterations = 0;  // Ipopt: iterations in its restoration phase (else 0)
  double objective = 0;
  /// Recomputed at the returned x: max violation of the constraint bounds and of the variable
  /// bounds (the solver may relax bounds internally).
  double constraint_violation = 0, bound_violation = 0;
  Timings timings;
  LinearSolverReport linear_solver;
  std::int64_t failed_evaluations = 0;
  std::string last_failure;  // where the last failed evaluation happened
  bool converged() const { return backends::converged(status); }
};

/// What a backend does with SolveOptions' solver-neutral requests and with a warm start.
struct SolverCapabilities {
  bool multiplier_warm_start = false;  // starts from WarmStart's multipliers, not only from x
  bool barrier = false;                // adaptive_barrier and warm_start_near_solution apply
  bool iteration_limits = false;       // iteration_limit and iteration_cap apply
  bool deadline = false;               // deadline_s applies
  bool tolerance = false;              // tolerance applies
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  /// Strategies ask this instead of the backend's name. Default: none of the requests.
  virtual SolverCapabilities capabilities() const { return {}; }
  virtual SolveResult solve(problem::Nlp& nlp, const SolveOptions& options) = 0;
  /// The options this backend defines, in the order docs/config.md lists them. Ipopt: the ones
  /// stride reads itself (its own hundreds are Ipopt's to document). Default: none.
  virtual std::vector<BackendOption> options() const { return {}; }
  /// stride's defaults for options the solver itself defines (Ipopt's tol...), which a solve
  /// applies before the user's; for the reference. Default: none.
  virtual OptionMap default_options() const { return {}; }
  /// Every option of `options` (as a user gives them under solver.<backend>) that a solve would
  /// refuse, without solving: unknown names, wrong types, values out of range. Default: none.
  virtual std::vector<OptionProblem> check_options(const OptionMap& options) const {
    (void)options;
    return {};
  }
  /// Whether solves with these options may run on two threads at once, each with a solver of
  /// its own (strategies::race asks). Default: yes. Ipopt with MUMPS: no (MUMPS as Ipopt 3.11
  /// drives it keeps global state; such solves are serialized in a process anyway).
  virtual bool concurrent_solves(const SolveOptions& options) const {
    (void)options;
    return true;
  }
};

/// stride's LDLᵀ under Ipopt (linear_solver = stride), its two tolerances; the KKT benchmark
/// factorizes with them too. The pivot tolerance is where Ipopt starts (its option
/// ma57_pivtol; Ipopt's MA57 default is 1e-8; Ipopt raises it when a solve is inaccurate); 1e-6
/// converged more often than 1e-8 over ensembles (docs/experiments.md, the linear solver).
inline constexpr double kStridePivotTolerance = 1e-6;
/// Only a pivot this small against its (equilibrated) column is zero, making the matrix
/// "singular" to Ipopt, which then perturbs the constraint block; a roundoff pivot of a
/// rank-deficient Jacobian (~1e-16) counts with its sign instead. Kept after measuring 1e-16
/// and 1e-13 over single-stage and auto ensembles: neither converged more often nor was better
/// throughout; solver.ipopt.stride_zero_pivot_tolerance selects another (docs/experiments.md,
/// the zero-pivot tolerance under Ipopt).
inline constexpr double kStrideZeroPivotTolerance = 1e-20;

/// Ipopt (interior point), exact Hessian, with stride's defaults for some of its options and two
/// options of stride's own, linear_solver "stride" (the default: stride's sparse LDLᵀ, linalg/)
/// and stride_zero_pivot_tolerance (Solver::options() and default_options(); docs/config.md).
std::unique_ptr<Solver> make_ipopt_solver();

/// NLopt's SLSQP (sequential quadratic programming with a dense quasi-Newton matrix). It sees
/// the free variables only (fixed_variables = keep: all), in units where the identity, its first
/// quasi-Newton matrix, matches the Lagrangian's curvature at the start, and the objective and
/// constraint rows scaled down the way Ipopt's gradient-based scaling does; it is converged only
/// when it stopped on ftol or xtol with every constraint within constraint_tol, and restarts
/// where it stopped violated (stop_rule). Its options, with their ranges and defaults, are its
/// Solver::options() (docs/config.md, solver.slsqp.*).
std::unique_ptr<Solver> make_slsqp_solver();

/// Ceres on an augmented Lagrangian: Levenberg-Marquardt (or dogleg) on the least-squares
/// residuals 1/2 |r_f|^2 (Nlp::least_squares(), else sqrt(2 (f + objective_offset))) plus
/// sqrt(rho) (c + lambda / rho) per constraint, and per finite bound of a free variable as a
/// hinge (bound_handling = lagrangian; "ceres": Ceres's own projection onto the bounds, which
/// stalls where a step pushes a variable into its bound), the objective and rows scaled the way
/// Ipopt's gradient-based scaling does. The outer loop follows LANCELOT's schedule: multipliers
/// updated when the violation meets eta_k, else rho raised; converged when the constraints and
/// bounds hold to constraint_tol and the last subproblem was solved to optimality_tol (or
/// Ceres could make no more progress on it). Its returned point may violate a bound by up to
/// constraint_tol, as it may a constraint. Its options, with their ranges and defaults, are its
/// Solver::options() (docs/config.md, solver.ceres.*).
std::unique_ptr<Solver> make_ceres_solver();

/// A backend as the rest of stride knows it: one entry of backend_table(). A new backend is its
/// adapter (a Solver) and one entry.
struct BackendInfo {
  std::string name;          // solver.backend, solver.<name>.* (e.g. "ipopt")
  std::string display_name;  // as people write it, in progress lines (e.g. "Ipopt")
  std::unique_ptr<Solver> (*make)();
  /// Its time limit option, in seconds: what a strategy's or a comparison's budget sets.
  std::string time_limit_option;
};

/// Every backend, in a stable order: ipopt, slsqp, ceres.
const std::vector<BackendInfo>& backend_table();
/// The entry of `backend`; std::invalid_argument naming the known ones otherwise.
const BackendInfo& backend_info(const std::string& backend);

/// backend_info(backend).make(): "ipopt", "slsqp" or "ceres"; std::invalid_argument otherwise.
std::unique_ptr<Solver> make_solver(const std::string& backend);
/// The backends' names, in the table's order.
std::vector<std::string> backend_names();
/// The name of a backend's time limit option, in seconds ("max_cpu_time" for Ipopt, "max_time"
/// for SLSQP and Ceres).
std::string time_limit_option(const std::string& backend);

/// Max violation of lower <= v <= upper.
double bound_violation(std::span<const double> v, std::span<const double> lower,
                       std::span<const double> upper);

}  // namespace stride::backends
