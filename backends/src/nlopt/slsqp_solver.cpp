// The NLopt SLSQP adapter: an Nlp as NLopt's C interface wants it — trampolines for the
// objective and one vector equality (and one vector inequality) constraint with dense row-major
// Jacobians — and nothing more. The only file of stride that includes nlopt.h.
//
// No exception crosses NLopt: a failed evaluation or an exception inside a callback is caught,
// recorded, and turned into nlopt_force_stop, so SLSQP returns and the result says why.

#include <nlopt.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <vector>

#include "../backend_support.hpp"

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
  // Constraint j of the Nlp, its side (+1: g - upper <= 0 or g = b; -1: lower - g <= 0), bound.
  std::vector<std::size_t> row;
  std::vector<double> sign, bound;
};

struct Context {
  problem::Nlp* nlp = nullptr;
  nlopt_opt opt = nullptr;
  const SolveOptions* options = nullptr;
  Rows equalities, inequalities;
  std::vector<double> g, jac, grad;
  std::string failure;
  int evaluations = 0;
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
    const std::span<const double> xs(x, n);
    double f = NAN;
    const auto st = timed(c.timings.f, [&] { return c.nlp->objective(xs, f); });
    if (!st.ok) {
      c.fail("objective: " + c.nlp->describe(st));
      return HUGE_VAL;
    }
    if (grad) {
      const auto sg =
          timed(c.timings.grad, [&] { return c.nlp->gradient(xs, std::span<double>(grad, n)); });
      if (!sg.ok) {
        c.fail("gradient: " + c.nlp->describe(sg));
        return HUGE_VAL;
      }
    }
    ++c.evaluations;
    if (c.options->on_iteration) {
      IterationInfo info;
      info.iteration = c.evaluations;
      info.objective = f;
      c.options->on_iteration(info);
    }
    if (c.options->stop && c.options->stop->load()) c.fail("interrupted");
    return f;
  } catch (const std::exception& e) {
    c.fail(std::string("exception in the objective: ") + e.what());
    return HUGE_VAL;
  }
}

