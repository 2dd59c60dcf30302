// The NLopt SLSQP adapter: an Nlp as NLopt's C interface wants it — trampolines for the
// objective and one vector equality (and one vector inequality) constraint with dense row-major
// Jacobians — plus what a benchmark author gives every entrant:
//
//   - Scaling, once, at the start point: Ipopt's gradient-based rule (gradient_scaling.hpp) on
//     the objective and on every constraint row; each row's feasibility tolerance is scaled with
//     it, so "feasible" still means |g - b| <= constraint_tol in the problem's own units.
//   - A stop rule that never ends a solve on ftol/xtol while the constraints are violated.
//     NLopt 2.7.1 (Debian 12's) does exactly that: its SLSQP tests ftol/xtol after each line
//     search whatever the constraints (stevengj/nlopt#368, fixed after 2.7.1 by PR #465). With
//     stop_rule = restart SLSQP is started again from the point it returned, with a fresh
//     quasi-Newton matrix, until it stops feasible or stops making progress; with
//     stop_rule = no_tolerances ftol/xtol are off, so only its line search (no descent
//     direction left: round-off) or a budget ends it; stop_rule = nlopt keeps NLopt's own stop.
//   - The reason it stopped, told as SLSQP's own: ftol, xtol, round-off (no descent direction
//     for its merit function after five quasi-Newton resets, or a singular LSQ subproblem), a
//     failed LSQ subproblem (inconsistent linearised constraints), maxeval, or time.
//
// No exception crosses NLopt: a failed evaluation or an exception inside a callback is caught,
// recorded, and turned into nlopt_force_stop, so SLSQP returns and the result says why. The only
// file of stride that includes nlopt.h.

#include <nlopt.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <vector>

#include "../backend_support.hpp"
#include "../gradient_scaling.hpp"

namespace stride::backends {
namespace {

using Clock = std::chrono::steady_clock;

/// Doubles SLSQP allocates for n variables, m constraints of which meq equalities: its work
/// array (nlopt's slsqp.c, length_work), its constraint Jacobian copy, and our dense Jacobians.
double slsqp_bytes(double n, double m, double meq) {
  const double n1 = n + 1, mineq = m - meq + 2 * n1;
  const double len_w = (3 * n1 + m) * (n1 + 1) + (n1 - meq + 1) * (mineq + 2) + 2 * mineq +
                       (n1 + mineq) * (n1 - meq) + 2 * meq + n1 + (n + 1) * n / 2 + 2 * m + 3 * n +
                       3 * n1 + 1;
  return 8.0 * (len_w + 2.0 * m * n1);
}

struct Rows {
  // Constraint j of the Nlp, its side (+1: g - upper <= 0 or g = b; -1: lower - g <= 0), bound,
  // and the row's scale factor (its feasibility tolerance is scaled alike).
  std::vector<std::size_t> row;
  std::vector<double> sign, bound, scale;
  void add(std::size_t j, double side, double b, double s) {
    row.push_back(j), sign.push_back(side), bound.push_back(b), scale.push_back(s);
  }
};

struct Context {
  problem::Nlp* nlp = nullptr;
  nlopt_opt opt = nullptr;
  const SolveOptions* options = nullptr;
  Rows equalities, inequalities;
  double objective_scale = 1;
  // SLSQP sees only the free variables: a fixed one (lower == upper) would be two opposite
  // bound rows, both active, which SLSQP's LSQ subproblem treats as degenerate (Ipopt, too,
  // takes fixed variables out by default: fixed_variable_treatment = make_parameter).
  std::vector<std::size_t> free;  // the NLP's index of each of SLSQP's variables
  std::vector<int> column;        // SLSQP's index of each NLP variable, -1 when fixed
  std::vector<double> x;          // the NLP's point: the fixed values and SLSQP's
  std::vector<double> unit;       // SLSQP's variable i is x[free[i]] * unit[i]
  std::vector<double> g, jac, grad;

