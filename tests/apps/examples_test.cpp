// The files in examples/ are what users copy: each must read, and the robot defined only in
// YAML must solve end to end through the real binary, with both of its contact points used.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "stride/config/run_config.hpp"
#include "stride/study/grid.hpp"
#include "temp_dir.hpp"

namespace stride::apps {

using config::load_run_config;
using config::parse_run_config_text;
using config::RunConfig;
using study::make_grid;

namespace {

namespace fs = std::filesystem;
using stride::testing::quote;
using stride::testing::run_stride;

const fs::path kExamples = fs::path(STRIDE_SOURCE_DIR) / "examples";

TEST(Examples, EveryConfigurationReads) {
  int configs = 0;
  for (const auto& entry : fs::directory_iterator(kExamples)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    if (entry.path().stem() == "slope-sweep") {
      EXPECT_NO_THROW(make_grid(entry.path().string(), {}));
    } else {
      EXPECT_NO_THROW(load_run_config(entry.path().string(), {}));
      ++configs;
    }
  }
  EXPECT_GE(configs, 4);
}

TEST(Examples, ReferenceIsTheDefaultProblem) {
  const RunConfig r = load_run_config((kExamples / "reference.yaml").string(), {});
  EXPECT_EQ(r.problem, RunConfig{}.problem);
  EXPECT_EQ(r.strategy.type, "single");
}

TEST(Examples, TheHeelToeWalkerDefinedInYamlSolvesWithBothContacts) {
  const fs::path out = stride::testing::process_dir() / "stride_test_walker";
  fs::remove_all(out);
  std::string output;
  // N = 40 keeps the test short; the example's own N = 100 converges too (667 iterations here).
  const int code =
      run_stride("solve " + quote((kExamples / "heel-toe-walker.yaml").string()) +
                     " --quiet --no-pictures --set problem.N=40 --out " + quote(out.string()),
                 &output);
  ASSERT_EQ(code, 0) << output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  EXPECT_TRUE(s["converged"].get<bool>());
  EXPECT_EQ(s["problem"], "custom");
  EXPECT_EQ(s["model"]["dof"], 4);
  EXPECT_EQ(s["model"]["actuated"], 3);
  EXPECT_EQ(s["model"]["contacts"], 2);
  EXPECT_LE(s["constraint_violation"].get<double>(), 1e-6);

  // The trajectory has a force pair per contact, and each contact both presses on the ground
  // (beyond f0, the force at zero gap) and lifts off at some time: the walker uses heel and
  // toe, not one point. (The carriage's track carries most of the weight, as in the PRR.)
  std::ifstream csv(out / "trajectory.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "t,x,hip,knee,ankle,x_dot,hip_dot,knee_dot,ankle_dot,u_hip,u_knee,u_ankle,ft_heel,"
            "fn_heel,ft_toe,fn_toe");
  double max_fn_heel = 0, max_fn_toe = 0;
  int heel_off = 0, toe_off = 0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, ',');) v.push_back(std::stod(field));
    ASSERT_EQ(v.size(), 16u);
    max_fn_heel = std::max(max_fn_heel, v[13]);
    max_fn_toe = std::max(max_fn_toe, v[15]);
    heel_off += v[13] < 1.0;
    toe_off += v[15] < 1.0;
  }
  const double f0 = 20.0;
  EXPECT_GT(max_fn_heel, f0);
  EXPECT_GT(max_fn_toe, f0);
  EXPECT_GT(heel_off, 0);
  EXPECT_GT(toe_off, 0);

  // The output directory holds the configuration that ran, and it reads back to the same one.
  const RunConfig used = load_run_config((out / "config.yaml").string(), {});
  const RunConfig asked =
      load_run_config((kExamples / "heel-toe-walker.yaml").string(), {"problem.N=40"});
  EXPECT_EQ(used.problem, asked.problem);
}

