// A study cell's result as a type (study/cell_result.hpp): real rows (single, two-stage, auto, an
// ensemble and repeated runs) read back into the same values and write out byte for byte; a row
// written before the `strategy` key reads, its strategy from the flags; a missing cell's row.

#include "stride/study/cell_result.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "stride/study/grid.hpp"
#include "stride/study/report.hpp"
#include "stride/study/results.hpp"
#include "stride/study/runner.hpp"
#include "temp_dir.hpp"

namespace stride::study {
namespace {

using nlohmann::json;
using testing::TempDir;

TEST(CellResult, RealRowsOfEveryKindReadBackAndWriteOutTheSame) {
  const TempDir dir("cell_result");
  // The reference, auto and a two-stage cell at one slope, two instances each, solved twice.
  const Grid grid = parse_grid(
      "base: {N: 20}\nslopes: [0.1]\nreference: true\nauto: true\nN1: [10]\n"
      "kappa_factor: [0.5]\nvhat_factor: [2]\nensemble: 2\n",
      "kinds.yaml", {});
  RunnerOptions o;
  o.jobs = 2;
  const StudyRun run = run_study(grid, grid.cells, 2, dir / "cells", o);
  ASSERT_EQ(run.results.size(), 3u);
  for (const CellResult& r : run.results) {
    const json written = r;
    const auto read = written.get<CellResult>();
    EXPECT_EQ(json(read).dump(2), written.dump(2)) << r.id;
    ASSERT_TRUE(r.ensemble) << r.id;
    EXPECT_EQ(r.ensemble->runs.size(), 2u);
    EXPECT_EQ(r.cpu_s_runs.value_or(std::vector<double>{}).size(), 2u) << r.id;
    EXPECT_TRUE(r.is_converged()) << r.id << ": " << r.status;
  }
  const CellResult& two = run.results.at(2);
  EXPECT_TRUE(two.two_stage);
  ASSERT_TRUE(two.stage1 && two.stage2);
  EXPECT_FALSE(two.stage1_failed.value_or(true));
  EXPECT_EQ(two.iterations.value(), two.first_stage().iterations + two.second_stage().iterations);
  EXPECT_TRUE(run.results.at(1).stages);  // auto: how many stages ran
  EXPECT_EQ(run.results.at(1).strategy_name(), "auto");

  // study.json's cells are these rows.
  write_report(dir.path(), run.results, false);
  json study;
  std::ifstream((dir / "study.json").string()) >> study;
  EXPECT_EQ(study["cells"], json(run.results));
}

TEST(CellResult, ARowWrittenBeforeTheStrategyKeyReadsItsStrategyFromTheFlags) {
  const json old = {{"id", "T2_N75_k1_v1"}, {"table", "T2"}, {"slope", 0.1},
                    {"two_stage", true},    {"N1", 75},      {"status", "converged"},
                    {"converged", true},    {"cpu_s", 1.5},  {"iterations", 40},
                    {"objective", 0.3}};
  const auto r = old.get<CellResult>();
  EXPECT_EQ(r.strategy_name(), "two-stage");
  EXPECT_EQ(r.N1, 75);
  EXPECT_EQ(r.iterations.value(), 40);
  EXPECT_FALSE(r.ensemble);
  EXPECT_FALSE(r.wall_s);
  EXPECT_EQ(json(CellResult{}).at("status"), "");
}

TEST(CellResult, AMissingCellHasNoFiguresAndItsFirstStageCountsAsFailed) {
  const TempDir dir("cell_result_missing");
  Cell c;
  c.id = "T2_N75_k1_v1";
  c.two_stage = true;
  const CellResult r = cell_result(c, dir / "nothing");
  EXPECT_EQ(r.status, "missing");
  EXPECT_TRUE(r.stage1_failed.value_or(false));
  const json j = r;
  for (const char* absent : {"cpu_s", "iterations", "objective", "converged", "ensemble"}) {
    EXPECT_FALSE(j.contains(absent)) << absent;
  }
}

}  // namespace
}  // namespace stride::study
