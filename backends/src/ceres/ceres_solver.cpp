// The Ceres adapter: the Nlp as a bound-constrained least-squares problem on an augmented
// Lagrangian, solved by Levenberg-Marquardt (or dogleg, or L-BFGS), with an outer loop on the
// multipliers and the penalty. The only file of stride that includes Ceres's headers.
//
//   minimise 1/2 |r_f(x)|^2 + sum_i rho/2 (c_i(x) + lambda_i / rho)^2,   x_lower <= x <= x_upper
//
// r_f: the problem's own least-squares objective (Nlp::least_squares), else one residual
// sqrt(2 (f + objective_offset)), both times sqrt(s_f). c_i: each equality s_j (g_j - b_j), and
// each finite side of an inequality as max(0, .) (the squared hinge is C^1). s_f and s_j are
// Ipopt's gradient-based scaling at the start (gradient_scaling.hpp): the penalty weighs rows
// alike, so a row of large gradients would otherwise set every step.
//
// Each finite bound of a free variable is a hinge piece too (bound_handling = lagrangian): Ceres
// projects a trust-region step onto the box, and where the step pushes a variable into its
// bound the decrease it predicted never comes, so the radius shrinks to nothing and the solve
// stalls (docs/experiments.md). Its points may then violate a bound by up to constraint_tol.
//
// The outer loop follows LANCELOT's schedule (al_schedule.hpp: multipliers updated only when the
// violation meets the current feasibility target eta_k, else rho raised; each subproblem solved
// to the projected-gradient tolerance omega_k, which is Ceres's own gradient test under bounds);
// schedule = classic keeps stride's earlier rule (multipliers updated after every subproblem,
// rho *= rho_factor when the violation fell by less than 4x), for comparison.
//
// Every variable is its own parameter block and every residual its own residual block over the
// variables its Jacobian row touches, so Ceres sees the NLP's sparsity; all residuals and
// Jacobians come from one batch evaluation per point (an EvaluationCallback), the cost functions
// only hand out their entries.

#include <ceres/ceres.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <vector>

#include "../al_schedule.hpp"
#include "../backend_support.hpp"
#include "../gradient_scaling.hpp"

namespace stride::backends {
namespace {

using Clock = std::chrono::steady_clock;

/// One constraint side: value scale sign (g_j - b), equality or hinge.
struct Piece {
  std::size_t row;  // the constraint row, or the variable when on_variable
  double sign, bound;
  bool equality;
  double scale = 1;
  bool on_variable = false;  // a bound of variable `row` (bound_handling = lagrangian)
};

/// Everything evaluated at the current point, shared by the cost functions.
struct Shared final : ceres::EvaluationCallback {
  problem::Nlp* nlp = nullptr;
  problem::LeastSquaresObjective* ls = nullptr;
  double objective_offset = 0;
  double objective_scale = 1;  // s_f
  std::vector<double> x;       // the parameter blocks live here
  std::vector<Piece> pieces;
  std::vector<double> lambda;  // per piece
  double rho = 10;
  std::vector<double> r, rjac, g, gjac, grad;
  double f_value = 0;
  bool ok = true, have_jacobians = false;
  std::string failure;
  std::int64_t failures = 0;
  Timings timings;  // only the evaluation parts: objective residuals under f, their Jacobian
                    // under grad

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_point) override {
    if (!new_point && (have_jacobians || !evaluate_jacobians)) return;
    ok = true;
    auto check = [&](EvalTiming& t, const char* what, auto&& eval) {
      const auto t0 = Clock::now();
      const ad::EvalStatus st = eval();
      t.wall_s += std::chrono::duration<double>(Clock::now() - t0).count();
      ++t.calls;
      if (st.ok || !ok) return;
      ok = false;
      ++failures;
      failure = std::string(what) + ": " + nlp->describe(st);
    };
    if (ls) {
      check(timings.f, "objective residuals", [&] { return ls->residuals(x, r); });
      if (evaluate_jacobians) {
        check(timings.grad, "objective residual Jacobian",
              [&] { return ls->residual_jacobian(x, rjac); });
      }
    } else {
      check(timings.f, "objective", [&] { return nlp->objective(x, f_value); });
      if (evaluate_jacobians)
        check(timings.grad, "gradient", [&] { return nlp->gradient(x, grad); });
      if (ok && !(f_value + objective_offset > 0)) {
        ok = false;
        ++failures;
        failure = "objective + objective_offset <= 0: no square root (raise objective_offset)";
      }
    }
    check(timings.g, "constraints", [&] { return nlp->constraints(x, g); });
    if (evaluate_jacobians)
      check(timings.jac, "constraint Jacobian", [&] { return nlp->jacobian(x, gjac); });
    have_jacobians = evaluate_jacobians;
  }

