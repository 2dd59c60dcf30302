// The Ipopt adapter: translates a problem::Nlp into Ipopt's TNLP and nothing more. With
// stride_linear_solver.cpp (Ipopt's linear-solver hook), the only files of stride that include
// Ipopt's headers.

#include <time.h>

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>

#include "../backend_support.hpp"
#include "option_file.hpp"
#include "stride/backends/solver.hpp"
#include "stride/problem/near_miss.hpp"
#include "stride_linear_solver.hpp"

namespace stride::backends {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using Clock = std::chrono::steady_clock;

/// Ipopt's linear solver unless the options say otherwise: stride's own, chosen by measurement
/// (bench/results/cpp_stride_bench_solve_summary.json: 48 of 48 reference solves converge, a
/// third of MUMPS's time per iteration). "mumps" keeps Ipopt's own default.
constexpr const char* kDefaultLinearSolver = "stride";

/// MUMPS, as Ipopt 3.11 drives it, is not safe to run on two threads at once (two concurrent
/// solves end in "PB allocation in DMUMPS_LOAD_INIT" and a heap error): solves with it take this
/// lock for as long as their Ipopt application lives, so they run one at a time in a process.
/// stride's own solver keeps its state per solve and needs none.
std::mutex& mumps_mutex() {
  static std::mutex m;
  return m;
}

/// Ipopt reads |bound| >= 1e19 as infinite.
double ipopt_bound(double b) {
  if (std::isinf(b)) return b > 0 ? 2e19 : -2e19;
  return b;
}

/// The (row, col) structure of a CSR pattern in Ipopt's triplet form.
void fill_structure(const ad::SparsityPattern& p, Index* row, Index* col) {
  std::size_t e = 0;
  for (std::size_t i = 0; i < p.rows; ++i) {
    for (auto k = p.row_begin[i]; k < p.row_begin[i + 1]; ++k, ++e) {
      row[e] = static_cast<Index>(i);
      col[e] = static_cast<Index>(p.col[k]);
    }
  }
}

class NlpAdapter final : public Ipopt::TNLP {
 public:
  /// `start`: when the solve began, what SolveOptions::deadline_s counts from.
  NlpAdapter(problem::Nlp& nlp, const SolveOptions& options, SolveResult& result,
             Clock::time_point start)
      : nlp_(nlp), options_(options), result_(result), start_(start), last_call_(start) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Index>(nlp_.num_variables());
    m = static_cast<Index>(nlp_.num_constraints());
    nnz_jac = static_cast<Index>(nlp_.jacobian_pattern().nnz());
    nnz_h = static_cast<Index>(nlp_.hessian_pattern().nnz());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = ipopt_bound(nlp_.variable_lower()[i]);
      x_u[i] = ipopt_bound(nlp_.variable_upper()[i]);
    }
    for (Index j = 0; j < m; ++j) {
      g_l[j] = ipopt_bound(nlp_.constraint_lower()[j]);
      g_u[j] = ipopt_bound(nlp_.constraint_upper()[j]);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_l, Number* z_u,
                          Index m, bool init_lambda, Number* lambda) override {
    const WarmStart* w = options_.warm_start;
    if (init_x) {
      const auto x0 = w && !w->x.empty() ? std::span<const double>(w->x) : nlp_.initial_point();
      std::copy(x0.begin(), x0.end(), x);
    }
    if (init_z) {
      if (!w || w->z_lower.size() != static_cast<std::size_t>(n) ||
          w->z_upper.size() != static_cast<std::size_t>(n)) {
        return fail("warm start asks for bound multipliers, none of the right size were given");
      }
      std::copy(w->z_lower.begin(), w->z_lower.end(), z_l);
      std::copy(w->z_upper.begin(), w->z_upper.end(), z_u);
    }
    if (init_lambda) {
      if (!w || w->lambda.size() != static_cast<std::size_t>(m)) {
        return fail("warm start asks for constraint multipliers, none of the right size");
      }
      std::copy(w->lambda.begin(), w->lambda.end(), lambda);
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    return timed(result_.timings.f, [&] { return nlp_.objective({x, std::size_t(n)}, f); });
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    return timed(result_.timings.grad, [&] {
      return nlp_.gradient({x, std::size_t(n)}, {grad, std::size_t(n)});
    });
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return timed(result_.timings.g, [&] {
      return nlp_.constraints({x, std::size_t(n)}, {g, std::size_t(m)});
    });
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* row, Index* col,
                  Number* values) override {
    const auto& p = nlp_.jacobian_pattern();
    if (static_cast<std::size_t>(nele) != p.nnz()) return fail("Jacobian size mismatch");
    if (values == nullptr) {
      fill_structure(p, row, col);
      return true;
    }
    return timed(result_.timings.jac, [&] {
      return nlp_.jacobian({x, std::size_t(n)}, {values, p.nnz()});
    });
  }
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda,
              bool, Index nele, Index* row, Index* col, Number* values) override {
    const auto& p = nlp_.hessian_pattern();
    if (static_cast<std::size_t>(nele) != p.nnz()) return fail("Hessian size mismatch");
    if (values == nullptr) {
      fill_structure(p, row, col);
      return true;
    }
    return timed(result_.timings.hess, [&] {
      return nlp_.hessian({x, std::size_t(n)}, obj_factor, {lambda, std::size_t(m)},
                          {values, p.nnz()});
    });
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l,
                         const Number* z_u, Index m, const Number*, const Number* lambda,
                         Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result_.x.assign(x, x + n);
    result_.z_lower.assign(z_l, z_l + n);
    result_.z_upper.assign(z_u, z_u + n);
    result_.lambda.assign(lambda, lambda + m);
    result_.objective = obj;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj, Number inf_pr,
                             Number inf_du, Number mu, Number, Number reg, Number alpha_du,
                             Number alpha_pr, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    last_iteration_ = iter;
    if (reg > 0) ++result_.linear_solver.inertia_corrections;
    if (mode == Ipopt::RestorationPhaseMode) ++result_.restoration_iterations;
    if (options_.on_iteration && !options_.solver_log) {
      IterationInfo info;
      info.iteration = iter;
      info.objective = obj;
      info.primal_infeasibility = inf_pr;
      info.dual_infeasibility = inf_du;
      info.mu = mu;
      info.step_primal = alpha_pr;
      info.step_dual = alpha_du;
      info.regularization = reg;
      info.restoration = mode == Ipopt::RestorationPhaseMode;
      try {
        options_.on_iteration(info);
      } catch (...) {
        // A failing progress printer must not take the solve down with it.
      }
    }
    if (aborted_) return false;
    if (options_.deadline_s && past_deadline()) {
      deadline_hit_ = true;
      return false;
    }
    if (const auto& guard = options_.progress_guard) {
      least_infeasibility_ = std::min(least_infeasibility_, inf_pr);
      if (iter >= guard->iterations && !(least_infeasibility_ <= guard->primal_infeasibility)) {
        guard_tripped_ = true;
        return false;
      }
    }
    return !(options_.stop && options_.stop->load());
  }

