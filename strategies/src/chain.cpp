// The chain mechanism of continuation.hpp: each stage recorded (or its grid's recording
// reconfigured), started from the last converged stage moved onto its grid (or from a secant
// prediction), solved, and the chain's state moved on.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "stride/problem/transcription.hpp"
#include "stride/strategies/continuation.hpp"
#include "stride/strategies/grid_transfer.hpp"

namespace stride::strategies {
namespace {

// The coordinate the secant predictor extrapolates in.
double relaxation_coordinate(const problem::ProblemConfig& c) {
  return std::log(c.contact.kappa) - std::log(c.contact.vhat);
}

// Whether two stages differ at most in the contact relaxation (kappa, vhat).
bool same_but_relaxation(problem::ProblemConfig a, problem::ProblemConfig b) {
  a.contact.kappa = b.contact.kappa;
  a.contact.vhat = b.contact.vhat;
  return a == b;
}

// Whether a solve that started from a prediction is worth repeating from the plain start: it
// ran out of its leash or lost its way — not a user's stop, a time limit or a rejected option,
// which the plain start would only meet again.
bool worth_a_plain_retry(backends::SolveStatus s) {
  using backends::SolveStatus;
  return s == SolveStatus::kMaxIterations || s == SolveStatus::kFailed ||
         s == SolveStatus::kInfeasible || s == SolveStatus::kStalled ||
         s == SolveStatus::kEvaluationError || s == SolveStatus::kInaccurate;
}

// The secant prediction for stage `st` (Stage::predict) from the two converged stages before
// it, or nothing when the three differ in more than the relaxation or not in it.
std::optional<std::vector<double>> predict_start(const StageResult& older, const StageResult& newer,
                                                 const Stage& st, const problem::Nlp& nlp) {
  const std::size_t n = nlp.num_variables();
  if (older.result.x.size() != n || newer.result.x.size() != n ||
      !same_but_relaxation(older.config, st.config) ||
      !same_but_relaxation(newer.config, st.config))
    return std::nullopt;
  const double a = relaxation_coordinate(older.config), b = relaxation_coordinate(newer.config),
               c = relaxation_coordinate(st.config);
  if (!(std::abs(b - a) > 1e-12) || !(std::abs(c - b) > 1e-12)) return std::nullopt;
  const double theta = (c - b) / (b - a);
  const auto lo = nlp.variable_lower(), hi = nlp.variable_upper();
  std::vector<double> x(n);
  for (std::size_t v = 0; v < n; ++v) {
    const double now = newer.result.x[v];
    x[v] = std::clamp(now + theta * (now - older.result.x[v]), lo[v], hi[v]);
  }
  // The extrapolated forces break the stiff contact laws the way interpolated ones do.
  project_contact_forces(st.config, x);
  return x;
}

/// `v` moved from one grid onto another by `move`, or nothing when there is none of the right
/// size (a backend without bound multipliers, e.g. Ceres, returns none).
template <class Move>
std::vector<double> moved_if_present(const std::vector<double>& v, std::size_t expected,
                                     Move&& move) {
  if (v.empty() || v.size() != expected) return {};
  return move(v);
}

void check_start(const StartPoint& s, const problem::Layout& stage) {
  const problem::Layout& l = s.layout;
  if (l.dof() != stage.dof() || l.actuated() != stage.actuated() ||
      l.contacts() != stage.contacts()) {
    throw std::invalid_argument("run_continuation: first_start is a trajectory of another model");
  }
  if (s.x.size() != l.num_variables()) {
    throw std::invalid_argument("run_continuation: first_start.x holds " +
                                std::to_string(s.x.size()) + " values, its layout " +
                                std::to_string(l.num_variables()));
  }
}

/// Where a chain stands between stages.
struct ChainState {
  /// The result the chain's first stage starts from (continue_from), or none.
  const StageResult* seed = nullptr;
  /// The stage the next one starts from: the last one that converged; and the converged one
  /// before it, the other end of the secant (Stage::predict). Indices into the chain's stages.
  std::optional<std::size_t> source, previous_source;
  /// The grid of the source (or the seed).
  std::optional<problem::Layout> source_layout;
  bool predicting = true;  // until a prediction fails