  /// What piece q bounds: g at its row, or the variable.
  double value(const Piece& q) const { return q.on_variable ? x[q.row] : g[q.row]; }

  /// Augmented-Lagrangian residual of piece p and its scale on the Jacobian row (0: inactive).
  std::pair<double, double> piece_value(std::size_t p) const {
    const Piece& q = pieces[p];
    const double s = std::sqrt(rho);
    const double t = q.scale * q.sign * (value(q) - q.bound) + lambda[p] / rho;
    if (q.equality || t > 0) return {s * t, s * q.scale * q.sign};
    return {0.0, 0.0};
  }
};

/// A residual of the objective's least-squares form: row `row` of r_f.
class ObjectiveResidual final : public ceres::CostFunction {
 public:
  ObjectiveResidual(const Shared& s, std::size_t row, std::size_t blocks) : s_(s), row_(row) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(blocks, 1);
  }
  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override {
    if (!s_.ok) return false;
    const ad::SparsityPattern& p = s_.ls->residual_jacobian_pattern();
    const double scale = std::sqrt(s_.objective_scale);
    residuals[0] = scale * s_.r[row_];
    if (jacobians) {
      for (auto k = p.row_begin[row_], j = 0u; k < p.row_begin[row_ + 1]; ++k, ++j) {
        if (jacobians[j]) jacobians[j][0] = scale * s_.rjac[k];
      }
    }
    return true;
  }

 private:
  const Shared& s_;
  std::size_t row_;
};

/// sqrt(2 (f + offset)) over every variable: for problems without a least-squares form.
class ObjectiveRoot final : public ceres::CostFunction {
 public:
  ObjectiveRoot(const Shared& s, std::size_t n) : s_(s) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(n, 1);
  }
  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override {
    if (!s_.ok) return false;
    const double root = std::sqrt(2 * s_.objective_scale * (s_.f_value + s_.objective_offset));
    residuals[0] = root;
    if (jacobians) {
      for (std::size_t j = 0; j < s_.grad.size(); ++j) {
        if (jacobians[j]) jacobians[j][0] = s_.objective_scale * s_.grad[j] / root;
      }
    }
    return true;
  }

 private:
  const Shared& s_;
};

class ConstraintResidual final : public ceres::CostFunction {
 public:
  ConstraintResidual(const Shared& s, std::size_t piece, std::size_t blocks)
      : s_(s), piece_(piece) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(blocks, 1);
  }
  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override {
    if (!s_.ok) return false;
    const auto [value, scale] = s_.piece_value(piece_);
    residuals[0] = value;
    if (jacobians) {
      const ad::SparsityPattern& p = s_.nlp->jacobian_pattern();
      const std::size_t row = s_.pieces[piece_].row;
      for (auto k = p.row_begin[row], j = 0u; k < p.row_begin[row + 1]; ++k, ++j) {
        if (jacobians[j]) jacobians[j][0] = scale * s_.gjac[k];
      }
    }
    return true;
  }

 private:
  const Shared& s_;
  std::size_t piece_;
};

/// A variable's bound as an augmented-Lagrangian hinge, over that variable alone.
class BoundResidual final : public ceres::SizedCostFunction<1, 1> {
 public:
  BoundResidual(const Shared& s, std::size_t piece) : s_(s), piece_(piece) {}
  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override {
    if (!s_.ok) return false;
    const auto [value, scale] = s_.piece_value(piece_);
    residuals[0] = value;
    if (jacobians && jacobians[0]) jacobians[0][0] = scale;
    return true;
  }

 private:
  const Shared& s_;
  std::size_t piece_;
};

