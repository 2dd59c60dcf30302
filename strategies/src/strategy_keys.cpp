#include "stride/strategies/registry.hpp"

namespace stride::strategies {
namespace {

using problem::Key;
using problem::ValueKind;

std::vector<Key<StrategyOptions>> make_strategy_keys() {
  using O = StrategyOptions;
  return {
      problem::key<O>(
          {.name = "type",
           .kind = ValueKind::kWord,
           .meaning = strategy_how_text(),
           .words = strategy_names()},
          [](auto& o) -> auto& { return o.type; }),
      problem::enum_key<O>(
          {.name = "warm_start_mode", .meaning = "what a stage hands the next"},
          kWarmStartModeWords, [](auto& o) -> auto& { return o.warm_start_mode; }),
      problem::key<O>(
          {.name = "physical_transfer",
           .kind = ValueKind::kFlag,
           .meaning = "continuation: recompute contact forces and scale multipliers "
                      "when the grid changes"},
          [](auto& o) -> auto& { return o.physical_transfer; }),
      problem::key<O>(
          {.name = "predict",
           .kind = ValueKind::kFlag,
           .meaning = "continuation: start a stage from the secant of the two "
                      "before it"},
          [](auto& o) -> auto& { return o.predict; }),
  };
}

}  // namespace

const std::vector<Key<StrategyOptions>>& strategy_keys() {
  static const std::vector<Key<StrategyOptions>> keys = make_strategy_keys();
  return keys;
}

}  // namespace stride::strategies
