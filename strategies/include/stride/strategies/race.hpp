#pragma once
// A portfolio race: schedules solving one target at once, one thread each, the first acceptable
// result kept (`--strategy race`: run_auto against the kappa/4 schedule).
//
// Why: a solve of this problem is one draw from a heavy tail, and the instances where one
// schedule goes astray are seldom those where another does (docs/experiments.md, the race). Two
// schedules on two cores cut the tail of the wall time; they about double the CPU time, so
// `auto` stays the frugal default and the race is asked for.
//
// Reproducible by work, not by the clock: each entrant counts its iterations, each weighted by
// its grid's size (race_iteration_work). The winner is the converged entrant with the least work
// (ties: the earlier entrant); an entrant is stopped once its work passes a converged one's,
// since it could no longer win. So the winner, its iterates and its J are the same on any
// machine under any load; only how far a loser got before it was stopped, and the times, vary.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "stride/strategies/auto_strategy.hpp"
#include "stride/strategies/continuation.hpp"

namespace stride::strategies {

/// One iteration's work on a grid of N intervals, in iterations of the target's grid: (N + 30) /
/// (target N + 30). Why the 30: an iteration's cost grows linearly with N plus a fixed part;
/// measured with stride's LDLᵀ at the spec's slopes, an N = 50 iteration costs 0.35 of an
/// N = 200 one (docs/experiments.md, the portfolio race).
double race_iteration_work(int N, int target_N);

/// A schedule in a race: runs to the end with the solver and options it is given (the race's
/// progress counter and stop flag are in them) and tells `on_stage_start` of every solve.
struct RaceEntry {
  std::string name;
  std::function<StrategyResult(backends::Solver&, const backends::SolveOptions&,
                               const std::function<void(const Stage&)>& on_stage_start)>
      run;
};

/// An entrant as it ended.
struct RaceEntrant {
  std::string name;
  StrategyResult result;
  double work = 0;       // its iterations, weighted (race_iteration_work)
  bool stopped = false;  // stopped by the race: its work passed a converged entrant's
  double wall_s = 0;     // its thread, start to end
};

struct RaceResult {
  std::vector<RaceEntrant> entrants;  // in the order of the entries
  /// The converged entrant with the least work (ties: the first); when none converged, the one
  /// whose last solve ended closest to feasible, among those the user did not stop.
  std::size_t winner = 0;
  double wall_s = 0;  // the race, its start to its last thread's end
  /// False when the solver cannot run beside itself (Solver::concurrent_solves: Ipopt with
  /// MUMPS): the entrants then ran one after another, to the same winner.
  bool concurrent = true;
  /// Every entrant's CPU time, set-up included: what the race cost.
  double cpu_s() const;
  const RaceEntrant& won() const { return entrants[winner]; }
};

/// What a race tells its caller, from the entrants' threads one call at a time, with the
/// entrant's index.
struct RaceCallbacks {
  std::function<void(std::size_t entrant, const Stage&)> on_stage_start;
  std::function<void(std::size_t entrant, const backends::IterationInfo&)> on_iteration;
};

/// Runs `entries` at once, each on a thread of its own with a solver of its own (`make_solver`,
/// called once per entry, on the calling thread) and its own analysis cache. `options`'
/// on_iteration is not called (use the callbacks); its stop flag stops every entrant.
/// When a solver cannot run beside itself, the entrants run one after another on the calling
/// thread, each later one stopped once its work passes an earlier converged one's: the same
/// winner, in the entrants' summed time. `target_N`: the grid race_iteration_work measures against.
/// An entrant's exception is rethrown once all have ended.
RaceResult race(const std::vector<RaceEntry>& entries, int target_N,
                const std::function<std::unique_ptr<backends::Solver>()>& make_solver,
                const backends::SolveOptions& options, const RaceCallbacks& callbacks = {});

/// The kappa/4 schedule (auto_schedule(target, options, 4), unguarded, from the naive guess or
/// `first_start`), its stages labelled "kappa4-<stage>": the one that reaches the target on the
/// instances where every kappa/8 path of run_auto goes astray.
StrategyResult run_kappa4(const problem::ProblemConfig& target, backends::Solver& solver,
                          WarmStartMode mode, const backends::SolveOptions& options = {},
                          const std::function<void(const Stage&)>& on_stage_start = {},
                          const StartPoint* first_start = nullptr);

/// `--strategy race`: run_auto (entrant 0, "auto") against run_kappa4 (entrant 1, "kappa4").
RaceResult run_race(const problem::ProblemConfig& target,
                    const std::function<std::unique_ptr<backends::Solver>()>& make_solver,
                    WarmStartMode mode, const backends::SolveOptions& options = {},
                    const RaceCallbacks& callbacks = {}, const StartPoint* first_start = nullptr);

}  // namespace stride::strategies