class Progress final : public ceres::IterationCallback {
 public:
  Progress(const SolveOptions& o, int& count) : o_(o), count_(count) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    ++count_;
    if (o_.on_iteration && !o_.solver_log) {
      IterationInfo info;
      info.iteration = count_;
      info.objective = s.cost;
      info.dual_infeasibility = s.gradient_max_norm;
      info.step_primal = s.step_norm;
      o_.on_iteration(info);
    }
    if (o_.stop && o_.stop->load()) return ceres::SOLVER_ABORT;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const SolveOptions& o_;
  int& count_;
};

/// The options this backend reads (solver.ceres.*), with their defaults.
struct AlOptions {
  double tol = 1e-8;
  double optimality_tol = 1e-6;  // omega*: the last subproblem's projected gradient (scaled)
  std::string schedule = "lancelot";
  std::int64_t max_outer = 50;
  double rho_init = 10, rho_factor = 100, rho_max = 1e12;
  std::int64_t max_inner = 1000;
  double max_time = 0;
  double offset = 0;
  double scaling_max_gradient = 100;  // Ipopt's nlp_scaling_max_gradient; 0: none
  std::string minimizer = "trust_region";
  std::string trust_region = "levenberg_marquardt";
  std::string bound_handling = "lagrangian";
  std::string linear = "sparse_normal_cholesky";
  std::int64_t threads = 1;
};

/// The largest integer option: Ceres counts in an int.
constexpr double kLargestCount = std::numeric_limits<int>::max();

/// solver.ceres.*: each option once, with its range and meaning (docs/config.md lists them).
const std::vector<problem::Key<AlOptions>>& ceres_table() {
  using O = AlOptions;
  using problem::key;
  using problem::ValueKind;
  const auto count = [](std::string name, std::string meaning, auto field) {
    return key<O>({.name = std::move(name),
                   .kind = ValueKind::kInteger,
                   .meaning = std::move(meaning),
                   .range = problem::closed(1, kLargestCount)},
                  field);
  };
  static const std::vector<problem::Key<O>> table{
      key<O>(
          {.name = "constraint_tol",
           .meaning = "max |violation| of each constraint and bound, in the problem's units",
           .range = problem::above(0)},
          [](auto& o) -> auto& { return o.tol; }),
      key<O>(
          {.name = "optimality_tol",
           .meaning = "the last subproblem's projected gradient (scaled)",
           .range = problem::above(0)},
          [](auto& o) -> auto& { return o.optimality_tol; }),
      key<O>(
          {.name = "schedule",
           .kind = ValueKind::kWord,
           .meaning = "the outer loop: LANCELOT's (multipliers updated when the violation "
                      "meets eta_k, else rho raised) or stride's earlier rule",
           .words = {"lancelot", "classic"}},
          [](auto& o) -> auto& { return o.schedule; }),
      key<O>(
          {.name = "rho_init", .meaning = "the first penalty", .range = problem::above(0)},
          [](auto& o) -> auto& { return o.rho_init; }),
      key<O>(
          {.name = "rho_factor",
           .meaning = "the penalty's growth when raised",
           .range = problem::above(1),
           .default_note = "100 (schedule classic: 10)"},
          [](auto& o) -> auto& { return o.rho_factor; }),
      key<O>(
          {.name = "rho_max",
           .meaning = "the largest penalty (at least rho_init)",
           .range = problem::above(0)},
          [](auto& o) -> auto& { return o.rho_max; }),
      count(
          "max_outer", "outer iterations", [](auto& o) -> auto& { return o.max_outer; }),
      count(
          "max_inner_iterations", "Ceres iterations per subproblem",
          [](auto& o) -> auto& { return o.max_inner; }),
      key<O>(
          {.name = "scaling_max_gradient",
           .meaning = "rows scaled down to this gradient, as Ipopt's "
                      "nlp_scaling_max_gradient (0: none)",
           .range = problem::at_least(0)},
          [](auto& o) -> auto& { return o.scaling_max_gradient; }),
      key<O>(
          {.name = "bound_handling",
           .kind = ValueKind::kWord,
           .meaning = "lagrangian: each finite bound a hinge in the augmented Lagrangian; "
                      "ceres: Ceres's own projection (stalls where a step pushes a variable "
                      "into its bound)",
           .words = {"lagrangian", "ceres"}},
          [](auto& o) -> auto& { return o.bound_handling; }),
      key<O>(
          {.name = "minimizer",
           .kind = ValueKind::kWord,
           .meaning = "each subproblem's minimiser: trust_region (Gauss-Newton steps on the "
                      "residuals) or line_search (L-BFGS with a Wolfe line search on their "
                      "squared sum; needs bound_handling = lagrangian)",
           .words = {"trust_region", "line_search"}},
          [](auto& o) -> auto& { return o.minimizer; }),
      key<O>(
          {.name = "trust_region",
           .kind = ValueKind::kWord,
           .meaning = "Ceres's trust-region strategy",
           .words = {"levenberg_marquardt", "dogleg"}},
          [](auto& o) -> auto& { return o.trust_region; }),
      key<O>(
          {.name = "linear_solver",
           .kind = ValueKind::kWord,
           .meaning = "Ceres's linear solver",
           .words = {"sparse_normal_cholesky", "dense_qr"}},
          [](auto& o) -> auto& { return o.linear; }),
      key<O>(
          {.name = "objective_offset",
           .meaning = "added to f before its square root, where the NLP has no least-squares "
                      "form",
           .range = problem::finite()},
          [](auto& o) -> auto& { return o.offset; }),
      key<O>(
          {.name = "max_time",
           .meaning = "time limit (0: none)",
           .range = problem::at_least(0, "s")},
          [](auto& o) -> auto& { return o.max_time; }),
      count(
          "threads", "Ceres's threads", [](auto& o) -> auto& { return o.threads; }),
  };
  return table;
}

