// The configuration written out (to_yaml: --print-config, config.yaml) reads back as the same
// configuration, and the key table behind docs/config.md names exactly the keys the reader
// takes: neither can drift from the code.

#include "stride/config/config_reference.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>

#include "stride/backends/solver.hpp"
#include "stride/config/run_config.hpp"
#include "stride/problem/config_keys.hpp"
#include "temp_dir.hpp"

namespace stride::config {

using problem::ConfigError;

namespace {

// A tree: two legs from one body (the second names its parent), walking a gait cycle.
const char* kTree = R"(
problem:
  model:
    joints:
      - {coordinate: x, type: prismatic, axis: [1, 0], offset: [0, 0.8], actuated: false}
      - {coordinate: left, type: revolute, angle_offset: -1.5707963267948966}
      - {coordinate: right, type: revolute, angle_offset: -1.5707963267948966, parent: body}
    links:
      - {name: body, mass: 5, length: 0.2}
      - {name: left_leg, mass: 1, length: 0.7, com: [0.35, 0], inertia: 0.04}
      - {name: right_leg, mass: 1, length: 0.7, com: [0.35, 0], inertia: 0.04}
    contacts:
      - {name: left_foot, link: 1, point: [0.7, 0]}
      - {name: right_foot, link: 2, point: [0.7, 0], radius: 0.05}
  q_initial: [0, 0.3, -0.3]
  q_lower: [-.inf, -1, -1]
  q_upper: [.inf, 1, 1]
  u_max: [30, 30]
  periodic: true
)";

const char* kChain = R"(
problem:
  model:
    base: {x: 0.5, y: 1.0, angle: 0.1}
    joints:
      - {coordinate: x, type: prismatic, axis: [1, 0], actuated: false}
      - {type: revolute, offset: [0, 0], angle_offset: -1.5707963267948966}
    links:
      - {name: body, mass: 5, length: 0.2}
      - {name: leg, mass: 1, length: 0.7, com: [0.35, 0], inertia: 0.04}
    contacts:
      - {name: foot, link: 1, point: [0.7, 0]}
  q_initial: [0, 0.3]
  q_lower: [-.inf, -1]
  q_upper: [.inf, 1]
  u_max: [30]
)";

/// Configurations that between them set every key the reader takes.
std::vector<RunConfig> samples() {
  const std::string option_file = (stride::testing::process_dir() / "stride_cfg.opt").string();
  std::ofstream(option_file) << "# an Ipopt option file\nmax_iter 100\n";
  std::vector<RunConfig> out;
  out.push_back(parse_run_config_text("", "defaults", {}));
  out.push_back(parse_run_config_text(
      "", "many keys",
      {"problem.N=37", "problem.slope=0.1234567890123", "problem.q_final=[3, 0.7, -1.5]",
       "problem.weights.sliding=0.5", "problem.fn_min=0.25", "solver.ipopt.tol=1e-9",
       "solver.ipopt.max_iter=77", "solver.ipopt.mu_strategy=adaptive",
       "solver.ipopt.bound_push=1.0", "solver.slsqp.max_eval=5", "solver.ceres.rho_init=20",
       "solver.log=solver", "solver.option_file=" + option_file,
       "warm_start=earlier/trajectory.csv", "strategy.type=two-stage",
       "strategy.warm_start_mode=primal-dual", "strategy.physical_transfer=true",
       "strategy.predict=true", "strategy.stage1.N=12"}));
  out.push_back(parse_run_config_text(
      "strategy: {type: continuation, stages: [{N: 20, contact: {kappa: 1000}}, {N: 40}]}",
      "continuation", {"problem.model=cart_double_pendulum", "problem.distance=1"}));
  out.push_back(parse_run_config_text(kChain, "chain", {}));
  out.push_back(parse_run_config_text(kTree, "tree", {}));
  // Every option a backend defines, at its default (which the reader must accept).
  std::vector<std::string> options;
  for (const std::string& b : backends::backend_names()) {
    for (const backends::BackendOption& o : backends::make_solver(b)->options()) {
      options.push_back("solver." + b + "." + o.spec.name + "=" +
                        problem::value_text(o.default_value));
    }
  }
  out.push_back(parse_run_config_text("", "every backend option", options));
  out.push_back(
      parse_run_config_text("mpc: {horizon: 1.0, delay: none, noise: {q: 0.001}, "
                            "pushes: [{time: 2, link: 0, impulse: [15, 0]}]}",
                            "mpc", {}));
  return out;
}

