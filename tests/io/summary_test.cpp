// summary.json as types (io/summary.hpp): what a solve writes reads back into the same values and
// writes out byte for byte; an earlier stride's summary (keys missing) reads with defaults; a
// file without a status is not a summary.

#include "stride/io/summary.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "stride/config/run_config.hpp"
#include "stride/io/solve_run.hpp"
#include "temp_dir.hpp"

namespace stride::io {
namespace {

using nlohmann::json;
using testing::TempDir;

json read_json(const std::filesystem::path& p) {
  json j;
  std::ifstream(p.string()) >> j;
  return j;
}

TEST(Summary, ASolvesSummaryReadsBackAndWritesOutTheSame) {
  const TempDir dir("summary_single");
  const config::RunConfig rc = config::load_run_config("", {"problem.N=10"});
  ASSERT_TRUE(solve_into(rc, dir / "out", {.pictures = false}).written);
  const json written = read_json(dir / "out" / "summary.json");
  const auto s = written.get<SolveSummary>();
  EXPECT_EQ(s.status, "converged");
  EXPECT_TRUE(s.converged);
  EXPECT_GT(s.iterations, 0);
  EXPECT_TRUE(s.kkt.detail);
  EXPECT_EQ(s.parameters.at("N"), 10);
  EXPECT_DOUBLE_EQ(s.total_cpu_s, s.cpu_s + s.setup_cpu_s);
  EXPECT_EQ(s.skipped_reason, "not asked for (--no-pictures)");
  EXPECT_EQ(json(s).dump(2), written.dump(2));
}

TEST(Summary, AStrategysSummaryReadsBackWithItsStagesAndWritesOutTheSame) {
  const TempDir dir("summary_two_stage");
  const config::RunConfig rc =
      config::load_run_config("", {"problem.N=20", "strategy.type=two-stage"});
  ASSERT_TRUE(solve_into(rc, dir / "out", {.pictures = false}).written);
  const json written = read_json(dir / "out" / "summary.json");
  const auto s = written.get<StrategySummary>();
  EXPECT_EQ(s.strategy, "two-stage");
  ASSERT_EQ(s.stages.size(), 2u);
  EXPECT_EQ(s.stages[0].label, "stage1");
  EXPECT_EQ(s.stages[1].N, 20);
  EXPECT_EQ(s.final_stage, "stage2");
  EXPECT_EQ(s.total_iterations, s.stages[0].iterations + s.stages[1].iterations);
  ASSERT_TRUE(s.kkt);
  EXPECT_EQ(json(s).dump(2), written.dump(2));
  // Each stage's own summary is a solve's.
  const auto stage2 = read_json(dir / "out" / "stage2" / "summary.json").get<SolveSummary>();
  EXPECT_EQ(stage2.iterations, s.stages[1].iterations);
  EXPECT_EQ(stage2.kkt.passed, s.kkt->passed);
}

TEST(Summary, ARaceRoundTrips) {
  StrategySummary s;
  s.status = "converged";
  s.race = RaceSummary{"auto", 1.5, 2.5, true, "model", {}};
  s.race->entrants.push_back({"auto", true, "converged", false, 3, 40, 38.5, 1.01, 1.4, 1.3});
  s.race->entrants.push_back({"kappa/4", false, "interrupted", true, 2, 30, 31, 0, 1.5, 1.2});
  s.stages.push_back({"auto/N25", 25, 1e4, 0.005, 0.1, "converged", 20, 1, 33, 1.2, 0.1, 0.1, 0.01,
                      0.01, true, "auto/N25"});
  s.answer_note = "why";
  const json j = s;
  const auto back = j.get<StrategySummary>();
  EXPECT_EQ(json(back), j);
  ASSERT_TRUE(back.race);
  EXPECT_EQ(back.race->entrants[1].name, "kappa/4");
  EXPECT_TRUE(back.race->entrants[1].stopped_by_race);
  EXPECT_TRUE(back.stages[0].predicted);
}

TEST(Summary, AnEarlierStridesSummaryReadsWithDefaults) {
  // Written before set-up and the KKT test were counted.
  const json old = {{"status", "converged"}, {"converged", true}, {"iterations", 12},
                    {"cpu_s", 0.5},          {"wall_s", 0.6},     {"objective", 1.25}};
  const auto s = old.get<SolveSummary>();
  EXPECT_EQ(s.iterations, 12);
  EXPECT_DOUBLE_EQ(s.total_cpu_s, 0.5);  // the solve's alone
  EXPECT_DOUBLE_EQ(s.total_wall_s(), 0.6);
  EXPECT_FALSE(s.kkt.evaluated);
  EXPECT_FALSE(s.linear_solver);
  // A point that did not fit the NLP: the short record, both ways.
  const json short_kkt = {{"evaluated", false}, {"passed", false}};
  EXPECT_FALSE(short_kkt.get<KktSummary>().detail);
  EXPECT_EQ(json(short_kkt.get<KktSummary>()), short_kkt);
}

TEST(Summary, AFileWithoutAStatusIsNotASummary) {
  const json not_one = {{"iterations", 3}};
  EXPECT_THROW((void)not_one.get<SolveSummary>(), json::exception);
  EXPECT_THROW((void)not_one.get<StrategySummary>(), json::exception);
}

}  // namespace
}  // namespace stride::io