void constraint_trampoline(const Rows& rows, unsigned m, double* result, unsigned n,
                           const double* x, double* grad, Context& c) {
  try {
    const std::span<const double> xs(x, n);
    const auto st = timed(c.timings.g, [&] { return c.nlp->constraints(xs, c.g); });
    if (!st.ok) return c.fail("constraints: " + c.nlp->describe(st));
    for (unsigned i = 0; i < m; ++i) {
      result[i] = rows.sign[i] * (c.g[rows.row[i]] - rows.bound[i]);
    }
    if (grad) {
      const auto sj = timed(c.timings.jac, [&] { return c.nlp->jacobian(xs, c.jac); });
      if (!sj.ok) return c.fail("constraint Jacobian: " + c.nlp->describe(sj));
      // Our sparse rows scattered into NLopt's dense, row-major m x n block.
      const ad::SparsityPattern& p = c.nlp->jacobian_pattern();
      std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
      for (unsigned i = 0; i < m; ++i) {
        const std::size_t r = rows.row[i];
        double* out = grad + static_cast<std::size_t>(i) * n;
        for (auto k = p.row_begin[r]; k < p.row_begin[r + 1]; ++k) {
          out[p.col[k]] = rows.sign[i] * c.jac[k];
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

class SlsqpSolver final : public Solver {
 public:
  std::string name() const override { return "slsqp"; }

  SolveResult solve(problem::Nlp& nlp, const SolveOptions& options) override {
    SolveResult result;
    result.backend = name();
    const auto wall0 = Clock::now();
    const double cpu0 = thread_cpu_seconds();
    check_warm_start(nlp, options.warm_start, name());
    OptionMap merged = options.defaults;  // then the user's, which win
    for (const auto& [key, value] : options.options) merged[key] = value;
    OptionReader read("slsqp", merged);
    const double constraint_tol = read.number("constraint_tol", 1e-8);
    const double ftol_rel = read.number("ftol_rel", 1e-12);
    const double xtol_rel = read.number("xtol_rel", 1e-10);
    const std::int64_t max_eval = read.integer("max_eval", 2000);
    const double max_time = read.number("max_time", 0);
    const double memory_limit_mb = read.number("memory_limit_mb", 2048);
    if (const std::string e = read.error(options.option_file); !e.empty()) {
      result.status = SolveStatus::kInvalidOption;
      result.message = e;
      return result;
    }
    const std::size_t n = nlp.num_variables(), m = nlp.num_constraints();
    Context c;
    c.nlp = &nlp;
    c.options = &options;
    for (std::size_t j = 0; j < m; ++j) {
      const double lo = nlp.constraint_lower()[j], up = nlp.constraint_upper()[j];
      if (lo == up) {
        c.equalities.row.push_back(j), c.equalities.sign.push_back(1),
            c.equalities.bound.push_back(lo);
        continue;
      }
      if (std::isfinite(up)) {
        c.inequalities.row.push_back(j), c.inequalities.sign.push_back(1);
        c.inequalities.bound.push_back(up);
      }
      if (std::isfinite(lo)) {
        c.inequalities.row.push_back(j), c.inequalities.sign.push_back(-1);
        c.inequalities.bound.push_back(lo);
      }
    }
    const double meq = static_cast<double>(c.equalities.row.size());
    const double mall = meq + static_cast<double>(c.inequalities.row.size());
    const double mb = slsqp_bytes(static_cast<double>(n), mall, meq) / (1024.0 * 1024.0);
    if (mb > memory_limit_mb) {
      std::ostringstream os;
      os << "SLSQP is dense: " << n << " variables and " << mall << " constraints need about "
         << static_cast<long long>(std::ceil(mb)) << " MB of workspace, above the limit of "
         << memory_limit_mb << " MB (solver.slsqp.memory_limit_mb)";
      result.status = SolveStatus::kRefused;
      result.message = os.str();
      return result;
    }
    c.g.resize(m);
    c.jac.resize(nlp.jacobian_pattern().nnz());

    c.opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n));
    std::vector<double> lower(nlp.variable_lower().begin(), nlp.variable_lower().end());
    std::vector<double> upper(nlp.variable_upper().begin(), nlp.variable_upper().end());
    nlopt_set_lower_bounds(c.opt, lower.data());
    nlopt_set_upper_bounds(c.opt, upper.data());
    nlopt_set_min_objective(c.opt, objective_trampoline, &c);
    if (!c.equalities.row.empty()) {
      const std::vector<double> tol(c.equalities.row.size(), constraint_tol);
      nlopt_add_equality_mconstraint(c.opt, static_cast<unsigned>(tol.size()), equality_trampoline,
                                     &c, tol.data());
    }
    if (!c.inequalities.row.empty()) {
      const std::vector<double> tol(c.inequalities.row.size(), constraint_tol);
      nlopt_add_inequality_mconstraint(c.opt, static_cast<unsigned>(tol.size()),
                                       inequality_trampoline, &c, tol.data());
    }
    nlopt_set_ftol_rel(c.opt, ftol_rel);
    nlopt_set_xtol_rel(c.opt, xtol_rel);
    nlopt_set_maxeval(c.opt, static_cast<int>(max_eval));
    if (max_time > 0) nlopt_set_maxtime(c.opt, max_time);

    const WarmStart* w = options.warm_start;
    const auto x0 = w && !w->x.empty() ? std::span<const double>(w->x) : nlp.initial_point();
    result.x.assign(x0.begin(), x0.end());
    // SLSQP wants a start inside the bounds.
    for (std::size_t i = 0; i < n; ++i) result.x[i] = std::clamp(result.x[i], lower[i], upper[i]);
    double f = NAN;
    const nlopt_result code = nlopt_optimize(c.opt, result.x.data(), &f);
    nlopt_destroy(c.opt);

    result.iterations = c.evaluations;
    finish_result(nlp, result);
    const bool feasible = result.constraint_violation <= std::max(1e-6, 10 * constraint_tol);
    result.message = nlopt_result_to_string(code);
    switch (code) {
      case NLOPT_SUCCESS:
      case NLOPT_FTOL_REACHED:
      case NLOPT_XTOL_REACHED:
      case NLOPT_STOPVAL_REACHED:
        // A stop with the constraints violated shows no infeasibility: SLSQP has no
        // restoration phase and ends on inconsistent linearised constraints.
        result.status = feasible ? SolveStatus::kConverged : SolveStatus::kStalled;
        break;
      case NLOPT_ROUNDOFF_LIMITED:
        // SLSQP stopped on round-off: usable when feasible, and said so.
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
      case NLOPT_OUT_OF_MEMORY:
        result.status = SolveStatus::kFailed;
        result.message += " (SLSQP could not allocate its dense workspace)";
        break;
      default:
        result.status = SolveStatus::kFailed;
        break;
    }
    if (!c.failure.empty() && c.failure != "interrupted") result.message += ": " + c.failure;
    if (!feasible && result.status != SolveStatus::kEvaluationError) {
      std::ostringstream os;
      os << " with the constraints violated by up to " << result.constraint_violation
         << " (SLSQP has no restoration phase: inconsistent linearised constraints end it)";
      result.message += os.str();
    }
    record_timings(result, wall0, cpu0, c.timings);
    return result;
  }
};

}  // namespace

std::unique_ptr<Solver> make_slsqp_solver() { return std::make_unique<SlsqpSolver>(); }

}  // namespace stride::backends