void expect_same(const RunConfig& a, const RunConfig& b) {
  EXPECT_EQ(a.problem, b.problem);
  EXPECT_EQ(a.preliminary, b.preliminary);
  EXPECT_EQ(a.strategy.type, b.strategy.type);
  EXPECT_EQ(a.strategy.warm_start_mode, b.strategy.warm_start_mode);
  EXPECT_EQ(a.strategy.physical_transfer, b.strategy.physical_transfer);
  EXPECT_EQ(a.strategy.predict, b.strategy.predict);
  EXPECT_EQ(a.backend, b.backend);
  EXPECT_EQ(a.backend_options("ipopt"), b.backend_options("ipopt"));
  EXPECT_EQ(a.backend_options("slsqp"), b.backend_options("slsqp"));
  EXPECT_EQ(a.backend_options("ceres"), b.backend_options("ceres"));
  EXPECT_EQ(a.option_file, b.option_file);
  EXPECT_EQ(a.solver_log, b.solver_log);
  EXPECT_EQ(a.warm_start, b.warm_start);
  EXPECT_EQ(a.model_name, b.model_name);
  EXPECT_EQ(a.mpc_given, b.mpc_given);
  EXPECT_EQ(a.mpc.tolerance, b.mpc.tolerance);
  EXPECT_EQ(a.mpc.horizon, b.mpc.horizon);
  EXPECT_EQ(a.mpc.noise_q, b.mpc.noise_q);
  EXPECT_EQ(a.mpc.delay, b.mpc.delay);
  ASSERT_EQ(a.mpc.pushes.size(), b.mpc.pushes.size());
  for (std::size_t i = 0; i < a.mpc.pushes.size(); ++i) {
    EXPECT_EQ(a.mpc.pushes[i].time, b.mpc.pushes[i].time);
    EXPECT_EQ(a.mpc.pushes[i].impulse_x, b.mpc.pushes[i].impulse_x);
  }
}

TEST(ConfigYaml, ReadsBackAsTheSameConfiguration) {
  for (const RunConfig& r : samples()) {
    const std::string text = to_yaml(r);
    SCOPED_TRACE(text);
    const RunConfig back = parse_run_config_text(text, "written", {});
    expect_same(r, back);
    EXPECT_EQ(to_yaml(back), text);
  }
}

TEST(ConfigYaml, OptionTypesSurvive) {
  const RunConfig r = samples()[1];
  const RunConfig back = parse_run_config_text(to_yaml(r), "written", {});
  // 1.0 stays a real number and 77 an integer: Ipopt tells the two apart.
  EXPECT_TRUE(std::holds_alternative<double>(back.backend_options("ipopt").at("bound_push")));
  EXPECT_TRUE(std::holds_alternative<std::int64_t>(back.backend_options("ipopt").at("max_iter")));
  EXPECT_TRUE(std::holds_alternative<std::string>(back.backend_options("ipopt").at("mu_strategy")));
}

TEST(ConfigReference, TableNamesExactlyTheKeysTheReaderTakes) {
  std::set<std::string> written;
  for (const RunConfig& r : samples()) {
    for (const std::string& k : leaf_keys(to_yaml(r))) written.insert(k);
  }
  std::set<std::string> table;
  for (const ConfigKey& k : config_keys()) {
    EXPECT_TRUE(table.insert(k.key).second) << "listed twice: " << k.key;
    EXPECT_FALSE(k.type.empty()) << k.key;
    EXPECT_FALSE(k.meaning.empty()) << k.key;
  }
  // problem.model is a name in most samples and a map in one: both spellings are the key.
  written.erase("problem.model");
  table.erase("problem.model");
  table.erase("problem.model.mjcf");  // read, never written: the model is written as a tree
  for (const auto& k : written) EXPECT_TRUE(table.count(k)) << "not in the table: " << k;
  for (const auto& k : table) EXPECT_TRUE(written.count(k)) << "the reader never writes: " << k;
}

