// Every strategy `stride solve` knows, in one table: its name (strategy.type, --strategy), what
// `--help` and docs/config.md say of it. Parsing, validation, the CLI's choices and the key
// reference all read this table, so a new strategy is one entry here and its case in run_solve.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace stride::apps {

enum class StrategyKind { kSingle, kTwoStage, kContinuation, kAuto, kRace };

struct StrategyInfo {
  StrategyKind kind;
  std::string_view name;
  /// `--strategy`'s help: the name and, in parentheses, what to know before choosing it.
  std::string_view help;
  /// docs/config.md: how the problem is solved, as a phrase ("after a coarse stage").
  std::string_view how;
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

/// The names, for the CLI's check of --strategy.
std::vector<std::string> strategy_names();

/// --strategy's help: every entry's help, listed as strategy_names_text() lists the names.
std::string strategy_help_text();

/// docs/config.md's description of strategy.type: "how the problem is solved: " and every
/// entry's phrase.
std::string strategy_how_text();

}  // namespace stride::apps
