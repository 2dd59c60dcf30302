// Ensembles in `stride study`: a grid's `ensemble` key and the command line's --ensemble, the
// deterministic instances they make, the spread statistics, and a small study run end to end
// (the same instances whatever --jobs is, shards that merge).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "stride/study/grid.hpp"
#include "stride/study/results.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using stride::config::EnsembleOverride;
using stride::problem::ConfigError;
using stride::study::Grid;
using stride::study::parse_grid;
using stride::testing::TempDir;

const char* kSweep = "base: {N: 16}\nslopes: [0.05, 0.1]\nauto: true\n";

/// The key a grid's ConfigError names ("" when the grid is accepted).
std::string error_key(const std::string& text, const EnsembleOverride& o = {}) {
  try {
    (void)parse_grid(text, "test.yaml", {}, o);
  } catch (const ConfigError& e) {
    return e.key();
  }
  return "";
}

std::string last_set(const Grid& g, std::size_t cell, int k) {
  const auto base = stride::config::load_run_config("", g.base_sets);
  return stride::study::instance_sets(g.cells[cell], g, base, k).back();
}

TEST(StudyEnsemble, OneInstanceIsTheCellItselfAndAddsNoOverride) {
  const Grid g = parse_grid(kSweep, "test.yaml", {});
  EXPECT_EQ(g.ensemble.instances, 1);
  const auto base = stride::config::load_run_config("", g.base_sets);
  EXPECT_EQ(stride::study::instance_sets(g.cells[0], g, base, 0),
            stride::study::cell_sets(g.cells[0], g, base));
}

TEST(StudyEnsemble, InstanceKMovesTheSlopeByKTimesTheScaleRelative) {
  const Grid g = parse_grid(std::string(kSweep) + "ensemble: 3\n", "test.yaml", {});
  ASSERT_EQ(g.ensemble.instances, 3);
  EXPECT_EQ(g.ensemble.parameter, "problem.slope");
  EXPECT_EQ(g.ensemble.scale, 1e-12);
  ASSERT_EQ(g.cells.size(), 4u);
  EXPECT_EQ(g.cells[2].nominal_value, 0.1);
  // Printed with 17 digits: the instance solves exactly this double.
  const std::string set = last_set(g, 2, 2);
  ASSERT_EQ(set.rfind("problem.slope=", 0), 0u) << set;
  EXPECT_EQ(std::stod(set.substr(14)), 0.1 * (1 + 2e-12)) << set;
  EXPECT_NE(std::stod(set.substr(14)), 0.1);
  // Instance 0 solves the nominal cell: no extra override.
  const auto base = stride::config::load_run_config("", g.base_sets);
  EXPECT_EQ(stride::study::instance_sets(g.cells[2], g, base, 0),
            stride::study::cell_sets(g.cells[2], g, base));
}

TEST(StudyEnsemble, AnyRealParameterAndScaleFromTheFileOrTheCommandLine) {
  const Grid g = parse_grid(std::string(kSweep) +
                                "ensemble: {instances: 2, scale: 1e-9, parameter: "
                                "problem.contact.kappa}\n",
                            "test.yaml", {});
  EXPECT_EQ(g.ensemble.instances, 2);
  const double kappa = g.cells[0].nominal_value;
  EXPECT_GT(kappa, 0);
  const std::string set = last_set(g, 0, 1);
  ASSERT_EQ(set.rfind("problem.contact.kappa=", 0), 0u) << set;
  EXPECT_EQ(std::stod(set.substr(22)), kappa * (1 + 1e-9));
  // The command line wins over the file.
  const Grid o = parse_grid(std::string(kSweep) + "ensemble: 3\n", "test.yaml", {},
                            EnsembleOverride{5, 1e-10, "problem.T"});
  EXPECT_EQ(o.ensemble.instances, 5);
  EXPECT_EQ(o.ensemble.scale, 1e-10);
  EXPECT_EQ(o.ensemble.parameter, "problem.T");
  EXPECT_EQ(o.cells[0].nominal_value, 6.0);
}

TEST(StudyEnsemble, ThePapersGridTakesAnEnsembleFromTheCommandLine) {
  const Grid g = stride::study::make_grid("paper", {}, EnsembleOverride{3});
  EXPECT_EQ(g.ensemble.instances, 3);
  const auto base = stride::config::load_run_config("", g.base_sets);
  for (const auto& c : g.cells) {
    EXPECT_EQ(c.nominal_value, c.slope) << c.id;  // the slope each cell solves
    const std::string set = stride::study::instance_sets(c, g, base, 2).back();
    ASSERT_EQ(set.rfind("problem.slope=", 0), 0u) << c.id;
    EXPECT_EQ(std::stod(set.substr(14)), c.slope * (1 + 2e-12)) << c.id;
  }
  EXPECT_EQ(stride::study::make_grid("paper", {}).ensemble.instances, 1);
}

