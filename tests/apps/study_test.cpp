// `stride study` on a small grid of one's own: the same results whatever --jobs is, shards that
// merge into the whole run, and clear errors for bad grid files.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args, std::string* output = nullptr) {
  return stride::testing::run_stride(args, output);
}

using stride::testing::read_text;
using stride::testing::TempDir;

/// Where a study of this test writes: inside the test's own directory (never shared by tests
/// running at the same time).
fs::path fresh(const TempDir& t, const std::string& name) { return t / name; }

std::string grid_file(const TempDir& t) {
  const fs::path p = t / "grid.yaml";
  std::ofstream(p) << "base: {N: 16}\nN1: [8]\nkappa_factor: [1, 0.5]\nvhat_factor: [2]\n";
  return p.string();
}

/// id -> (status, iterations, objective) of every cell: everything but the timings.
std::map<std::string, std::string> outcome(const fs::path& dir) {
  nlohmann::json s;
  std::ifstream((dir / "study.json").string()) >> s;
  std::map<std::string, std::string> m;
  for (const auto& c : s["cells"]) {
    m[c["id"].get<std::string>()] = c["status"].get<std::string>() + " " +
                                    std::to_string(c["iterations"].get<int>()) + " " +
                                    c["objective"].dump();
  }
  return m;
}

TEST(Study, ResultsDoNotDependOnJobsAndShardsMergeIntoTheWhole) {
  TempDir t("study");
  const std::string grid = grid_file(t);
  const fs::path one = fresh(t, "jobs1"), two = fresh(t, "jobs2"), s1 = fresh(t, "s1"),
                 s2 = fresh(t, "s2"), merged = fresh(t, "merged");
  std::string out;
  ASSERT_EQ(run("study --grid " + grid + " --jobs 1 --out " + one.string(), &out), 0) << out;
  ASSERT_EQ(run("study --grid " + grid + " --jobs 2 --out " + two.string(), &out), 0) << out;
  const auto whole = outcome(one);
  EXPECT_EQ(whole.size(), 3u);  // the reference and two two-stage cells
  EXPECT_EQ(outcome(two), whole);
  ASSERT_EQ(run("study --grid " + grid + " --shard 1/2 --out " + s1.string(), &out), 0) << out;
  ASSERT_EQ(run("study --grid " + grid + " --shard 2/2 --out " + s2.string(), &out), 0) << out;
  EXPECT_EQ(outcome(s1).size() + outcome(s2).size(), 3u);
  ASSERT_EQ(
      run("study merge " + s1.string() + " " + s2.string() + " --out " + merged.string(), &out), 0)
      << out;
  EXPECT_EQ(outcome(merged), whole);
  for (const char* f : {"study.md", "study.csv", "study.json"}) {
    EXPECT_TRUE(fs::exists(merged / f)) << f;
  }
  // Shards that are not one study's whole split are refused, naming what is wrong.
  const fs::path other = fresh(t, "other"), whole_again = fresh(t, "bad");
  ASSERT_EQ(
      run("study --grid " + grid + " --shard 2/2 --set problem.N=20 --out " + other.string(), &out),
      0)
      << out;
  const std::vector<std::pair<std::string, std::string>> bad{
      {s1.string() + " " + s1.string(), "given twice"},
      {s1.string(), "shard 2/2"},
      {s1.string() + " " + other.string(), "other settings"},
      {one.string() + " " + s2.string(), "whole study"},
  };
  for (const auto& [inputs, why] : bad) {
    EXPECT_EQ(run("study merge " + inputs + " --out " + whole_again.string(), &out), 2) << inputs;
    EXPECT_NE(out.find(why), std::string::npos) << inputs << "\n" << out;
    EXPECT_FALSE(fs::exists(whole_again / "study.md")) << inputs;
  }
}