  int last_iteration() const { return last_iteration_; }
  bool aborted() const { return aborted_; }
  bool guard_tripped() const { return guard_tripped_; }
  bool deadline_hit() const { return deadline_hit_; }

 private:
  /// Whether the next iteration, were it as long as the longest so far, would end past the
  /// deadline. The first call comes after Ipopt's initialization, each later one an iteration
  /// after the last.
  bool past_deadline() {
    const Clock::time_point now = Clock::now();
    if (calls_++ > 0) longest_ = std::max(longest_, seconds(now - last_call_));
    last_call_ = now;
    return seconds(now - start_) + longest_ > *options_.deadline_s;
  }
  static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

  bool fail(const std::string& why) {
    result_.last_failure = why;
    aborted_ = true;
    return false;
  }

  /// Runs an evaluation: no exception crosses into Ipopt; a failed evaluation returns false
  /// (Ipopt then shortens its step) and is counted; an exception stops the solve.
  template <class F>
  bool timed(EvalTiming& t, F&& eval) {
    const auto t0 = Clock::now();
    bool ok = false;
    try {
      const problem::EvalStatus s = eval();
      ok = s.ok;
      if (!ok) {
        ++result_.failed_evaluations;
        result_.last_failure = nlp_.describe(s);
      }
    } catch (const std::exception& e) {
      fail(std::string("exception in evaluation: ") + e.what());
    } catch (...) {
      fail("unknown exception in evaluation");
    }
    t.wall_s += std::chrono::duration<double>(Clock::now() - t0).count();
    ++t.calls;
    return ok;
  }

