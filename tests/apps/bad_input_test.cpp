// Every kind of bad input, across `stride solve`, `study`, `compare` and `check-derivatives`,
// through the real binary. The contract for any input: exit 2 with a message naming what was
// wrong (the key, the file, the directory), and nothing written — no output directory, no
// temporary one beside it; or a solve. And Ctrl-C during every strategy: exit 130 with the last
// iterate written whole.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using stride::testing::quote;
using stride::testing::run_shell;
using stride::testing::run_stride;
using stride::testing::TempDir;

struct BadInput {
  std::string name;        // the test's name
  std::string command;     // {dir} stands for the test's own directory
  std::string expect;      // a fragment the message must hold
  bool writes_out = true;  // the command takes --out {dir}/out
};

std::string expand(std::string s, const std::string& dir) {
  for (std::size_t p; (p = s.find("{dir}")) != std::string::npos;) s.replace(p, 5, dir);
  return s;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

const std::string kHeader = "t,q1,q2,q3,qd1,qd2,qd3,u2,u3,ft,fn\n";

/// The inputs the table refers to, in the test's own directory.
void make_inputs(const fs::path& d) {
  write(d / "nan.csv", kHeader +
                           "0,0,0,0,0,0,0,0,0,0,0\n0.1,nan,0,0,0,0,0,0,0,0,0\n"
                           "0.2,0,0,0,0,0,0,0,0,0,0\n");
  write(d / "pendulum.csv",
        "t,x,q2,q3,x_dot,qd2,qd3,u_x,ft,fn\n0,0,0,0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0,0,0,0\n");
  write(d / "two_rows.csv", kHeader + "0,0,0,0,0,0,0,0,0,0,0\n6,3,0,0,0,0,0,0,0,0,0\n");
  // The rows are the grid points of [0, T]: times that are uneven, going back or another span.
  write(d / "uneven_t.csv", kHeader +
                                "0,0,0,0,0,0,0,0,0,0,0\n2.2,1,0,0,0,0,0,0,0,0,0\n"
                                "6,3,0,0,0,0,0,0,0,0,0\n");
  write(d / "backwards_t.csv", kHeader +
                                   "0,0,0,0,0,0,0,0,0,0,0\n-3,1,0,0,0,0,0,0,0,0,0\n"
                                   "-6,3,0,0,0,0,0,0,0,0,0\n");
  write(d / "short_span.csv", kHeader +
                                  "0,0,0,0,0,0,0,0,0,0,0\n1,1,0,0,0,0,0,0,0,0,0\n"
                                  "2,3,0,0,0,0,0,0,0,0,0\n");
  write(d / "no_value.opt", "tol 1e-7\nmax_iter\n");
  write(d / "open_quote.opt", "mu_strategy \"adaptive\n");
  write(d / "mine/thesis.tex", "my work");
  write(d / "afile", "x");
  write(d / "toplist.yaml", "[1, 2, 3]\n");
  write(d / "mapkey.yaml", "{problem: 1}: 2\n");
  write(d / "deep.yaml", std::string(20000, '[') + std::string(20000, ']') + "\n");
  write(d / "tabs.yaml", "problem:\n\tN: 3\n");
  write(d / "twice.yaml", "problem:\n  N: 30\n  slope: 0.1\n  N: 40\n");
  write(d / "grid_nan.yaml", "slopes: [.nan]\n");
  write(d / "grid_steep.yaml", "slopes: [0.1, 1.7]\n");
  write(d / "grid_repeat.yaml", "slopes: [0.1, 0.2, 0.1]\n");
  std::string many = "slopes: [";
  for (int i = 0; i < 20001; ++i) many += (i ? ", " : "") + std::to_string(0.01 + 1e-6 * i);
  write(d / "grid_many.yaml", many + "]\n");
  write(d / "grid_n1.yaml", "N1: [100000000]\nkappa_factor: [1]\nvhat_factor: [1]\n");
  write(d / "grid_base.yaml", "base: {N: 0}\n");
  write(d / "grid_misspelt.yaml", "slope: [0.1]\n");
  write(d / "grid_list.yaml", "- 1\n- 2\n");
  write(d / "grid_stage.yaml", "N1: [8]\nkappa_factor: [1e308]\nvhat_factor: [1]\n");
  write(d / "not_a_study/readme.txt", "x");
  write(d / "broken_study/grid.json", "{\"paper\": tru");
  write(d / "typed_study/grid.json", "{\"paper\": 1, \"grid\": [], \"base_sets\": 5}");
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, Exits2NamesTheProblemAndWritesNothing) {
  TempDir t("badinput");
  make_inputs(t.path());
  const BadInput& c = GetParam();
  std::string command = expand(c.command, quote(t.str()));
  if (c.writes_out) command += " --out " + quote(t.str("out"));
  std::string out;
  const int code = run_stride(command, &out);
  EXPECT_EQ(code, 2) << command << "\n" << out;
  EXPECT_NE(out.find(expand(c.expect, t.str())), std::string::npos) << command << "\n" << out;
  EXPECT_EQ(out.find("internal error"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "out")) << command;
  for (const auto& e : fs::directory_iterator(t.path())) {
    EXPECT_EQ(e.path().filename().string().rfind("out.", 0), std::string::npos)
        << "left behind: " << e.path();
  }
  EXPECT_TRUE(fs::exists(t / "mine/thesis.tex"));
}

const BadInput kCases[] = {
    // solve: values out of range, wrong types, NaN/Inf/huge
    {"SolveNTooLargeForAnyIndex", "solve --set problem.N=100000000", "problem.N"},
    {"SolveNNotAnInteger", "solve --set problem.N=1e3", "problem.N"},
    {"SolveSlopeNan", "solve --set problem.slope=.nan", "problem.slope"},
    {"SolveHorizonInf", "solve --set problem.T=.inf", "problem.T"},
    {"SolveGravityHuge", "solve --set problem.gravity=1e400", "problem.gravity"},
    {"SolveFrictionNegative", "solve --set problem.contact.mu=-0.1", "problem.contact.mu"},
    // Finite but absurd: they used to end in Ipopt's Invalid_Number_Detected.
    {"SolveHorizonAbsurd", "solve --set problem.T=1e308", "problem.T = 1e+308"},
    {"SolveStiffnessAbsurd", "solve --set problem.contact.kappa=1e300", "problem.contact.kappa"},
    {"SolveMassAbsurd", "solve --set 'problem.model={joints: [{}], links: [{mass: 1e300}]}'",
     "problem.model.links[0].mass"},
    {"SolveTorqueLimitAbsurd", "solve --set problem.u_max=[1e-300,50]", "problem.u_max[0]"},
    {"SolveCeresNegativeTime", "solve --set solver.backend=ceres --set solver.ceres.max_time=-1",
     "solver.ceres.max_time"},
    {"SolveWeightText", "solve --set problem.weights.control=abc", "problem.weights.control"},
    {"SolveUnknownModel", "solve --set problem.model=hexapod", "problem.model"},
    {"SolveEmptyChain", "solve --set 'problem.model={joints: [], links: []}'",
     "problem.model.joints"},
    {"SolveChainNanMass", "solve --set 'problem.model={joints: [{}], links: [{mass: .nan}]}'",
     "problem.model.links[0].mass"},
    {"SolveBoundsOfTheWrongSize", "solve --set problem.u_max=[50]", "problem.u_max"},
    {"SolveChainContactOnLinkMinusOne",
     "solve --set 'problem.model={joints: [{}], links: [{}], contacts: [{link: -1}]}'",
     "problem.model.contacts[0].link = -1"},
    {"SolveChainTwoJointsNamedAlike",
     "solve --set 'problem.model={joints: [{coordinate: hip}, {coordinate: hip}], links: [{}, "
     "{}]}'",
     "problem.model.joints[1].coordinate"},
    {"SolveStageTooCoarse", "solve --strategy continuation --set 'strategy.stages=[{N: 1}]'",
     "strategy.stages[0].N"},
    {"SolveIpoptOptionAList", "solve --set solver.ipopt.max_iter=[1,2]", "solver.ipopt.max_iter"},
    {"SolveSlsqpOptionText", "solve --set solver.backend=slsqp --set solver.slsqp.max_eval=abc",
     "max_eval"},
    // Integers past an int would wrap (2^32 + 1 to 1) in Ipopt's Index or the adapters' fields.
    {"SolveIpoptIntegerThatWouldWrap", "solve --set solver.ipopt.max_iter=4294967297",
     "solver.ipopt.max_iter"},
    {"SolveSlsqpIntegerThatWouldWrap",
     "solve --set solver.backend=slsqp --set solver.slsqp.max_eval=4294967297",
     "solver.slsqp.max_eval"},
    {"CompareNNotANumber", "compare --sizes 6 --set problem.N=abc", "problem.N"},
    // CLI11's own range check printed its bound, DBL_MAX, in 309 digits.
    {"CompareTimeLimitNegative", "compare --sizes 6 --time-limit -1e300",
     "--time-limit: value -1e300: allowed: a finite number > 0"},
    {"SolveSetWithoutEquals", "solve --set noequals", "--set"},
    {"SolveSetWithoutKey", "solve --set =5", "--set"},
    {"SolveAutoOnATooCoarseGrid", "solve --strategy auto --set problem.N=1", "problem.N"},
    // mpc: its section's keys and what they must agree on with the problem
    {"MpcUnknownKey", "mpc --set mpc.colour=1", "mpc.colour"},
    {"MpcPeriodPastT", "mpc --set mpc.control_period=7", "mpc.control_period"},
    {"MpcPlantStepAbovePeriod", "mpc --set mpc.plant.step=0.05", "mpc.plant.step"},
    {"MpcPushOnAMissingLink", "mpc --set 'mpc.pushes=[{time: 1, link: 5, impulse: [1, 0]}]'",
     "mpc.pushes[0].link"},
    {"MpcPushImpulseNotAPair", "mpc --set 'mpc.pushes=[{time: 1, link: 0, impulse: [1]}]'",
     "mpc.pushes[0].impulse"},
    {"MpcDelayUnknown", "mpc --set mpc.delay=sometimes", "measured or none"},
    {"MpcNegativeNoise", "mpc --set mpc.noise.q=-1", "mpc.noise.q"},
    {"MpcShrinkingUnknown", "mpc --set mpc.shrinking=sideways", "fewer_intervals"},
    {"MpcGridsBeyondMemory", "mpc --set mpc.horizon=6 --set mpc.intervals=100000",
     "what fits in memory: the horizons'"},
    {"MpcFinalToleranceWrongSize", "mpc --set 'mpc.final_tolerance.q=[0.1, 0.1]'",
     "mpc.final_tolerance.q"},
    {"MpcFinalToleranceNegative", "mpc --set 'mpc.final_tolerance.qd=[0.1, -1, 0]'",
     "mpc.final_tolerance.qd"},
    {"ProblemFinalToleranceWrongSize", "solve --set 'problem.q_final_tolerance=[1]'",
     "problem.q_final_tolerance"},
    {"ProblemFixedControlsNotWholeIntervals", "solve --set 'problem.u_fixed=[1, 2, 3]'",
     "problem.u_fixed = 3: allowed: a list of whole intervals' controls"},
    {"ProblemFixedControlBeyondItsLimit", "solve --set 'problem.u_fixed=[1, 60]'",
     "problem.u_fixed[1] = 60"},
    // solve: warm starts of the wrong shape, model or content; unreadable files
    {"WarmStartNan", "solve --set warm_start={dir}/nan.csv", "finite numbers"},
    {"WarmStartOfAnotherModel", "solve --set warm_start={dir}/pendulum.csv", "header column 2"},
    {"WarmStartTooShort", "solve --set warm_start={dir}/two_rows.csv", "at least 3 rows"},
    {"WarmStartUnevenTimes", "solve --set warm_start={dir}/uneven_t.csv", "uneven_t.csv:3 t = 2.2"},
    {"WarmStartTimesGoingBack", "solve --set warm_start={dir}/backwards_t.csv",
     "backwards_t.csv:4 t = -6"},
    {"WarmStartOfAnotherHorizon", "solve --set warm_start={dir}/short_span.csv",
     "spans t = 0 to 2"},
    {"WarmStartADirectory", "solve --set warm_start={dir}", "warm_start"},
    {"WarmStartMissing", "solve --set warm_start={dir}/none.csv", "{dir}/none.csv"},
    // solve: option files missing or malformed
    {"OptionFileMissing", "solve --set solver.option_file={dir}/none.opt", "{dir}/none.opt"},
    {"OptionFileADirectory", "solve --set solver.option_file={dir}", "solver.option_file"},
    {"OptionFileNameWithoutValue", "solve --set solver.option_file={dir}/no_value.opt",
     "no_value.opt:2"},
    {"OptionFileOpenQuote", "solve --set solver.option_file={dir}/open_quote.opt",
     "open_quote.opt:1"},
    // solve: config files that are not configurations
    {"ConfigMissing", "solve {dir}/none.yaml", "none.yaml"},
    {"ConfigADirectory", "solve {dir}/mine", "mine"},
    {"ConfigAList", "solve {dir}/toplist.yaml", "config"},
    {"ConfigAMapAsKey", "solve {dir}/mapkey.yaml", "config"},
    {"ConfigNestedTooDeep", "solve {dir}/deep.yaml", "config"},
    {"ConfigWithTabs", "solve {dir}/tabs.yaml", "tabs.yaml"},
    {"ConfigAKeyGivenTwice", "solve {dir}/twice.yaml", "problem.N = 40: allowed: each key once"},
    // solve: output directories that are not stride's
    {"OutAFolderOfTheUsers", "solve --quiet --out {dir}/mine", "{dir}/mine", false},
    {"OutAFile", "solve --quiet --out {dir}/afile", "it is a file", false},
    // study
    {"StudySlopeNan", "study --grid {dir}/grid_nan.yaml", "grid.slopes[0]"},
    {"StudySlopeTooSteep", "study --grid {dir}/grid_steep.yaml", "grid.slopes[1]"},
    {"StudyARepeatedValue", "study --grid {dir}/grid_repeat.yaml", "grid.slopes[2]"},
    {"StudyTooManyCells", "study --grid {dir}/grid_many.yaml", "cells"},
    {"StudyStageTooFine", "study --grid {dir}/grid_n1.yaml", "grid.N1"},
    {"StudyBaseInvalid", "study --grid {dir}/grid_base.yaml", "problem.N"},
    {"StudyAKeyMisspelt", "study --grid {dir}/grid_misspelt.yaml",
     "grid.slope = (present): allowed: a known key: base, reference, slopes, N1, kappa_factor, "
     "vhat_factor, auto, race, ensemble, backends (did you mean slopes?)"},
    {"StudyGridAList", "study --grid {dir}/grid_list.yaml", "--grid"},
    {"StudyGridADirectory", "study --grid {dir}/mine", "--grid"},
    {"StudyCellInvalid", "study --grid {dir}/grid_stage.yaml", "strategy.stage1.contact.kappa"},
    {"StudyRepeatZero", "study --repeat 0", "--repeat"},
    {"StudyOutAFolderOfTheUsers", "study --out {dir}/mine", "{dir}/mine", false},
    {"StudyMergeNotAStudy", "study merge {dir}/not_a_study", "not_a_study"},
    {"StudyMergeBrokenGridJson", "study merge {dir}/broken_study", "broken_study"},
    {"StudyMergeGridJsonOfOtherTypes", "study merge {dir}/typed_study", "typed_study"},
    // compare
    {"CompareSizeTooSmall", "compare --sizes 1", "--sizes"},
    {"CompareZeroTimeLimit", "compare --time-limit 0", "--time-limit"},
    {"CompareUnknownBackend", "compare --backends ipopt,gurobi", "--backends"},
    {"CompareSlopeTooSteep", "compare --set problem.slope=2", "problem.slope"},
    {"CompareOutAFolderOfTheUsers", "compare --quiet --sizes 10 --out {dir}/mine", "{dir}/mine",
     false},
    // check-derivatives
    {"CheckDerivativesNText", "check-derivatives --set problem.N=abc", "problem.N", false},
    {"CheckDerivativesOptionFileMissing",
     "check-derivatives --set solver.option_file={dir}/none.opt", "none.opt", false},
    {"CheckDerivativesConfigMissing", "check-derivatives {dir}/none.yaml", "none.yaml", false},
};

INSTANTIATE_TEST_SUITE_P(Table, BadInputTest, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return info.param.name; });

