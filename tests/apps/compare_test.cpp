// `stride compare` on tiny grids: every (start, N, backend) gets a row, a backend that declines a
// size says why in the table, bad input is a clear error.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using stride::testing::run_stride;

fs::path fresh(const std::string& name) {
  const fs::path p = stride::testing::process_dir() / ("compare_" + name);
  fs::remove_all(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Compare, EveryStartSizeAndBackendGetsARow) {
  const fs::path out = fresh("rows");
  std::string log;
  const int code = run_stride(
      "compare --sizes 6,8 --backends ipopt,ceres --time-limit 20 --out " + out.string(), &log);
  ASSERT_EQ(code, 0) << log;
  nlohmann::json j;
  std::ifstream(out / "compare.json") >> j;
  ASSERT_EQ(j["runs"].size(), 8u);  // 2 starts x 2 sizes x 2 backends
  for (const auto& r : j["runs"]) {
    EXPECT_TRUE(r.contains("status") && r.contains("wall_s") && r.contains("cpu_s") &&
                r.contains("iterations") && r.contains("constraint_violation"))
        << r.dump();
    EXPECT_TRUE(r["backend"] == "ipopt" || r["backend"] == "ceres");
    EXPECT_EQ(r["n_variables"], r["N"] == 6 ? 66 : 86);
    EXPECT_TRUE(
        fs::exists(out / "runs" /
                   (r["start"].get<std::string>() + "_N" + std::to_string(r["N"].get<int>()) + "_" +
                    r["backend"].get<std::string>()) /
                   "trajectory.csv"));
  }
  const std::string md = read(out / "compare.md");
  EXPECT_NE(md.find("| naive | 6 | 66 | ipopt |"), std::string::npos) << md;
  EXPECT_NE(md.find("| relaxed | 8 | 86 | ceres |"), std::string::npos) << md;
}

TEST(Compare, ABackendThatDeclinesASizeSaysWhyInTheTable) {
  const fs::path out = fresh("refused");
  std::string log;
  const int code = run_stride(
      "compare --sizes 8 --backends slsqp --starts naive --set solver.slsqp.memory_limit_mb=0.01 "
      "--out " +
          out.string(),
      &log);
  ASSERT_EQ(code, 0) << log;
  const std::string md = read(out / "compare.md");
  EXPECT_NE(md.find("| refused |"), std::string::npos) << md;
  EXPECT_NE(md.find("memory_limit_mb"), std::string::npos) << md;
}

TEST(Compare, BadInputIsAClearErrorAndWritesNothing) {
  for (const std::string args : {"--backends gurobi", "--sizes 1", "--set solver.ceres.no_such=1",
                                 "--starts warm", "--set problem.colour=red"}) {
    const fs::path out = fresh("bad");
    std::string log;
    EXPECT_EQ(run_stride("compare --sizes 6 " + args + " --out " + out.string(), &log), 2)
        << args << ": " << log;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace

namespace {

TEST(Compare, RowsFromARelaxedStartThatDidNotConvergeSaySo) {
  // The relaxed start is Ipopt's solve with the user's Ipopt settings: two iterations cannot
  // converge it, and every row that starts from it must say so.
  const fs::path out = fresh("unconverged_start");
  std::string log;
  const int code = run_stride(
      "compare --sizes 6 --backends ceres --starts relaxed --set solver.ipopt.max_iter=2 "
      "--time-limit 20 --quiet --out " +
          out.string(),
      &log);
  ASSERT_EQ(code, 0) << log;
  nlohmann::json j;
  std::ifstream(out / "compare.json") >> j;
  ASSERT_EQ(j["runs"].size(), 1u);
  EXPECT_EQ(j["runs"][0]["start_status"], "max_iterations") << j.dump(2);
  const std::string md = read(out / "compare.md");
  EXPECT_NE(md.find("start not converged (Ipopt's relaxed solve: max_iterations)"),
            std::string::npos)
      << md;
}

}  // namespace