  problem::Nlp& nlp_;
  const SolveOptions& options_;
  SolveResult& result_;
  int last_iteration_ = 0;
  bool aborted_ = false;
  double least_infeasibility_ = std::numeric_limits<double>::infinity();
  bool guard_tripped_ = false;  // SolveOptions::progress_guard stopped the solve
  Clock::time_point start_, last_call_;
  int calls_ = 0;
  double longest_ = 0;         // the longest iteration so far (s)
  bool deadline_hit_ = false;  // SolveOptions::deadline_s stopped the solve
};

/// What stride reads itself among the Ipopt options: the linear solver, and stride's LDLᵀ's
/// zero-pivot tolerance (no Ipopt option carries it).
struct StrideSide {
  std::string linear_solver = kDefaultLinearSolver;
  double zero_pivot_tolerance = kStrideZeroPivotTolerance;
};

/// The option stride_zero_pivot_tolerance's range (stride's LDLᵀ refuses 1 and above).
constexpr double kLargestZeroPivotTolerance = 1e-2;

/// The Ipopt options stride reads itself, each once with its range and meaning.
const std::vector<problem::Key<StrideSide>>& stride_side_table() {
  using problem::key;
  static const std::vector<problem::Key<StrideSide>> table{
      key<StrideSide>(
          {.name = "linear_solver",
           .kind = problem::ValueKind::kWord,
           .meaning = "stride: stride's own sparse LDLT (linalg/); mumps: Ipopt's own "
                      "default (Debian's Ipopt has no HSL or Pardiso)",
           .words = {"stride", "mumps"}},
          [](auto& side) -> auto& { return side.linear_solver; }),
      key<StrideSide>(
          {.name = "stride_zero_pivot_tolerance",
           .meaning = "stride's LDLT: a pivot at most this times its equilibrated "
                      "column is zero (the matrix singular to Ipopt)",
           .range = problem::closed(0, kLargestZeroPivotTolerance)},
          [](auto& side) -> auto& { return side.zero_pivot_tolerance; }),
  };
  return table;
}

const problem::Key<StrideSide>* stride_side_key(const std::string& name) {
  for (const auto& k : stride_side_table()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

/// stride's defaults for Ipopt's own options, before the option file's and the user's.
OptionMap stride_ipopt_defaults() {
  return {
      {"tol", 1e-8},
      // Ipopt tests tol on its scaled problem, and the unscaled violation only against
      // constr_viol_tol (1e-4; acceptable_constr_viol_tol 1e-2): with rows scaled down by its
      // gradient-based scaling it called points violated by 1e-5 solved. stride calls nothing
      // converged above kConvergedViolation, so Ipopt is asked for that too.
      {"constr_viol_tol", kConvergedViolation},
      {"acceptable_constr_viol_tol", kConvergedViolation},
      // Ipopt solves on bounds relaxed by bound_relax_factor (1e-8) and would move its answer
      // back inside the original ones, which leaves stiff rows violated (1e-5 where 1e-8 of a
      // variable meets a contact stiffness of 1e4): the point it converged at is returned
      // instead, its bound violation (at most ~1e-8) recomputed and reported.
      {"honor_original_bounds", std::string("no")},
      {"max_iter", std::int64_t{5000}},
      {"ma57_pivtol", kStridePivotTolerance},  // read only by stride's solver
  };
}

/// Sets one option; an integer may stand for a real, and text for either. The options of
/// stride_side_table() are ours to read: linear_solver "stride" reaches Ipopt as "ma57" (the
/// hook's name, see stride_linear_solver.hpp; "ma57" itself is refused, since it could only mean
/// stride's solver under another name), stride_zero_pivot_tolerance never reaches Ipopt.
bool set_option(Ipopt::OptionsList& list, const std::string& key, const OptionValue& v,
                StrideSide& side) {
  if (const problem::Key<StrideSide>* k = stride_side_key(key)) {
    const problem::KeyValue value = option_key_value(*k, v);
    if (!k->accepts(value)) return false;
    k->set(side, value);
    if (key != "linear_solver") return true;
    return list.SetStringValue(key, side.linear_solver == "stride" ? "ma57" : side.linear_solver);
  }
  if (const auto* i = std::get_if<std::int64_t>(&v)) {
    // Ipopt's integers are an Index (int): a larger value would wrap (2^32 + 1 to 1), so it is
    // offered as a number only, which an integer option refuses.
    const bool fits =
        *i >= std::numeric_limits<Index>::min() && *i <= std::numeric_limits<Index>::max();
    return (fits && list.SetIntegerValue(key, static_cast<Index>(*i))) ||
           list.SetNumericValue(key, static_cast<double>(*i));
  }
  if (const auto* d = std::get_if<double>(&v)) return list.SetNumericValue(key, *d);
  return list.SetStringValue(key, std::get<std::string>(v));
}

/// What a rejected option of `key` may be, for the message; a name neither Ipopt (`app`'s
/// registered options) nor stride knows is followed by the nearest that is.
std::string allowed_values(const std::string& key, Ipopt::IpoptApplication& app) {
  if (const problem::Key<StrideSide>* k = stride_side_key(key)) return k->allowed();
  std::string text =
      "an Ipopt option of Ipopt's type and range (Ipopt rejected it: unknown name, wrong type "
      "or out of range)";
  const Ipopt::RegisteredOptions::RegOptionsList& registered =
      app.RegOptions()->RegisteredOptionsList();
  if (registered.count(key)) return text;
  std::vector<std::string> names;
  for (const auto& [name, option] : registered) names.push_back(name);
  for (const auto& k : stride_side_table()) names.push_back(k.name);
  return text + problem::did_you_mean(key, names);
}

SolveStatus map_status(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return SolveStatus::kConverged;
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::kAcceptable;
    case Ipopt::Infeasible_Problem_Detected:
      return SolveStatus::kInfeasible;
    case Ipopt::User_Requested_Stop:
      return SolveStatus::kInterrupted;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolveStatus::kMaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::kTimeLimit;
    case Ipopt::Invalid_Option:
      return SolveStatus::kInvalidOption;
    case Ipopt::Invalid_Number_Detected:
      return SolveStatus::kEvaluationError;
    default:
      return SolveStatus::kFailed;
  }
}

std::string ipopt_status_text(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    default:
      return "Internal_Error";
  }
}