TEST(BadInput, AProblemTooLargeForThisMachinesMemoryIsRefusedBeforeAllocating) {
  const double bytes = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
  const double N = 2 * bytes / 40e3;  // twice what the memory holds at ~40 KB an interval
  if (N > 1e6) GTEST_SKIP() << "this machine holds the largest N the indices allow";
  TempDir t("badinput");
  std::string out;
  EXPECT_EQ(run_stride("solve --set problem.N=" + std::to_string(static_cast<long>(N)) + " --out " +
                           quote(t.str("out")),
                       &out),
            2)
      << out;
  EXPECT_NE(out.find("intervals on this machine"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "out"));
}

/// A chain of `links` links on a cart, as a problem: section of a config file.
std::string chain_config(int links, int N) {
  std::string joints = "      - {type: prismatic, axis: [1, 0]}\n", bodies, q = "0", u = "40";
  for (int i = 1; i < links; ++i) {
    joints += "      - {type: revolute, offset: [0.1, 0], actuated: " +
              std::string(i % 2 ? "true" : "false") + "}\n";
    q += i == 1 ? ", -1.5" : ", 0";
    if (i % 2) u += ", 40";
  }
  for (int i = 0; i < links; ++i) bodies += "      - {mass: 1.0, com: [0.05, 0], inertia: 0.001}\n";
  return "problem:\n  N: " + std::to_string(N) + "\n  T: 4.0\n  distance: 1.0\n  model:\n" +
         "    joints:\n" + joints + "    links:\n" + bodies +
         "    contacts:\n      - {link: " + std::to_string(links - 1) +
         ", point: [0.1, 0]}\n  q_initial: [" + q + "]\n  u_max: [" + u + "]\n";
}

