// `stride compare` on tiny grids: every (instance, start, solver) gets a row, the near starts
// are Ipopt optima with multipliers, a backend that declines a size says why, bad input is a
// clear error, a suite file runs; every row is judged by the common first-order test, a strategy
// entrant runs on its own backend alone, names cannot lead out of --out, a problem solved at its
// start is counted nowhere.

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
  EXPECT_NE(md.find("| slsqp | not converged: refused | 1 |"), std::string::npos) << md;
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

TEST(Compare, EveryRowIsJudgedByTheCommonTestBesideItsSolversOwnWord) {
  // Loose own tests: Ceres's subproblem tolerance 1 ends it far from stationary.
  const fs::path out = fresh("common_test");
  std::string log;
  ASSERT_EQ(run_stride("compare --sizes 8 --backends ipopt,ceres --starts near_kappa --time-limit "
                       "20 --set solver.ceres.optimality_tol=1 --quiet --out " +
                           out.string(),
                       &log),
            0)
      << log;
  const nlohmann::json j = read_json(out / "compare.json");
  ASSERT_EQ(j["runs"].size(), 2u);
  for (const auto& r : j["runs"]) {
    ASSERT_TRUE(r["kkt_residual"].is_number()) << r.dump();
    // Solved means the common test passed: feasible and first-order optimal.
    EXPECT_EQ(r["solved"].get<bool>(), r["kkt_passed"].get<bool>()) << r.dump();
    if (r["solved"].get<bool>()) {
      EXPECT_LE(r["kkt_residual"].get<double>(), 1e-6);
      EXPECT_LE(r["constraint_violation"].get<double>(), 1e-6);
    }
    if (r["solver"] == "ipopt") {
      EXPECT_EQ(r["verdict"], "solved") << r.dump();
      EXPECT_DOUBLE_EQ(r["objective_ratio"].get<double>(), 1.0);  // the only solved: the best
    } else {
      EXPECT_TRUE(r["converged_own_test"].get<bool>()) << r.dump();
      EXPECT_FALSE(r["solved"].get<bool>()) << r.dump();
      EXPECT_EQ(r["verdict"], "own test only");
      EXPECT_GT(r["kkt_residual"].get<double>(), 1e-6);
      EXPECT_TRUE(r["objective_ratio"].is_null());
    }
  }
  const std::string md = read_text(out / "compare.md");
  EXPECT_NE(md.find("| ceres | 1 | 1 | 0 | 1 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("own test only: converged"), std::string::npos) << md;
  const std::string csv = read_text(out / "compare.csv");
  EXPECT_NE(csv.find(",kkt_residual,"), std::string::npos);
  EXPECT_NE(csv.find(",objective_ratio,"), std::string::npos);
}

TEST(Compare, AStrategyEntrantRunsOnItsOwnBackendAloneFromTheNaiveGuess) {
  stride::testing::TempDir dir("compare_strategy");
  const fs::path suite = dir.path() / "suite.yaml";
  std::ofstream(suite) << "models: {prr: {}}\n"
                          "N: [8]\n"
                          "starts: [naive, near_T]\n"
                          "solvers: [ceres, {name: slsqp-auto, backend: slsqp, strategy: auto},\n"
                          "          {name: ceres-2s, backend: ceres,\n"
                          "           strategy: {type: two-stage, stage1: {N: 4}}}]\n"
                          "time_limit: 30\n";
  const fs::path out = dir.path() / "out";
  std::string log;
  ASSERT_EQ(run_stride("compare --suite " + quote(suite.string()) + " --quiet --out " +
                           quote(out.string()),
                       &log),
            0)
      << log;
  const nlohmann::json j = read_json(out / "compare.json");
  ASSERT_EQ(j["runs"].size(), 4u);  // ceres from both starts, each strategy from naive only
  for (const auto& r : j["runs"]) {
    if (r["solver"] == "ceres") {
      EXPECT_EQ(r["stages"], 1);
      continue;
    }
    EXPECT_EQ(r["start"], "naive") << r.dump();
    // No Ipopt solve inside: every stage ran on the entrant's own backend.
    EXPECT_EQ(r["stage_backends"], nlohmann::json::array({r["backend"]})) << r.dump();
    // auto's chain on N = 8: its coarse and tightening stages, then a direct solve.
    if (r["solver"] == "slsqp-auto") {
      EXPECT_GT(r["stages"].get<int>(), 3) << r.dump();
      EXPECT_TRUE(fs::exists(out / "runs" / "prr_N8_i0_naive_slsqp-auto" / "trajectory.csv"));
    }
  }
  EXPECT_EQ(j["solvers"][2]["strategy"], "{type: two-stage, stage1: {N: 4}}");
  // Its rows are naive only, so it is compared where it entered: no near-start column for it.
  const std::string md = read_text(out / "compare.md");
  EXPECT_NE(md.find("| slsqp-auto | naive |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| slsqp-auto | near |"), std::string::npos) << md;
}

TEST(Compare, AProblemSolvedAtItsStartIsFlaggedAndCountedNowhere) {
  // The cart's tip never presses the ground at its optimum, so halving kappa does not move it:
  // the near_kappa start is already the instance's solution.
  const fs::path out = fresh("solved_at_start");
  std::string log;
  ASSERT_EQ(run_stride("compare " + quote(STRIDE_SOURCE_DIR "/examples/cart-double-pendulum.yaml") +
                           " --sizes 6 --backends ipopt --starts near_kappa,near_gravity "
                           "--set problem.slope=1e-9 --time-limit 20 --quiet --out " +
                           out.string(),
                       &log),
            0)
      << log;
  const nlohmann::json j = read_json(out / "compare.json");
  ASSERT_EQ(j["runs"].size(), 2u);
  for (const auto& r : j["runs"]) {
    EXPECT_EQ(r["start_solved"].get<bool>(), r["start"] == "near_kappa") << r.dump();
  }
  const std::string md = read_text(out / "compare.md");
  EXPECT_NE(md.find("## Problems solved at their start"), std::string::npos) << md;
  EXPECT_NE(md.find("N 6 #0 near_kappa (KKT residual"), std::string::npos) << md;
  EXPECT_NE(md.find("| ipopt | 1 | 1 | 1 | 0 | 0 |"), std::string::npos) << md;  // one counted
}

TEST(Compare, NamesThatWouldLeaveTheOutputAreRefusedAndTheUsersFileIsUntouched) {
  stride::testing::TempDir dir("compare_escape");
  const fs::path work = dir.path() / "a" / "b";
  fs::create_directories(work);
  // Where a model named ../../esc would have written its run.
  const fs::path victim_dir = dir.path() / "esc_N6_i0_naive_ipopt";
  fs::create_directories(victim_dir);
  std::ofstream(victim_dir / "trajectory.csv") << "the user's own data\n";
  const std::pair<std::string, std::string> cases[] = {
      {"models: {../../esc: {}}\n", "suite.models"},
      {"models: {prr: {}}\n", "suite.solvers[0].name"},  // with the entrant below
      {"models: {.hidden: {}}\n", "suite.models"},
  };
  for (std::size_t c = 0; c < std::size(cases); ++c) {
    const fs::path suite = work / "suite.yaml";
    std::ofstream(suite) << cases[c].first << "N: [6]\nstarts: [naive]\n"
                         << (c == 1 ? "solvers: [{name: ../../esc, backend: ipopt}]\n"
                                    : "solvers: [ipopt]\n");
    const fs::path out = work / "out";
    std::string log;
    EXPECT_EQ(
        run_stride("compare --suite " + quote(suite.string()) + " --out " + quote(out.string()),
                   &log),
        2)
        << cases[c].first << log;
    EXPECT_NE(log.find(cases[c].second), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(out));
  }
  EXPECT_EQ(read_text(victim_dir / "trajectory.csv"), "the user's own data\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
}

TEST(Compare, DuplicatesMisspeltOptionsAndBinaryFilesAreRefusedBeforeAnySolve) {
  stride::testing::TempDir dir("compare_refusals");
  const fs::path suite = dir.path() / "suite.yaml";
  const std::pair<std::string, std::string> files[] = {
      {"models: {prr: {}, prr: {}}\nN: [6]\nstarts: [naive]\nsolvers: [ipopt]\n",
       "suite.models.prr"},
      {"models: {prr: {}}\nN: [6]\nN: [8]\nstarts: [naive]\nsolvers: [ipopt]\n", "suite.N"},
      {"models: {prr: {}}\nN: [6]\nstarts: [naive]\nsolvers: [ipopt, {name: \"\", backend: "
       "ipopt}]\n",
       "suite.solvers[1].name"},
      {"models: {prr: {}}\nN: [6]\nstarts: [naive]\nsolvers: [ipopt, {name: bad, backend: "
       "ceres, options: {no_such: 1}}]\n",
       "solver.ceres.no_such"},
      {"models: {prr: {}}\nN: [6]\nstarts: [naive]\nsolvers: [{name: x, backend: ipopt, "
       "strategy: sideways}]\n",
       "strategy.type"},
      // A NUL where "\nstarts" begins: byte 25.
      {std::string("models: {prr: {}}\nN: [6]\0\nstarts: [naive]\nsolvers: [ipopt]\n", 59),
       "byte 25 is 0x00"},
  };
  for (const auto& [text, key] : files) {
    std::ofstream(suite, std::ios::binary) << text;
    const fs::path out = dir.path() / "out";
    std::string log;
    EXPECT_EQ(
        run_stride("compare --suite " + quote(suite.string()) + " --out " + quote(out.string()),
                   &log),
        2)
        << text << log;
    EXPECT_NE(log.find(key), std::string::npos) << key << ": " << log;
    EXPECT_EQ(log.find("stride compare ["), std::string::npos) << "a solve ran: " << log;
    EXPECT_FALSE(fs::exists(out));
  }
  for (const std::string& args :
       {std::string("--backends ipopt,ipopt"), std::string("--sizes 6,6"),
        std::string("--starts naive,naive"), std::string("--strategies auto,auto"),
        std::string("--strategies sideways")}) {
    const fs::path out = dir.path() / "out";
    std::string log;
    EXPECT_EQ(run_stride("compare --sizes 6 " + args + " --out " + quote(out.string()), &log), 2)
        << args << ": " << log;
    EXPECT_NE(log.find(args.substr(0, args.find(' '))), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(out));
  }
}

/// A PNG's width, from its IHDR chunk.
int png_width(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  unsigned char b[24] = {};
  in.read(reinterpret_cast<char*>(b), 24);
  return (b[16] << 24) | (b[17] << 16) | (b[18] << 8) | b[19];
}

TEST(Compare, APictureOfOneModelIsWideEnoughForItsTitle) {
  const fs::path out = fresh("picture");
  std::string log;
  ASSERT_EQ(
      run_stride("compare --sizes 6 --backends ipopt --starts naive --quiet --out " + out.string(),
                 &log),
      0)
      << log;
  if (!fs::exists(out / "convergence.png")) GTEST_SKIP() << "no matplotlib: " << log;
  EXPECT_GE(png_width(out / "convergence.png"), 600);
  EXPECT_GE(png_width(out / "profile.png"), 600);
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
