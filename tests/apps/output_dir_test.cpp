// --out never takes what stride did not write: a directory holding anything else is refused
// (exit 2, the directory named, nothing touched), an earlier stride output is replaced whole.

#include "stride/io/output_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"
#include "stride/problem/config_error.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using stride::io::OutputDir;
using stride::testing::quote;
using stride::testing::run_stride;
using stride::testing::TempDir;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Everything beside `dir` whose name starts with dir's name and ".tmp": leftovers.
int leftovers(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir.parent_path())) {
    const std::string name = e.path().filename().string();
    n += name.rfind(dir.filename().string() + ".", 0) == 0;
  }
  return n;
}

TEST(OutputDir, ANewDirectoryAppearsWholeOnCommit) {
  TempDir t("outdir");
  const fs::path target = t / "run";
  {
    OutputDir out(target);
    write(out.file("a.txt"), "a");
    write(out.file("sub/b.txt"), "b");
    EXPECT_FALSE(fs::exists(target));  // nothing visible before the commit
    out.commit();
  }
  EXPECT_EQ(read(target / "a.txt"), "a");
  EXPECT_EQ(read(target / "sub/b.txt"), "b");
  EXPECT_EQ(leftovers(target), 0);
}

TEST(OutputDir, AnUncommittedDirectoryLeavesNothing) {
  TempDir t("outdir");
  {
    OutputDir out(t / "run");
    write(out.file("a.txt"), "a");
  }
  EXPECT_TRUE(fs::is_empty(t.path()));
}

TEST(OutputDir, AnEarlierOutputIsReplacedWhole) {
  TempDir t("outdir");
  const fs::path target = t / "run";
  {
    OutputDir out(target);
    write(out.file("old.txt"), "old");
    write(out.file("stage1/x.csv"), "x");
    out.commit();
  }
  {
    OutputDir out(target);
    write(out.file("new.txt"), "new");
    out.commit();
  }
  EXPECT_EQ(read(target / "new.txt"), "new");
  EXPECT_FALSE(fs::exists(target / "old.txt"));
  EXPECT_FALSE(fs::exists(target / "stage1"));
  EXPECT_EQ(leftovers(target), 0);
}

TEST(OutputDir, ADirectoryWithFilesStrideDidNotWriteIsRefusedAndLeftAlone) {
  TempDir t("outdir");
  const fs::path target = t / "mine";
  write(target / "thesis.tex", "years of work");
  write(target / "data/raw.bin", "raw");
  try {
    OutputDir out(target);
    FAIL() << "a directory of the user's was accepted";
  } catch (const stride::problem::ConfigError& e) {
    EXPECT_EQ(e.key(), "--out");
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(target / "thesis.tex"), "years of work");
  EXPECT_EQ(read(target / "data/raw.bin"), "raw");
  EXPECT_EQ(leftovers(target), 0);
}

TEST(OutputDir, AnEarlierOutputWithAUsersFileAddedIsRefused) {
  TempDir t("outdir");
  const fs::path target = t / "run";
  {
    OutputDir out(target);
    write(out.file("summary.json"), "{}");
    out.commit();
  }
  write(target / "notes.txt", "my notes");
  EXPECT_THROW(OutputDir{target}, stride::problem::ConfigError);
  EXPECT_EQ(read(target / "notes.txt"), "my notes");
  EXPECT_TRUE(fs::exists(target / "summary.json"));
}

TEST(OutputDir, TheCurrentDirectoryAFileAndASymlinkAreRefused) {
  TempDir t("outdir");
  write(t / "file.txt", "x");
  EXPECT_THROW(OutputDir{t / "file.txt"}, stride::problem::ConfigError);
  fs::create_directory(t / "real");
  fs::create_directory_symlink(t / "real", t / "link");
  EXPECT_THROW(OutputDir{t / "link"}, stride::problem::ConfigError);
  // An empty current directory: refused for being the current directory, not for what it holds.
  fs::create_directories(t / "empty/inner");
  const fs::path cwd = fs::current_path();
  fs::current_path(t / "empty/inner");
  for (const char* here : {".", "..", "./"}) {
    try {
      OutputDir out{here};
      ADD_FAILURE() << here << " was accepted";
    } catch (const stride::problem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("current directory"), std::string::npos) << e.what();
    }
  }
  fs::current_path(cwd);
  EXPECT_TRUE(fs::exists(t / "empty/inner"));
  EXPECT_EQ(read(t / "file.txt"), "x");
  EXPECT_TRUE(fs::is_symlink(t / "link"));
}