TEST(BadInput, AThousandLinkChainIsRefusedAtOnceWhereItsMemoryWouldNotFit) {
  // Its recording printed nothing for minutes (and would have needed ~100 GB): an interval's
  // Hessian and Jacobian blocks grow as the square of the coordinates, and so does the guard.
  const double bytes = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
  const long N = static_cast<long>(2 * bytes / 4e9) + 2;  // twice what fits at ~4 GB an interval
  if (N > 2000) GTEST_SKIP() << "this machine holds a 1000-link chain on many intervals";
  TempDir t("badinput");
  write(t / "chain.yaml", chain_config(1000, static_cast<int>(N)));
  std::string out;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(
      run_stride("solve " + quote(t.str("chain.yaml")) + " --out " + quote(t.str("out")), &out), 2)
      << out;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30);
  EXPECT_NE(out.find("problem.N"), std::string::npos) << out;
  EXPECT_NE(out.find("1000 coordinates"), std::string::npos) << out;
  EXPECT_NE(out.find("intervals on this machine"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(BadInput, ASecondRunIntoAnOutputBeingWrittenIsRefusedAtItsStart) {
  // Both used to report success, the second's results silently replacing the first's.
  TempDir t("badinput");
  const std::string out = quote(t.str("out"));
  std::string text;
  run_shell(std::string(STRIDE_EXE) + " solve --quiet --no-pictures --out " + out +
                " > /dev/null 2>&1 & first=$!; sleep 0.5; " + STRIDE_EXE +
                " solve --quiet --no-pictures --set problem.N=10 --out " + out +
                " 2>&1; echo second=$?; wait $first; echo first=$?",
            &text);
  EXPECT_NE(text.find("second=2"), std::string::npos) << text;
  EXPECT_NE(text.find("is locked by a run in progress"), std::string::npos) << text;
  EXPECT_NE(text.find("first=0"), std::string::npos) << text;
  nlohmann::json s;
  std::ifstream(t / "out" / "summary.json") >> s;
  EXPECT_EQ(s["parameters"]["N"].get<int>(), 200) << "the first run's results";
  EXPECT_FALSE(fs::exists(t / "out.lock")) << "the lock goes with its run";
}

TEST(BadInput, OutAsTheCurrentDirectoryIsRefusedAndItIsLeftAlone) {
  TempDir t("badinput");
  write(t / "keep.txt", "keep");
  std::string out;
  EXPECT_EQ(run_shell("cd " + quote(t.str()) + " && " + std::string(STRIDE_EXE) +
                          " solve --quiet --set problem.N=10 --out .",
                      &out),
            2)
      << out;
  EXPECT_NE(out.find("current directory"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(t / "keep.txt"));
}

// Ctrl-C during each strategy: the solve stops at its next iteration, the stages run so far
// and the last iterate are written whole, and the exit code is 130. SIGTERM (what Slurm sends
// at a job's time limit) the same: "single-sigterm".
class CtrlC : public ::testing::TestWithParam<std::string> {};

TEST_P(CtrlC, StopsCleanlyAndWritesTheLastIterateWhole) {
  TempDir t("ctrlc");
  const fs::path out = t / "out";
  std::string args = "solve --quiet --no-pictures --out " + quote(out.string());
  const bool sigterm = GetParam() == "single-sigterm";
  if (GetParam() == "continuation") {
    write(t / "cont.yaml", "strategy:\n  type: continuation\n  stages:\n    - {N: 100}\n");
    args += " " + quote(t.str("cont.yaml"));
  } else {
    args += " --strategy " + std::string(sigterm ? "single" : GetParam());
  }
  // The reference problem takes seconds under every strategy; interrupt it well before. MUMPS
  // is pinned: its paths here are known to run for seconds, where stride's faster solver can
  // end a stage (converged or not) within the half second.
  args += " --set solver.ipopt.linear_solver=mumps";
  std::string text;
  run_shell(std::string(STRIDE_EXE) + " " + args + " & pid=$!; sleep 0.5; kill -" +
                (sigterm ? "TERM" : "INT") + " $pid; wait $pid; echo exit=$?",
            &text);
  EXPECT_NE(text.find("exit=130"), std::string::npos) << text;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  EXPECT_EQ(s["status"].get<std::string>(), "interrupted") << s.dump(1);
  for (const auto& e : fs::directory_iterator(t.path())) {
    EXPECT_EQ(e.path().filename().string().rfind("out.", 0), std::string::npos) << e.path();
  }
  EXPECT_TRUE(fs::exists(out / ".stride-output"));
}

INSTANTIATE_TEST_SUITE_P(EveryStrategy, CtrlC,
                         ::testing::Values("single", "two-stage", "continuation", "auto", "race",
                                           "single-sigterm"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

TEST(CtrlC, AStudyStopsItsSolvesAndWritesNothing) {
  TempDir t("ctrlc");
  write(t / "grid.yaml", "slopes: [0.1, 0.11, 0.12]\n");
  std::string text;
  run_shell(std::string(STRIDE_EXE) + " study --jobs 1 --grid " + quote(t.str("grid.yaml")) +
                " --out " + quote(t.str("out")) +
                " 2>&1 & pid=$!; sleep 1; kill -INT $pid; wait $pid; echo exit=$?",
            &text);
  EXPECT_NE(text.find("exit=130"), std::string::npos) << text;
  // The solve cut short is counted as such, not as finished.
  EXPECT_NE(text.find("1 stopped mid-solve"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(t / "out"));
  for (const auto& e : fs::directory_iterator(t.path())) {
    EXPECT_EQ(e.path().filename().string().rfind("out.", 0), std::string::npos) << e.path();
  }
}

TEST(CtrlC, ACompareStopsItsSolveAndWritesNothing) {
  TempDir t("ctrlc_compare");
  std::string text;
  run_shell(
      std::string(STRIDE_EXE) + " compare --sizes 200 --backends ipopt --starts naive --out " +
          quote(t.str("out")) + " 2>&1 & pid=$!; sleep 1; kill -INT $pid; wait $pid; echo exit=$?",
      &text);
  EXPECT_NE(text.find("exit=130"), std::string::npos) << text;
  EXPECT_NE(text.find("interrupted"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(t / "out"));
  for (const auto& e : fs::directory_iterator(t.path())) {
    EXPECT_EQ(e.path().filename().string().rfind("out.", 0), std::string::npos) << e.path();
  }
}

}  // namespace