std::vector<OptionProblem> read_options(const OptionMap& options, AlOptions& o) {
  std::vector<OptionProblem> problems = read_option_table("ceres", ceres_table(), options, o);
  // The classic rule raised rho tenfold; LANCELOT's tau is 100.
  if (o.schedule == "classic" && !options.count("rho_factor")) o.rho_factor = 10;
  if (!(o.rho_max >= o.rho_init)) {
    const auto it = options.find("rho_max");
    problems.push_back(
        {"solver.ceres.rho_max",
         it == options.end() ? problem::number_text(o.rho_max) : option_text(it->second),
         "a number >= rho_init = " + problem::number_text(o.rho_init)});
  }
  // Ceres's line-search minimiser takes no bounds on the parameters.
  if (o.minimizer == "line_search" && o.bound_handling != "lagrangian") {
    problems.push_back({"solver.ceres.minimizer", "line_search",
                        "trust_region where solver.ceres.bound_handling = " + o.bound_handling +
                            " (a line search takes no bounds: use bound_handling = lagrangian)"});
  }
  return problems;
}

/// The options, or the message naming every bad one.
std::string read_options(const SolveOptions& options, AlOptions& o) {
  OptionMap merged = options.defaults;  // then the user's, which win
  for (const auto& [key, value] : options.options) merged[key] = value;
  std::vector<OptionProblem> problems = read_options(merged, o);
  for (auto& p : option_file_problem("ceres", options.option_file)) problems.push_back(p);
  o.max_time = capped_time_limit(o.max_time, options.time_limit_s);
  return option_problems_text(problems);
}