TEST(StudyEnsemble, BadEnsemblesAreErrorsNamingTheKey) {
  EXPECT_EQ(error_key(std::string(kSweep) + "ensemble: 0\n"), "ensemble (instances)");
  EXPECT_EQ(error_key(std::string(kSweep) + "ensemble: 100000\n"), "ensemble (instances)");
  EXPECT_EQ(error_key(std::string(kSweep) + "ensemble: 2.5\n"), "grid.ensemble");
  EXPECT_EQ(error_key(std::string(kSweep) + "ensemble: [1, 2]\n"), "grid.ensemble");
  EXPECT_EQ(error_key(std::string(kSweep) + "ensemble: {colour: 1}\n"), "grid.ensemble.colour");
  EXPECT_EQ(error_key(std::string(kSweep) + "ensemble: {scale: big}\n"), "grid.ensemble.scale");
  EXPECT_EQ(error_key(std::string(kSweep) + "ensemble: {instances: 2, scale: 0.5}\n"),
            "ensemble scale");
  EXPECT_EQ(error_key(std::string(kSweep) + "ensemble: {instances: 2, scale: -1e-12}\n"),
            "ensemble scale");
  EXPECT_EQ(error_key(std::string(kSweep) + "ensemble: {instances: 2, parameter: problem.nope}\n"),
            "ensemble parameter");
  // A list, a map, or a key whose value is 0 has nothing to perturb relatively.
  EXPECT_EQ(
      error_key(std::string(kSweep) + "ensemble: {instances: 2, parameter: problem.q_initial}\n"),
      "ensemble parameter");
  EXPECT_EQ(error_key(std::string(kSweep) + "ensemble: {instances: 2, parameter: problem}\n"),
            "ensemble parameter");
  // An integer key cannot take a perturbed value: the cell's own check says which.
  const std::string n =
      error_key(std::string(kSweep) + "ensemble: {instances: 2, parameter: problem.N}\n");
  EXPECT_NE(n.find("problem.N"), std::string::npos) << n;
  EXPECT_EQ(error_key(kSweep, EnsembleOverride{0, 0, "problem.nope"}), "ensemble parameter");
}

TEST(StudyEnsemble, SpreadIsTheMedianTheNearestRankP90AndTheWorst) {
  const auto s = [](std::vector<double> v) { return json(stride::study::spread(std::move(v))); };
  const json ten = s({10, 9, 8, 7, 6, 5, 4, 3, 2, 1});
  EXPECT_EQ(ten["median"], 5.5);
  EXPECT_EQ(ten["p90"], 9.0);
  EXPECT_EQ(ten["worst"], 10.0);
  const json eight = s({1, 2, 3, 4, 5, 6, 7, 100});
  EXPECT_EQ(eight["median"], 4.5);
  EXPECT_EQ(eight["p90"], 100.0);  // ceil(7.2) = 8th of 8
  std::vector<double> sixteen;
  for (int i = 1; i <= 16; ++i) sixteen.push_back(i);
  EXPECT_EQ(s(sixteen)["p90"], 15.0);  // ceil(14.4) = 15th of 16
  const json one = s({3});
  EXPECT_EQ(one["median"], 3.0);
  EXPECT_EQ(one["p90"], 3.0);
  EXPECT_EQ(one["worst"], 3.0);
  const json none = s({});
  EXPECT_TRUE(none["median"].is_null());
  EXPECT_TRUE(none["worst"].is_null());
}

TEST(StudyEnsemble, InstancesWriteIntoTheirOwnSiblingFolders) {
  stride::study::Cell c;
  c.id = "slope1_auto";
  const fs::path cells = "/x/cells";
  EXPECT_EQ(stride::study::run_dir(cells, c, 0, 0), cells / "slope1_auto");
  EXPECT_EQ(stride::study::run_dir(cells, c, 1, 0), cells / "slope1_auto.run2");
  EXPECT_EQ(stride::study::run_dir(cells, c, 0, 3), cells / "slope1_auto.i3");
  EXPECT_EQ(stride::study::run_dir(cells, c, 2, 3), cells / "slope1_auto.i3.run3");
}

/// id -> every instance's (status, iterations, objective): everything but the timings.
std::map<std::string, std::string> instance_outcomes(const fs::path& dir) {
  json s;
  std::ifstream((dir / "study.json").string()) >> s;
  std::map<std::string, std::string> m;
  for (const auto& c : s["cells"]) {
    std::string text;
    for (const auto& r : c.at("ensemble").at("runs")) {
      text += r["status"].get<std::string>() + " " + r["iterations"].dump() + " " +
              r["objective"].dump() + "; ";
    }
    m[c["id"].get<std::string>()] = text;
  }
  return m;
}

