// `stride solve` end to end, through the real binary: outputs complete and parseable, warm
// start from a trajectory file, and every kind of bad input (exit 2, a message naming the key,
// no output directory).

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int code;
  std::string output;
};

CommandRun run_shell(const std::string& script) {
  const std::string cmd = "sh -c '" + script + "' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = p ? pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

CommandRun run(const std::string& args) { return run_shell(std::string(STRIDE_EXE) + " " + args); }

fs::path scratch(const std::string& name) {
  const fs::path p = stride::testing::process_dir() / ("stride_test_" + name);
  fs::remove_all(p);
  return p;
}

TEST(SolveCommand, WritesCompleteParseableOutputs) {
  const fs::path out = scratch("outputs");
  const CommandRun r = run("solve --quiet --set problem.N=40 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  for (const char* key : {"status", "converged", "iterations", "restoration_iterations",
                          "objective", "constraint_violation", "wall_s", "cpu_s", "eval",
                          "n_variables", "n_constraints", "jac_nnz", "hess_nnz", "parameters",
                          "stride_version", "setup_s", "setup_cpu_s", "total_cpu_s"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_TRUE(s["converged"].get<bool>());
  // The common first-order test, as stride compare judges every backend, agrees.
  EXPECT_TRUE(s["kkt"]["passed"].get<bool>()) << s["kkt"].dump();
  EXPECT_LE(s["kkt"]["residual"].get<double>(), 1e-6);
  // What the solve cost counts the recording of its NLP too.
  EXPECT_GT(s["setup_cpu_s"].get<double>(), 0);
  EXPECT_DOUBLE_EQ(s["total_cpu_s"].get<double>(),
                   s["cpu_s"].get<double>() + s["setup_cpu_s"].get<double>());
  EXPECT_EQ(s["n_variables"].get<int>(), 2 * 3 * 41 + 4 * 40);
  EXPECT_LE(s["constraint_violation"].get<double>(), 1e-6);
  EXPECT_EQ(s["parameters"]["N"].get<int>(), 40);
  std::ifstream csv(out / "trajectory.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,q1,q2,q3,qd1,qd2,qd3,u2,u3,ft,fn");
  int rows = 0;
  while (std::getline(csv, line)) {
    int commas = 0;
    for (char c : line) commas += c == ',';
    EXPECT_EQ(commas, 10);
    ++rows;
  }
  EXPECT_EQ(rows, 41);
  EXPECT_TRUE(fs::exists(out / "animation.html"));
  EXPECT_TRUE(fs::exists(out / "skeleton.csv"));
  if (!s.contains("skipped_pictures")) {
    EXPECT_GT(fs::file_size(out / "trajectory.png"), 10000u);
    EXPECT_GT(fs::file_size(out / "frames.png"), 10000u);
  }

  // The same file back as a warm start, onto another grid.
  const fs::path again = scratch("warm");
  const CommandRun w =
      run("solve --quiet --set problem.N=50 --set warm_start=" + (out / "trajectory.csv").string() +
          " --out " + again.string());
  EXPECT_EQ(w.code, 0) << w.output;
  nlohmann::json s2;
  std::ifstream(again / "summary.json") >> s2;
  EXPECT_TRUE(s2["converged"].get<bool>());
}

/// `stride mpc` end to end on a short task (1 m in 2 s): the closed loop meets it under a mass
/// mismatch, the open-loop replay does not, and every output is there and parseable.
TEST(MpcCommand, WritesTheClosedLoopTheReplayAndTheStepLog) {
  const fs::path out = scratch("mpc");
  const CommandRun r =
      run("mpc --quiet --no-pictures --set problem.T=2 --set problem.distance=1 --set problem.N=80 "
          "--set mpc.horizon=0.5 --set mpc.intervals=50 --set mpc.delay=none "
          "--set mpc.max_iterations=50 --set mpc.max_step_seconds=10 --set mpc.min_horizon=0.05 "
          "--set mpc.plant.mass_scale=1.2 --set mpc.plant.step=0.005 --out " +
          out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  EXPECT_TRUE(s["offline_plan"]["converged"].get<bool>());
  EXPECT_TRUE(s["closed_loop"]["met"].get<bool>()) << s.dump(2);
  EXPECT_FALSE(s["open_loop"]["met"].get<bool>()) << s.dump(2);
  EXPECT_GT(s["steps"]["count"].get<int>(), 50);
  EXPECT_GT(s["steps"]["real_time_factor"].get<double>(), 0);
  for (const char* file : {"closed_loop.csv", "open_loop.csv", "steps.csv", "plan.csv",
                           "config.yaml", "summary.json", "animation.html"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  // One row per control period (20 ms) and the end: 101 samples, the header first.
  std::ifstream csv(out / "closed_loop.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,q1,q2,q3,qd1,qd2,qd3,u2,u3,ft,fn");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 101);
  // The run's config.yaml runs it again.
  EXPECT_NE(
      std::string(std::istreambuf_iterator<char>(std::ifstream(out / "config.yaml").rdbuf()), {})
          .find("mass_scale: 1.2"),
      std::string::npos);
  EXPECT_TRUE(s["closed_loop"]["ran"].get<bool>());
  EXPECT_FALSE(s["closed_loop"]["interrupted"].get<bool>());
  EXPECT_DOUBLE_EQ(s["closed_loop"]["time_reached"].get<double>(), 2.0);
  EXPECT_EQ(s["columns"]["travel"], "q1");
  EXPECT_EQ(s["columns"]["positions"], nlohmann::json({"q1", "q2", "q3"}));
  for (const auto& file : s["outputs"]) EXPECT_TRUE(fs::exists(out / file.get<std::string>()));
}

/// A run that re-plans its reference says how its re-plans went; one that does not has no such
/// block.
TEST(MpcCommand, ReportsTheReferencesReplansWhenThereAreAny) {
  const std::string task =
      "mpc --quiet --no-pictures --set problem.T=2 --set problem.distance=1 --set problem.N=80 "
      "--set mpc.horizon=0.5 --set mpc.intervals=20 --set mpc.control_period=0.025 "
      "--set mpc.delay=none --set mpc.max_iterations=50 --set mpc.max_step_seconds=10 "
      "--set mpc.plant.step=0.005 ";
  const fs::path out = scratch("mpc_replans");
  const CommandRun r = run(task + "--set mpc.replan.period=0.25 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  const nlohmann::json& p = s["replans"];
  EXPECT_DOUBLE_EQ(p["period"].get<double>(), 0.25);
  EXPECT_EQ(p["count"].get<int>(), 4) << p.dump(2);  // at 0.25, 0.5, 0.75, 1.0 s
  EXPECT_EQ(p["used"].get<int>(), 4);
  EXPECT_GT(p["wall_ms"]["max"].get<double>(), 0);
  EXPECT_GE(p["iterations"]["median"].get<double>(), 1);
  EXPECT_TRUE(p.contains("longer_than_period"));

  const fs::path plain = scratch("mpc_no_replans");
  ASSERT_EQ(run(task + "--out " + plain.string()).code, 0);
  nlohmann::json q;
  std::ifstream(plain / "summary.json") >> q;
  EXPECT_FALSE(q.contains("replans"));
}

/// A closed loop that never ran is not reported as one: no copy of the open loop, no file listed
/// that is not there.
TEST(MpcCommand, AnOfflinePlanThatFailsRunsNoClosedLoopAndSaysSo) {
  const fs::path out = scratch("mpc_failed_plan");
  const CommandRun r =
      run("mpc --quiet --no-pictures --set problem.T=2 --set problem.distance=1 --set problem.N=80 "
          "--set mpc.horizon=0.5 --set mpc.intervals=50 --set solver.ipopt.max_iter=3 --out " +
          out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  EXPECT_FALSE(s["closed_loop"]["ran"].get<bool>()) << s.dump(2);
  EXPECT_FALSE(s["closed_loop"]["met"].get<bool>());
  EXPECT_NE(s["closed_loop"]["reason"].get<std::string>().find("did not converge"),
            std::string::npos);
  EXPECT_FALSE(s.contains("steps"));
  EXPECT_FALSE(fs::exists(out / "closed_loop.csv"));
  for (const auto& file : s["outputs"]) EXPECT_TRUE(fs::exists(out / file.get<std::string>()));
  EXPECT_FALSE(s["open_loop"]["plan_converged"].get<bool>());
}

/// Settings the controller cannot carry out: exit 2 naming the key, nothing written.
TEST(MpcCommand, RefusesIntervalsLongerThanTheControlPeriod) {
  const fs::path out = scratch("mpc_refused");
  const CommandRun r =
      run("mpc --quiet --set mpc.intervals=30 --set mpc.horizon=1.5 --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("mpc.intervals"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SolveCommand, WithoutAPlottingToolTheSolveSucceedsAndSaysWhatItSkipped) {
  const fs::path out = scratch("noplot");
  const CommandRun r = run_shell("STRIDE_PYTHON=/nonexistent/python3 " + std::string(STRIDE_EXE) +
                                 " solve --quiet --set problem.N=20 --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("skipped trajectory.png and frames.png"), std::string::npos) << r.output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  EXPECT_EQ(s["skipped_pictures"].size(), 2u);
  EXPECT_FALSE(fs::exists(out / "trajectory.png"));
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
}

TEST(SolveCommand, IpoptsLogSaysOnceThatItsMa57IsStridesOwnSolver) {
  const fs::path out = scratch("ma57banner");
  const CommandRun r =
      run("solve --no-pictures --set solver.log=solver --set problem.N=10 --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  const std::size_t ours = r.output.find("is stride's own sparse LDLT");
  ASSERT_NE(ours, std::string::npos) << r.output;
  EXPECT_LT(ours, r.output.find("running with linear solver ma57")) << "said before Ipopt's banner";
  EXPECT_EQ(r.output.find("is stride's own sparse LDLT", ours + 1), std::string::npos);
}

// Issue K: at N = 30 auto's tightening stages each ended Solve_Succeeded while the point stride
// re-evaluated violated the constraints by up to 5.6e-4 (Ipopt had moved its converged point
// back inside the original bounds: honor_original_bounds). Converged now means converged there.
TEST(SolveCommand, EveryStageCalledConvergedMeetsTheConstraintsWhereStrideChecksThem) {
  const fs::path out = scratch("auto30");
  const CommandRun r =
      run("solve --quiet --no-pictures --strategy auto --set problem.N=30 --out " + out.string());
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.output;
  nlohmann::json top;
  std::ifstream(out / "summary.json") >> top;
  int converged = 0;
  for (const auto& st : top["stages"]) {
    nlohmann::json s;
    std::ifstream(out / st["dir"].get<std::string>() / "summary.json") >> s;
    if (!s["converged"].get<bool>()) continue;
    ++converged;
    EXPECT_LE(s["constraint_violation"].get<double>(), 1e-6) << st["label"];
    EXPECT_LE(s["bound_violation"].get<double>(), 1e-6) << st["label"];
  }
  EXPECT_GT(converged, 3);
}

TEST(SolveCommand, TwoStageWritesEachStageAndTheTotals) {
  const fs::path out = scratch("twostage");
  const CommandRun r =
      run("solve --quiet --strategy two-stage --set problem.N=30 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json top;
  std::ifstream(out / "summary.json") >> top;
  EXPECT_EQ(top["strategy"].get<std::string>(), "two-stage");
  ASSERT_EQ(top["stages"].size(), 2u);
  EXPECT_EQ(top["stages"][0]["N"].get<int>(), 15);  // the paper's best cell: N/2, kappa/2, 2 vhat
  EXPECT_DOUBLE_EQ(top["stages"][0]["kappa"].get<double>(), 5000.0);
  EXPECT_DOUBLE_EQ(top["stages"][0]["vhat"].get<double>(), 0.01);
  EXPECT_EQ(top["total_iterations"].get<int>(),
            top["stages"][0]["iterations"].get<int>() + top["stages"][1]["iterations"].get<int>());
  // Where each stage's iterations went: restoration phase, factorizations (stride's solver).
  double total_cpu = 0;
  for (const auto& st : top["stages"]) {
    total_cpu += st["cpu_s"].get<double>() + st["setup_cpu_s"].get<double>();
    EXPECT_GT(st["setup_cpu_s"].get<double>(), 0);  // two grids: two recordings
    EXPECT_GE(st["restoration_iterations"].get<int>(), 0);
    EXPECT_LE(st["restoration_iterations"].get<int>(), st["iterations"].get<int>());
    EXPECT_GE(st["factorizations"].get<std::int64_t>(), st["iterations"].get<std::int64_t>());
  }
  EXPECT_NEAR(top["total_cpu_s"].get<double>(), total_cpu, 1e-12);
  for (const char* stage : {"stage1", "stage2"}) {
    EXPECT_TRUE(fs::exists(out / stage / "summary.json")) << stage;
    EXPECT_TRUE(fs::exists(out / stage / "trajectory.csv")) << stage;
  }
  // The answer is at the top, as after a single solve: the final stage's files.
  EXPECT_EQ(top["final_stage"].get<std::string>(), "stage2");
  for (const char* file : {"trajectory.csv", "skeleton.csv", "animation.html"}) {
    ASSERT_TRUE(fs::exists(out / file)) << file;
    std::ifstream a(out / file), b(out / "stage2" / file);
    const std::string top_text((std::istreambuf_iterator<char>(a)), {});
    const std::string stage_text((std::istreambuf_iterator<char>(b)), {});
    EXPECT_EQ(top_text, stage_text) << file;
  }
}

TEST(SolveCommand, ARaceWritesTheWinnersStagesAndWhatBothEntrantsDid) {
  const fs::path out = scratch("race");
  const CommandRun r =
      run("solve --quiet --no-pictures --strategy race --set problem.N=30 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("race won by"), std::string::npos) << r.output;
  nlohmann::json top;
  std::ifstream(out / "summary.json") >> top;
  EXPECT_EQ(top["strategy"].get<std::string>(), "race");
  EXPECT_TRUE(top["converged"].get<bool>());
  const nlohmann::json& race = top["race"];
  ASSERT_EQ(race["entrants"].size(), 2u);
  EXPECT_EQ(race["entrants"][0]["name"].get<std::string>(), "auto");
  EXPECT_EQ(race["entrants"][1]["name"].get<std::string>(), "kappa4");
  EXPECT_TRUE(race["concurrent"].get<bool>());
  const std::string winner = race["winner"].get<std::string>();
  // The race costs both threads' CPU time; its iterations are the winner's (deterministic).
  double cpu = 0;
  for (const auto& e : race["entrants"]) {
    cpu += e["cpu_s"].get<double>();
    if (e["name"] == winner) {
      EXPECT_TRUE(e["converged"].get<bool>());
      EXPECT_EQ(e["iterations"], top["total_iterations"]);
      EXPECT_EQ(e["solves"].get<std::size_t>(), top["stages"].size());
    }
  }
  EXPECT_NEAR(top["total_cpu_s"].get<double>(), cpu, 1e-12);
  EXPECT_DOUBLE_EQ(top["total_wall_s"].get<double>(), race["wall_s"].get<double>());
  int iterations = 0;
  for (const auto& st : top["stages"]) {
    iterations += st["iterations"].get<int>();
    const std::string label = st["label"].get<std::string>();
    EXPECT_EQ(label.rfind("kappa4-", 0) == 0, winner == "kappa4") << label;
    EXPECT_TRUE(fs::exists(out / label / "trajectory.csv")) << label;
  }
  EXPECT_EQ(top["total_iterations"].get<int>(), iterations);
}

TEST(SolveCommand, AContinuationFromTheConfig) {
  const fs::path cfg = stride::testing::process_dir() / "stride_test_cont.yaml";
  std::ofstream(cfg) << "problem: {N: 30}\nstrategy:\n  type: continuation\n"
                        "  warm_start_mode: primal\n  stages:\n"
                        "    - {N: 10, contact: {kappa: 2500, vhat: 0.02}}\n"
                        "    - {N: 20, contact: {kappa: 5000, vhat: 0.01}}\n";
  const fs::path out = scratch("cont");
  const CommandRun r = run("solve --quiet " + cfg.string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json top;
  std::ifstream(out / "summary.json") >> top;
  ASSERT_EQ(top["stages"].size(), 3u);
  EXPECT_EQ(top["stages"][1]["N"].get<int>(), 20);
  EXPECT_EQ(top["stages"][2]["N"].get<int>(), 30);
  EXPECT_TRUE(top["converged"].get<bool>());
}

TEST(SolveCommand, AContinuationWithPredictedStarts) {
  const fs::path cfg = stride::testing::process_dir() / "stride_test_predict.yaml";
  std::ofstream(cfg) << "problem: {N: 30}\nstrategy:\n  type: continuation\n  predict: true\n"
                        "  stages:\n"
                        "    - {contact: {kappa: 6300, vhat: 0.0079}}\n"
                        "    - {contact: {kappa: 7937, vhat: 0.0063}}\n";
  const fs::path out = scratch("predict");
  const CommandRun r = run("solve --quiet " + cfg.string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json top;
  std::ifstream(out / "summary.json") >> top;
  // The third stage starts from the prediction; if that had to be abandoned, its attempt is a
  // stage of its own, with its own folder.
  ASSERT_GE(top["stages"].size(), 3u);
  EXPECT_TRUE(top["stages"][2]["predicted"].get<bool>());
  EXPECT_FALSE(top["stages"][1]["predicted"].get<bool>());
  for (const auto& st : top["stages"])
    EXPECT_TRUE(fs::exists(out / st["dir"].get<std::string>() / "summary.json")) << st["dir"];
  EXPECT_EQ(top["stages"].back()["label"].get<std::string>(), "stage3");
  EXPECT_TRUE(top["converged"].get<bool>());
}

TEST(SolveCommand, AConfigFileAndAnIterationLimit) {
  const fs::path cfg = stride::testing::process_dir() / "stride_test_cfg.yaml";
  std::ofstream(cfg) << "problem:\n  N: 30\nsolver:\n  ipopt:\n    max_iter: 3\n";
  const fs::path out = scratch("limit");
  const CommandRun r = run("solve --quiet " + cfg.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.output;  // not converged, but a result
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  EXPECT_EQ(s["status"].get<std::string>(), "max_iterations");
  EXPECT_EQ(s["iterations"].get<int>(), 3);
  EXPECT_EQ(s["solver"]["options"]["max_iter"].get<int>(), 3);
}

struct BadInput {
  std::string args, expect;
};

class SolveBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(SolveBadInput, ExitsWith2NamesTheProblemAndWritesNothing) {
  const fs::path out = scratch("bad");
  const CommandRun r = run("solve --quiet " + GetParam().args + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().expect), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  // No temporary directory left beside it either.
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_EQ(e.path().filename().string().rfind("stride_test_bad.tmp", 0), std::string::npos);
  }
}

std::string file_with(const std::string& name, const std::string& text) {
  const fs::path p = stride::testing::process_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SolveBadInput,
    ::testing::Values(
        BadInput{"--set problem.colour=red", "problem.colour"},
        // A near miss is named, with the key or word meant.
        BadInput{"--set problem.slop=0.1",
                 "problem.slop = 0.1: allowed: a known key; problem has: "},
        BadInput{"--set problem.slop=0.1", "(did you mean slope?)"},
        BadInput{"--set problem.contact.kapa=1", "(did you mean kappa?)"},
        BadInput{"--set strategy.type=two-stag", "(did you mean two-stage?)"},
        BadInput{"--set solver.bakend=ipopt", "(did you mean backend?)"},
        BadInput{"--set solver.ipopt.max_itr=3", "(did you mean max_iter?)"},
        BadInput{"--set solver.ipopt.linear_solvr=stride", "(did you mean linear_solver?)"},
        BadInput{"--set solver.backend=slsqp --set solver.slsqp.max_evl=5",
                 "(did you mean max_eval?)"},
        BadInput{"--set problem.N=many", "problem.N"},
        BadInput{"--set problem.contact.kappa=-1", "problem.contact.kappa"},
        BadInput{"--set problem.q_initial=[0,3,0]", "problem.q_initial[1]"},
        BadInput{"--set solver.backend=gurobi", "solver.backend"},
        BadInput{"--set strategy.type=three-stage", "strategy.type"},
        BadInput{"--set strategy.physical_transfer=maybe", "strategy.physical_transfer"},
        BadInput{"--set strategy.predict=often", "strategy.predict"},
        BadInput{"--strategy two-stage --set strategy.stage1.N=1", "strategy.stage1.N"},
        BadInput{"--set strategy.type=continuation", "strategy.stages"},
        BadInput{"--set solver.ipopt.no_such_option=1", "no_such_option"},
        BadInput{"--set solver.backend=slsqp --set solver.slsqp.tolerance=1", "tolerance"},
        BadInput{"--set solver.backend=slsqp --set solver.slsqp.memory_limit_mb=1",
                 "memory_limit_mb"},
        BadInput{"--set solver.backend=ceres --set solver.ceres.linear_solver=magic",
                 "linear_solver"},
        BadInput{"/no/such/config.yaml", "config"},
        BadInput{file_with("stride_test_malformed.yaml", "problem:\n  N: [3\n"), ".yaml:"},
        BadInput{"--set warm_start=" + file_with("stride_test_bad.csv", "t,a,b\n0,1,2\n"),
                 "warm_start"},
        BadInput{"--set warm_start=" +
                     file_with("stride_test_short.csv",
                               "t,q1,q2,q3,qd1,qd2,qd3,u2,u3,ft,fn\n0,0,0,0,0,0,0,0,0,0\n"),
                 "warm_start"}),
    [](const auto& info) { return "case" + std::to_string(info.index); });

TEST(SolveCommand, EveryBackendIsSelectableAndNamedInTheSummary) {
  for (const std::string backend : {"slsqp", "ceres"}) {
    const fs::path out = scratch("backend_" + backend);
    const CommandRun r = run("solve --quiet --set problem.N=20 --set solver.backend=" + backend +
                             " --set solver." + backend + ".max_time=5 --out " + out.string());
    EXPECT_TRUE(r.code == 0 || r.code == 1) << r.output;  // converged or not: a result
    std::ifstream in((out / "summary.json").string());
    ASSERT_TRUE(in) << r.output;
    nlohmann::json s;
    in >> s;
    EXPECT_EQ(s["backend"], backend);
    EXPECT_EQ(s["solver"]["backend"], backend);
    EXPECT_EQ(s["n_variables"], 206);
  }
}

TEST(SolveCommand, CtrlCStopsCleanlyAndWritesTheLastIterate) {
  const fs::path out = scratch("interrupt");
  // The reference problem takes seconds; interrupt it after one.
  const std::string script = std::string(STRIDE_EXE) + " solve --quiet --out " + out.string() +
                             " & pid=$!; sleep 1; kill -INT $pid; wait $pid; echo exit=$?";
  const CommandRun r = run_shell(script);
  EXPECT_NE(r.output.find("exit=130"), std::string::npos) << r.output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  EXPECT_EQ(s["status"].get<std::string>(), "interrupted");
  EXPECT_TRUE(s["interrupted"].get<bool>());
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
}

TEST(Command, HelpAndVersion) {
  EXPECT_EQ(run("--version").code, 0);
  EXPECT_NE(run("--version").output.find("stride 0."), std::string::npos);
  EXPECT_EQ(run("--help").code, 0);
  const CommandRun h = run("solve --help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.output.find("--set"), std::string::npos);
}

TEST(Command, CheckDerivativesPassesOnASmallProblem) {
  const CommandRun r = run("check-derivatives --set problem.N=10");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("derivatives OK"), std::string::npos) << r.output;
}

}  // namespace

namespace {

/// Regression: summary.json said "prr-benchmark" for any model, and the progress line named
/// Ipopt whatever the backend.
TEST(SolveCommand, TheSummaryNamesTheModelAndTheProgressLineTheBackend) {
  const fs::path out = scratch("named");
  const CommandRun r =
      run("solve --no-pictures --set problem.model=cart_double_pendulum "
          "--set problem.N=10 --set solver.backend=ceres "
          "--set solver.ceres.max_outer=2 --out " +
          out.string());
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  EXPECT_EQ(s["problem"].get<std::string>(), "cart_double_pendulum");
  EXPECT_NE(r.output.find("Ceres"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Ipopt"), std::string::npos) << r.output;
  // Ceres books each kind of evaluation under its own name, not all of them under f.
  EXPECT_GT(s["eval"]["g"]["calls"].get<int>(), 0);
  EXPECT_GT(s["eval"]["jac_g"]["calls"].get<int>(), 0);
}

}  // namespace

namespace {

// --quiet keeps a long solve from looking hung: every --report-every seconds one line says which
// stage and iteration it is at and whether Ipopt is in its restoration phase.
TEST(SolveCommand, AQuietLongSolveSaysWhereItIs) {
  const fs::path out = scratch("report_every");
  const CommandRun r =
      run("solve --quiet --no-pictures --strategy two-stage --report-every 0.001"
          " --set problem.N=20 --out " +
          out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* stage : {"[stage1]: still running after", "[stage2]: still running after"}) {
    EXPECT_NE(r.output.find(stage), std::string::npos) << r.output;
  }
  EXPECT_NE(r.output.find("restoration phase ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("iteration "), std::string::npos) << r.output;

  const fs::path quiet = scratch("report_default");
  const CommandRun q =
      run("solve --quiet --no-pictures --set problem.N=20 --out " + quiet.string());
  ASSERT_EQ(q.code, 0) << q.output;
  EXPECT_EQ(q.output.find("still running"), std::string::npos) << q.output;  // a short solve
  const CommandRun never =
      run("solve --quiet --no-pictures --report-every 0 --set problem.N=20 "
          "--out " +
          scratch("report_never").string());
  EXPECT_EQ(never.output.find("still running"), std::string::npos) << never.output;
}

}  // namespace
