// `--strategy auto` as policy: the schedule and its attempts are data (the constants and
// kAttempts below, each with its reason); the chains run on continuation.hpp's mechanism.

#include "stride/strategies/auto_strategy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>

namespace stride::strategies {
namespace {

// The schedule (auto_schedule). The measurements behind each number are in docs/experiments.md
// (the auto strategy).

/// The coarse grid is N / kCoarseDivisor intervals, at least kCoarsestN: cheap per iteration,
/// and fine enough for its solution to be a start on the target grid.
constexpr int kCoarseDivisor = 4;
constexpr int kCoarsestN = 10;
/// The contact is tightened by 2^(1 / kStepsPerDoubling) per same-grid stage: the smaller the
/// step, the fewer iterations it takes; a third of a doubling was the cheapest sum.
constexpr double kStepsPerDoubling = 3;
/// An intermediate stage that needs this many iterations has left the path; the chain goes on
/// from the last converged stage, so the target is always attempted (it keeps the spec's 5000).
constexpr std::int64_t kIntermediateIterations = 500;

// The attempts (run_auto_chains).

/// The smooth coarse chain: kappa/32 to kappa/8 by sqrt(2) on the coarse grid, the first from the
/// naive guess. Cheaper, and it finds lower minima where it works.
constexpr double kSmoothRelaxations[] = {32, 16 * std::numbers::sqrt2, 16, 8 * std::numbers::sqrt2,
                                         8};
/// A smooth start that needs more iterations has found a branch its chain rarely follows to the
/// target.
constexpr std::int64_t kSmoothStartIterations = 140;
/// A smooth start whose primal infeasibility has not once been at most 1 by its 70th iteration has
/// found such a branch too, and is abandoned there.
constexpr backends::ProgressGuard kSmoothStartProgress{70, 1.0};
/// A coarse sqrt(2) step that needs more is on a path that later goes astray.
constexpr std::int64_t kSmoothStepIterations = 30;
/// The fine chain from the smooth start: its regrid stage may take this many iterations, ...
constexpr std::int64_t kTryRegridIterations = 100;
/// ... and a same-grid tightening step this many; on a good path each takes 5-35, on one that has
/// gone astray the steps grow (66, 176, 213, 392, then 500 each) until the target fails.
constexpr std::int64_t kAstrayIterations = 60;
/// The rescue's relaxation: on some instances every kappa/8 start leads onto a branch that never
/// reaches the target, where a cold kappa/4 start finds another one.
constexpr double kRescueRelaxation = 4;

/// The last resort on a slope, where every chain and the direct solve failed: the same problem on
/// gentler ground first (these fractions of its slope, the first whose chains reach it), then the
/// slope restored from its answer in steps of kSlopeStep, a step that fails halved down to
/// kSmallestSlopeStep. Why: a backend without a restoration phase (Ceres's augmented Lagrangian)
/// stalls on a steep slope at a point of local infeasibility, its torques at their bounds, and
/// from a gentler slope's solution converges.
constexpr double kGentlerSlopes[] = {0.5, 0.0};
constexpr double kSlopeStep = 0.25;
constexpr double kSmallestSlopeStep = 1.0 / 16;

/// One chain auto may try: the schedule from `start_relaxation` (its coarse stage replaced by
/// the smooth chain's end when `after_smooth`), with iteration guards for its parts. A guarded
/// stage ends the attempt when it trips (Stage::may_fail off); an unguarded part keeps the
/// schedule's own (kIntermediateIterations, may fail; the target: none).
struct Attempt {
  const char* label_prefix;
  double start_relaxation;
  bool after_smooth;
  std::optional<std::int64_t> regrid_guard, first_step_guard, later_steps_guard, target_guard;
  /// Whether the next attempt runs when this one reached the target and failed there (else only
  /// when it stopped early).
  bool next_after_failed_target;
};

constexpr Attempt kAttempts[] = {
    // The smooth start's fine chain, every stage guarded: a trip means the smooth start led it
    // astray, which the plain schedule may not be.
    {"try-", 8, true, kTryRegridIterations, kAstrayIterations, kAstrayIterations, kAstrayIterations,
     true},
    // The schedule from its direct kappa/8 coarse start, the tightening steps after the first
    // guarded.
    {"", 8, false, std::nullopt, std::nullopt, kAstrayIterations, std::nullopt, false},
    // The last chance, unguarded: the target is always attempted.
    {"rescue-", kRescueRelaxation, false, std::nullopt, std::nullopt, std::nullopt, std::nullopt,
     false},
};

/// auto_schedule's parts, for the attempts to guard each by its role.
struct Schedule {
  std::optional<Stage> coarse;  // none when the target grid is the coarsest
  std::optional<Stage> regrid;  // the target grid at the start's relaxation (none when that is 1)
  std::vector<Stage> steps;     // the same-grid tightening steps after it
  Stage target;
};

Schedule schedule_parts(const problem::ProblemConfig& target, const backends::SolveOptions& options,
                        double start_relaxation) {
  if (!(start_relaxation >= 1)) {
    throw std::invalid_argument("auto_schedule: the start relaxation must be at least 1");
  }
  int count = 0;
  const auto stage = [&](int N, double relax) {
    Stage s{"stage" + std::to_string(++count), target, options};
    s.config.N = N;
    s.config.contact.kappa = target.contact.kappa / relax;
    s.config.contact.vhat = target.contact.vhat * relax;
    s.physical_transfer = true;
    s.may_fail = true;
    s.warm.iteration_limit = kIntermediateIterations;
    return s;
  };
  // relax = start / 2^(k/3) while above 1, then 1: for kappa/8, 8, 6.35, 5.04, 4, ..., 1.26, 1.
  // (The small tolerance keeps a start that is a power of 2^(1/3) from a step of ~1 + 1e-15.)
  const int steps =
      static_cast<int>(std::ceil(kStepsPerDoubling * std::log2(start_relaxation) - 1e-9));
  const int coarse = std::max(kCoarsestN, target.N / kCoarseDivisor);
  const auto relaxation = [&](int k) {
    return start_relaxation / std::pow(2.0, static_cast<double>(k) / kStepsPerDoubling);
  };
  Schedule s;
  if (coarse < target.N) s.coarse = stage(coarse, start_relaxation);
  if (steps > 0) s.regrid = stage(target.N, relaxation(0));
  for (int k = 1; k < steps; ++k) {
    s.steps.push_back(stage(target.N, relaxation(k)));
    // Warm same-grid stages only: the barrier's adaptation helps there.
    s.steps.back().warm.adaptive_barrier = true;
    // The first step's two predecessors are on different grids: nothing to extrapolate.
    if (k > 1) s.steps.back().predict = true;
  }
  s.target = stage(target.N, 1);
  s.target.predict = true;
  s.target.may_fail = false;
  s.target.warm.iteration_limit.reset();
  s.target.warm.adaptive_barrier = true;
  return s;
}

/// The schedule's stages in order, without the coarse one when `with_coarse` is off.
std::vector<Stage> flatten(Schedule s, bool with_coarse = true) {
  std::vector<Stage> out;
  if (s.coarse && with_coarse) out.push_back(std::move(*s.coarse));
  if (s.regrid) out.push_back(std::move(*s.regrid));
  for (Stage& st : s.steps) out.push_back(std::move(st));
  out.push_back(std::move(s.target));
  return out;
}

}  // namespace
std::vector<Stage> auto_schedule(const problem::ProblemConfig& target,
                                 const backends::SolveOptions& options, double start_relaxation) {
  return flatten(schedule_parts(target, options, start_relaxation));
}

namespace {

bool interrupted(const StrategyResult& r) {
  return !r.stages.empty() && r.stages.back().result.status == backends::SolveStatus::kInterrupted;
}

void append(StrategyResult& to, const StrategyResult& from) {
  to.stages.insert(to.stages.end(), from.stages.begin(), from.stages.end());
  to.stopped_early = from.stopped_early;
}

/// A guarded stage: at most `limit` iterations when warm-started, and a trip ends its chain.
void guard(Stage& s, std::optional<std::int64_t> limit) {
  if (!limit) return;
  s.may_fail = false;
  s.warm.iteration_limit = *limit;
}

/// The attempt's schedule, its parts guarded and its stages labelled.
Schedule attempt_schedule(const Attempt& a, const problem::ProblemConfig& target,
                          const backends::SolveOptions& options) {
  Schedule s = schedule_parts(target, options, a.start_relaxation);
  if (s.regrid) guard(*s.regrid, a.regrid_guard);
  for (std::size_t i = 0; i < s.steps.size(); ++i) {
    guard(s.steps[i], i == 0 ? a.first_step_guard : a.later_steps_guard);
  }
  guard(s.target, a.target_guard);
  const auto label = [&](Stage& st) { st.label = a.label_prefix + st.label; };
  if (s.coarse) label(*s.coarse);
  if (s.regrid) label(*s.regrid);
  for (Stage& st : s.steps) label(st);
  label(s.target);
  return s;
}

/// The smooth coarse chain (kSmoothRelaxations) on the grid of the schedule's `coarse` stage.
std::vector<Stage> smooth_chain(const Stage& coarse, const problem::ProblemConfig& target) {
  std::vector<Stage> smooth;
  for (const double relax : kSmoothRelaxations) {
    Stage s = coarse;
    s.label = "smooth" + std::to_string(smooth.size() + 1);
    s.config.contact.kappa = target.contact.kappa / relax;
    s.config.contact.vhat = target.contact.vhat * relax;
    s.may_fail = false;
    if (smooth.empty()) {
      if (!s.options.iteration_limit) s.options.iteration_limit = kSmoothStartIterations;
      if (!s.options.progress_guard) s.options.progress_guard = kSmoothStartProgress;
    } else {
      s.warm.iteration_limit = kSmoothStepIterations;
    }
    smooth.push_back(std::move(s));
  }
  return smooth;
}

/// Every stage's label prefixed (the chains of the gentler ground run beside the target's own).
std::vector<Stage> labelled(std::vector<Stage> stages, const std::string& prefix) {
  for (Stage& s : stages) s.label = prefix + s.label;
  return stages;
}

/// run_auto's chains: kAttempts in order, each until one reaches the target (auto_strategy.hpp);
/// every stage's label starts with `prefix`.
StrategyResult run_auto_chains(const problem::ProblemConfig& target, backends::Solver& solver,
                               WarmStartMode mode, const backends::SolveOptions& options,
                               const std::function<void(const Stage&)>& on_stage_start,
                               const StartPoint* first_start, problem::RecordingPool* pool,
                               const std::string& prefix = "") {
  const Schedule plain = schedule_parts(target, options, kAttempts[0].start_relaxation);
  if (first_start) {
    return run_continuation(labelled(flatten(plain), prefix), solver, mode, first_start,
                            on_stage_start, pool);
  }
  // The smooth chain's grid: the coarse stage's, or the target's own where that is the coarsest
  // (there the smooth chain ends on the regrid stage's problem, which it then replaces).
  const Stage& smooth_grid = plain.coarse   ? *plain.coarse
                             : plain.regrid ? *plain.regrid
                                            : plain.target;
  // Where the target grid is the coarsest, the smooth start has no cheaper grid to be tried on
  // first: the plain schedule, unguarded, goes first there (as it always has), and only where it
  // does not reach the target the smooth chain on the target grid, then the rescue. Why: the
  // Ceres backend reaches no target from the plain kappa/8 start on such grids and does from
  // the smooth one; Ipopt and SLSQP lose lower minima if the smooth one goes first
  // (docs/experiments.md, strategies on every backend).
  std::vector<const Attempt*> order;
  StrategyResult out;
  if (plain.coarse) {
    for (const Attempt& a : kAttempts) order.push_back(&a);
  } else {
    out = run_continuation(labelled(flatten(plain), prefix), solver, mode, nullptr, on_stage_start,
                           pool);
    if (out.converged() || interrupted(out)) return out;
    order = {&kAttempts[0], &kAttempts[2]};  // the smooth start, then the rescue
  }
  for (const Attempt* attempt : order) {
    const Attempt& a = *attempt;
    Schedule s = attempt_schedule(a, target, options);
    StrategyResult ran;
    if (a.after_smooth) {
      const StrategyResult smooth =
          run_continuation(labelled(smooth_chain(smooth_grid, target), prefix), solver, mode,
                           nullptr, on_stage_start, pool);
      append(out, smooth);
      if (interrupted(smooth)) return out;  // the user's stop: no other attempt
      const StageResult smooth_end = smooth.stages.back();
      const Stage& first = s.regrid ? *s.regrid : s.target;
      if (!smooth_end.result.converged() ||
          smooth_end.config.contact.kappa != first.config.contact.kappa) {
        continue;
      }
      if (!plain.coarse) s.regrid.reset();  // the smooth chain solved it, on this very grid
      ran = continue_from(&smooth_end, labelled(flatten(std::move(s), false), prefix), solver, mode,
                          on_stage_start, pool);
    } else {
      ran = run_continuation(labelled(flatten(std::move(s)), prefix), solver, mode, nullptr,
                             on_stage_start, pool);
    }
    append(out, ran);
    if (ran.converged() || interrupted(ran)) return out;
    if (!ran.stopped_early && !a.next_after_failed_target) return out;
  }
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

/// The gentler ground (kGentlerSlopes): for each fraction until one works, auto's chains on the
/// problem at that share of the slope (stages "slope50-..."), then from their answer the slope
/// raised a step a stage ("slope75", ..., "slope100": the target itself), a failed step halved
/// and tried again from the last solved slope.
StrategyResult gentler_ground(const problem::ProblemConfig& target, backends::Solver& solver,
                              WarmStartMode mode, const backends::SolveOptions& options,
                              const std::function<void(const Stage&)>& on_stage_start,
                              problem::RecordingPool* pool) {
  const auto percent = [](double f) { return std::to_string(static_cast<int>(100 * f + 0.5)); };
  StrategyResult out;
  std::set<std::string> labels;  // a slope tried again gets a label of its own
  for (const double fraction : kGentlerSlopes) {
    problem::ProblemConfig gentle = target;
    gentle.slope = fraction * target.slope;
    const StrategyResult base = run_auto_chains(gentle, solver, mode, options, on_stage_start,
                                                nullptr, pool, "slope" + percent(fraction) + "-");
    append(out, base);
    if (interrupted(base)) return out;
    if (!base.converged()) continue;
    StageResult from = base.answer();
    double reached = fraction, step = kSlopeStep;
    while (step >= kSmallestSlopeStep) {
      const double f = std::min(1.0, reached + step);
      Stage s{"slope" + percent(f), target, options};
      for (int again = 2; labels.count(s.label); ++again) {
        s.label = "slope" + percent(f) + "-" + std::to_string(again);
      }
      labels.insert(s.label);
      s.config.slope = f * target.slope;
      const StrategyResult raised = continue_from(&from, {s}, solver, mode, on_stage_start, pool);
      append(out, raised);
      if (interrupted(raised)) return out;
      if (!raised.converged()) {
        step /= 2;
        continue;
      }
      if (f >= 1) return out;
      from = raised.stages.back();
      reached = f;
    }
  }
  return out;
}

/// What became of the direct solve against the chain's answer, for the run's answer note.
std::string direct_verdict(bool direct_wins, const backends::SolveResult& kept,
                           const backends::SolveResult& cold, const std::string& kept_label,
                           const std::optional<std::int64_t>& budget) {
  std::string verdict;
  if (direct_wins) {
    verdict = "kept, objective " + number(cold.objective) +
              (kept.converged() ? " against the chain's " + number(kept.objective)
                                : std::string(" (the chain failed)"));
  } else if (kept.converged()) {
    verdict = "the chain's " + kept_label + " kept, objective " + number(kept.objective);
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
  return verdict;
}

}  // namespace

StrategyResult run_auto(const problem::ProblemConfig& target, backends::Solver& solver,
                        WarmStartMode mode, const backends::SolveOptions& given_options,
                        const std::function<void(const Stage&)>& on_stage_start,
                        const StartPoint* first_start, problem::RecordingPool* recordings) {
  problem::RecordingPool own;
  problem::RecordingPool* pool = recordings ? recordings : &own;
  // All of the run's chains share one cache: the fallback and the rescue meet the grids the
  // first try did.
  backends::SolveOptions options = given_options;
  if (!options.analysis_cache) options.analysis_cache = backends::make_analysis_cache();
  if (target.N > kAutoLargestContinuationN && !first_start) {
    const std::vector<Stage> direct{Stage{"single", target, options}};
    return run_continuation(direct, solver, mode, nullptr, on_stage_start, pool);
  }
  StrategyResult out =
      run_auto_chains(target, solver, mode, options, on_stage_start, first_start, pool);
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
  // The direct solve is the single stage's: its own analysis cache, as a first solve has; the
  // target grid's recording is the chain's.
  backends::SolveOptions direct_options = given_options;
  direct_options.analysis_cache = nullptr;
  if (budget) {
    direct_options.iteration_cap =
        direct_options.iteration_cap ? std::min(*direct_options.iteration_cap, *budget) : *budget;
  }
  const std::size_t chain_end = out.stages.size() - 1;
  const StrategyResult direct = run_continuation({Stage{"direct", target, direct_options}}, solver,
                                                 mode, nullptr, on_stage_start, pool);
  out.stages.insert(out.stages.end(), direct.stages.begin(), direct.stages.end());
  if (interrupted(direct)) return out;  // the user's stop is the answer
  const backends::SolveResult& kept = out.stages[chain_end].result;
  const backends::SolveResult& cold = out.stages.back().result;
  const bool direct_wins =
      cold.converged() && (!kept.converged() || cold.objective < kept.objective);
  if (!direct_wins) out.answer_index = chain_end;
  out.answer_note = "direct solve tried (" + why + "): " +
                    direct_verdict(direct_wins, kept, cold, out.stages[chain_end].label, budget);
  if (out.converged() || target.slope == 0) return out;
  const std::size_t failed_answer = out.answer_index.value_or(out.stages.size() - 1);
  const StrategyResult gentle = gentler_ground(target, solver, mode, options, on_stage_start, pool);
  out.stages.insert(out.stages.end(), gentle.stages.begin(), gentle.stages.end());
  if (gentle.converged() || interrupted(gentle)) {
    out.answer_index.reset();  // the last stage: the target, reached from gentler ground
    if (gentle.converged()) out.answer_note += "; the target reached from gentler ground";
  } else {
    out.answer_index = failed_answer;
    out.answer_note += "; from gentler ground neither";
  }
  return out;
}

}  // namespace stride::strategies
