// The strategy registry (stride/strategies/registry.hpp): every entry found by name and kind, the
// lists and phrases built from the table and from the constants they quote, two-stage's default
// first stage, the strategy.* keys, and run_strategy dispatching each name to its strategy (the
// same iterates as calling that strategy directly).

#include "stride/strategies/registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "stride/strategies/auto_strategy.hpp"

namespace stride::strategies {
namespace {

problem::ProblemConfig small(int N) {
  problem::ProblemConfig c;
  c.N = N;
  return c;
}

TEST(StrategyTable, FindsEveryEntryByNameAndKindAndBuildsItsListsFromIt) {
  EXPECT_EQ(strategy_names_text(), "single, two-stage, continuation, auto or race");
  const std::vector<std::string> names = strategy_names();
  ASSERT_EQ(names.size(), strategy_table().size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const StrategyInfo& s = strategy_table()[i];
    EXPECT_EQ(names[i], s.name);
    EXPECT_EQ(find_strategy(s.name), &s);
    EXPECT_EQ(&strategy_info(s.kind), &s);
    EXPECT_EQ(strategy_kind(s.name), s.kind);
    EXPECT_NE(strategy_help_text().find(s.help), std::string::npos) << s.name;
    EXPECT_NE(strategy_how_text().find(s.how), std::string::npos) << s.name;
    EXPECT_NE(s.run, nullptr) << s.name;
  }
  EXPECT_EQ(find_strategy("fastest"), nullptr);
  EXPECT_THROW(strategy_kind("fastest"), std::invalid_argument);
  EXPECT_EQ(strategy_info(StrategyKind::kTwoStage).preliminary, Preliminary::kDefault);
  EXPECT_EQ(strategy_info(StrategyKind::kContinuation).preliminary, Preliminary::kListed);
  EXPECT_EQ(strategy_info(StrategyKind::kAuto).preliminary, Preliminary::kNone);
}

TEST(StrategyTable, ItsTextsQuoteTheConstantsTheyDescribe) {
  const std::string& how = strategy_info(StrategyKind::kAuto).how;
  EXPECT_NE(how.find("above N = " + std::to_string(kAutoLargestContinuationN)), std::string::npos)
      << how;
  EXPECT_NE(how.find("N <= " + std::to_string(kAutoAlwaysDirectN)), std::string::npos) << how;
  const std::string d = std::to_string(kTwoStageDivisor);
  EXPECT_EQ(strategy_info(StrategyKind::kTwoStage).help,
            "two-stage (default stage 1: N/" + d + ", kappa/" + d + ", " + d + " vhat)");
}

TEST(TwoStageFirst, IsThePapersBestCell) {
  const problem::ProblemConfig p = small(41);
  const problem::ProblemConfig first = two_stage_first(p);
  EXPECT_EQ(first.N, 20);
  EXPECT_DOUBLE_EQ(first.contact.kappa, p.contact.kappa / 2);
  EXPECT_DOUBLE_EQ(first.contact.vhat, 2 * p.contact.vhat);
  EXPECT_EQ(two_stage_first(small(3)).N, 2);  // never below two intervals
}

TEST(StrategyKeys, AreTheStrategysOptionsWithTheTablesWords) {
  std::vector<std::string> names;
  for (const auto& k : strategy_keys()) names.push_back(k.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"type", "warm_start_mode", "physical_transfer", "predict"}));
  const auto& type = strategy_keys().front();
  EXPECT_EQ(type.words, strategy_names());
  EXPECT_EQ(type.meaning, strategy_how_text());
  StrategyOptions o;
  type.set(o, problem::KeyValue{std::string("auto")});
  EXPECT_EQ(o.type, "auto");
  EXPECT_EQ(std::get<std::string>(type.get(o)), "auto");
}

TEST(RunStrategy, ListsTheStagesAndRunsEachNameAsItsStrategyWould) {
  const problem::ProblemConfig p = small(20);
  const std::vector<problem::ProblemConfig> first{two_stage_first(p)};
  StrategyOptions o;
  o.type = "two-stage";
  o.physical_transfer = true;
  const StrategyRequest request{.problem = p, .preliminary = first, .options = o};
  const std::vector<Stage> stages = listed_stages(request);
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0].label, "stage1");
  EXPECT_EQ(stages[1].label, "stage2");
  EXPECT_EQ(stages[0].config.N, 10);
  EXPECT_TRUE(stages[1].physical_transfer);

  const StrategyRun two_stage = run_strategy(request);
  auto solver = backends::make_ipopt_solver();
  const StrategyResult direct = run_continuation(stages, *solver, WarmStartMode::kIpopt);
  ASSERT_TRUE(two_stage.result.converged());
  EXPECT_FALSE(two_stage.race);
  EXPECT_EQ(two_stage.result.iterations(), direct.iterations());
  EXPECT_EQ(two_stage.result.answer().result.x, direct.answer().result.x);

  o.type = "auto";
  const StrategyRun automatic = run_strategy({.problem = p, .preliminary = {}, .options = o});
  const StrategyResult by_hand = run_auto(p, *solver, WarmStartMode::kIpopt);
  EXPECT_EQ(automatic.result.iterations(), by_hand.iterations());
  EXPECT_EQ(automatic.result.answer().result.x, by_hand.answer().result.x);

  o.type = "fastest";
  EXPECT_THROW(run_strategy({.problem = p, .preliminary = {}, .options = o}),
               std::invalid_argument);
}

}  // namespace
}  // namespace stride::strategies
