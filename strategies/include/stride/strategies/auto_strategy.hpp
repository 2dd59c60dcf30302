#pragma once
// stride's own strategy (`--strategy auto`), a policy over the chain mechanism of
// continuation.hpp: which chains it builds, in which order it tries them, and when it also
// solves directly. Its numbers are named constants in auto_strategy.cpp, each with its reason;
// the measurements behind them are in docs/experiments.md (the auto strategy).

#include <functional>

#include "stride/strategies/continuation.hpp"

namespace stride::strategies {

/// stride's own schedule (`--strategy auto`), for a target problem with N intervals, kappa, vhat,
/// starting from kappa/r, r vhat (`start_relaxation` r >= 1, default 8):
///   1. N/4 intervals (at least 10), kappa/8, 8 vhat, from the naive guess: a smooth contact on a
///      coarse grid, cheap per iteration and far less nonlinear;
///   2. the target grid, same contact, with the physical transfer (forces recomputed, multipliers
///      scaled);
///   3.-11. the contact tightened on that grid by factors of 2^(1/3): kappa/6.35, kappa/5.04,
///      kappa/4, ..., kappa/1.26 (vhat likewise), then the target itself; from the second of
///      these on, each starts from the secant prediction of the two before it (Stage::predict).
///      From r = 4: kappa/4, kappa/3.17, ..., kappa/1.26, the target.
/// Why this shape: refining the grid while the contact is stiff costs hundreds of iterations;
/// tightening on a fixed grid costs few, and fewer the smaller the step; the adaptive barrier
/// helps the warm same-grid stages only. Intermediate stages may fail (a 500-iteration guard):
/// the chain goes on from the last converged stage, so the target is always attempted. The
/// measurements are in docs/experiments.md (the auto strategy).
std::vector<Stage> auto_schedule(const problem::ProblemConfig& target,
                                 const backends::SolveOptions& options = {},
                                 double start_relaxation = 8);

/// Above this many intervals run_auto() solves the target directly, as the single stage does:
/// there the refinement onto the fine grid costs as much as a cold solve (docs/experiments.md,
/// where continuation stops paying).
inline constexpr int kAutoLargestContinuationN = 800;

/// A converged target-grid stage whose objective is more than this many times that of the coarse
/// solve its run refined has left that solution's branch: run_auto() then also solves directly
/// (docs/experiments.md, auto on grids it was not tuned on).
inline constexpr double kAutoAstrayObjectiveGrowth = 3;
/// At or below this many intervals run_auto() always adds the direct solve: a cold solve costs at
/// most a few seconds there, and the chain and the direct solve each find the lower minimum on
/// some instances (docs/experiments.md, as above).
inline constexpr int kAutoAlwaysDirectN = 40;
/// That direct solve, a second opinion on a chain that looked sound, may take at most this many
/// times the chain's iterations (SolveOptions::iteration_cap): those that found the lower minimum
/// rarely needed more (docs/experiments.md, as above).
inline constexpr int kAutoDirectIterationBudget = 3;

/// `--strategy auto`. Above kAutoLargestContinuationN intervals, the target from the naive guess
/// (one stage, labelled "single"). Otherwise first a smoother coarse chain on N/4 (kappa/32 from
/// the naive guess, at most 140 iterations, abandoned at the 70th when its primal infeasibility
/// has not once been at most 1 (backends::ProgressGuard), tightened by sqrt(2) to kappa/8), then
/// auto_schedule's
/// fine chain from it, under a guard: each coarse tightening may take 30 iterations, the regrid
/// stage 100, every later one 60 (a stage needing more has left the path); if the guard trips, the
/// fallback: auto_schedule from kappa/8 and the naive guess, its tightening steps after the first
/// guarded at 60 iterations too; if that guard trips, the rescue: auto_schedule from kappa/4,
/// unguarded. Why: the smoother start is cheaper and finds lower minima where it works, and leads
/// the fine chain astray where it does not; on some instances (4 of 16 at pi/15) every kappa/8
/// start leads onto a branch that never reaches the target, where a kappa/4 start does (docs/
/// experiments.md). Backends without iteration limits (Solver::capabilities) run unguarded.
/// Where the target grid is itself the coarsest (N <= 10: no coarse stage), auto_schedule from
/// kappa/8, unguarded, goes first; only where it does not reach the target, the smooth chain on
/// the target grid (its kappa/8 end in place of the schedule's first stage), then the rescue.
/// Every solve is reported and counted. With a `first_start` (a user's warm start) there is no
/// smooth chain to try: auto_schedule runs from it. Without one, up to kAutoLargestContinuationN,
/// the direct solve (labelled "direct") at or below kAutoAlwaysDirectN intervals, or where the
/// chain went astray (kAutoAstrayObjectiveGrowth) or failed; the answer is the converged one of
/// lower objective (StrategyResult::answer_index, answer_note). Where all of that failed on a
/// slope, the last resort: the same chains on gentler ground (half the slope, else flat; stages
/// "slope50-...", "slope0-..."), then the slope raised from that answer a quarter a stage
/// ("slope75", ..., "slope100", the target), a step that fails halved down to a sixteenth. Why: a
/// backend without a restoration phase (Ceres) stalls at a point of local infeasibility on a steep
/// slope and converges from a gentler slope's solution (docs/experiments.md, strategies on every
/// backend). All of its chains and the direct
/// solve take their NLPs from one pool (`recordings`, or the run's own): each grid is recorded
/// once.
StrategyResult run_auto(const problem::ProblemConfig& target, backends::Solver& solver,
                        WarmStartMode mode, const backends::SolveOptions& options = {},
                        const std::function<void(const Stage&)>& on_stage_start = {},
                        const StartPoint* first_start = nullptr,
                        problem::RecordingPool* recordings = nullptr);

}  // namespace stride::strategies