TEST(StudyEnsemble, AStudyOfEnsemblesIsTheSameWhateverJobsAndShardsMerge) {
  TempDir t("study_ensemble");
  const fs::path grid = t / "sweep.yaml";
  std::ofstream(grid) << "base: {N: 12}\nslopes: [0.06]\nauto: true\n";
  std::string out;
  const std::string study = "study --grid " + grid.string() + " --ensemble 3 ";
  ASSERT_EQ(stride::testing::run_stride(study + "--jobs 1 --out " + t.str("one"), &out), 0) << out;
  EXPECT_NE(out.find("6 solves"), std::string::npos) << out;
  EXPECT_NE(out.find("3 instances per cell"), std::string::npos) << out;
  ASSERT_EQ(stride::testing::run_stride(study + "--jobs 2 --out " + t.str("two"), &out), 0) << out;
  const auto whole = instance_outcomes(t / "one");
  ASSERT_EQ(whole.size(), 2u);
  EXPECT_EQ(instance_outcomes(t / "two"), whole);
  for (const char* dir : {"slope1_single.i1", "slope1_single.i2", "slope1_auto.i2"}) {
    EXPECT_TRUE(fs::exists(t / "one" / "cells" / dir / "summary.json")) << dir;
  }
  // Instance 2 solved the slope it was given.
  json config_of_i2;
  {
    std::ifstream in((t / "one" / "cells" / "slope1_single.i2" / "summary.json").string());
    in >> config_of_i2;
  }
  EXPECT_EQ(config_of_i2["parameters"]["slope"].get<double>(), 0.06 * (1 + 2e-12));
  json s;
  std::ifstream((t / "one" / "study.json").string()) >> s;
  EXPECT_EQ(s["ensemble"]["instances"], 3);
  for (const auto& c : s["cells"]) {
    const json& e = c["ensemble"];
    EXPECT_EQ(e["runs"].size(), 3u);
    EXPECT_EQ(e["instances"], 3);
    EXPECT_LE(e["cpu_s"]["median"].get<double>(), e["cpu_s"]["worst"].get<double>());
    EXPECT_EQ(e["runs"][0]["iterations"], c["iterations"]);  // instance 0 is the cell
  }
  std::ifstream csv((t / "one" / "ensemble.csv").string());
  const std::string rows((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 7);  // a header and 2 cells x 3
  std::ifstream md((t / "one" / "study.md").string());
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("## Ensembles: 3 instances per cell"), std::string::npos) << text;
  EXPECT_NE(text.find("### Against the single stage's median"), std::string::npos) << text;
  // Shards keep every instance of a cell together and merge into the whole.
  ASSERT_EQ(stride::testing::run_stride(study + "--shard 1/2 --out " + t.str("s1"), &out), 0)
      << out;
  ASSERT_EQ(stride::testing::run_stride(study + "--shard 2/2 --out " + t.str("s2"), &out), 0)
      << out;
  ASSERT_EQ(
      stride::testing::run_stride(
          "study merge " + t.str("s1") + " " + t.str("s2") + " --out " + t.str("merged"), &out),
      0)
      << out;
  EXPECT_EQ(instance_outcomes(t / "merged"), whole);
  // Shards of different ensembles do not merge.
  ASSERT_EQ(
      stride::testing::run_stride(
          "study --grid " + grid.string() + " --ensemble 2 --shard 1/2 --out " + t.str("e2"), &out),
      0)
      << out;
  EXPECT_EQ(stride::testing::run_stride(
                "study merge " + t.str("s2") + " " + t.str("e2") + " --out " + t.str("bad"), &out),
            2);
  EXPECT_NE(out.find("the same ensemble"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "bad"));
}

TEST(StudyEnsemble, BadEnsembleOptionsAreClearErrors) {
  TempDir t("study_ensemble");
  const fs::path grid = t / "sweep.yaml";
  std::ofstream(grid) << kSweep;
  std::string out;
  const std::string study = "study --grid " + grid.string() + " --out " + t.str("x") + " ";
  EXPECT_NE(stride::testing::run_stride(study + "--ensemble 0", &out), 0);
  EXPECT_NE(out.find("--ensemble"), std::string::npos) << out;
  EXPECT_NE(stride::testing::run_stride(study + "--ensemble 2 --ensemble-scale 0", &out), 0);
  EXPECT_NE(out.find("--ensemble-scale"), std::string::npos) << out;
  EXPECT_EQ(
      stride::testing::run_stride(study + "--ensemble 2 --ensemble-parameter problem.nope", &out),
      2);
  EXPECT_NE(out.find("ensemble parameter"), std::string::npos) << out;
  EXPECT_NE(out.find("problem.nope"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "x"));
}

}  // namespace