/// The start (the warm start's x clamped into the bounds), the scaling there, each constraint
/// side as a piece, their multipliers (the warm start's, in the scaled problem's units), and the
/// evaluation buffers.
void prepare(problem::Nlp& nlp, const WarmStart* w, double scaling_max_gradient,
             bool bounds_in_lagrangian, Shared& s) {
  const std::size_t n = nlp.num_variables(), m = nlp.num_constraints();
  const auto x0 = w && !w->x.empty() ? std::span<const double>(w->x) : nlp.initial_point();
  s.x.assign(x0.begin(), x0.end());
  const auto lo = nlp.variable_lower(), up = nlp.variable_upper();
  for (std::size_t i = 0; i < n; ++i) s.x[i] = std::clamp(s.x[i], lo[i], up[i]);
  const GradientScaling scaling = gradient_scaling(nlp, s.x, scaling_max_gradient);
  s.objective_scale = scaling.objective;
  for (std::size_t j = 0; j < m; ++j) {
    const double gl = nlp.constraint_lower()[j], gu = nlp.constraint_upper()[j];
    const double sj = scaling.constraints[j];
    if (gl == gu) {
      s.pieces.push_back({j, 1, gl, true, sj});
      continue;
    }
    if (std::isfinite(gu)) s.pieces.push_back({j, 1, gu, false, sj});
    if (std::isfinite(gl)) s.pieces.push_back({j, -1, gl, false, sj});
  }
  const std::size_t constraint_pieces = s.pieces.size();
  if (bounds_in_lagrangian) {
    for (std::size_t i = 0; i < n; ++i) {
      if (lo[i] == up[i]) continue;  // fixed: a constant block
      if (std::isfinite(up[i])) s.pieces.push_back({i, 1, up[i], false, 1, true});
      if (std::isfinite(lo[i])) s.pieces.push_back({i, -1, lo[i], false, 1, true});
    }
  }
  s.lambda.assign(s.pieces.size(), 0.0);
  if (w && !w->z_lower.empty() && !w->z_upper.empty()) {
    // Ipopt's bound multipliers: grad f + J^T lambda - z_L + z_U = 0, z >= 0, which are the
    // hinges' own (x - u <= 0 with z_U, l - x <= 0 with z_L), times s_f.
    for (std::size_t p = constraint_pieces; p < s.pieces.size(); ++p) {
      const Piece& q = s.pieces[p];
      s.lambda[p] = s.objective_scale * (q.sign > 0 ? w->z_upper[q.row] : w->z_lower[q.row]);
    }
  }
  if (w && !w->lambda.empty()) {
    // Ipopt's sign convention is ours (L = f + lambda^T g): an active upper side has
    // lambda >= 0, an active lower side lambda <= 0. In the scaled problem, s_f L reads
    // s_f f + sum (s_f lambda_j / s_j) (s_j g_j).
    for (std::size_t p = 0; p < constraint_pieces; ++p) {
      const Piece& q = s.pieces[p];
      const double l = w->lambda[q.row];
      s.lambda[p] = s.objective_scale * (q.equality ? l : std::max(0.0, q.sign * l)) / q.scale;
    }
  }
  s.g.resize(m);
  s.gjac.resize(nlp.jacobian_pattern().nnz());
  if (s.ls) {
    s.r.resize(s.ls->num_residuals());
    s.rjac.resize(s.ls->residual_jacobian_pattern().nnz());
  } else {
    s.grad.resize(n);
  }
}

/// Every variable a parameter block with its bounds, every residual a block over the variables
/// of its Jacobian row: Ceres sees the NLP's sparsity.
void build_problem(problem::Nlp& nlp, Shared& s, bool bounds_in_lagrangian,
                   ceres::Problem& problem) {
  const std::size_t n = nlp.num_variables();
  std::vector<double*> all;
  for (std::size_t i = 0; i < n; ++i) {
    problem.AddParameterBlock(&s.x[i], 1);
    all.push_back(&s.x[i]);
  }
  auto blocks_of = [&](const ad::SparsityPattern& p, std::size_t row) {
    std::vector<double*> b;
    for (auto k = p.row_begin[row]; k < p.row_begin[row + 1]; ++k) b.push_back(&s.x[p.col[k]]);
    return b;
  };
  if (s.ls) {
    const ad::SparsityPattern& p = s.ls->residual_jacobian_pattern();
    for (std::size_t r = 0; r < p.rows; ++r) {
      if (p.row_begin[r] == p.row_begin[r + 1]) continue;  // a constant: no say in the minimum
      const auto b = blocks_of(p, r);
      problem.AddResidualBlock(new ObjectiveResidual(s, r, b.size()), nullptr, b);
    }
  } else {
    problem.AddResidualBlock(new ObjectiveRoot(s, n), nullptr, all);
  }
  for (std::size_t q = 0; q < s.pieces.size(); ++q) {
    if (s.pieces[q].on_variable) {
      problem.AddResidualBlock(new BoundResidual(s, q), nullptr, &s.x[s.pieces[q].row]);
      continue;
    }
    if (nlp.jacobian_pattern().row_begin[s.pieces[q].row] ==
        nlp.jacobian_pattern().row_begin[s.pieces[q].row + 1]) {
      continue;
    }
    const auto b = blocks_of(nlp.jacobian_pattern(), s.pieces[q].row);
    problem.AddResidualBlock(new ConstraintResidual(s, q, b.size()), nullptr, b);
  }
  const auto lo = nlp.variable_lower(), up = nlp.variable_upper();
  for (std::size_t i = 0; i < n; ++i) {
    if (!problem.HasParameterBlock(&s.x[i])) continue;
    if (lo[i] == up[i]) {
      problem.SetParameterBlockConstant(&s.x[i]);
      continue;
    }
    if (bounds_in_lagrangian) continue;
    if (std::isfinite(lo[i])) problem.SetParameterLowerBound(&s.x[i], 0, lo[i]);
    if (std::isfinite(up[i])) problem.SetParameterUpperBound(&s.x[i], 0, up[i]);
  }
}

