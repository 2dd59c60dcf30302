#pragma once
// Every strategy, in one table: its name (strategy.type, `--strategy`), what `--help` and
// docs/config.md say of it, the stages it solves before the problem, and how it runs. The
// configuration's reader and writer, the command line's choices, the key reference, `stride
// solve` and `stride compare` all read this table: a new strategy is one entry here (and its run,
// in a file of its own). The strategy.* keys besides the stages are strategy_keys().

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "stride/problem/key_table.hpp"
#include "stride/strategies/continuation.hpp"
#include "stride/strategies/race.hpp"

namespace stride::strategies {

enum class StrategyKind { kSingle, kTwoStage, kContinuation, kAuto, kRace };

/// The stages a strategy solves before the problem itself.
enum class Preliminary {
  kNone,     // single, auto, race
  kDefault,  // two-stage: one, two_stage_first(problem) unless the configuration gives it
  kListed,   // continuation: the configuration's list, which it must give
};

/// The strategy.* values besides the stages (strategy_keys()).
struct StrategyOptions {
  std::string type = "single";  // a name of strategy_table()
  /// kIpopt is the fastest (docs/experiments.md, two-stage warm-start modes).
  WarmStartMode warm_start_mode = WarmStartMode::kIpopt;
  bool physical_transfer = false;  // the listed stages' Stage::physical_transfer
  bool predict = false;            // the listed stages' Stage::predict
};

/// strategy.type, strategy.warm_start_mode, strategy.physical_transfer and strategy.predict,
/// named below `strategy.` ("type").
const std::vector<problem::Key<StrategyOptions>>& strategy_keys();

/// What a strategy is run on.
struct StrategyRequest {
  const problem::ProblemConfig& problem;
  /// The stages before the problem (Preliminary: empty, two-stage's first, or the listed ones).
  const std::vector<problem::ProblemConfig>& preliminary;
  const StrategyOptions& options;
  std::string backend = "ipopt";      // backends::make_solver's name
  backends::SolveOptions solve{};     // every solve's
  const StartPoint* start = nullptr;  // null: the naive guess
  /// Where each grid's NLP is recorded, for the caller to find afterwards (null: the run's own);
  /// a race records its own.
  problem::RecordingPool* recordings = nullptr;
};

struct StrategyRun {
  /// The strategy's stages; for a race, its winner's.
  StrategyResult result;
  std::optional<RaceResult> race;
  /// What the whole strategy cost: every stage's set-up and solve, every racer's.
  double cpu_s() const { return race ? race->cpu_s() : result.cpu_s(); }
  double wall_s() const { return race ? race->wall_s : result.wall_s(); }
};

struct StrategyCallbacks {
  std::function<void(const Stage&)> on_stage_start;  // every strategy but race
  RaceCallbacks race;                                // race
};

struct StrategyInfo {
  StrategyKind kind;
  std::string name;
  /// `--strategy`'s help: the name and, in parentheses, what to know before choosing it.
  std::string help;
  /// docs/config.md: how the problem is solved, as a phrase ("after a coarse stage").
  std::string how;
  Preliminary preliminary;
  StrategyRun (*run)(const StrategyRequest&, const StrategyCallbacks&);
};

/// The strategies, in the order they are listed to users.
std::span<const StrategyInfo> strategy_table();

/// The entry of `name`, or null when there is none.
const StrategyInfo* find_strategy(std::string_view name);

/// The entry of `kind` (every kind has one).
const StrategyInfo& strategy_info(StrategyKind kind);

/// The kind of a name that find_strategy() knows; std::invalid_argument otherwise.
StrategyKind strategy_kind(std::string_view name);

/// "single, two-stage, continuation, auto or race": what strategy.type allows.
std::string strategy_names_text();

/// The names, for the command line's check of --strategy.
std::vector<std::string> strategy_names();

/// --strategy's help: every entry's help, listed as strategy_names_text() lists the names.
std::string strategy_help_text();

/// docs/config.md's description of strategy.type: "how the problem is solved: " and every
/// entry's phrase.
std::string strategy_how_text();

/// Two-stage's first stage by default, the paper's best cell: N / kTwoStageDivisor intervals
/// (at least 2), kappa / kTwoStageDivisor and vhat x kTwoStageDivisor.
inline constexpr int kTwoStageDivisor = 2;
problem::ProblemConfig two_stage_first(const problem::ProblemConfig& problem);

/// The listed stages of single, two-stage and continuation: the preliminary ones, then the
/// problem itself, each with the request's solve options.
std::vector<Stage> listed_stages(const StrategyRequest& request);

/// Runs the request's strategy (options.type); std::invalid_argument for a name the table lacks.
StrategyRun run_strategy(const StrategyRequest& request, const StrategyCallbacks& callbacks = {});

}  // namespace stride::strategies
