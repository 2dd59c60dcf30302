// The study's report, rendered from fixed cell results, byte for byte: `stride study merge` over
// a committed study directory (tests/apps/data/<name>/: grid.json and each run's summary.json,
// trimmed to the fields the report reads) must write the committed study.md, study.csv and
// study.json (tests/apps/data/<name>_expected/). Splitting or reworking the report code may not
// change a byte of it. A deliberate change of the report regenerates the expected files with
// `stride study merge` over a copy of the fixture (grid.json's grid as an absolute path), then
// copying study.md, study.csv and study.json into tests/apps/data/<name>_expected/.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using stride::testing::quote;
using stride::testing::run_stride;

const fs::path kData = fs::path(STRIDE_SOURCE_DIR) / "tests/apps/data";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A copy of the fixture whose grid.json names its grid file by absolute path (a grid file is
/// read again at merge time, relative to the working directory).
fs::path fixture_copy(const std::string& name) {
  const fs::path copy = stride::testing::process_dir() / ("stride_test_report_" + name);
  fs::remove_all(copy);
  fs::copy(kData / name, copy, fs::copy_options::recursive);
  nlohmann::json grid;
  std::ifstream(copy / "grid.json") >> grid;
  if (grid["grid"] != "paper") {
    grid["grid"] = (fs::path(STRIDE_SOURCE_DIR) / grid["grid"].get<std::string>()).string();
    std::ofstream(copy / "grid.json") << grid.dump(2) << "\n";
  }
  return copy;
}

void expect_report_unchanged(const std::string& name, const std::vector<std::string>& files = {
                                                          "study.md", "study.csv", "study.json"}) {
  const fs::path input = fixture_copy(name);
  const fs::path out = stride::testing::process_dir() / ("stride_test_report_" + name + "_out");
  fs::remove_all(out);
  std::string output;
  const int code =
      run_stride("study merge " + quote(input.string()) + " --out " + quote(out.string()), &output);
  ASSERT_EQ(code, 0) << output;
  for (const std::string& file : files) {
    EXPECT_EQ(read_text(out / file), read_text(kData / (name + "_expected") / file))
        << name << ": " << file << " differs from the committed one";
  }
}

TEST(StudyReport, ThePaperGridsReportIsByteForByteTheCommittedOne) {
  expect_report_unchanged("study_paper");
}

TEST(StudyReport, AGridOfOnesOwnWithAutoCellsIsByteForByteTheCommittedOne) {
  expect_report_unchanged("study_slopes");
}

// Four instances per cell, one of which failed (slope1_auto.i3) and one left no summary
// (slope2_single.i2): the ensemble section, its judgement of auto, and ensemble.csv.
TEST(StudyReport, AnEnsembleStudysReportIsByteForByteTheCommittedOne) {
  expect_report_unchanged("study_ensemble",
                          {"study.md", "study.csv", "study.json", "ensemble.csv"});
}

}  // namespace