/// The inner solver: Levenberg-Marquardt, dogleg or L-BFGS, with tolerances tight enough that the
/// outer loop decides when to stop (it sets the gradient tolerance, omega_k, per subproblem).
ceres::Solver::Options inner_solver_options(const AlOptions& o, bool log) {
  ceres::Solver::Options so;
  if (o.minimizer == "line_search") {
    so.minimizer_type = ceres::LINE_SEARCH;
    so.line_search_direction_type = ceres::LBFGS;
    so.line_search_type = ceres::WOLFE;
  } else {
    so.minimizer_type = ceres::TRUST_REGION;
  }
  so.trust_region_strategy_type =
      o.trust_region == "dogleg" ? ceres::DOGLEG : ceres::LEVENBERG_MARQUARDT;
  if (o.linear == "dense_qr") {
    so.linear_solver_type = ceres::DENSE_QR;
  } else {
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.sparse_linear_algebra_library_type =
        ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ? ceres::SUITE_SPARSE
                                                                              : ceres::EIGEN_SPARSE;
  }
  so.max_num_iterations = static_cast<int>(o.max_inner);
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.num_threads = static_cast<int>(o.threads);
  so.logging_type = log ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  so.minimizer_progress_to_stdout = log;
  return so;
}

/// How the outer loop ended.
struct OuterLoop {
  int outer = 0;
  int multiplier_updates = 0, penalty_raises = 0;
  std::string last_message;              // the last inner solve's
  double projected_gradient = INFINITY;  // at the end of the last inner solve (scaled units)
  bool done = false, stopped = false, timed_out = false, stalled = false;
};

/// lambda += rho c over every piece (hinges kept >= 0), in the scaled problem's units.
void update_multipliers(Shared& s) {
  for (std::size_t q = 0; q < s.pieces.size(); ++q) {
    const Piece& p = s.pieces[q];
    const double c = p.scale * p.sign * (s.value(p) - p.bound);
    s.lambda[q] = p.equality ? s.lambda[q] + s.rho * c : std::max(0.0, s.lambda[q] + s.rho * c);
  }
}

/// What the schedule decides after a subproblem. `classic`: stride's earlier rule, multipliers
/// after every subproblem and rho raised when the violation fell by less than 4x.
class OuterSchedule {
 public:
  explicit OuterSchedule(const AlOptions& o)
      : o_(o),
        lancelot_({.rho_init = o.rho_init,
                   .rho_factor = o.rho_factor,
                   .rho_max = o.rho_max,
                   .eta_target = o.tol,
                   .omega_target = o.optimality_tol}) {}

  double rho() const { return o_.schedule == "classic" ? rho_ : lancelot_.rho(); }
  /// The gradient tolerance of the next subproblem.
  double omega() const { return o_.schedule == "classic" ? 1e-14 : lancelot_.omega(); }

  AlSchedule::Step next(double violation, double projected_gradient, bool stagnated) {
    if (o_.schedule != "classic") return lancelot_.next(violation, projected_gradient, stagnated);
    if (violation <= o_.tol) return AlSchedule::Step::kConverged;
    const bool slow = violation > 0.25 * previous_;
    previous_ = violation;
    if (!slow) return AlSchedule::Step::kUpdateMultipliers;
    if (rho_ * o_.rho_factor > o_.rho_max) return AlSchedule::Step::kPenaltyAtLimit;
    rho_ *= o_.rho_factor;
    return AlSchedule::Step::kRaisePenalty;  // the classic rule updates the multipliers too
  }

