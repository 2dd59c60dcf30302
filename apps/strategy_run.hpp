#pragma once
// A configuration's strategy run, the one dispatch from strategy.type to the strategies
// library: `stride solve` and `stride compare`'s strategy entrants both run through it.

#include <functional>
#include <optional>

#include "run_config.hpp"
#include "stride/strategies/continuation.hpp"
#include "stride/strategies/race.hpp"

namespace stride::apps {

struct StrategyRun {
  /// The strategy's stages; for a race, its winner's.
  strategies::StrategyResult result;
  std::optional<strategies::RaceResult> race;
  /// What the whole strategy cost: every stage's set-up and solve, every racer's.
  double cpu_s() const { return race ? race->cpu_s() : result.cpu_s(); }
  double wall_s() const { return race ? race->wall_s : result.wall_s(); }
};

struct StrategyCallbacks {
  std::function<void(const strategies::Stage&)> on_stage_start;  // every strategy but race
  strategies::RaceCallbacks race;                                // race
};

/// Runs `rc`'s strategy (strategy.type, its stages and warm-start mode) on `rc`'s backend with
/// `options` for every solve, from `start` (null: the naive guess). Each grid's NLP comes from
/// `recordings` (null: the run's own), where the caller finds them afterwards; a race records
/// its own.
StrategyRun run_strategy(const RunConfig& rc, const backends::SolveOptions& options,
                         const StrategyCallbacks& callbacks = {},
                         const strategies::StartPoint* start = nullptr,
                         problem::RecordingPool* recordings = nullptr);

/// The stages of single, two-stage and continuation: the configuration's preliminary ones, then
/// the problem itself, each with `options`.
std::vector<strategies::Stage> listed_stages(const RunConfig& rc,
                                             const backends::SolveOptions& options);

}  // namespace stride::apps