/// The linear solver a solve with these options uses: the last linear_solver that is text among
/// the defaults, the option file and the options, in the order they are applied (an unreadable
/// file counts as naming none: the solve itself reports it).
std::string linear_solver_of(const SolveOptions& options) {
  std::string chosen = kDefaultLinearSolver;
  const auto take = [&](const OptionValue& v) {
    if (const auto* text = std::get_if<std::string>(&v)) chosen = *text;
  };
  if (const auto it = options.defaults.find("linear_solver"); it != options.defaults.end())
    take(it->second);
  if (!options.option_file.empty()) {
    std::vector<FileOption> from_file;
    std::string error;
    if (read_ipopt_option_file(options.option_file, from_file, error)) {
      for (const FileOption& o : from_file) {
        if (o.name == "linear_solver") take(o.value);
      }
    }
  }
  if (const auto it = options.options.find("linear_solver"); it != options.options.end())
    take(it->second);
  return chosen;
}

/// Sets the solve's options on `opts`: the spec's settings, stride's defaults, the solver-neutral
/// requests, `defaults`, the option file's, then the user's (each later one wins), then the
/// iteration cap. Empty when all were taken, else why not (the solve is then kInvalidOption).
std::string set_solve_options(Ipopt::IpoptApplication& app, const SolveOptions& options,
                              StrideSide& side) {
  Ipopt::OptionsList& opts = *app.Options();
  opts.SetStringValue("hessian_approximation", "exact");
  opts.SetStringValue("linear_solver",
                      side.linear_solver == "stride" ? "ma57" : side.linear_solver);
  for (const auto& [key, value] : stride_ipopt_defaults()) set_option(opts, key, value, side);
  opts.SetStringValue("sb", "yes");
  opts.SetIntegerValue("print_level", options.solver_log ? 5 : 0);
  const WarmStart* w = options.warm_start;
  if (w && !w->lambda.empty() && !w->z_lower.empty() && !w->z_upper.empty()) {
    opts.SetStringValue("warm_start_init_point", "yes");
  }
  // The solver-neutral requests, as Ipopt options; `defaults` and later win over them.
  if (options.iteration_limit) opts.SetIntegerValue("max_iter", *options.iteration_limit);
  if (options.adaptive_barrier) opts.SetStringValue("mu_strategy", "adaptive");
  if (options.warm_start_near_solution) {
    opts.SetNumericValue("warm_start_bound_push", 1e-9);
    opts.SetNumericValue("warm_start_slack_bound_push", 1e-9);
    opts.SetNumericValue("warm_start_mult_bound_push", 1e-9);
    opts.SetNumericValue("mu_init", 1e-4);
  }
  if (options.initial_barrier) opts.SetNumericValue("mu_init", *options.initial_barrier);
  if (options.final_barrier) opts.SetNumericValue("mu_target", *options.final_barrier);
  if (options.refinement_on_demand) opts.SetIntegerValue("min_refinement_steps", 0);
  if (options.tolerance && !opts.SetNumericValue("tol", *options.tolerance)) {
    return "Ipopt rejected the tolerance tol = " + option_text(*options.tolerance);
  }
  for (const auto& [key, value] : options.defaults) {
    if (!set_option(opts, key, value, side)) {
      return "Ipopt rejected stride's own option " + key + " = " + option_text(value);
    }
  }
  if (!options.option_file.empty()) {
    std::vector<FileOption> from_file;
    std::string error;
    if (!read_ipopt_option_file(options.option_file, from_file, error)) {
      return "solver.option_file = " + error;
    }
    for (const FileOption& o : from_file) {
      if (!set_option(opts, o.name, o.value, side)) {
        return "solver.option_file = " + options.option_file + ":" + std::to_string(o.line) +
               ": Ipopt rejected option " + o.name + " = " + option_text(o.value) +
               " (unknown name, wrong type or out of range)";
      }
    }
  }
  for (const auto& [key, value] : options.options) {
    if (!set_option(opts, key, value, side)) {
      return "solver.ipopt." + key + " = " + option_text(value) +
             ": allowed: " + allowed_values(key, app);
    }
  }
  if (options.time_limit_s) {
    Ipopt::Number limit = 0;
    opts.GetNumericValue("max_cpu_time", limit, "");
    if (!opts.SetNumericValue("max_cpu_time", std::min<double>(limit, *options.time_limit_s))) {
      return "Ipopt rejected the time limit max_cpu_time = " +
             option_text(std::min<double>(limit, *options.time_limit_s));
    }
  }
  if (options.iteration_cap) {
    Ipopt::Index limit = 0;
    opts.GetIntegerValue("max_iter", limit, "");
    opts.SetIntegerValue("max_iter", static_cast<Ipopt::Index>(
                                         std::min<std::int64_t>(limit, *options.iteration_cap)));
  }
  return {};
}

