#include "stride/strategies/continuation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <variant>

#include "stride/problem/transcription.hpp"
#include "stride/strategies/grid_transfer.hpp"

namespace stride::strategies {

std::string_view mode_name(WarmStartMode m) {
  switch (m) {
    case WarmStartMode::kPrimal:
      return "primal";
    case WarmStartMode::kPrimalDual:
      return "primal-dual";
    case WarmStartMode::kIpopt:
      return "ipopt";
  }
  return "primal";
}

WarmStartMode parse_mode(const std::string& name) {
  if (name == "primal") return WarmStartMode::kPrimal;
  if (name == "primal-dual") return WarmStartMode::kPrimalDual;
  if (name == "ipopt") return WarmStartMode::kIpopt;
  throw std::invalid_argument("warm start mode '" + name +
                              "': allowed: primal, primal-dual, ipopt");
}

double StrategyResult::wall_s() const {
  double t = 0;
  for (const auto& s : stages) t += s.result.timings.wall_s + s.setup_s;
  return t;
}

double StrategyResult::cpu_s() const {
  double t = 0;
  for (const auto& s : stages) t += s.result.timings.cpu_s + s.setup_cpu_s;
  return t;
}

int StrategyResult::iterations() const {
  int n = 0;
  for (const auto& s : stages) n += s.result.iterations;
  return n;
}

namespace {

/// run_auto's fallback: a same-grid tightening step that needs more iterations than this has
/// left the path (docs/experiments.md, the auto strategy).
constexpr std::int64_t kAstrayIterations = 60;

/// run_auto's smooth start (kappa/32 on the coarse grid, from the naive guess): one that needs
/// more iterations has found a branch its chain rarely follows to the target
/// (docs/experiments.md, the smooth start's guard at 140 iterations).
constexpr std::int64_t kSmoothStartIterations = 140;

/// run_auto's smooth start, watched: one whose primal infeasibility has not once been at most 1
/// by its 70th iteration has found such a branch too, and is abandoned there
/// (docs/experiments.md, the least primal infeasibility by iteration K).
constexpr backends::ProgressGuard kSmoothStartProgress{70, 1.0};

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

StrategyResult run_chain(const StageResult* seed, const std::vector<Stage>& stages,
                         backends::Solver& solver, WarmStartMode mode,
                         const StartPoint* first_start,
                         const std::function<void(const Stage&)>& on_stage_start) {
  StrategyResult out;
  // One cache for the chain's solves unless the caller gave one: stages on one grid share the
  // linear solver's symbolic analysis (backends::AnalysisCache).
  const std::shared_ptr<backends::AnalysisCache> chain_cache = backends::make_analysis_cache();
  // The stage the next one starts from: the last one that converged (or the seed); and the
  // converged one before it, the other end of the secant (Stage::predict).
  std::optional<std::size_t> source, previous_source;
  bool predicting = true;  // until a prediction fails
  std::unique_ptr<problem::Layout> source_layout;
  if (seed) source_layout = std::make_unique<problem::Layout>(seed->config);
  // One recording per grid: a stage that differs from the last only in parameters (contact,
  // slope, weights, bounds) reconfigures its NLP instead of recording and colouring it again.
  std::unique_ptr<problem::CollocationNlp> recorded;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const Stage& st = stages[i];
    const auto setup_wall0 = std::chrono::steady_clock::now();
    const double setup_cpu0 = backends::thread_cpu_seconds();
    problem::CollocationNlp& nlp = problem::reuse_recording(recorded, st.config);
    const double setup_cpu_s = backends::thread_cpu_seconds() - setup_cpu0;
    const double setup_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_wall0).count();
    const problem::Layout& layout = nlp.layout();
    backends::SolveOptions options = st.options;
    if (!options.analysis_cache) options.analysis_cache = chain_cache;
    backends::WarmStart start;
    std::optional<std::vector<double>> predicted;
    const StageResult* from = source ? &out.stages[*source] : seed;
    if (from) {
      // Move that solution onto this stage's grid.
      const backends::SolveResult& last = from->result;
      const problem::ProblemConfig& last_config = from->config;
      const bool regrid =
          source_layout->intervals() != layout.intervals() || last_config.T != st.config.T;
      start.x = interpolate(*source_layout, last.x, layout);
      const bool physical = regrid && st.physical_transfer;
      if (physical) project_contact_forces(st.config, start.x);
      // Multipliers are moved only for a backend that starts from them.
      if (mode != WarmStartMode::kPrimal && solver.capabilities().multiplier_warm_start) {
        const std::size_t n = source_layout->num_variables(), m = source_layout->num_constraints();
        const auto vars = [&](const std::vector<double>& v) {
          return interpolate(*source_layout, v, layout);
        };
        start.lambda = moved_if_present(last.lambda, m, [&](const std::vector<double>& v) {
          return interpolate_constraints(*source_layout, v, layout);
        });
        start.z_lower = moved_if_present(last.z_lower, n, vars);
        start.z_upper = moved_if_present(last.z_upper, n, vars);
        if (physical && !start.lambda.empty()) {
          rescale_multipliers(layout, (st.config.T / st.config.N) / (last_config.T / last_config.N),
                              start.lambda);
        }
      }
      if (st.predict && predicting && !regrid && source && previous_source) {
        predicted = predict_start(out.stages[*previous_source], out.stages[*source], st, nlp);
      }
      if (st.warm_iteration_limit && !options.iteration_limit)
        options.iteration_limit = st.warm_iteration_limit;
      options.adaptive_barrier = options.adaptive_barrier || st.warm_adaptive_barrier;
      if (mode == WarmStartMode::kIpopt) options.warm_start_near_solution = true;
      options.warm_start = &start;
    } else if (first_start) {
      check_start(*first_start, layout);
      start.x = interpolate(first_start->layout, first_start->x, layout);
      options.warm_start = &start;
    }
    if (on_stage_start) {
      if (predicted) {
        Stage attempt = st;
        attempt.label += "-predicted";
        on_stage_start(attempt);
      } else {
        on_stage_start(st);
      }
    }
    StageResult r;
    r.label = st.label;
    r.config = st.config;
    r.setup_s = setup_s;
    r.setup_cpu_s = setup_cpu_s;
    if (predicted) {
      // First from the prediction, on a short leash; if it does not converge within it, the
      // stage is solved again from the plain start (both solves are reported and counted).
      r.predicted = true;
      backends::WarmStart guess = start;
      guess.x = std::move(*predicted);
      backends::SolveOptions leash = options;
      leash.warm_start = &guess;
      leash.iteration_cap = st.predict_max_iterations;  // the smaller of it and any other wins
      r.result = solver.solve(nlp, leash);
      if (!r.result.converged()) r.label += "-predicted";
      if (!r.result.converged() && worth_a_plain_retry(r.result.status)) {
        predicting = false;  // the path bends here; plain starts from now on
        out.stages.push_back(r);
        if (on_stage_start) on_stage_start(st);  // every solve is announced
        r.label = st.label;
        r.predicted = false;
        r.setup_s = r.setup_cpu_s = 0;
        r.result = solver.solve(nlp, options);
      }
    } else {
      r.result = solver.solve(nlp, options);
    }
    const bool ok = r.result.converged();
    const bool interrupted = r.result.status == backends::SolveStatus::kInterrupted;
    out.stages.push_back(std::move(r));
    if (ok) {
      previous_source = source;
      source = out.stages.size() - 1;
      source_layout = std::make_unique<problem::Layout>(layout);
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
                                const std::function<void(const Stage&)>& on_stage_start) {
  return run_chain(nullptr, stages, solver, mode, first_start, on_stage_start);
}

StrategyResult continue_from(const StageResult* from, const std::vector<Stage>& stages,
                             backends::Solver& solver, WarmStartMode mode,
                             const std::function<void(const Stage&)>& on_stage_start) {
  return run_chain(from, stages, solver, mode, nullptr, on_stage_start);
}

std::vector<Stage> two_stage(const problem::ProblemConfig& target, int N1, double kappa1,
                             double vhat1, const backends::SolveOptions& options) {
  Stage first{"stage1", target, options};
  first.config.N = N1;
  first.config.contact.kappa = kappa1;
  first.config.contact.vhat = vhat1;
  Stage second{"stage2", target, options};
  return {first, second};
}

std::vector<Stage> auto_schedule(const problem::ProblemConfig& target,
                                 const backends::SolveOptions& options, double start_relaxation) {
  if (!(start_relaxation >= 1)) {
    throw std::invalid_argument("auto_schedule: the start relaxation must be at least 1");
  }
  std::vector<Stage> stages;
  auto add = [&](int N, double relax) {
    Stage s{"stage" + std::to_string(stages.size() + 1), target, options};
    s.config.N = N;
    s.config.contact.kappa = target.contact.kappa / relax;
    s.config.contact.vhat = target.contact.vhat * relax;
    s.physical_transfer = true;
    s.may_fail = true;
    // A stage that needs this many iterations has left the path; the next one starts from the
    // last converged stage instead (the target keeps the spec's 5000).
    s.warm_iteration_limit = 500;
    stages.push_back(std::move(s));
  };
  // relax = start / 2^(k/3) while above 1, then 1: for kappa/8, 8, 6.35, 5.04, 4, ..., 1.26, 1.
  // (The small tolerance keeps a start that is a power of 2^(1/3) from a step of ~1 + 1e-15.)
  const int steps = static_cast<int>(std::ceil(3 * std::log2(start_relaxation) - 1e-9));
  const int coarse = std::max(10, target.N / 4);
  if (coarse < target.N) add(coarse, start_relaxation);
  for (int k = 0; k < steps; ++k) {
    add(target.N, start_relaxation / std::pow(2.0, static_cast<double>(k) / 3.0));
    if (k > 0) stages.back().warm_adaptive_barrier = true;
    // The first step's two predecessors are on different grids: nothing to extrapolate.
    if (k > 1) stages.back().predict = true;
  }
  add(target.N, 1);
  stages.back().predict = true;
  stages.back().may_fail = false;
  stages.back().warm_iteration_limit.reset();
  stages.back().warm_adaptive_barrier = true;
  return stages;
}

namespace {

bool interrupted(const StrategyResult& r) {
  return !r.stages.empty() && r.stages.back().result.status == backends::SolveStatus::kInterrupted;
}

/// run_auto's chains: the smooth try, the fallback, the rescue (continuation.hpp).
StrategyResult run_auto_chains(const problem::ProblemConfig& target, backends::Solver& solver,
                               WarmStartMode mode, const backends::SolveOptions& options,
                               const std::function<void(const Stage&)>& on_stage_start,
                               const StartPoint* first_start) {
  const std::vector<Stage> schedule = auto_schedule(target, options);
  const int coarse = schedule.front().config.N;
  if (coarse >= target.N || first_start)
    return run_continuation(schedule, solver, mode, first_start, on_stage_start);
  const std::vector<Stage> fine(schedule.begin() + 1, schedule.end());
  auto append = [](StrategyResult& to, const StrategyResult& from) {
    to.stages.insert(to.stages.end(), from.stages.begin(), from.stages.end());
    to.stopped_early = from.stopped_early;
  };

  // First try: the smooth coarse chain, then the fine chain under a guard.
  std::vector<Stage> smooth;
  for (double relax : {32.0, 16 * std::sqrt(2.0), 16.0, 8 * std::sqrt(2.0), 8.0}) {
    Stage s = schedule.front();
    s.label = "smooth" + std::to_string(smooth.size() + 1);
    s.config.contact.kappa = target.contact.kappa / relax;
    s.config.contact.vhat = target.contact.vhat * relax;
    s.may_fail = false;
    if (smooth.empty()) {
      // Guard: a smooth coarse solve that needs more has found a branch the tightening cannot
      // follow (docs/experiments.md).
      if (!s.options.iteration_limit) s.options.iteration_limit = kSmoothStartIterations;
      if (!s.options.progress_guard) s.options.progress_guard = kSmoothStartProgress;
    } else {
      // Guard: a coarse sqrt(2) step that needs more is on a path that later goes astray.
      s.warm_iteration_limit = 30;
    }
    smooth.push_back(std::move(s));
  }
  StrategyResult out = run_continuation(smooth, solver, mode, nullptr, on_stage_start);
  if (interrupted(out)) return out;  // the user's stop: no fallback
  const StageResult smooth_end = out.stages.back();
  if (smooth_end.result.converged() &&
      smooth_end.config.contact.kappa == fine[0].config.contact.kappa) {
    std::vector<Stage> guarded = fine;
    for (std::size_t i = 0; i < guarded.size(); ++i) {
      guarded[i].label = "try-" + guarded[i].label;
      guarded[i].may_fail = false;
      guarded[i].warm_iteration_limit = i == 0 ? 100 : 60;
    }
    const StrategyResult tried = continue_from(&smooth_end, guarded, solver, mode, on_stage_start);
    append(out, tried);
    // A chain that stopped early ends on the stage that failed.
    if (tried.converged() || interrupted(tried)) return out;
  }
  // Fallback: the schedule from its direct kappa/8 coarse start, its tightening steps after the
  // first guarded: on a good path each takes 5-35 iterations, on one that has gone astray the
  // steps grow (66, 176, 213, 392, then 500 each) until the target fails.
  std::vector<Stage> fallback = schedule;
  for (std::size_t i = 3; i + 1 < fallback.size(); ++i) {
    fallback[i].may_fail = false;
    fallback[i].warm_iteration_limit = kAstrayIterations;
  }
  const StrategyResult fell = run_continuation(fallback, solver, mode, nullptr, on_stage_start);
  append(out, fell);
  if (fell.converged() || interrupted(fell) || !fell.stopped_early) return out;
  // Rescue: the kappa/8 solutions of such an instance lie on a branch that does not reach the
  // target (tightening from them in smaller steps, or from a cold kappa/8 start on the fine
  // grid, goes astray the same way), while a cold kappa/4 start finds another one. Unguarded,
  // as the last chance: the target is always attempted.
  std::vector<Stage> rescue = auto_schedule(target, options, 4);
  for (Stage& st : rescue) st.label = "rescue-" + st.label;
  append(out, run_continuation(rescue, solver, mode, nullptr, on_stage_start));
  return out;
}

/// How many times the objective of the chain's last run on the target grid rose, at its
/// highest, above that of the coarse solve the run started from (0 when it did not start from a
/// coarser grid): a fine stage far above it has left the coarse solution's branch, whether the
/// later stages come back down or not.
double objective_growth(const StrategyResult& chain, int target_N) {
  std::size_t i = chain.stages.size();
  while (i > 0 && chain.stages[i - 1].config.N == target_N) --i;
  if (i == 0) return 0;
  const StageResult& coarse = chain.stages[i - 1];
  if (!coarse.result.converged() || !(coarse.result.objective > 0)) return 0;
  double highest = 0;
  for (std::size_t k = i; k < chain.stages.size(); ++k) {
    const backends::SolveResult& r = chain.stages[k].result;
    if (r.converged()) highest = std::max(highest, r.objective);
  }
  return highest / coarse.result.objective;
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

}  // namespace

StrategyResult run_auto(const problem::ProblemConfig& target, backends::Solver& solver,
                        WarmStartMode mode, const backends::SolveOptions& given_options,
                        const std::function<void(const Stage&)>& on_stage_start,
                        const StartPoint* first_start) {
  // All of the run's chains share one cache: the fallback and the rescue meet the grids the
  // first try did.
  backends::SolveOptions options = given_options;
  if (!options.analysis_cache) options.analysis_cache = backends::make_analysis_cache();
  if (target.N > kAutoLargestContinuationN && !first_start) {
    const std::vector<Stage> direct{Stage{"single", target, options}};
    return run_continuation(direct, solver, mode, nullptr, on_stage_start);
  }
  StrategyResult out = run_auto_chains(target, solver, mode, options, on_stage_start, first_start);
  if (first_start || out.stages.empty() || interrupted(out)) return out;
  const double growth = objective_growth(out, target.N);
  std::string why;
  std::optional<std::int64_t> budget;
  if (!out.converged()) {
    why = "the chain did not reach the target";
  } else if (growth > kAutoAstrayObjectiveGrowth) {
    why = "the chain's objective rose " + number(growth) + "x above its coarse solve's";
  } else if (target.N <= kAutoAlwaysDirectN) {
    why = "N = " + std::to_string(target.N) + " is at most " + std::to_string(kAutoAlwaysDirectN);
    budget = std::int64_t{kAutoDirectIterationBudget} * out.iterations();
  } else {
    return out;
  }
  // The direct solve is the single stage's: its own analysis cache, as a first solve has.
  backends::SolveOptions direct_options = given_options;
  direct_options.analysis_cache = nullptr;
  if (budget) {
    direct_options.iteration_cap =
        direct_options.iteration_cap ? std::min(*direct_options.iteration_cap, *budget) : *budget;
  }
  const std::size_t chain_end = out.stages.size() - 1;
  const StrategyResult direct = run_continuation({Stage{"direct", target, direct_options}}, solver,
                                                 mode, nullptr, on_stage_start);
  out.stages.insert(out.stages.end(), direct.stages.begin(), direct.stages.end());
  if (interrupted(direct)) return out;  // the user's stop is the answer
  const backends::SolveResult& kept = out.stages[chain_end].result;
  const backends::SolveResult& cold = out.stages.back().result;
  const bool direct_wins =
      cold.converged() && (!kept.converged() || cold.objective < kept.objective);
  if (!direct_wins) out.answer_index = chain_end;
  std::string verdict;
  if (direct_wins) {
    verdict = "kept, objective " + number(cold.objective) +
              (kept.converged() ? " against the chain's " + number(kept.objective)
                                : std::string(" (the chain failed)"));
  } else if (kept.converged()) {
    verdict =
        "the chain's " + out.stages[chain_end].label + " kept, objective " + number(kept.objective);
    if (cold.converged()) {
      verdict += " against " + number(cold.objective);
    } else if (budget && cold.status == backends::SolveStatus::kMaxIterations) {
      verdict +=
          " (the direct solve stopped at its budget of " + std::to_string(*budget) + " iterations)";
    } else {
      verdict += " (the direct solve failed)";
    }
  } else {
    verdict = "it failed too";
  }
  out.answer_note = "direct solve tried (" + why + "): " + verdict;
  return out;
}

}  // namespace stride::strategies
