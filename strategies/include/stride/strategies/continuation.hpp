#pragma once
// The mechanism of strategies that compose solves: a chain of stages, each warm-started from the
// last converged one; auto's policy, which builds such chains, is auto_strategy.hpp.
//
// A continuation is an ordered list of stages, each a complete problem (any parameter may differ
// from the last: grid, kappa, vhat, f0, weights, slope, ...) with its solver options; each stage
// starts from the last converged one's solution moved onto its grid (grid_transfer.hpp), or
// from the secant through the last two when only the contact relaxation changes
// (Stage::predict). The paper's two-stage strategy is a two-element continuation; a single solve
// is a one-element one.
//
// How much of the last solution is carried over is a WarmStartMode:
//   kPrimal      x only (the solver initialises the multipliers itself);
//   kPrimalDual  x, constraint multipliers (moved like the controls), bound multipliers (like
//                the variables they belong to), for solvers that start from multipliers;
//   kIpopt       kPrimalDual, and the start kept close (SolveOptions::warm_start_near_solution:
//                for Ipopt, the warm-start pushes and small mu_init its documentation advises).

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/enum_words.hpp"

namespace stride::strategies {

enum class WarmStartMode { kPrimal, kPrimalDual, kIpopt };

/// What a stage asks of its solve when it is warm-started, for the backends that support it
/// (Solver::capabilities); explicit SolveOptions win.
struct WarmStartGuard {
  /// SolveOptions::iteration_limit: a warm stage that needs more has left the path.
  std::optional<std::int64_t> iteration_limit{};
  bool adaptive_barrier = false;  // SolveOptions::adaptive_barrier
};

/// The configuration's words for the modes (strategy.warm_start_mode), in the order docs list them.
inline constexpr std::array<problem::EnumWord<WarmStartMode>, 3> kWarmStartModeWords{{
    {WarmStartMode::kPrimal, "primal"},
    {WarmStartMode::kPrimalDual, "primal-dual"},
    {WarmStartMode::kIpopt, "ipopt"},
}};

std::string_view mode_name(WarmStartMode m);
/// "primal", "primal-dual", "ipopt"; throws std::invalid_argument otherwise.
WarmStartMode parse_mode(const std::string& name);

struct Stage {
  std::string label;
  problem::ProblemConfig config;
  backends::SolveOptions options;  // warm_start is set by the strategy
  /// Entering this stage from another grid: recompute the contact forces from the model at the
  /// new midpoints (strategies::project_contact_forces) instead of copying them, and scale the
  /// contact-law multipliers by the ratio of the interval lengths (strategies::rescale_multipliers;
  /// the defect multipliers are costates and the bound multipliers do not shrink with h).
  /// Off for the paper's two-stage strategy, whose spec moves everything piecewise constant.
  bool physical_transfer = false;
  /// When this stage does not converge the chain goes on, the next stage starting from the last
  /// stage that did converge (or the first start); otherwise a failure ends the chain.
  bool may_fail = false;
  /// Start from a secant prediction instead of the last solution, when the last two converged
  /// stages differ from this one only in kappa and vhat (same grid, slope, gravity, f0, mu):
  /// their solutions extrapolated linearly in log(kappa / vhat), clipped to the bounds, the
  /// contact forces recomputed. Why: along a kappa-vhat path the solution moves nearly linearly,
  /// so a predicted stage needs fewer iterations. A bent path makes a prediction cost more, so a
  /// predicted solve is on a leash; when it fails, the stage is solved again from the plain start
  /// and the chain stops predicting (docs/experiments.md, the auto strategy).
  bool predict = false;
  /// The leash of a predicted solve (SolveOptions::iteration_cap; a smaller limit wins).
  std::int64_t predict_max_iterations = 8;
  WarmStartGuard warm{};
};

struct StageResult {
  std::string label;
  problem::ProblemConfig config;
  backends::SolveResult result;
  /// Building this stage's NLP (recording, patterns, colouring; or reconfiguring the last
  /// stage's when only parameters changed: CollocationNlp::reconfigure): wall and CPU seconds.
  double setup_s = 0, setup_cpu_s = 0;
  /// This solve started from the secant prediction (Stage::predict). An abandoned prediction is
  /// a result of its own, labelled `<label>-predicted`, followed by the plain solve.
  bool predicted = false;
};

/// A starting point on a grid of its own (e.g. a trajectory.csv of another N, read back): a
/// strategy moves it onto the grid of each stage it starts (problem::interpolate). `x` must hold
/// layout.num_variables() values.
struct StartPoint {
  problem::Layout layout;
  std::vector<double> x;
};

struct StrategyResult {
  std::vector<StageResult> stages;
  /// The stage whose result is the strategy's answer; none: the last one. run_auto() may end
  /// with a direct solve that lost to its chain, whose target then stays the answer.
  std::optional<std::size_t> answer_index;
  /// Why the answer is not simply the last solve, in a sentence for the user (empty otherwise).
  std::string answer_note;
  /// The answer's stage; stages must not be empty.
  const StageResult& answer() const { return stages[answer_index.value_or(stages.size() - 1)]; }
  bool converged() const { return !stages.empty() && answer().result.converged(); }
  /// Sums over the stages that ran, set-up included (cpu: the solving thread's clock).
  double wall_s() const;
  double cpu_s() const;
  int iterations() const;
  /// True when a stage did not converge and the chain stopped there.
  bool stopped_early = false;
};

/// Runs the stages in order; a stage that does not converge ends the chain (its result kept),
/// unless it is the last or may fail. `first_start`: the first stage's starting point, on any grid
/// of the same model (null: its naive guess); std::invalid_argument when it is of another model
/// or its size does not match its layout. `on_stage_start` is told of each solve before it runs:
/// a stage whose predicted start is abandoned is announced twice, first labelled
/// `<label>-predicted`. Each stage's NLP comes from `recordings` (one recording per grid; null:
/// a pool of the chain's own), where the caller finds them afterwards.
StrategyResult run_continuation(const std::vector<Stage>& stages, backends::Solver& solver,
                                WarmStartMode mode, const StartPoint* first_start = nullptr,
                                const std::function<void(const Stage&)>& on_stage_start = {},
                                problem::RecordingPool* recordings = nullptr);
/// The same, the first stage starting from an earlier stage's result (moved onto its grid, with
/// its multipliers, as between stages of one chain); `from` null: the naive guess.
StrategyResult continue_from(const StageResult* from, const std::vector<Stage>& stages,
                             backends::Solver& solver, WarmStartMode mode,
                             const std::function<void(const Stage&)>& on_stage_start = {},
                             problem::RecordingPool* recordings = nullptr);

/// The paper's two-stage strategy: stage 1 on N', kappa', vhat' (everything else as `target`),
/// from the naive guess; stage 2 the target problem, warm-started from stage 1.
std::vector<Stage> two_stage(const problem::ProblemConfig& target, int N1, double kappa1,
                             double vhat1, const backends::SolveOptions& options = {});

}  // namespace stride::strategies
