// solver.option_file: a file that is not there, or that Ipopt would not take, is an error naming
// the key and the file; options given with --set win over the file (the command line is the
// user's last word, as in every CLI).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using stride::testing::quote;
using stride::testing::run_stride;
using stride::testing::TempDir;

nlohmann::json summary(const fs::path& dir) {
  nlohmann::json s;
  std::ifstream(dir / "summary.json") >> s;
  return s;
}

/// Regression: a missing option file was ignored and the solve went on without a word.
TEST(OptionFile, AMissingFileIsAnErrorNamingTheKeyAndTheFile) {
  TempDir t("optfile");
  std::string out;
  EXPECT_EQ(run_stride("solve --quiet --set problem.N=10 --set solver.option_file=/no/such/file "
                       "--out " +
                           quote(t.str("o")),
                       &out),
            2)
      << out;
  EXPECT_NE(out.find("solver.option_file"), std::string::npos) << out;
  EXPECT_NE(out.find("/no/such/file"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "o"));
}

TEST(OptionFile, AnOptionIpoptRejectsNamesTheFileAndTheLine) {
  TempDir t("optfile");
  const fs::path opt = t / "ipopt.opt";
  std::ofstream(opt) << "# a comment\ntol 1e-7\nno_such_option 3\n";
  std::string out;
  EXPECT_EQ(run_stride("solve --quiet --set problem.N=10 --set solver.option_file=" +
                           quote(opt.string()) + " --out " + quote(t.str("o")),
                       &out),
            2)
      << out;
  EXPECT_NE(out.find("solver.option_file"), std::string::npos) << out;
  EXPECT_NE(out.find(opt.string() + ":3"), std::string::npos) << out;
  EXPECT_NE(out.find("no_such_option"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "o"));
}

/// Regression: the file overrode the command line.
TEST(OptionFile, ABinaryFileIsSaidToBeOneNotEchoed) {
  TempDir t("optfile");
  const fs::path opt = t / "garbage.opt";
  std::ofstream(opt, std::ios::binary) << "tol 1e-7\r\nmax_iter \x01\x9b\xff\x7f 3\n";
  std::string out;
  EXPECT_EQ(run_stride("solve --quiet --set problem.N=10 --set solver.option_file=" +
                           quote(opt.string()) + " --out " + quote(t.str("o")),
                       &out),
            2)
      << out;
  EXPECT_NE(out.find("garbage.opt:2: byte 0x01 is not text"), std::string::npos) << out;
  for (const char c : out) {
    const unsigned char u = static_cast<unsigned char>(c);
    EXPECT_TRUE(u == '\n' || (u >= 0x20 && u < 0x7f)) << "raw byte " << int(u) << " in: " << out;
  }
  EXPECT_FALSE(fs::exists(t / "o"));
}

TEST(OptionFile, TheFileIsReadAndSetWinsOverIt) {
  TempDir t("optfile");
  const fs::path opt = t / "ipopt.opt";
  std::ofstream(opt) << "max_iter 2   # stop early\nmu_strategy \"adaptive\"\n";
  std::string out;
  EXPECT_EQ(run_stride("solve --quiet --set problem.N=10 --set solver.option_file=" +
                           quote(opt.string()) + " --out " + quote(t.str("file")),
                       &out),
            1)
      << out;
  EXPECT_EQ(summary(t / "file")["iterations"].get<int>(), 2);
  EXPECT_EQ(run_stride(
                "solve --quiet --set problem.N=10 --set solver.option_file=" + quote(opt.string()) +
                    " --set solver.ipopt.max_iter=3 --out " + quote(t.str("set")),
                &out),
            1)
      << out;
  EXPECT_EQ(summary(t / "set")["iterations"].get<int>(), 3);
}

TEST(OptionFile, OnlyIpoptReadsOne) {
  TempDir t("optfile");
  const fs::path opt = t / "ipopt.opt";
  std::ofstream(opt) << "tol 1e-7\n";
  std::string out;
  EXPECT_EQ(run_stride("solve --quiet --set solver.backend=slsqp --set solver.option_file=" +
                           quote(opt.string()) + " --out " + quote(t.str("o")),
                       &out),
            2)
      << out;
  EXPECT_NE(out.find("solver.option_file"), std::string::npos) << out;
}

}  // namespace