TEST(OutputDir, AnEmptyDirectoryIsUsedAndATrailingSlashIsTheSameDirectory) {
  TempDir t("outdir");
  fs::create_directory(t / "empty");
  {
    OutputDir out(t.str("empty") + "/");
    write(out.file("a.txt"), "a");
    out.commit();
  }
  EXPECT_EQ(read(t / "empty/a.txt"), "a");
  EXPECT_EQ(leftovers(t / "empty"), 0);
}

TEST(OutputDir, ADirectoryBesideTheTargetThatLooksLikeATemporaryOneIsNotTouched) {
  TempDir t("outdir");
  // Today's temporary names are random; a user's folder with an old-style name stays.
  write(t / ("run.tmp-" + std::to_string(::getpid())) / "keep.txt", "keep");
  {
    OutputDir out(t / "run");
    write(out.file("a.txt"), "a");
    out.commit();
  }
  EXPECT_EQ(read(t / ("run.tmp-" + std::to_string(::getpid())) / "keep.txt"), "keep");
}

// The defect as a user met it: `stride solve --out DIR` on a folder of theirs.
TEST(OutputDirCommand, SolveRefusesAFolderOfTheUsersBeforeSolvingAndTouchesNothing) {
  TempDir t("outcmd");
  const fs::path mine = t / "my results";
  write(mine / "paper.pdf", "pdf");
  write(mine / "old/run.csv", "csv");
  std::string out;
  EXPECT_EQ(run_stride("solve --quiet --set problem.N=10 --out " + quote(mine.string()), &out), 2)
      << out;
  EXPECT_NE(out.find("--out"), std::string::npos) << out;
  EXPECT_NE(out.find(mine.string()), std::string::npos) << out;
  EXPECT_EQ(out.find("stride solve [solve]"), std::string::npos) << "solved before refusing";
  EXPECT_EQ(read(mine / "paper.pdf"), "pdf");
  EXPECT_EQ(read(mine / "old/run.csv"), "csv");
  EXPECT_EQ(leftovers(mine), 0);
}

TEST(OutputDirCommand, EveryCommandRefusesAFolderOfTheUsers) {
  TempDir t("outcmd");
  const fs::path mine = t / "mine";
  write(mine / "keep.txt", "keep");
  const std::string grid = (t / "grid.yaml").string();
  write(grid, "base: {N: 10}\n");
  for (const std::string& cmd :
       {std::string("solve --quiet --set problem.N=10"), std::string("ad-demo --stages 4"),
        std::string("compare --quiet --sizes 10 --backends ipopt --starts naive"),
        "study --grid " + quote(grid)}) {
    std::string out;
    EXPECT_EQ(run_stride(cmd + " --out " + quote(mine.string()), &out), 2) << cmd << "\n" << out;
    EXPECT_NE(out.find(mine.string()), std::string::npos) << cmd << "\n" << out;
    EXPECT_EQ(read(mine / "keep.txt"), "keep") << cmd;
    EXPECT_EQ(fs::directory_iterator(mine) != fs::directory_iterator(), true);
  }
  std::string out;
  EXPECT_EQ(
      run_stride("study merge " + quote(mine.string()) + " --out " + quote(mine.string()), &out), 2)
      << out;
  EXPECT_EQ(read(mine / "keep.txt"), "keep");
}

TEST(OutputDirCommand, SolveReplacesItsOwnEarlierOutputInAPathWithSpaces) {
  TempDir t("outcmd");
  const fs::path dir = t / "a dir; with $pace";
  std::string out;
  ASSERT_EQ(run_stride("solve --quiet --set problem.N=10 --out " + quote(dir.string()), &out), 0)
      << out;
  if (out.find("python3 with matplotlib not found") == std::string::npos) {
    EXPECT_EQ(out.find("skipped"), std::string::npos) << out;  // the pictures were drawn too
  }
  ASSERT_EQ(run_stride("solve --quiet --set problem.N=12 --out " + quote(dir.string()), &out), 0)
      << out;
  EXPECT_NE(read(dir / "summary.json").find("\"N\": 12"), std::string::npos);
  EXPECT_EQ(leftovers(dir), 0);
}

}  // namespace