TEST(ConfigReference, DocsConfigIsTheGeneratedReference) {
  std::ifstream in(std::string(STRIDE_SOURCE_DIR) + "/docs/config.md");
  ASSERT_TRUE(in) << "docs/config.md is missing: stride config-reference > docs/config.md";
  const std::string committed((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
  // The grid and suite files' sections follow (tests/apps/input_files_test.cpp checks them).
  EXPECT_EQ(committed.substr(0, config_reference_markdown().size()), config_reference_markdown())
      << "docs/config.md is stale: regenerate it with stride config-reference > docs/config.md";
}

TEST(ConfigReference, EveryKeyHasADefaultOrSaysWhy) {
  const std::string md = config_reference_markdown();
  EXPECT_EQ(md.find("| `(none)` | (none)"), std::string::npos);
  for (const ConfigKey& k : config_keys()) {
    EXPECT_NE(md.find("| `" + k.key + "` |"), std::string::npos) << k.key;
  }
  EXPECT_NE(md.find("| `problem.N` | an integer in [2, 1000000] | `200` |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| `problem.model.links[].mass` | a number in [0, 1e9] (kg) | `1.0` |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| `solver.slsqp.max_eval` | an integer in [1, 2147483647] | `5000` |"),
            std::string::npos)
      << md;
}

TEST(ConfigYaml, PrintsQFinalAsTheDefaultWhenNotGiven) {
  const std::string text = to_yaml(parse_run_config_text("", "defaults", {}));
  EXPECT_NE(text.find("q_final: ~  # default: q_initial, travel_joint moved by distance"),
            std::string::npos)
      << text;
  const RunConfig given = parse_run_config_text("", "given", {"problem.q_final=[3, 0.7, -1.5]"});
  EXPECT_NE(to_yaml(given).find("q_final: [3.0, 0.7, -1.5]"), std::string::npos);
  // ~ is the default again, also over a value given earlier.
  EXPECT_FALSE(
      parse_run_config_text("problem: {q_final: [3, 0.7, -1.5]}", "reset", {"problem.q_final=~"})
          .problem.q_final);
}

/// Each key of the problem's table, set by --set to its default's text, gives the default
/// configuration: the reader takes every key by the table's name and kind.
TEST(ConfigReference, EveryProblemKeyIsReadByItsTableEntry) {
  const RunConfig defaults = parse_run_config_text("", "defaults", {});
  for (const auto& k : problem::problem_keys()) {
    const RunConfig r = parse_run_config_text(
        "", "one key", {"problem." + k.name + "=" + problem::value_text(k.get(defaults.problem))});
    EXPECT_EQ(r.problem, defaults.problem) << k.name;
  }
}

/// The option maps of every backend are checked whichever backend runs: the reference's
/// drift (solver.slsqp.max_iter listed, refused by SLSQP, accepted unread under Ipopt) is gone.
TEST(ConfigReference, EveryBackendsOptionsAreCheckedWhicheverRuns) {
  const auto key_of = [](const std::vector<std::string>& sets) {
    try {
      parse_run_config_text("", "options", sets);
    } catch (const ConfigError& e) {
      return e.key();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(key_of({"solver.slsqp.max_iter=5"}), "solver.slsqp.max_iter");
  EXPECT_EQ(key_of({"solver.ceres.penalty=10"}), "solver.ceres.penalty");
  EXPECT_EQ(key_of({"solver.ceres.rho_init=-1"}), "solver.ceres.rho_init");
  EXPECT_EQ(key_of({"solver.ceres.rho_init=100", "solver.ceres.rho_max=10"}),
            "solver.ceres.rho_max");
  EXPECT_EQ(key_of({"solver.slsqp.stop_rule=never"}), "solver.slsqp.stop_rule");
  EXPECT_EQ(key_of({"solver.slsqp.max_eval=1.5"}), "solver.slsqp.max_eval");
  EXPECT_EQ(key_of({"solver.ipopt.no_such_option=1"}), "solver.ipopt.no_such_option");
  EXPECT_EQ(key_of({"solver.ipopt.linear_solver=ma27"}), "solver.ipopt.linear_solver");
  EXPECT_EQ(key_of({"solver.ipopt.stride_zero_pivot_tolerance=0.5"}),
            "solver.ipopt.stride_zero_pivot_tolerance");
  EXPECT_EQ(key_of({"solver.ipopt.max_iter=abc"}), "solver.ipopt.max_iter");
  EXPECT_EQ(key_of({"solver.backend=slsqp", "solver.ipopt.nonsense=1"}), "solver.ipopt.nonsense");
  EXPECT_EQ(key_of({"solver.ipopt.mu_strategy=adaptive", "solver.ipopt.tol=1e-9",
                    "solver.slsqp.max_eval=10", "solver.ceres.schedule=classic"}),
            "(no error)");
  try {
    parse_run_config_text("", "options", {"solver.slsqp.stop_rule=never"});
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.allowed(), "restart, no_tolerances or nlopt");
  }
}

}  // namespace
}  // namespace stride::config
