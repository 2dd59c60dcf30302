#include "strategy_registry.hpp"

#include <array>
#include <stdexcept>

namespace stride::apps {

namespace {

constexpr std::array<StrategyInfo, 5> kStrategies{{
    {StrategyKind::kSingle, "single", "single", "directly"},
    {StrategyKind::kTwoStage, "two-stage", "two-stage (default stage 1: N/2, kappa/2, 2 vhat)",
     "after a coarse stage"},
    {StrategyKind::kContinuation, "continuation", "continuation (strategy.stages in the config)",
     "after listed stages"},
    {StrategyKind::kAuto, "auto", "auto (stride's schedule)",
     "by stride's schedule (directly above N = 800, where continuation was measured not to pay; "
     "also directly, the lower J kept, at N <= 40 or where the chain leaves its branch; where "
     "all that fails on a slope, from gentler ground, the slope raised in steps)"},
    {StrategyKind::kRace, "race",
     "race (auto against the kappa/4 schedule on two threads: the first to converge by work "
     "wins)",
     "by a race of that schedule and the kappa/4 one on two threads (the wall time's tail cut, "
     "about twice the CPU time)"},
}};

}  // namespace

std::span<const StrategyInfo> strategy_table() { return kStrategies; }

const StrategyInfo* find_strategy(std::string_view name) {
  for (const StrategyInfo& s : kStrategies) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const StrategyInfo& strategy_info(StrategyKind kind) {
  for (const StrategyInfo& s : kStrategies) {
    if (s.kind == kind) return s;
  }
  throw std::logic_error("strategy_info: a kind without an entry");
}

StrategyKind strategy_kind(std::string_view name) {
  const StrategyInfo* s = find_strategy(name);
  if (!s) throw std::invalid_argument("not a strategy: " + std::string(name));
  return s->kind;
}

namespace {

/// The entries' `field`, joined by ", " and, before the last, `last_separator`.
std::string listed(std::string_view StrategyInfo::*field, std::string_view last_separator) {
  std::string text;
  for (std::size_t i = 0; i < kStrategies.size(); ++i) {
    if (i > 0) text += i + 1 == kStrategies.size() ? last_separator : std::string_view(", ");
    text += kStrategies[i].*field;
  }
  return text;
}

}  // namespace

std::string strategy_names_text() { return listed(&StrategyInfo::name, " or "); }

std::vector<std::string> strategy_names() {
  std::vector<std::string> names;
  for (const StrategyInfo& s : kStrategies) names.emplace_back(s.name);
  return names;
}

std::string strategy_help_text() { return listed(&StrategyInfo::help, " or "); }

std::string strategy_how_text() {
  return "how the problem is solved: " + listed(&StrategyInfo::how, ", or ");
}

}  // namespace stride::apps