TEST(Study, TheInProcessRunnerGivesTheProcessRunnersResults) {
  TempDir t("study_in_process");
  const std::string grid = grid_file(t);
  const fs::path processes = fresh(t, "processes"), threads = fresh(t, "threads");
  std::string out;
  ASSERT_EQ(run("study --grid " + grid + " --jobs 2 --out " + processes.string(), &out), 0) << out;
  ASSERT_EQ(run("study --grid " + grid + " --jobs 2 --in-process --out " + threads.string(), &out),
            0)
      << out;
  EXPECT_EQ(outcome(threads), outcome(processes));
  EXPECT_EQ(outcome(threads).size(), 3u);
  // Each cell's solve writes the same files either way; only the process runner keeps a log.
  for (const char* f : {"summary.json", "trajectory.csv", "config.yaml"}) {
    EXPECT_TRUE(fs::exists(threads / "cells" / "slope1_single" / f)) << f;
  }
  EXPECT_EQ(read_text(threads / "cells" / "slope1_single" / "trajectory.csv"),
            read_text(processes / "cells" / "slope1_single" / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(processes / "cells" / "slope1_single.log"));
  EXPECT_FALSE(fs::exists(threads / "cells" / "slope1_single.log"));
}

TEST(Study, RepeatedRunsReportTheirMedianAndAgreeInEverythingButTime) {
  TempDir t("study");
  const std::string grid = grid_file(t);
  const fs::path once = fresh(t, "once"), thrice = fresh(t, "thrice");
  std::string out;
  ASSERT_EQ(run("study --grid " + grid + " --jobs 2 --out " + once.string(), &out), 0) << out;
  ASSERT_EQ(run("study --grid " + grid + " --jobs 2 --repeat 3 --out " + thrice.string(), &out), 0)
      << out;
  EXPECT_NE(out.find("9 solves"), std::string::npos) << out;
  EXPECT_EQ(outcome(thrice), outcome(once));
  nlohmann::json s;
  std::ifstream((thrice / "study.json").string()) >> s;
  for (const auto& c : s["cells"]) {
    ASSERT_EQ(c["cpu_s_runs"].size(), 3u) << c["id"];
    EXPECT_FALSE(c.contains("runs_differ")) << c["id"];
    std::vector<double> t = c["cpu_s_runs"].get<std::vector<double>>();
    std::sort(t.begin(), t.end());
    EXPECT_DOUBLE_EQ(c["cpu_s"].get<double>(), t[1]) << c["id"];  // the median run
    EXPECT_TRUE(
        fs::exists(thrice / "cells" / (c["id"].get<std::string>() + ".run3") / "summary.json"));
  }
  const std::string text = read_text(thrice / "study.md");
  EXPECT_NE(text.find("each cell solved 3 times"), std::string::npos);
  EXPECT_EQ(run("study --grid " + grid + " --repeat 0 --out " + fresh(t, "r0").string(), &out), 2);
  EXPECT_NE(out.find("--repeat"), std::string::npos) << out;
}

TEST(Study, ASlopeSweepWithAutoComparesEachSlopeWithItsSingleStage) {
  TempDir t("study");
  const fs::path grid = t / "auto.yaml";
  std::ofstream(grid) << "base: {N: 16}\nslopes: [0.05, 0.1]\nauto: true\n";
  const fs::path out_dir = fresh(t, "auto");
  std::string out;
  ASSERT_EQ(run("study --grid " + grid.string() + " --jobs 2 --out " + out_dir.string(), &out), 0)
      << out;
  const auto cells = outcome(out_dir);
  EXPECT_EQ(cells.size(), 4u);  // no two-stage axes: a single stage and auto per slope
  for (const char* id : {"slope1_single", "slope1_auto", "slope2_single", "slope2_auto"}) {
    EXPECT_TRUE(cells.count(id)) << id;
  }
  const std::string text = read_text(out_dir / "study.md");
  EXPECT_NE(text.find("`--strategy auto` against the single stage of each slope"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Over the 2 slopes where both converged"), std::string::npos) << text;
  const std::string table = read_text(out_dir / "study.csv");
  EXPECT_NE(table.find(",auto,"), std::string::npos) << table;
  // The slope plot drew, unless there is no matplotlib to draw it with.
  if (out.find("python3 with matplotlib not found") == std::string::npos) {
    EXPECT_TRUE(fs::exists(out_dir / "study.png")) << out;
  }
}

TEST(Study, ARaceCellIsJudgedInWallAndCpuTimeAgainstTheSingleStage) {
  TempDir t("study");
  const fs::path grid = t / "race.yaml";
  std::ofstream(grid) << "base: {N: 12}\nslopes: [0.06]\nrace: true\nensemble: 2\n";
  const fs::path out_dir = fresh(t, "race");
  std::string out;
  ASSERT_EQ(run("study --grid " + grid.string() + " --jobs 1 --out " + out_dir.string(), &out), 0)
      << out;
  const auto cells = outcome(out_dir);
  EXPECT_EQ(cells.size(), 2u);
  EXPECT_TRUE(cells.count("slope1_race"));
  const std::string text = read_text(out_dir / "study.md");
  EXPECT_NE(text.find("### The race in wall time"), std::string::npos) << text;
  EXPECT_NE(text.find("| slope1_race | slope1_single |"), std::string::npos) << text;
  const std::string table = read_text(out_dir / "study.csv");
  EXPECT_NE(table.find(",race,"), std::string::npos) << table;
  nlohmann::json s;
  std::ifstream((out_dir / "study.json").string()) >> s;
  for (const auto& c : s["cells"]) {
    if (c["id"] != "slope1_race") continue;
    EXPECT_EQ(c["strategy"].get<std::string>(), "race");
    EXPECT_EQ(c["race"]["entrants"].size(), 2u);
    EXPECT_TRUE(c["ensemble"]["wall_s"]["median"].is_number());
  }
}

TEST(Study, TheBackendAxisSolvesEveryCellOnEachBackendAloneAndReportsEach) {
  TempDir t("study");
  const fs::path grid = t / "backends.yaml";
  std::ofstream(grid) << "base: {N: 10}\nN1: [6]\nkappa_factor: [0.5]\nvhat_factor: [2]\n"
                         "backends: [ipopt, slsqp]\n";
  const fs::path out_dir = fresh(t, "backends");
  std::string out;
  ASSERT_EQ(run("study --grid " + grid.string() + " --jobs 2 --out " + out_dir.string(), &out), 0)
      << out;
  const auto cells = outcome(out_dir);
  ASSERT_EQ(cells.size(), 4u) << out;  // a single stage and a two-stage cell on each backend
  for (const char* id : {"ipopt-slope1_single", "ipopt-slope1_N6_k0.5_v2", "slsqp-slope1_single",
                         "slsqp-slope1_N6_k0.5_v2"}) {
    EXPECT_TRUE(cells.count(id)) << id;
  }
  // Each cell's solve ran on its backend, every stage of it.
  EXPECT_TRUE(
      fs::exists(out_dir / "cells" / "slsqp-slope1_N6_k0.5_v2" / "stage1" / "summary.json"));
  for (const char* b : {"ipopt", "slsqp"}) {
    const fs::path cell = out_dir / "cells" / (std::string(b) + "-slope1_N6_k0.5_v2");
    for (const char* stage : {"stage1", "stage2"}) {
      if (!fs::exists(cell / stage / "summary.json")) continue;  // stage 1 failed: no stage 2
      const std::string summary = read_text(cell / stage / "summary.json");
      EXPECT_NE(summary.find("\"backend\": \"" + std::string(b) + "\""), std::string::npos)
          << cell / stage << ": " << summary.substr(0, 300);
    }
  }
  const std::string text = read_text(out_dir / "study.md");
  EXPECT_NE(text.find("## Backend: ipopt"), std::string::npos) << text;
  EXPECT_NE(text.find("## Backend: slsqp"), std::string::npos) << text;
  // Within a backend's section, its cells are named as a study of that backend alone would.
  EXPECT_NE(text.find("| slope1_N6_k0.5_v2 |"), std::string::npos) << text;
  const std::string table = read_text(out_dir / "study.csv");
  EXPECT_NE(table.find(",slsqp,"), std::string::npos) << table;
  nlohmann::json s;
  std::ifstream((out_dir / "study.json").string()) >> s;
  EXPECT_TRUE(s["backends"].contains("ipopt") && s["backends"].contains("slsqp")) << s.dump();
  // The command line's axis wins over the file's; a backend twice or unknown is refused.
  EXPECT_EQ(
      run("study --grid " + grid.string() + " --backends ceres,ceres --out " + t.str("x"), &out),
      2);
  EXPECT_NE(out.find("--backends"), std::string::npos) << out;
  std::ofstream(grid) << "reference: true\nbackends: [gurobi]\n";
  EXPECT_EQ(run("study --grid " + grid.string() + " --out " + t.str("x"), &out), 2);
  EXPECT_NE(out.find("grid.backends"), std::string::npos) << out;
}

TEST(Study, BadGridsAndShardsAreClearErrors) {
  TempDir t("study");
  const fs::path bad = t / "bad.yaml";
  std::string out;
  std::ofstream(bad) << "N1: [8]\nkappa_factor: [1]\nvhat_factor: [2]\ncolour: blue\n";
  EXPECT_EQ(run("study --grid " + bad.string() + " --out " + t.str("x"), &out), 2);
  EXPECT_NE(out.find("grid.colour"), std::string::npos) << out;
  std::ofstream(bad) << "N1: [1]\nkappa_factor: [1]\nvhat_factor: [2]\n";
  EXPECT_EQ(run("study --grid " + bad.string() + " --out " + t.str("x"), &out), 2);
  EXPECT_NE(out.find("grid.N1"), std::string::npos) << out;
  std::ofstream(bad) << "N1: [8]\nvhat_factor: [2]\n";
  EXPECT_EQ(run("study --grid " + bad.string() + " --out " + t.str("x"), &out), 2);
  EXPECT_NE(out.find("grid.kappa_factor"), std::string::npos) << out;
  std::ofstream(bad) << "auto: maybe\n";
  EXPECT_EQ(run("study --grid " + bad.string() + " --out " + t.str("x"), &out), 2);
  EXPECT_NE(out.find("grid.auto"), std::string::npos) << out;
  EXPECT_NE(out.find("true or false"), std::string::npos) << out;
  std::ofstream(bad) << "race: 2\n";
  EXPECT_EQ(run("study --grid " + bad.string() + " --out " + t.str("x"), &out), 2);
  EXPECT_NE(out.find("grid.race"), std::string::npos) << out;
  std::ofstream(bad) << "reference: false\n";  // nothing to solve
  EXPECT_EQ(run("study --grid " + bad.string() + " --out " + t.str("x"), &out), 2);
  EXPECT_NE(out.find("at least one kind of cell"), std::string::npos) << out;
  std::ofstream(bad) << "N1: [8\n";
  EXPECT_EQ(run("study --grid " + bad.string() + " --out " + t.str("x"), &out), 2);
  EXPECT_NE(out.find("--grid"), std::string::npos) << out;
  EXPECT_EQ(run("study --grid " + grid_file(t) + " --shard 3/2 --out /tmp/stride_study_x", &out),
            2);
  EXPECT_NE(out.find("--shard"), std::string::npos) << out;
  // Given empty it is not "no shard"; more shards than cells leave some with nothing to do.
  EXPECT_EQ(run("study --grid " + grid_file(t) + " --shard '' --out " + t.str("x"), &out), 2);
  EXPECT_NE(out.find("--shard"), std::string::npos) << out;
  EXPECT_EQ(run("study --grid " + grid_file(t) + " --shard 7/7 --out " + t.str("x"), &out), 2);
  EXPECT_NE(out.find("cells"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(t.str("x"))) << "nothing written";
  EXPECT_EQ(run("study merge /nonexistent/dir", &out), 2);
}

}  // namespace