 private:
  const AlOptions& o_;
  AlSchedule lancelot_;
  double rho_ = o_.rho_init, previous_ = INFINITY;
};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Subproblems until the schedule says converged, or the outer limit, the time limit, a stop, or
/// rho at its limit.
OuterLoop run_outer_loop(problem::Nlp& nlp, const AlOptions& o, Shared& s,
                         ceres::Solver::Options& so, ceres::Problem& problem,
                         Clock::time_point wall0) {
  OuterLoop l;
  OuterSchedule schedule(o);
  s.rho = schedule.rho();
  for (; l.outer < o.max_outer && !l.done; ++l.outer) {
    if (o.max_time > 0) {
      const double left = o.max_time - seconds_since(wall0);
      if (left <= 0) {
        l.timed_out = true;
        break;
      }
      so.max_solver_time_in_seconds = left;
    }
    if (!s.ls) {
      // sqrt(2 (f + offset)) needs f + offset > 0; the offset does not move the minimum but a
      // large one flattens the Gauss-Newton model, so add one only when f + offset < 1, then
      // with a margin of 1 + 2|f| (a step below it fails and is retried shorter).
      s.PrepareForEvaluation(false, true);
      if (std::isfinite(s.f_value) && s.f_value + s.objective_offset < 1) {
        s.objective_offset = std::max(o.offset, 1 + 2 * std::abs(s.f_value) - s.f_value);
      }
    }
    so.gradient_tolerance = schedule.omega();
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    l.last_message = summary.message;
    if (!summary.iterations.empty())
      l.projected_gradient = summary.iterations.back().gradient_max_norm;
    if (summary.termination_type == ceres::USER_FAILURE) {
      l.stopped = true;
      ++l.outer;
      break;
    }
    s.PrepareForEvaluation(false, true);
    if (!s.ok) break;
    // With the bounds in the Lagrangian, they are constraints like the others.
    const double violation =
        std::max(bound_violation(s.g, nlp.constraint_lower(), nlp.constraint_upper()),
                 bound_violation(s.x, nlp.variable_lower(), nlp.variable_upper()));
    // Ceres's CONVERGENCE is any of its tests: below the gradient tolerance asked for, or no
    // more progress by its function or step tolerance (stagnation).
    const bool stagnated = summary.termination_type == ceres::CONVERGENCE &&
                           !(l.projected_gradient <= so.gradient_tolerance);
    const AlSchedule::Step step = schedule.next(violation, l.projected_gradient, stagnated);
    if (step == AlSchedule::Step::kConverged) {
      l.done = true;
      ++l.outer;
      break;
    }
    if (step == AlSchedule::Step::kPenaltyAtLimit) {
      l.stalled = true;
      ++l.outer;
      break;
    }
    if (step == AlSchedule::Step::kUpdateMultipliers || o.schedule == "classic") {
      update_multipliers(s);
      ++l.multiplier_updates;
    }
    if (step == AlSchedule::Step::kRaisePenalty) ++l.penalty_raises;
    s.rho = schedule.rho();
    if (summary.termination_type == ceres::NO_CONVERGENCE && o.max_time > 0 &&
        seconds_since(wall0) >= o.max_time) {
      l.timed_out = true;
      ++l.outer;
      break;
    }
  }
  return l;
}

