// Configuration for `stride solve`: YAML files and --set overrides, strictly checked.

#include "stride/config/run_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "stride/strategies/auto_strategy.hpp"
#include "stride/strategies/registry.hpp"
#include "temp_dir.hpp"

namespace stride::config {

using problem::ConfigError;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const auto path = stride::testing::process_dir() / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string error_key(const std::string& path, const std::vector<std::string>& sets) {
  try {
    load_run_config(path, sets);
  } catch (const ConfigError& e) {
    return e.key();
  }
  return "(no error)";
}

TEST(RunConfig, DefaultsAreTheSpec) {
  const RunConfig r = load_run_config("", {});
  EXPECT_EQ(r.problem.N, 200);
  EXPECT_DOUBLE_EQ(r.problem.contact.kappa, 1e4);
  EXPECT_EQ(r.backend, "ipopt");
  EXPECT_TRUE(r.solver_options.empty());
}

TEST(RunConfig, KeysWorkInAFileAndWithSet) {
  const std::string path = write_file("stride_cfg_ok.yaml", R"(
problem:
  N: 50
  T: 5.5
  slope: 0.1
  distance: 2.0
  contact: {kappa: 5000, vhat: 0.01, f0: 25, mu: 0.8}
solver:
  backend: ipopt
  ipopt: {mu_strategy: adaptive, max_iter: 100, tol: 1e-7}
warm_start: earlier/trajectory.csv
)");
  RunConfig r = load_run_config(path, {});
  EXPECT_EQ(r.problem.N, 50);
  EXPECT_DOUBLE_EQ(r.problem.T, 5.5);
  EXPECT_DOUBLE_EQ(r.problem.slope, 0.1);
  EXPECT_DOUBLE_EQ(r.problem.distance, 2.0);
  EXPECT_DOUBLE_EQ(r.problem.contact.kappa, 5000);
  EXPECT_DOUBLE_EQ(r.problem.contact.vhat, 0.01);
  EXPECT_DOUBLE_EQ(r.problem.contact.f0, 25);
  EXPECT_DOUBLE_EQ(r.problem.contact.mu, 0.8);
  EXPECT_EQ(std::get<std::string>(r.backend_options("ipopt").at("mu_strategy")), "adaptive");
  EXPECT_EQ(std::get<std::int64_t>(r.backend_options("ipopt").at("max_iter")), 100);
  EXPECT_DOUBLE_EQ(std::get<double>(r.backend_options("ipopt").at("tol")), 1e-7);
  // A relative path in a file is beside the file; one given with --set is the shell's.
  EXPECT_EQ(r.warm_start,
            (std::filesystem::absolute(path).parent_path() / "earlier/trajectory.csv").string());
  r = load_run_config(
      path, {"problem.N=80", "problem.T=4", "problem.slope=0.2", "problem.distance=1.5",
             "problem.contact.kappa=2e4", "problem.contact.vhat=0.02", "problem.contact.f0=10",
             "problem.contact.mu=0.5", "solver.backend=ipopt", "solver.ipopt.mumps_pivtol=1e-8",
             "warm_start=other.csv"});
  EXPECT_EQ(r.problem.N, 80);
  EXPECT_DOUBLE_EQ(r.problem.T, 4);
  EXPECT_DOUBLE_EQ(r.problem.slope, 0.2);
  EXPECT_DOUBLE_EQ(r.problem.distance, 1.5);
  EXPECT_DOUBLE_EQ(r.problem.contact.kappa, 2e4);
  EXPECT_DOUBLE_EQ(r.problem.contact.vhat, 0.02);
  EXPECT_DOUBLE_EQ(r.problem.contact.f0, 10);
  EXPECT_DOUBLE_EQ(r.problem.contact.mu, 0.5);
  EXPECT_DOUBLE_EQ(std::get<double>(r.backend_options("ipopt").at("mumps_pivtol")), 1e-8);
  EXPECT_EQ(r.warm_start, "other.csv");
}

TEST(RunConfig, TheModelIsData) {
  const std::string path = write_file("stride_cfg_model.yaml", R"(
problem:
  model:
    base: {x: 0, y: 1.2}
    joints:
      - {coordinate: x, type: prismatic, axis: [1, 0], actuated: true}
      - {coordinate: th1, type: revolute, angle_offset: -1.5707963267948966, actuated: false}
    links:
      - {name: cart, mass: 2, length: 0.3}
      - {name: pole, mass: 1, length: 0.6, com: [0.3, 0], inertia: 0.03}
    contacts:
      - {name: tip, link: 1, point: [0.6, 0]}
  q_initial: [0, 0.2]
  u_max: [80]
)");
  const RunConfig r = load_run_config(path, {});
  ASSERT_EQ(r.problem.model.dof(), 2u);
  EXPECT_EQ(r.problem.model.joints[1].coordinate, "th1");
  EXPECT_FALSE(r.problem.model.joints[1].actuated);
  EXPECT_DOUBLE_EQ(r.problem.model.links[1].com_x, 0.3);
  EXPECT_EQ(r.problem.model.contacts[0].name, "tip");
  EXPECT_EQ(r.problem.u_max.size(), 1u);
}

TEST(RunConfig, BadInputNamesTheKey) {
  EXPECT_EQ(error_key("", {"problem.foo=1"}), "problem.foo");
  EXPECT_EQ(error_key("", {"problem.N=abc"}), "problem.N");
  EXPECT_EQ(error_key("", {"problem.N=1"}), "problem.N");
  EXPECT_EQ(error_key("", {"problem.contact.kappa=-5"}), "problem.contact.kappa");
  EXPECT_EQ(error_key("", {"problem.contact.stiffness=5"}), "problem.contact.stiffness");
  EXPECT_EQ(error_key("", {"solver.backend=magic"}), "solver.backend");
  EXPECT_EQ(error_key("", {"nonsense=3"}), "nonsense");
  EXPECT_EQ(error_key("", {"problem.N"}), "--set");
  EXPECT_EQ(error_key("", {"problem.q_initial=[0, 1]"}), "problem.q_initial");
  EXPECT_EQ(error_key("/no/such/file.yaml", {}), "config");
  const std::string broken = write_file("stride_cfg_bad.yaml", "problem:\n  N: [1, 2\n");
  try {
    load_run_config(broken, {});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "config");
    EXPECT_NE(e.value().find(":"), std::string::npos) << e.what();  // the line
  }
}