  /// The NLP's point at SLSQP's x.
  std::span<const double> expand(const double* x_free) {
    for (std::size_t i = 0; i < free.size(); ++i) x[free[i]] = x_free[i] / unit[i];
    return x;
  }
  std::string failure;
  int evaluations = 0;
  // The best point evaluated, by stride's rule: feasible (max violation <= tol) and of least
  // objective, else of least violation. NLopt 2.7.1 keeps the infeasible point of least
  // objective, which from a guess with f = 0 is the guess itself however far SLSQP got.
  double tol = 0;
  double last_f = NAN;         // the objective at the point being evaluated
  std::vector<double> best_x;  // in SLSQP's variables
  double best_f = INFINITY, best_violation = INFINITY;
  bool have_constraints = false;

  void consider(const double* x_free, double f, double violation) {
    const bool better = violation <= tol ? best_violation > tol || f < best_f
                                         : best_violation > tol && violation < best_violation;
    if (!better || !std::isfinite(f)) return;
    best_x.assign(x_free, x_free + free.size());
    best_f = f, best_violation = violation;
  }
  Timings timings;  // only the evaluation parts

  void fail(const std::string& why) {
    if (failure.empty()) failure = why;
    nlopt_force_stop(opt);
  }
};

/// Runs `eval`, booking its wall time and one call under `t`.
template <class F>
auto timed(EvalTiming& t, F&& eval) {
  const auto t0 = Clock::now();
  auto status = eval();
  t.wall_s += std::chrono::duration<double>(Clock::now() - t0).count();
  ++t.calls;
  return status;
}

double objective_trampoline(unsigned n, const double* x, double* grad, void* data) {
  auto& c = *static_cast<Context*>(data);
  try {
    const std::span<const double> xs = c.expand(x);
    double f = NAN;
    const auto st = timed(c.timings.f, [&] { return c.nlp->objective(xs, f); });
    if (!st.ok) {
      c.fail("objective: " + c.nlp->describe(st));
      return HUGE_VAL;
    }
    if (grad) {
      const auto sg = timed(c.timings.grad, [&] { return c.nlp->gradient(xs, c.grad); });
      if (!sg.ok) {
        c.fail("gradient: " + c.nlp->describe(sg));
        return HUGE_VAL;
      }
      for (unsigned i = 0; i < n; ++i) grad[i] = c.objective_scale * c.grad[c.free[i]] / c.unit[i];
    }
    ++c.evaluations;
    c.last_f = f;
    if (!c.have_constraints) c.consider(x, f, 0.0);
    if (c.options->on_iteration) {
      IterationInfo info;
      info.iteration = c.evaluations;
      info.objective = f;
      c.options->on_iteration(info);
    }
    if (c.options->stop && c.options->stop->load()) c.fail("interrupted");
    return c.objective_scale * f;
  } catch (const std::exception& e) {
    c.fail(std::string("exception in the objective: ") + e.what());
    return HUGE_VAL;
  }
}

void constraint_trampoline(const Rows& rows, unsigned m, double* result, unsigned n,
                           const double* x, double* grad, Context& c) {
  try {
    const std::span<const double> xs = c.expand(x);
    const auto st = timed(c.timings.g, [&] { return c.nlp->constraints(xs, c.g); });
    if (!st.ok) return c.fail("constraints: " + c.nlp->describe(st));
    c.consider(x, c.last_f,
               bound_violation(c.g, c.nlp->constraint_lower(), c.nlp->constraint_upper()));
    for (unsigned i = 0; i < m; ++i) {
      result[i] = rows.scale[i] * rows.sign[i] * (c.g[rows.row[i]] - rows.bound[i]);
    }
    if (grad) {
      const auto sj = timed(c.timings.jac, [&] { return c.nlp->jacobian(xs, c.jac); });
      if (!sj.ok) return c.fail("constraint Jacobian: " + c.nlp->describe(sj));
      // Our sparse rows scattered into NLopt's dense, row-major m x n block.
      const ad::SparsityPattern& p = c.nlp->jacobian_pattern();
      std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
      for (unsigned i = 0; i < m; ++i) {
        const std::size_t r = rows.row[i];
        const double factor = rows.scale[i] * rows.sign[i];
        double* out = grad + static_cast<std::size_t>(i) * n;
        for (auto k = p.row_begin[r]; k < p.row_begin[r + 1]; ++k) {
          if (const int j = c.column[p.col[k]]; j >= 0) out[j] = factor * c.jac[k] / c.unit[j];
        }
      }
    }
  } catch (const std::exception& e) {
    c.fail(std::string("exception in the constraints: ") + e.what());
  }
}

void equality_trampoline(unsigned m, double* r, unsigned n, const double* x, double* g, void* d) {
  auto& c = *static_cast<Context*>(d);
  constraint_trampoline(c.equalities, m, r, n, x, g, c);
}
void inequality_trampoline(unsigned m, double* r, unsigned n, const double* x, double* g, void* d) {
  auto& c = *static_cast<Context*>(d);
  constraint_trampoline(c.inequalities, m, r, n, x, g, c);
}

/// The options this backend reads (solver.slsqp.*), with their defaults.
struct SlsqpOptions {
  double constraint_tol = 1e-8;
  double ftol_rel = 1e-12, xtol_rel = 1e-10;
  std::int64_t max_eval = 5000;
  double max_time = 0;
  double memory_limit_mb = 2048;
  double scaling_max_gradient = 100;  // Ipopt's nlp_scaling_max_gradient; 0: no scaling
  std::string stop_rule = "restart";
  std::int64_t max_restarts = 20;
  std::string fixed_variables = "remove";
  double obj_scaling_factor = 1;  // Ipopt's option of that name: times the gradient-based factor
  std::string variable_scaling = "hessian";
  double restart_objective_factor = 0.01;  // the objective's weight in every run after the first
};

/// The largest integer option: NLopt and the restart loop count in an int.
constexpr double kLargestCount = std::numeric_limits<int>::max();

/// solver.slsqp.*: each option once, with its range and meaning (docs/config.md lists them).
const std::vector<problem::Key<SlsqpOptions>>& slsqp_table() {
  using O = SlsqpOptions;
  using problem::key;
  using problem::ValueKind;
  static const std::vector<problem::Key<O>> table{
      key<O>(
          {.name = "constraint_tol",
           .meaning = "max |violation| of each constraint, in the problem's units",
           .range = problem::above(0)},
          [](auto& o) -> auto& { return o.constraint_tol; }),
      key<O>(
          {.name = "ftol_rel",
           .meaning = "NLopt's relative objective tolerance",
           .range = problem::at_least(0)},
          [](auto& o) -> auto& { return o.ftol_rel; }),
      key<O>(
          {.name = "xtol_rel",
           .meaning = "NLopt's relative step tolerance",
           .range = problem::at_least(0)},
          [](auto& o) -> auto& { return o.xtol_rel; }),
      key<O>(
          {.name = "stop_rule",
           .kind = ValueKind::kWord,
           .meaning = "what ends it on ftol/xtol (or round-off) while violated: restart starts "
                      "it again from where it stopped (max_restarts; three restarts in a row "
                      "that do not lower the violation by a tenth end it), no_tolerances turns "
                      "ftol/xtol off, nlopt accepts NLopt's stop as it is",
           .words = {"restart", "no_tolerances", "nlopt"}},
          [](auto& o) -> auto& { return o.stop_rule; }),
      key<O>(
          {.name = "max_restarts",
           .kind = ValueKind::kInteger,
           .meaning = "restarts of stop_rule restart",
           .range = problem::closed(0, kLargestCount)},
          [](auto& o) -> auto& { return o.max_restarts; }),
      key<O>(
          {.name = "restart_objective_factor",
           .meaning = "the objective's weight in every run after the first (the same KKT "
                      "points, a merit function that lets it step toward feasibility)",
           .range = problem::left_open(0, 1)},
          [](auto& o) -> auto& { return o.restart_objective_factor; }),
      key<O>(
          {.name = "variable_scaling",
           .kind = ValueKind::kWord,
           .meaning = "hessian: units where the identity, its first quasi-Newton matrix, "
                      "matches the Lagrangian's curvature at the start",
           .words = {"hessian", "none"}},
          [](auto& o) -> auto& { return o.variable_scaling; }),
      key<O>(
          {.name = "scaling_max_gradient",
           .meaning = "rows scaled down to this gradient, as Ipopt's "
                      "nlp_scaling_max_gradient (0: no row scaling)",
           .range = problem::at_least(0)},
          [](auto& o) -> auto& { return o.scaling_max_gradient; }),
      key<O>(
          {.name = "obj_scaling_factor",
           .meaning = "times the objective's gradient-based factor, as Ipopt's option",
           .range = problem::above(0)},
          [](auto& o) -> auto& { return o.obj_scaling_factor; }),
      key<O>(
          {.name = "fixed_variables",
           .kind = ValueKind::kWord,
           .meaning = "remove: SLSQP sees the free variables only",
           .words = {"remove", "keep"}},
          [](auto& o) -> auto& { return o.fixed_variables; }),
      key<O>(
          {.name = "max_eval",
           .kind = ValueKind::kInteger,
           .meaning = "objective evaluations over all restarts (one per iteration, plus line "
                      "searches)",
           .range = problem::closed(1, kLargestCount)},
          [](auto& o) -> auto& { return o.max_eval; }),
      key<O>(
          {.name = "max_time",
           .meaning = "time limit (0: none)",
           .range = problem::at_least(0, "s")},
          [](auto& o) -> auto& { return o.max_time; }),
      key<O>(
          {.name = "memory_limit_mb",
           .meaning = "a problem whose dense workspace would need more is refused before "
                      "starting (status refused, the estimate in the message)",
           .range = problem::above(0, "MB")},
          [](auto& o) -> auto& { return o.memory_limit_mb; }),
  };
  return table;
}

std::string read_options(const SolveOptions& options, SlsqpOptions& o) {
  OptionMap merged = options.defaults;  // then the user's, which win
  for (const auto& [key, value] : options.options) merged[key] = value;
  std::vector<OptionProblem> problems = read_option_table("slsqp", slsqp_table(), merged, o);
  for (auto& p : option_file_problem("slsqp", options.option_file)) problems.push_back(p);
  o.max_time = capped_time_limit(o.max_time, options.time_limit_s);
  return option_problems_text(problems);
}

/// Each constraint side as SLSQP wants it (g = b, or sign (g - b) <= 0), with its row's scale.
void split_constraints(problem::Nlp& nlp, const GradientScaling& scaling, Context& c) {
  for (std::size_t j = 0; j < nlp.num_constraints(); ++j) {
    const double lo = nlp.constraint_lower()[j], up = nlp.constraint_upper()[j];
    const double s = scaling.constraints[j];
    if (lo == up) {
      c.equalities.add(j, 1, lo, s);
      continue;
    }
    if (std::isfinite(up)) c.inequalities.add(j, 1, up, s);
    if (std::isfinite(lo)) c.inequalities.add(j, -1, lo, s);
  }
}

/// Units in which the identity, SLSQP's first quasi-Newton matrix, matches the curvature of the
/// Lagrangian at the start: sqrt |H_ii| (the warm start's multipliers, else none), within
/// [1e-2, 1e2]; 1 where the diagonal is zero.
std::vector<double> hessian_units(problem::Nlp& nlp, std::span<const double> x, double sigma,
                                  const WarmStart* w, const std::vector<std::size_t>& free) {
  std::vector<double> lambda(nlp.num_constraints(), 0.0);
  if (w && !w->lambda.empty()) {
    for (std::size_t j = 0; j < lambda.size(); ++j) lambda[j] = sigma * w->lambda[j];
  }
  const ad::SparsityPattern& p = nlp.hessian_pattern();
  std::vector<double> h(p.nnz());
  std::vector<double> units(free.size(), 1.0);
  if (!nlp.hessian(x, sigma, lambda, h).ok) return units;
  std::vector<double> diagonal(nlp.num_variables(), 0.0);
  for (std::size_t r = 0; r < p.rows; ++r) {
    for (auto k = p.row_begin[r]; k < p.row_begin[r + 1]; ++k) {
      if (p.col[k] == r) diagonal[r] = std::abs(h[k]);
    }
  }
  for (std::size_t i = 0; i < free.size(); ++i) {
    const double d = diagonal[free[i]];
    if (d > 0) units[i] = std::clamp(std::sqrt(d), 1e-2, 1e2);
  }
  return units;
}

/// How the runs of SLSQP ended: the last run's code, the runs made, and why no more were.
struct Runs {
  nlopt_result code = NLOPT_FAILURE;
  int count = 0;
  std::string why_last;  // why the restarts ended, when they did before a feasible stop
  std::string nlopt_message;
};

bool is_stop_on_tolerance(nlopt_result code) {
  return code == NLOPT_FTOL_REACHED || code == NLOPT_XTOL_REACHED ||
         code == NLOPT_ROUNDOFF_LIMITED || code == NLOPT_SUCCESS;
}

/// Restarts in a row that did not lower the least violation seen by a tenth: SLSQP is stuck.
constexpr int kStaleRestarts = 3;

/// SLSQP from `x`, again from where it stopped while it stops violated on a tolerance or on
/// round-off (stop_rule restart), each run on what is left of the evaluation and time budgets.
/// A run restarts from the point NLopt returned (its own choice, which SLSQP's path suggests);
/// `x` ends at the best point evaluated (Context::consider).
Runs run_slsqp(Context& c, const SlsqpOptions& o, std::vector<double>& x, Clock::time_point wall0) {
  Runs runs;
  double least = INFINITY;
  int stale = 0;
  for (;;) {
    const int left = static_cast<int>(o.max_eval) - c.evaluations;
    if (left <= 0) {
      runs.code = NLOPT_MAXEVAL_REACHED;
      break;
    }
    nlopt_set_maxeval(c.opt, left);
    if (o.max_time > 0) {
      const double time_left =
          o.max_time - std::chrono::duration<double>(Clock::now() - wall0).count();
      if (time_left <= 0) {
        runs.code = NLOPT_MAXTIME_REACHED;
        break;
      }
      nlopt_set_maxtime(c.opt, time_left);
    }
    double f = NAN;
    runs.code = nlopt_optimize(c.opt, x.data(), &f);
    ++runs.count;
    if (const char* m = nlopt_get_errmsg(c.opt)) runs.nlopt_message = m;
    if (o.stop_rule != "restart" || !is_stop_on_tolerance(runs.code)) break;
    if (c.best_violation <= o.constraint_tol) break;
    if (runs.count > o.max_restarts) {
      runs.why_last = "restarted " + std::to_string(o.max_restarts) + " times (max_restarts)";
      break;
    }
    // A restart weighs the objective less, so that SLSQP's merit function lets it take the
    // steps toward feasibility its line search refused; its KKT points are the same.
    if (runs.count == 1) c.objective_scale *= o.restart_objective_factor;
    stale = c.best_violation < 0.9 * least ? 0 : stale + 1;
    least = std::min(least, c.best_violation);
    if (stale >= kStaleRestarts) {
      std::ostringstream os;
      os << kStaleRestarts << " restarts in a row left the least violation at " << least
         << ": no more restarts";
      runs.why_last = os.str();
      break;
    }
  }
  if (!c.best_x.empty()) x = c.best_x;
  return runs;
}

/// SLSQP's own reason for the last stop, in words.
std::string stop_reason(nlopt_result code, const std::string& nlopt_message) {
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_FTOL_REACHED:
      return "ftol: the objective changed by less than ftol_rel over an iteration";
    case NLOPT_XTOL_REACHED:
      return "xtol: the step was shorter than xtol_rel";
    case NLOPT_STOPVAL_REACHED:
      return "stopval reached";
    case NLOPT_ROUNDOFF_LIMITED:
      return "round-off: no descent direction for SLSQP's merit function after five resets of "
             "its quasi-Newton matrix, or a singular LSQ subproblem";
    case NLOPT_MAXEVAL_REACHED:
      return "maxeval: the evaluation budget (max_eval) was spent";
    case NLOPT_MAXTIME_REACHED:
      return "time: the time limit (max_time) was reached";
    case NLOPT_FAILURE:
      // NLopt 2.7.1 words modes 3, 4 and 9 of slsqp.c as "bug: more than iter SQP iterations".
      return "SLSQP's LSQ subproblem failed: the linearised constraints are inconsistent even "
             "after its relaxation, or the subproblem's iteration limit was hit (NLopt: " +
             nlopt_message + ")";
    case NLOPT_OUT_OF_MEMORY:
      return "SLSQP could not allocate its dense workspace";
    default:
      return nlopt_message.empty() ? std::string("failed") : nlopt_message;
  }
}

/// The status and message of finished runs: converged only when SLSQP stopped on its own
/// optimality test (ftol or xtol) with the constraints within constraint_tol.
void label(const Runs& runs, const Context& c, const SlsqpOptions& o, SolveResult& result) {
  const bool feasible = result.constraint_violation <= o.constraint_tol;
  switch (runs.code) {
    case NLOPT_SUCCESS:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
    case NLOPT_STOPVAL_REACHED:
      result.status = feasible ? SolveStatus::kConverged : SolveStatus::kStalled;
      break;
    case NLOPT_ROUNDOFF_LIMITED:
      result.status = feasible ? SolveStatus::kAcceptable : SolveStatus::kStalled;
      break;
    case NLOPT_MAXEVAL_REACHED:
      result.status = SolveStatus::kMaxIterations;
      break;
    case NLOPT_MAXTIME_REACHED:
      result.status = SolveStatus::kTimeLimit;
      break;
    case NLOPT_FORCED_STOP:
      if (c.failure == "interrupted") {
        result.status = SolveStatus::kInterrupted;
      } else {
        result.status = SolveStatus::kEvaluationError;
        result.last_failure = c.failure;
        result.failed_evaluations = 1;
      }
      break;
    default:
      result.status = SolveStatus::kFailed;
      break;
  }
  std::ostringstream os;
  os << nlopt_result_to_string(runs.code);
  if (runs.code != NLOPT_FORCED_STOP)
    os << " (" << stop_reason(runs.code, runs.nlopt_message) << ")";
  if (!c.failure.empty() && c.failure != "interrupted") os << ": " << c.failure;
  if (runs.count > 1) os << "; " << runs.count - 1 << " restarts";
  if (!feasible && result.status != SolveStatus::kEvaluationError) {
    os << "; constraints violated by up to " << result.constraint_violation << " (constraint_tol "
       << o.constraint_tol << ")";
  }
  if (!runs.why_last.empty()) os << "; " << runs.why_last;
  result.message = os.str();
}

/// NLopt's SLSQP set up on the free variables: their units (by the Hessian's diagonal, or 1),
/// bounds, the objective and the constraints with their tolerances, and the stopping rule.
/// `x_free` and the bounds are scaled into those units in place.
void configure_nlopt(Context& c, const SlsqpOptions& o, problem::Nlp& nlp,
                     const std::vector<double>& x, const WarmStart* w, std::vector<double>& x_free,
                     std::vector<double>& lower_free, std::vector<double>& upper_free) {
  const std::size_t n_free = c.free.size();
  c.opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n_free));
  c.unit.assign(n_free, 1.0);
  if (o.variable_scaling == "hessian") {
    c.unit = hessian_units(nlp, x, c.objective_scale, w, c.free);
  }
  for (std::size_t i = 0; i < n_free; ++i) {
    x_free[i] *= c.unit[i], lower_free[i] *= c.unit[i], upper_free[i] *= c.unit[i];
  }
  nlopt_set_lower_bounds(c.opt, lower_free.data());
  nlopt_set_upper_bounds(c.opt, upper_free.data());
  nlopt_set_min_objective(c.opt, objective_trampoline, &c);
  const auto tolerances = [&](const Rows& rows) {
    std::vector<double> tol(rows.row.size());
    for (std::size_t i = 0; i < tol.size(); ++i) tol[i] = o.constraint_tol * rows.scale[i];
    return tol;
  };
  if (!c.equalities.row.empty()) {
    const std::vector<double> tol = tolerances(c.equalities);
    nlopt_add_equality_mconstraint(c.opt, static_cast<unsigned>(tol.size()), equality_trampoline,
                                   &c, tol.data());
  }
  if (!c.inequalities.row.empty()) {
    const std::vector<double> tol = tolerances(c.inequalities);
    nlopt_add_inequality_mconstraint(c.opt, static_cast<unsigned>(tol.size()),
                                     inequality_trampoline, &c, tol.data());
  }
  const bool tolerances_on = o.stop_rule != "no_tolerances";
  nlopt_set_ftol_rel(c.opt, tolerances_on ? o.ftol_rel : 0.0);
  nlopt_set_xtol_rel(c.opt, tolerances_on ? o.xtol_rel : 0.0);
}