/// The status and message of a finished loop.
void report(const OuterLoop& l, const Shared& s, const AlOptions& o, SolveResult& result) {
  std::ostringstream msg;
  msg << "augmented Lagrangian (" << o.schedule << "): " << l.outer << " outer iterations ("
      << l.multiplier_updates << " multiplier updates, " << l.penalty_raises
      << " penalty raises), rho = " << s.rho << ", max violation " << result.constraint_violation
      << ", projected gradient " << l.projected_gradient
      << "; last inner solve: " << l.last_message;
  result.message = msg.str();
  if (!s.ok) {
    result.status = SolveStatus::kEvaluationError;
    result.last_failure = s.failure;
    result.message += "; " + s.failure;
  } else if (l.done) {
    result.status = SolveStatus::kConverged;
  } else if (l.stopped) {
    result.status = SolveStatus::kInterrupted;
  } else if (l.timed_out) {
    result.status = SolveStatus::kTimeLimit;
  } else if (l.stalled) {
    result.status = SolveStatus::kStalled;
    std::ostringstream os;
    os << " (the violation stayed above the feasibility target with rho at its limit " << o.rho_max
       << ": stalled, which shows no infeasibility)";
    result.message += os.str();
  } else {
    result.status = SolveStatus::kMaxIterations;
    result.message += " (max_outer reached)";
  }
  // Ceres retries a step whose evaluation failed, and its message says only that one failed:
  // where (the row or variable and the value) is ours to tell, even when the solve went on.
  if (s.ok && s.failures > 0) {
    result.last_failure = s.failure;
    result.message +=
        "; " + std::to_string(s.failures) + " failed evaluation(s), the last: " + s.failure;
  }
}

class CeresSolver final : public Solver {
 public:
  std::vector<BackendOption> options() const override { return describe_options(ceres_table()); }
  std::vector<OptionProblem> check_options(const OptionMap& options) const override {
    AlOptions o;
    return read_options(options, o);
  }
  // The augmented Lagrangian starts from WarmStart::lambda; it has no barrier, and its
  // iterations are inner Levenberg-Marquardt steps, not the ones a strategy's guard counts.
  SolverCapabilities capabilities() const override { return {.multiplier_warm_start = true}; }
  std::string name() const override { return "ceres"; }

  SolveResult solve(problem::Nlp& nlp, const SolveOptions& options) override {
    SolveStart start = start_solve(nlp, options, name());
    SolveResult result = std::move(start.result);
    const auto wall0 = start.wall0;
    const double cpu0 = start.cpu0;
    if (!start.refusal.empty()) return refuse_option(std::move(result), start.refusal);
    AlOptions o;
    if (std::string e = read_options(options, o); !e.empty()) {
      return refuse_option(std::move(result), std::move(e));
    }

    Shared s;
    s.nlp = &nlp;
    s.ls = nlp.least_squares();
    s.objective_offset = o.offset;
    s.rho = o.rho_init;
    const bool bounds_in_lagrangian = o.bound_handling == "lagrangian";
    prepare(nlp, options.warm_start, o.scaling_max_gradient, bounds_in_lagrangian, s);
    ceres::Problem::Options po;
    po.evaluation_callback = &s;
    ceres::Problem problem(po);
    build_problem(nlp, s, bounds_in_lagrangian, problem);
    ceres::Solver::Options so = inner_solver_options(o, options.solver_log);
    int inner_count = 0;
    Progress progress(options, inner_count);
    so.callbacks.push_back(&progress);

    const OuterLoop l = run_outer_loop(nlp, o, s, so, problem, wall0);

    result.x = s.x;
    // Back to the problem's units: lambda_j = s_j mu_j / s_f.
    result.lambda.assign(nlp.num_constraints(), 0.0);
    if (bounds_in_lagrangian) {
      result.z_lower.assign(nlp.num_variables(), 0.0);
      result.z_upper.assign(nlp.num_variables(), 0.0);
    }
    for (std::size_t q = 0; q < s.pieces.size(); ++q) {
      const Piece& p = s.pieces[q];
      const double mu = s.lambda[q] / s.objective_scale;
      if (!p.on_variable) {
        result.lambda[p.row] += p.sign * p.scale * mu;
      } else {
        (p.sign > 0 ? result.z_upper : result.z_lower)[p.row] = mu;
      }
    }
    result.iterations = inner_count;
    result.outer_iterations = l.outer;
    finish_result(nlp, result);
    report(l, s, o, result);
    label_by_violation(result);
    result.failed_evaluations = s.failures;
    record_timings(result, wall0, cpu0, s.timings);
    return result;
  }
};

}  // namespace

std::unique_ptr<Solver> make_ceres_solver() { return std::make_unique<CeresSolver>(); }

}  // namespace stride::backends