TEST(RunConfig, ALongSetUpIsAnnouncedAndAShortOneIsNot) {
  // The recording grows as N times the cube of the coordinates: the reference problem (3) sets
  // up in milliseconds, an 80-coordinate chain on 40 intervals in ~12 s.
  problem::ProblemConfig c = load_run_config("", {}).problem;
  EXPECT_EQ(setup_notice(c), "");
  c.N = 20000;
  EXPECT_EQ(setup_notice(c), "");
  c.N = 40;
  c.model.joints.resize(80, c.model.joints.back());
  c.model.links.resize(80, c.model.links.back());
  ASSERT_EQ(c.model.dof(), 80u);
  const std::string notice = setup_notice(c);
  EXPECT_NE(notice.find("40 intervals of a model of 80 coordinates"), std::string::npos) << notice;
  EXPECT_NE(notice.find(" s before the first iteration"), std::string::npos) << notice;
  c.model.joints.resize(1000, c.model.joints.back());
  c.model.links.resize(1000, c.model.links.back());
  EXPECT_NE(setup_notice(c).find(" h before"), std::string::npos) << setup_notice(c);
}

/// The registry's phrase for auto quotes auto's own bounds; it must move when they do.
TEST(StrategyRegistry, AutosPhraseQuotesItsBounds) {
  const std::string how(strategies::strategy_info(strategies::StrategyKind::kAuto).how);
  EXPECT_NE(how.find("above N = " + std::to_string(strategies::kAutoLargestContinuationN)),
            std::string::npos)
      << how;
  EXPECT_NE(how.find("N <= " + std::to_string(strategies::kAutoAlwaysDirectN)), std::string::npos)
      << how;
}

TEST(StrategyRegistry, EveryStrategyIsAcceptedByNameAndTheListsComeFromTheTable) {
  EXPECT_EQ(strategies::strategy_names_text(), "single, two-stage, continuation, auto or race");
  ASSERT_EQ(strategies::strategy_names().size(), strategies::strategy_table().size());
  for (const strategies::StrategyInfo& s : strategies::strategy_table()) {
    EXPECT_EQ(strategies::find_strategy(s.name), &s);
    EXPECT_EQ(&strategies::strategy_info(s.kind), &s);
    EXPECT_NE(strategies::strategy_help_text().find(s.help), std::string::npos) << s.name;
    EXPECT_NE(strategies::strategy_how_text().find(s.how), std::string::npos) << s.name;
    const std::string set = "strategy.type=" + std::string(s.name);
    if (s.kind == strategies::StrategyKind::kContinuation) {  // needs its stages
      try {
        load_run_config("", {set});
        FAIL() << "continuation without stages";
      } catch (const ConfigError& e) {
        EXPECT_EQ(e.key(), "strategy.stages");
      }
      continue;
    }
    EXPECT_EQ(load_run_config("", {set}).strategy.type, s.name);
  }
  try {
    load_run_config("", {"strategy.type=fastest"});
    FAIL() << "an unknown strategy";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "strategy.type");
    EXPECT_NE(std::string(e.what()).find(strategies::strategy_names_text()), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(strategies::find_strategy("fastest"), nullptr);
  EXPECT_THROW(strategies::strategy_kind("fastest"), std::invalid_argument);
}

}  // namespace
}  // namespace stride::config