class SlsqpSolver final : public Solver {
 public:
  std::vector<BackendOption> options() const override { return describe_options(slsqp_table()); }
  std::vector<OptionProblem> check_options(const OptionMap& options) const override {
    SlsqpOptions o;
    return read_option_table("slsqp", slsqp_table(), options, o);
  }
  std::string name() const override { return "slsqp"; }

  SolveResult solve(problem::Nlp& nlp, const SolveOptions& options) override {
    SolveStart start = start_solve(nlp, options, name());
    SolveResult result = std::move(start.result);
    const auto wall0 = start.wall0;
    const double cpu0 = start.cpu0;
    if (!start.refusal.empty()) return refuse_option(std::move(result), start.refusal);
    SlsqpOptions o;
    if (std::string e = read_options(options, o); !e.empty()) {
      return refuse_option(std::move(result), std::move(e));
    }
    const std::size_t n = nlp.num_variables(), m = nlp.num_constraints();
    const auto lower = nlp.variable_lower(), upper = nlp.variable_upper();
    const WarmStart* w = options.warm_start;
    const auto x0 = w && !w->x.empty() ? std::span<const double>(w->x) : nlp.initial_point();
    result.x.assign(x0.begin(), x0.end());
    // SLSQP wants a start inside the bounds.
    for (std::size_t i = 0; i < n; ++i) result.x[i] = std::clamp(result.x[i], lower[i], upper[i]);

    Context c;
    c.nlp = &nlp;
    c.options = &options;
    c.x = result.x;
    c.column.assign(n, -1);
    std::vector<double> x_free, lower_free, upper_free;
    for (std::size_t i = 0; i < n; ++i) {
      if (lower[i] == upper[i] && o.fixed_variables == "remove") continue;
      c.column[i] = static_cast<int>(c.free.size());
      c.free.push_back(i);
      x_free.push_back(result.x[i]), lower_free.push_back(lower[i]);
      upper_free.push_back(upper[i]);
    }
    const std::size_t n_free = c.free.size();
    GradientScaling scaling;
    scaling.constraints.assign(m, 1.0);
    split_constraints(nlp, scaling, c);  // unscaled first: the size guard needs only the counts
    const double meq = static_cast<double>(c.equalities.row.size());
    const double mall = meq + static_cast<double>(c.inequalities.row.size());
    const double mb = slsqp_bytes(static_cast<double>(n_free), mall, meq) / (1024.0 * 1024.0);
    if (mb > o.memory_limit_mb) {
      std::ostringstream os;
      os << "SLSQP is dense: " << n_free << " free variables and " << mall
         << " constraints need about " << static_cast<long long>(std::ceil(mb))
         << " MB of workspace, above the limit of " << o.memory_limit_mb
         << " MB (solver.slsqp.memory_limit_mb)";
      result.status = SolveStatus::kRefused;
      result.message = os.str();
      result.x.clear();
      return result;
    }
    if (o.scaling_max_gradient > 0) {
      scaling = gradient_scaling(nlp, result.x, o.scaling_max_gradient);
      c.equalities = {}, c.inequalities = {};
      split_constraints(nlp, scaling, c);
    }
    c.objective_scale = scaling.objective * o.obj_scaling_factor;
    c.g.resize(m);
    c.tol = o.constraint_tol;
    c.have_constraints = !c.equalities.row.empty() || !c.inequalities.row.empty();
    c.jac.resize(nlp.jacobian_pattern().nnz());
    c.grad.resize(n);

    configure_nlopt(c, o, nlp, result.x, w, x_free, lower_free, upper_free);

    const Runs runs = run_slsqp(c, o, x_free, wall0);
    nlopt_destroy(c.opt);
    result.x = c.x;
    for (std::size_t i = 0; i < n_free; ++i) result.x[c.free[i]] = x_free[i] / c.unit[i];

    result.iterations = c.evaluations;
    result.outer_iterations = runs.count;
    finish_result(nlp, result);
    label(runs, c, o, result);
    label_by_violation(result);
    record_timings(result, wall0, cpu0, c.timings);
    return result;
  }
};

}  // namespace

std::unique_ptr<Solver> make_slsqp_solver() { return std::make_unique<SlsqpSolver>(); }

}  // namespace stride::backends