  const StageResult* from(const StrategyResult& out) const {
    return source ? &out.stages[*source] : seed;
  }
};

/// Stage `st`'s start from `from`'s solution (on `from_layout`) moved onto `layout`'s grid: x,
/// and the multipliers for a backend that starts from them; `regrid` says whether the grid (or
/// the horizon) changed.
backends::WarmStart transfer(const StageResult& from, const problem::Layout& from_layout,
                             const Stage& st, const problem::Layout& layout, WarmStartMode mode,
                             const backends::Solver& solver, bool& regrid) {
  const backends::SolveResult& last = from.result;
  const problem::ProblemConfig& last_config = from.config;
  regrid = from_layout.intervals() != layout.intervals() || last_config.T != st.config.T;
  backends::WarmStart start;
  start.x = interpolate(from_layout, last.x, layout);
  const bool physical = regrid && st.physical_transfer;
  if (physical) project_contact_forces(st.config, start.x);
  if (mode == WarmStartMode::kPrimal || !solver.capabilities().multiplier_warm_start) return start;
  const std::size_t n = from_layout.num_variables(), m = from_layout.num_constraints();
  const auto vars = [&](const std::vector<double>& v) {
    return interpolate(from_layout, v, layout);
  };
  start.lambda = moved_if_present(last.lambda, m, [&](const std::vector<double>& v) {
    return interpolate_constraints(from_layout, v, layout);
  });
  start.z_lower = moved_if_present(last.z_lower, n, vars);
  start.z_upper = moved_if_present(last.z_upper, n, vars);
  if (physical && !start.lambda.empty()) {
    rescale_multipliers(layout, (st.config.T / st.config.N) / (last_config.T / last_config.N),
                        start.lambda);
  }
  return start;
}

/// The options of a warm-started stage: its guard, and for kIpopt a start kept close.
void apply_warm_guard(const Stage& st, WarmStartMode mode, backends::SolveOptions& options) {
  if (st.warm.iteration_limit && !options.iteration_limit) {
    options.iteration_limit = st.warm.iteration_limit;
  }
  options.adaptive_barrier = options.adaptive_barrier || st.warm.adaptive_barrier;
  if (mode == WarmStartMode::kIpopt) options.warm_start_near_solution = true;
}

struct SetupTime {
  double wall_s = 0, cpu_s = 0;
};

StageResult solve_once(const Stage& st, problem::CollocationNlp& nlp, backends::Solver& solver,
                       const backends::SolveOptions& options, SetupTime setup) {
  StageResult r;
  r.label = st.label;
  r.config = st.config;
  r.setup_s = setup.wall_s;
  r.setup_cpu_s = setup.cpu_s;
  if (!options.cpu_deadline_s) {
    r.result = solver.solve(nlp, options);
    return r;
  }
  // The strategy's budget: this solve gets what is left of it.
  const double left = *options.cpu_deadline_s - backends::thread_cpu_seconds();
  if (!(left > 0)) {
    r.result.backend = solver.name();
    r.result.status = backends::SolveStatus::kTimeLimit;
    r.result.message = "not started: the strategy's time budget was spent";
    return r;
  }
  // The backend holds the smaller of this and its options' own limit.
  backends::SolveOptions limited = options;
  limited.time_limit_s = std::min(options.time_limit_s.value_or(left), left);
  r.result = solver.solve(nlp, limited);
  return r;
}

/// Stage `st` solved from `predicted` on a short leash (Stage::predict_max_iterations), and, if
/// that does not converge for a reason a plain start may not meet, again from the plain start
/// in `options` (the chain then stops predicting). Every solve is appended to `out` and, before
/// it runs, announced.
void solve_predicted(const Stage& st, problem::CollocationNlp& nlp, backends::Solver& solver,
                     const backends::SolveOptions& options, std::vector<double> predicted,
                     SetupTime setup, const std::function<void(const Stage&)>& on_stage_start,
                     ChainState& state, StrategyResult& out) {
  backends::WarmStart guess = *options.warm_start;
  guess.x = std::move(predicted);
  backends::SolveOptions leash = options;
  leash.warm_start = &guess;
  leash.iteration_cap = st.predict_max_iterations;  // the smaller of it and any other wins
  StageResult attempt = solve_once(st, nlp, solver, leash, setup);
  attempt.predicted = true;
  const bool retry = !attempt.result.converged() && worth_a_plain_retry(attempt.result.status);
  if (!attempt.result.converged()) attempt.label += "-predicted";
  out.stages.push_back(std::move(attempt));
  if (!retry) return;
  state.predicting = false;  // the path bends here; plain starts from now on
  if (on_stage_start) on_stage_start(st);
  out.stages.push_back(solve_once(st, nlp, solver, options, {}));
}

StrategyResult run_chain(const StageResult* seed, const std::vector<Stage>& stages,
                         backends::Solver& solver, WarmStartMode mode,
                         const StartPoint* first_start,
                         const std::function<void(const Stage&)>& on_stage_start,
                         problem::RecordingPool* recordings) {
  StrategyResult out;
  // One cache for the chain's solves unless the caller gave one: stages on one grid share the
  // linear solver's symbolic analysis (backends::AnalysisCache).
  const std::shared_ptr<backends::AnalysisCache> chain_cache = backends::make_analysis_cache();
  ChainState state;
  state.seed = seed;
  if (seed) state.source_layout.emplace(seed->config);
  // One recording per grid: a stage on a grid recorded before (it differs only in parameters:
  // contact, slope, weights, bounds) reconfigures that NLP instead of recording and colouring
  // it again.
  problem::RecordingPool own;
  problem::RecordingPool& pool = recordings ? *recordings : own;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const Stage& st = stages[i];
    const auto setup_wall0 = std::chrono::steady_clock::now();
    const double setup_cpu0 = backends::thread_cpu_seconds();
    problem::CollocationNlp& nlp = pool.get(st.config);
    const SetupTime setup{
        std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_wall0).count(),
        backends::thread_cpu_seconds() - setup_cpu0};
    const problem::Layout& layout = nlp.layout();
    backends::SolveOptions options = st.options;
    if (!options.analysis_cache) options.analysis_cache = chain_cache;
    backends::WarmStart start;
    std::optional<std::vector<double>> predicted;
    if (const StageResult* from = state.from(out)) {
      bool regrid = false;
      start = transfer(*from, *state.source_layout, st, layout, mode, solver, regrid);
      if (st.predict && state.predicting && !regrid && state.source && state.previous_source) {
        predicted =
            predict_start(out.stages[*state.previous_source], out.stages[*state.source], st, nlp);
      }
      apply_warm_guard(st, mode, options);
      options.warm_start = &start;
    } else if (first_start) {
      check_start(*first_start, layout);
      start.x = interpolate(first_start->layout, first_start->x, layout);
      options.warm_start = &start;
    }
    if (predicted) {
      if (on_stage_start) {
        Stage attempt = st;
        attempt.label += "-predicted";
        on_stage_start(attempt);
      }
      solve_predicted(st, nlp, solver, options, std::move(*predicted), setup, on_stage_start, state,
                      out);
    } else {
      if (on_stage_start) on_stage_start(st);
      out.stages.push_back(solve_once(st, nlp, solver, options, setup));
    }
    const backends::SolveResult& result = out.stages.back().result;
    const bool ok = result.converged();
    const bool interrupted = result.status == backends::SolveStatus::kInterrupted;
    if (ok) {
      state.previous_source = state.source;
      state.source = out.stages.size() - 1;
      state.source_layout.emplace(layout);
    }
    if (!ok && i + 1 < stages.size() && (!st.may_fail || interrupted)) {
      out.stopped_early = true;
      break;
    }
  }
  return out;
}

}  // namespace

StrategyResult run_continuation(const std::vector<Stage>& stages, backends::Solver& solver,
                                WarmStartMode mode, const StartPoint* first_start,
                                const std::function<void(const Stage&)>& on_stage_start,
                                problem::RecordingPool* recordings) {
  return run_chain(nullptr, stages, solver, mode, first_start, on_stage_start, recordings);
}

StrategyResult continue_from(const StageResult* from, const std::vector<Stage>& stages,
                             backends::Solver& solver, WarmStartMode mode,
                             const std::function<void(const Stage&)>& on_stage_start,
                             problem::RecordingPool* recordings) {
  return run_chain(from, stages, solver, mode, nullptr, on_stage_start, recordings);
}

}  // namespace stride::strategies