/// The linear solver's account of the solve: stride's session counts its own; MUMPS runs inside
/// Ipopt, out of sight (-1: not counted). Ipopt's timers give the factorization and back-solve
/// times (its MUMPS interface times only the symbolic phase and the solves).
void report_linear_solver(const std::optional<ipopt_linear_solver::Session>& session,
                          const std::string& linear_solver, Ipopt::IpoptApplication& app,
                          SolveResult& result) {
  if (session) {
    const int corrections = result.linear_solver.inertia_corrections;
    result.linear_solver = session->report();
    result.linear_solver.inertia_corrections = corrections;
  } else {
    result.linear_solver.name = linear_solver;
    result.linear_solver.factorizations = -1;
    result.linear_solver.solves = -1;
    result.linear_solver.delayed_pivots = -1;
    result.linear_solver.analyses = -1;
    result.linear_solver.analyses_reused = -1;
    result.linear_solver.singular = -1;
  }
  if (const Ipopt::SmartPtr<Ipopt::IpoptData> data = app.IpoptDataObject(); IsValid(data)) {
    result.linear_solver.factorization_wall_s =
        session ? data->TimingStats().LinearSystemFactorization().TotalWallclockTime() : -1;
    result.linear_solver.backsolve_wall_s =
        data->TimingStats().LinearSystemBackSolve().TotalWallclockTime();
  }
}

/// The result's status and message: Ipopt's, unless stride's adapter ended the solve (a failed
/// evaluation, the deadline, the progress guard).
void set_status(Ipopt::ApplicationReturnStatus status, const NlpAdapter& adapter,
                const SolveOptions& options, SolveResult& result) {
  result.status = map_status(status);
  result.message = ipopt_status_text(status);
  if (adapter.aborted()) {
    result.status = SolveStatus::kEvaluationError;
    result.message += ": " + result.last_failure;
  } else if (adapter.deadline_hit()) {
    result.status = SolveStatus::kTimeLimit;
    result.message = "stopped at the deadline (" + option_text(*options.deadline_s) +
                     " s): the next iteration would have ended past it";
  } else if (adapter.guard_tripped()) {
    result.status = SolveStatus::kMaxIterations;
    result.message = "stopped by the progress guard: primal infeasibility above " +
                     option_text(options.progress_guard->primal_infeasibility) + " for " +
                     std::to_string(options.progress_guard->iterations) + " iterations";
  }
}

