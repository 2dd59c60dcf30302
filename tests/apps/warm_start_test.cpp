// Warm starts from a trajectory.csv, end to end through `stride solve`: a file of another grid
// under every multi-stage strategy (each stage gets the start moved onto its own grid), files
// written by other tools (CRLF line ends, a UTF-8 BOM), and headers that differ, said plainly.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using stride::testing::quote;
using stride::testing::run_stride;
using stride::testing::TempDir;

/// A converged N = 20 trajectory.csv, made once for the whole suite.
std::string coarse_trajectory(const TempDir& t) {
  const fs::path dir = t / "coarse";
  std::string out;
  EXPECT_EQ(
      run_stride("solve --quiet --no-pictures --set problem.N=20 --out " + quote(dir.string()),
                 &out),
      0)
      << out;
  return (dir / "trajectory.csv").string();
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Regression: a warm start of N = 20 handed to a N = 40 two-stage solve was copied whole into
/// the N = 20 first stage's buffer ("double free or corruption").
TEST(WarmStart, AnotherGridUnderEveryStrategyIsMovedOntoEachStage) {
  TempDir t("warm");
  const std::string csv = coarse_trajectory(t);
  for (const std::string strategy : {"two-stage", "auto", "single"}) {
    const fs::path dir = t / ("out_" + strategy);
    std::string out;
    const int code = run_stride("solve --quiet --no-pictures --strategy " + strategy +
                                    " --set problem.N=40 --set warm_start=" + quote(csv) +
                                    " --out " + quote(dir.string()),
                                &out);
    EXPECT_TRUE(code == 0 || code == 1) << strategy << "\n" << out;  // a result, never a crash
    EXPECT_TRUE(fs::exists(dir / "summary.json")) << strategy << "\n" << out;
  }
  // A continuation whose first stage is coarser than the file.
  const fs::path cfg = t / "cont.yaml";
  std::ofstream(cfg) << "problem: {N: 40}\nstrategy:\n  type: continuation\n  stages:\n"
                        "    - {N: 10}\n";
  std::string out;
  const int code = run_stride("solve --quiet --no-pictures " + quote(cfg.string()) +
                                  " --set warm_start=" + quote(csv) + " --out " +
                                  quote((t / "out_cont").string()),
                              &out);
  EXPECT_TRUE(code == 0 || code == 1) << out;
}

std::string with_crlf(const std::string& text, bool bom) {
  std::string s = bom ? "\xEF\xBB\xBF" : "";
  for (char c : text) s += c == '\n' ? std::string("\r\n") : std::string(1, c);
  return s;
}

/// Regression: Python's csv module writes CRLF (RFC 4180); the header was then refused with a
/// message that showed the same header twice.
TEST(WarmStart, CrlfLineEndsAndAByteOrderMarkAreRead) {
  TempDir t("warm");
  const std::string text = read(coarse_trajectory(t));
  for (const bool bom : {false, true}) {
    const fs::path csv = t / (bom ? "bom.csv" : "crlf.csv");
    std::ofstream(csv, std::ios::binary) << with_crlf(text, bom);
    std::string out;
    EXPECT_EQ(
        run_stride("solve --quiet --set problem.N=20 --set warm_start=" + quote(csv.string()) +
                       " --out " + quote((t / "o").string() + (bom ? "b" : "c")),
                   &out),
        0)
        << out;
  }
}

TEST(WarmStart, AHeaderThatDiffersNamesTheFirstDifferentColumnWithInvisiblesShown) {
  TempDir t("warm");
  const fs::path csv = t / "tab.csv";
  std::ofstream(csv) << "t,q1,q2,q3\t,qd1,qd2,qd3,u2,u3,ft,fn\n0,0,0,0,0,0,0,0,0,0,0\n";
  std::string out;
  EXPECT_EQ(run_stride("solve --quiet --set warm_start=" + quote(csv.string()) + " --out " +
                           quote((t / "o").string()),
                       &out),
            2)
      << out;
  EXPECT_NE(out.find("column 4"), std::string::npos) << out;
  EXPECT_NE(out.find("q3\\t"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "o"));
}

/// A relative warm_start in a configuration file means beside that file, wherever stride runs
/// from; the config.yaml a run saves names it absolutely, so it runs again from anywhere.
TEST(WarmStart, ARelativePathInAConfigFileIsBesideTheFile) {
  TempDir t("warm");
  const fs::path dir = t / "project";
  fs::create_directories(dir);
  fs::copy_file(coarse_trajectory(t), dir / "coarse.csv");
  std::ofstream(dir / "config.yaml") << "problem: {N: 20}\nwarm_start: coarse.csv\n";
  const fs::path out = t / "o";
  std::string text;
  ASSERT_EQ(run_stride("solve --quiet --no-pictures " + quote((dir / "config.yaml").string()) +
                           " --out " + quote(out.string()),
                       &text),
            0)
      << text;
  std::ifstream saved(out / "config.yaml");
  const std::string yaml((std::istreambuf_iterator<char>(saved)), {});
  EXPECT_NE(yaml.find(fs::absolute(dir / "coarse.csv").lexically_normal().string()),
            std::string::npos)
      << yaml;
  EXPECT_EQ(run_stride("solve --quiet --no-pictures " + quote((out / "config.yaml").string()) +
                           " --out " + quote((t / "again").string()),
                       &text),
            0)
      << text;
}

}  // namespace
