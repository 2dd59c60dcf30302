// A study run in-process, as a C++ user would (study/runner.hpp): its cells solved on threads,
// their results read, the same whatever the thread count and the same as the process runner's;
// a stop ends it before anything runs; a bad base is refused.

#include "stride/study/runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "stride/study/grid.hpp"
#include "stride/study/results.hpp"
#include "temp_dir.hpp"

namespace stride::study {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

/// Two cells: the single stage at two slopes, on a small grid.
Grid two_cells(const std::string& extra = "") {
  return parse_grid("base: {N: 10}\nslopes: [0.05, 0.1]\n" + extra, "two.yaml", {});
}

/// `j` without the keys that hold times or are judged by them (as bench/outputs_identical.py).
nlohmann::json untimed(const nlohmann::json& j) {
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : j) out.push_back(untimed(v));
    return out;
  }
  if (!j.is_object()) return j;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [k, v] : j.items()) {
    const bool timed = k.find("cpu") != std::string::npos || k.find("wall") != std::string::npos ||
                       k.find("time") != std::string::npos || k.find("_s") != std::string::npos ||
                       k.find("ms") != std::string::npos;
    if (!timed) out[k] = untimed(v);
  }
  return out;
}

TEST(StudyRunner, RunsEveryCellInProcessAndReadsItsResult) {
  const TempDir dir("study_runner");
  const Grid grid = two_cells();
  std::vector<std::string> seen;
  RunnerOptions o;
  o.on_done = [&](const SolveDone& d) {
    EXPECT_EQ(d.done, seen.size() + 1);
    EXPECT_EQ(d.total, 2u);
    seen.push_back(d.cell.id);
  };
  const StudyRun run = run_study(grid, grid.cells, 1, dir / "cells", o);
  EXPECT_EQ(run.pool.outcome, PoolResult::kDone);
  EXPECT_EQ(run.pool.done, 2u);
  ASSERT_EQ(run.results.size(), 2u);
  for (const auto& r : run.results) {
    EXPECT_EQ(r.status, "converged") << nlohmann::json(r).dump();
    EXPECT_GT(r.iterations.value_or(0), 0);
  }
  EXPECT_EQ(seen.size(), 2u);
  // Each solve's directory is what `stride solve --out` writes.
  for (const Cell& c : grid.cells) {
    for (const char* f : {"summary.json", "trajectory.csv", "config.yaml", ".stride-output"}) {
      EXPECT_TRUE(fs::exists(dir / "cells" / c.id / f)) << c.id << "/" << f;
    }
  }
}

TEST(StudyRunner, TheResultsAreTheSameOnOneThreadOrTwo) {
  const TempDir a("study_runner_a"), b("study_runner_b");
  const Grid grid = two_cells("ensemble: 2\n");
  RunnerOptions one, two;
  two.jobs = 2;
  const StudyRun serial = run_study(grid, grid.cells, 1, a / "cells", one);
  const StudyRun parallel = run_study(grid, grid.cells, 1, b / "cells", two);
  EXPECT_EQ(serial.pool.done, 4u);
  EXPECT_EQ(untimed(serial.results), untimed(parallel.results));
  EXPECT_FALSE(untimed(serial.results).dump().empty());
}

TEST(StudyRunner, AStopAskedForBeforehandRunsNothing) {
  const TempDir dir("study_runner_stop");
  const Grid grid = two_cells();
  const std::atomic<bool> stop{true};
  RunnerOptions o;
  o.stop = &stop;
  o.jobs = 2;
  const StudyRun run = run_study(grid, grid.cells, 1, dir / "cells", o);
  EXPECT_EQ(run.pool.outcome, PoolResult::kInterrupted);
  EXPECT_EQ(run.pool.done, 0u);
  EXPECT_TRUE(run.results.empty());
}

TEST(StudyRunner, ACellThatCannotRunIsMissingWithItsReasonInItsLog) {
  const TempDir dir("study_runner_bad");
  // The configuration is valid; its warm start is no trajectory, found out when the cell runs.
  std::ofstream((dir / "start.csv").string()) << "not,a\ntrajectory\n";
  const Grid grid =
      parse_grid("base: {N: 10}\n", "bad.yaml", {"warm_start=" + dir.str("start.csv")});
  const StudyRun run = run_study(grid, grid.cells, 1, dir / "cells");
  ASSERT_EQ(run.results.size(), 1u);
  EXPECT_EQ(run.results[0].status, "missing");
  std::ifstream log((dir / "cells" / (grid.cells[0].id + ".log")).string());
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("start.csv"), std::string::npos) << text;
}

TEST(StudyRunner, ABadRepeatIsRefusedNamingTheKey) {
  const TempDir dir("study_runner_repeat");
  const Grid grid = two_cells();
  try {
    (void)run_study(grid, grid.cells, 0, dir / "cells");
    FAIL() << "no ConfigError";
  } catch (const problem::ConfigError& e) {
    EXPECT_EQ(e.key(), "--repeat");
  }
}

}  // namespace
}  // namespace stride::study