TEST(Examples, TheHopperReadFromMjcfHopsACycleSolvedFromTheNaiveGuessByAuto) {
  // A floating base and one leg, its model read from examples/hopper.xml beside the
  // configuration; N = 40, the example's own; a periodic cycle.
  const fs::path out = stride::testing::process_dir() / "stride_test_hopper";
  fs::remove_all(out);
  std::string output;
  const int code =
      run_stride("solve " + quote((kExamples / "hopper.yaml").string()) +
                     " --strategy auto --quiet --no-pictures --out " + quote(out.string()),
                 &output);
  ASSERT_EQ(code, 0) << output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  EXPECT_TRUE(s["converged"].get<bool>());
  // The saved configuration is the tree itself, and reads without the MJCF file.
  const RunConfig saved = load_run_config((out / "config.yaml").string(), {});
  EXPECT_EQ(saved.problem.model.dof(), 6u);
  EXPECT_EQ(saved.problem.model.joints[4].coordinate, "leg_joint");
  EXPECT_TRUE(saved.problem.periodic);

  // It hops: on some nodes no contact carries load (every fn below 1 % of the peak), on others
  // the foot pushes; and the cycle closes: the last node is the first, 1 m further on.
  std::ifstream csv(out / "trajectory.csv");
  std::string header, line;
  std::getline(csv, header);
  std::vector<std::size_t> fn;
  {
    std::stringstream ss(header);
    std::size_t i = 0;
    for (std::string name; std::getline(ss, name, ','); ++i) {
      if (name.rfind("fn", 0) == 0) fn.push_back(i);
    }
  }
  ASSERT_EQ(fn.size(), 2u);  // the foot capsule's two ends
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, ',');) v.push_back(std::stod(field));
    rows.push_back(v);
  }
  ASSERT_EQ(rows.size(), 41u);
  double peak = 0;
  for (const auto& r : rows) {
    for (const std::size_t i : fn) peak = std::max(peak, r[i]);
  }
  int flight = 0, stance = 0;
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {  // the last row repeats interval N-1's
    double most = 0;
    for (const std::size_t i : fn) most = std::max(most, rows[k][i]);
    flight += most < 0.01 * peak;
    stance += most > 20.0;  // beyond f0, the force at zero gap
  }
  EXPECT_GT(flight, 0);
  EXPECT_GT(stance, 0);
  for (std::size_t i = 1; i <= 12; ++i) {
    const double moved = i == 1 ? 1.0 : 0.0;  // rootx travels 1 m
    EXPECT_NEAR(rows.back()[i] - rows.front()[i], moved, 1e-6) << header;
  }
}

TEST(Examples, StrideMpcDrivesTheHopperOnItsPlantToTheTasksEnd) {
  // The travel-and-stop hopper of examples/hopper-mpc.yaml, its model read from MJCF, driven at
  // 50 Hz: the loop runs to T on a plant that does not fail, each step within its iteration cap.
  // (Whether the task is met is measured in docs/models.md, not asserted: it is not yet.)
  const fs::path out = stride::testing::process_dir() / "stride_test_hopper_mpc";
  fs::remove_all(out);
  std::string output;
  const int code = run_stride("mpc " + quote((kExamples / "hopper-mpc.yaml").string()) +
                                  " --quiet --no-pictures --out " + quote(out.string()),
                              &output);
  ASSERT_EQ(code, 0) << output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  const auto& loop = s["closed_loop"];
  EXPECT_TRUE(loop["ran"].get<bool>());
  EXPECT_TRUE(loop["plant_ok"].get<bool>());
  EXPECT_DOUBLE_EQ(loop["time_reached"].get<double>(), 2.0);
  // 2 s at 50 Hz is 97 steps when each ends within its period; on a loaded machine a late step
  // holds its plan longer and fewer run (68-71 with three runs on two cores), so the count
  // only says the loop kept stepping.
  EXPECT_GT(s["steps"]["count"].get<int>(), 40);
  EXPECT_LE(s["steps"]["iterations"]["max"].get<double>(), 3.0);
}

TEST(Examples, PrintConfigShowsTheEffectiveConfigurationAndSolvesNothing) {
  std::string output;
  const int code =
      run_stride("solve " + quote((kExamples / "steep-slope-two-stage.yaml").string()) +
                     " --set problem.N=60 --print-config",
                 &output);
  ASSERT_EQ(code, 0) << output;
  const RunConfig printed = parse_run_config_text(output, "printed", {});
  EXPECT_EQ(printed.problem.N, 60);
  EXPECT_EQ(printed.strategy.type, "two-stage");
  ASSERT_EQ(printed.preliminary.size(), 1u);
  EXPECT_EQ(printed.preliminary[0].N, 30);                  // the default first stage, N/2
  EXPECT_EQ(output.find("results in"), std::string::npos);  // nothing was solved
}

}  // namespace
}  // namespace stride::apps

namespace stride::apps {
namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The README's C++ example is tests/consumer/main.cpp between its two `// [readme]` markers,
// dedented by the function body's two spaces; the consumer is built and run by the test command.
TEST(Readme, ShowsTheConsumerProgramVerbatim) {
  const std::string program = read_text(fs::path(STRIDE_SOURCE_DIR) / "tests/consumer/main.cpp");
  const std::string marker = "  // [readme]\n";
  const auto first = program.find(marker);
  ASSERT_NE(first, std::string::npos);
  const auto second = program.find(marker, first + marker.size());
  ASSERT_NE(second, std::string::npos);
  std::stringstream body(program.substr(first + marker.size(), second - first - marker.size()));
  std::string expected;
  for (std::string line; std::getline(body, line);) {
    expected += (line.rfind("  ", 0) == 0 ? line.substr(2) : line) + "\n";
  }
  const std::string readme = read_text(fs::path(STRIDE_SOURCE_DIR) / "README.md");
  EXPECT_NE(readme.find("```cpp\n" + expected + "```\n"), std::string::npos)
      << "README.md's C++ block differs from tests/consumer/main.cpp; it should read:\n"
      << expected;
}

}  // namespace
}  // namespace stride::apps