/// With linear_solver = stride: stride's LDLT registered as Ipopt's MA57, its session (counts,
/// the analysis cache) in `session` for this solve.
void open_stride_session(const StrideSide& side, const SolveOptions& options,
                         std::optional<ipopt_linear_solver::Session>& session) {
  if (side.linear_solver != "stride") return;
  ipopt_linear_solver::register_with_ipopt();
  linalg::LdltOptions ldlt;
  ldlt.zero_pivot_tolerance = side.zero_pivot_tolerance;
  session.emplace(ldlt, options.on_kkt_matrix, options.analysis_cache);
  // Ipopt's own banner below names the MA57 interface it calls through.
  if (options.solver_log) {
    std::printf(
        "stride: Ipopt's \"linear solver ma57\" below is stride's own sparse LDLT "
        "(linear_solver = stride), called through Ipopt's MA57 interface; no HSL "
        "code runs\n");
    std::fflush(stdout);
  }
}

class IpoptSolver final : public Solver {
 public:
  std::vector<BackendOption> options() const override {
    return describe_options(stride_side_table());
  }
  OptionMap default_options() const override { return stride_ipopt_defaults(); }
  std::vector<OptionProblem> check_options(const OptionMap& options) const override {
    // An application without a console: Ipopt's complaints about a name go to the problem list.
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
    StrideSide side;
    std::vector<OptionProblem> problems;
    for (const auto& [key, value] : options) {
      if (!set_option(*app->Options(), key, value, side)) {
        problems.push_back({"solver.ipopt." + key, option_text(value), allowed_values(key, *app)});
      }
    }
    return problems;
  }
  std::string name() const override { return "ipopt"; }

  SolverCapabilities capabilities() const override {
    return {.multiplier_warm_start = true,
            .barrier = true,
            .iteration_limits = true,
            .deadline = true,
            .tolerance = true};
  }

  bool concurrent_solves(const SolveOptions& options) const override {
    return linear_solver_of(options) != "mumps";
  }

  SolveResult solve(problem::Nlp& nlp, const SolveOptions& options) override {
    SolveStart start = start_solve(nlp, options, name());
    SolveResult result = std::move(start.result);
    if (!start.refusal.empty()) return refuse_option(std::move(result), start.refusal);
    // Declared before the application, so released after it is gone (with MUMPS in it).
    std::unique_lock<std::mutex> mumps_lock(mumps_mutex(), std::defer_lock);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    StrideSide side;
    if (std::string e = set_solve_options(*app, options, side); !e.empty()) {
      return refuse_option(std::move(result), std::move(e));
    }
    // No file here: Ipopt would otherwise read ./ipopt.opt silently. Initialize after the
    // options are set: it configures the console log from them.
    const Ipopt::ApplicationReturnStatus init = app->Initialize(std::string());
    if (init != Ipopt::Solve_Succeeded) {
      return refuse_option(std::move(result),
                           "Ipopt could not initialise: " + ipopt_status_text(init));
    }

    if (side.linear_solver == "mumps") mumps_lock.lock();
    std::optional<ipopt_linear_solver::Session> session;
    open_stride_session(side, options, session);
    Ipopt::SmartPtr<NlpAdapter> adapter = new NlpAdapter(nlp, options, result, start.wall0);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(GetRawPtr(adapter));
    report_linear_solver(session, side.linear_solver, *app, result);
    set_status(status, *adapter, options, result);
    const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
    result.iterations = IsValid(stats) ? stats->IterationCount() : adapter->last_iteration();
    if (result.x.empty()) {  // Ipopt stopped before finalize_solution
      const auto x0 = nlp.initial_point();
      result.x.assign(x0.begin(), x0.end());
    }
    // Objective and violations at the returned point, recomputed: Ipopt relaxes bounds
    // internally.
    finish_result(nlp, result);
    label_by_violation(result);
    result.timings.wall_s = std::chrono::duration<double>(Clock::now() - start.wall0).count();
    result.timings.cpu_s = thread_cpu_seconds() - start.cpu0;
    return result;
  }
};

}  // namespace

std::unique_ptr<Solver> make_ipopt_solver() { return std::make_unique<IpoptSolver>(); }

}  // namespace stride::backends
