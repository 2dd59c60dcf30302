// `stride compare` on tiny grids: every (instance, start, solver) gets a row, the near starts
// are Ipopt optima with multipliers, a backend that declines a size says why, bad input is a
// clear error, a suite file runs.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using stride::testing::quote;
using stride::testing::read_text;
using stride::testing::run_stride;

fs::path fresh(const std::string& name) {
  const fs::path p = stride::testing::process_dir() / ("compare_" + name);
  fs::remove_all(p);
  return p;
}

nlohmann::json read_json(const fs::path& p) {
  nlohmann::json j;
  std::ifstream(p) >> j;
  return j;
}

TEST(Compare, EveryStartSizeAndSolverGetsARow) {
  const fs::path out = fresh("rows");
  std::string log;
  const int code = run_stride(
      "compare --sizes 6,8 --backends ipopt,ceres --time-limit 20 --out " + out.string(), &log);
  ASSERT_EQ(code, 0) << log;
  const nlohmann::json j = read_json(out / "compare.json");
  ASSERT_EQ(j["runs"].size(), 8u);  // 2 starts x 2 sizes x 2 solvers
  for (const auto& r : j["runs"]) {
    EXPECT_TRUE(r.contains("status") && r.contains("wall_s") && r.contains("cpu_s") &&
                r.contains("iterations") && r.contains("constraint_violation") &&
                r.contains("solved"))
        << r.dump();
    EXPECT_TRUE(r["backend"] == "ipopt" || r["backend"] == "ceres");
    EXPECT_EQ(r["n_variables"], r["N"] == 6 ? 66 : 86);
    EXPECT_TRUE(fs::exists(out / "runs" /
                           ("reference_N" + std::to_string(r["N"].get<int>()) + "_i0_" +
                            r["start"].get<std::string>() + "_" + r["solver"].get<std::string>()) /
                           "trajectory.csv"));
  }
  // compare.csv: a header and a row per solve.
  std::istringstream csv(read_text(out / "compare.csv"));
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 9);
  const std::string md = read_text(out / "compare.md");
  EXPECT_NE(md.find("## Solved, by start"), std::string::npos) << md;
  EXPECT_NE(md.find("| ipopt | naive |"), std::string::npos) << md;  // the convergence map
  EXPECT_TRUE(fs::exists(out / "profile.csv"));
  EXPECT_TRUE(fs::exists(out / "profile.png"));
  EXPECT_TRUE(fs::exists(out / "convergence.png"));
}

TEST(Compare, NearStartsAreNeighbouringOptimaWithMultipliers) {
  const fs::path out = fresh("near");
  std::string log;
  const int code = run_stride(
      "compare --sizes 20 --backends ipopt --starts naive,near_kappa,near_coarse,near_distance,"
      "near_T --time-limit 30 --quiet --out " +
          out.string(),
      &log);
  ASSERT_EQ(code, 0) << log;
  const nlohmann::json j = read_json(out / "compare.json");
  ASSERT_EQ(j["runs"].size(), 5u);
  int naive_iterations = 0;
  for (const auto& r : j["runs"]) {
    if (r["start"] == "naive") naive_iterations = r["iterations"];
  }
  for (const auto& r : j["runs"]) {
    if (r["start"] == "naive") continue;
    EXPECT_EQ(r["start_status"], "converged") << r.dump();
    EXPECT_TRUE(r["solved"].get<bool>()) << r.dump();
    // A neighbour's optimum with its multipliers, and Ipopt told it is near: fewer iterations
    // than from the naive guess.
    EXPECT_LT(r["iterations"].get<int>(), naive_iterations) << r.dump();
  }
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
  const std::string md = read_text(out / "compare.md");
  EXPECT_NE(md.find("| slsqp | refused | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("memory_limit_mb"), std::string::npos) << md;
}

TEST(Compare, BadInputIsAClearErrorAndWritesNothing) {
  for (const std::string& args : std::vector<std::string>{
           "--backends gurobi", "--sizes 1", "--set solver.ceres.no_such=1", "--starts warm",
           "--set problem.colour=red", "--starts near_coarse --sizes 3", "--ensemble 0",
           "--suite " + quote(STRIDE_SOURCE_DIR "/bench/suites/solvers.yaml"),  // with --sizes
           "--set solver.slsqp.stop_rule=never --backends slsqp"}) {
    const fs::path out = fresh("bad");
    std::string log;
    EXPECT_EQ(run_stride("compare --sizes 6 " + args + " --out " + out.string(), &log), 2)
        << args << ": " << log;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST(Compare, RowsFromARelaxedStartThatDidNotConvergeSaySo) {
  // The relaxed start is Ipopt's solve with the user's Ipopt settings: two iterations cannot
  // converge it, and the report must say so.
  const fs::path out = fresh("unconverged_start");
  std::string log;
  const int code = run_stride(
      "compare --sizes 6 --backends ceres --starts relaxed --set solver.ipopt.max_iter=2 "
      "--time-limit 20 --quiet --out " +
          out.string(),
      &log);
  ASSERT_EQ(code, 0) << log;
  const nlohmann::json j = read_json(out / "compare.json");
  ASSERT_EQ(j["runs"].size(), 1u);
  EXPECT_EQ(j["runs"][0]["start_status"], "max_iterations") << j.dump(2);
  const std::string md = read_text(out / "compare.md");
  EXPECT_NE(md.find("Starts whose Ipopt solve did not converge"), std::string::npos) << md;
  EXPECT_NE(md.find("reference N 6 #0 relaxed (max_iterations)"), std::string::npos) << md;
}

TEST(Compare, ASuiteFileRunsEveryModelSizeInstanceStartAndSolver) {
  stride::testing::TempDir dir("compare_suite");
  const fs::path suite = dir.path() / "suite.yaml";
  std::ofstream(suite) << "models:\n"
                          "  prr: {}\n"
                          "  cart: {config: " STRIDE_SOURCE_DIR
                          "/examples/cart-double-pendulum.yaml,\n"
                          "         ensemble: {parameter: problem.distance}}\n"
                          "N: [6]\n"
                          "starts: [naive, near_T]\n"
                          "ensemble: 2\n"
                          "solvers: [ipopt, {name: ceres-loose, backend: ceres,\n"
                          "                  options: {constraint_tol: 1e-6}}]\n"
                          "time_limit: 20\n";
  const fs::path out = dir.path() / "out";
  std::string log;
  ASSERT_EQ(run_stride("compare --suite " + quote(suite.string()) + " --quiet --out " +
                           quote(out.string()),
                       &log),
            0)
      << log;
  const nlohmann::json j = read_json(out / "compare.json");
  ASSERT_EQ(j["runs"].size(), 16u);  // 2 models x 2 instances x 2 starts x 2 solvers
  int cart = 0;
  for (const auto& r : j["runs"]) {
    if (r["model"] == "cart") {
      ++cart;
      // Instance 1 moved the cart's distance (1 m) by 1e-12.
      EXPECT_DOUBLE_EQ(r["parameter_value"].get<double>(), r["instance"] == 0 ? 1.0 : 1.0 + 1e-12);
    }
  }
  EXPECT_EQ(cart, 8);
  EXPECT_NE(read_text(out / "compare.md").find("ceres-loose"), std::string::npos);
}

}  // namespace
