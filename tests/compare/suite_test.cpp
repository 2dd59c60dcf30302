// The suite file of `stride compare`: what a good one gives, and every bad input refused with the
// key named, before anything is solved.

#include "stride/compare/suite.hpp"

#include <gtest/gtest.h>

#include <string>

namespace stride::compare {

using config::RunConfig;
using problem::ConfigError;

namespace {

constexpr const char* kGood =
    "models:\n"
    "  prr: {}\n"
    "  steep: {set: [problem.slope=0.2]}\n"
    "N: [6, 8]\n"
    "starts: [naive, near_coarse]\n"
    "ensemble: {instances: 3, scale: 1e-10}\n"
    "solvers: [ipopt, slsqp-plain, {name: mine, backend: ceres, options: {rho_init: 100}}]\n"
    "time_limit: 5\n";

TEST(CompareSuite, AGoodFileGivesEveryModelSizeAndInstance) {
  const Suite s = parse_suite(kGood, "good.yaml", "", {});
  ASSERT_EQ(s.models.size(), 2u);
  EXPECT_EQ(s.models[0].name, "prr");
  EXPECT_EQ(s.models[1].ensemble.instances, 3);
  EXPECT_EQ(s.models[1].ensemble.scale, 1e-10);
  EXPECT_EQ(s.sizes, (std::vector<int>{6, 8}));
  ASSERT_EQ(s.solvers.size(), 3u);
  EXPECT_EQ(s.solvers[1].backend, "slsqp");
  EXPECT_EQ(std::get<std::string>(s.solvers[1].options.at("stop_rule")), "nlopt");
  EXPECT_EQ(std::get<std::int64_t>(s.solvers[2].options.at("rho_init")), 100);
  EXPECT_EQ(s.time_limit, 5);
  const std::vector<Instance> all = suite_instances(s);
  ASSERT_EQ(all.size(), 12u);  // 2 models x 2 sizes x 3 instances
  EXPECT_EQ(all[3].model, "prr");
  EXPECT_EQ(all[3].N, 8);
  EXPECT_EQ(all[3].k, 0);
  const Instance& last = all.back();
  EXPECT_EQ(last.model, "steep");
  EXPECT_DOUBLE_EQ(last.config.problem.slope, 0.2 * (1 + 2e-10));
  EXPECT_DOUBLE_EQ(last.parameter_value, 0.2 * (1 + 2e-10));
  EXPECT_EQ(last.config.problem.N, 8);
}

TEST(CompareSuite, TheCommandLinesSetsApplyToEveryModelAfterItsOwn) {
  const Suite s = parse_suite(kGood, "good.yaml", "", {"problem.T=5"});
  for (const Instance& i : suite_instances(s)) EXPECT_EQ(i.config.problem.T, 5);
}

/// The text of kGood with `from` replaced by `to`.
std::string with(const std::string& from, const std::string& to) {
  std::string t = kGood;
  const auto at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return t.replace(at, from.size(), to);
}

TEST(CompareSuite, EveryBadInputNamesItsKey) {
  const std::pair<std::string, std::string> cases[] = {
      {"not: [a, map", "--suite"},
      {"[1, 2]", "--suite"},
      {with("time_limit: 5", "time_limit: 5\ncolour: red"), "suite.colour"},
      {with("  prr: {}\n", ""), "suite.models.steep"},  // still valid: steep alone
      {with("N: [6, 8]", "N: []"), "suite.N"},
      {with("N: [6, 8]", "N: [6, six]"), "suite.N"},
      {with("N: [6, 8]", "N: [6, 1]"), "suite.N"},
      {with("N: [6, 8]", "N: [6, 6]"), "suite.N"},
      {with("N: [6, 8]", "N: [3, 8]"), "suite.N"},  // near_coarse needs N >= 4
      {with("starts: [naive, near_coarse]", "starts: [warm]"), "suite.starts"},
      {with("starts: [naive, near_coarse]", "starts: [naive, naive]"), "suite.starts"},
      {with("solvers: [ipopt,", "solvers: [gurobi,"), "suite.solvers[0]"},
      {with("backend: ceres", "backend: knitro"), "suite.solvers[2].backend"},
      {with("{name: mine,", "{nme: mine,"), "suite.solvers[2].nme"},
      {with("{name: mine,", "{name: a/b,"), "suite.solvers[2].name"},
      {with("steep: {set", "../steep: {set"), "suite.models"},
      {with("time_limit: 5", "time_limit: 5\ntime_limit: 6"), "suite.time_limit"},
      {with("  steep: {set: [problem.slope=0.2]}", "  prr: {set: [problem.slope=0.2]}"),
       "suite.models.prr"},
      {with("rho_init: 100", "rho_init: -1"), "suite.solvers[2] (mine)"},
      {with("{name: mine,", "{name: mine, strategy: [auto],"), "suite.solvers[2].strategy"},
      {with("{name: mine,", "{name: mine, strategy: {type: continuation},"),
       "solver mine on prr (N = 6): strategy.stages"},
      {std::string("N: [6]\x01\n"), "--suite"},
      {with("slsqp-plain", "ipopt"), "suite.solvers[1]"},  // a name twice
      {with("{instances: 3, scale: 1e-10}", "{instances: 0}"), "suite.models.prr.ensemble"},
      {with("{instances: 3, scale: 1e-10}", "{scale: 2}"), "suite.models.prr.ensemble"},
      {with("{instances: 3, scale: 1e-10}", "{parameter: problem.fn_min}"),
       "suite.models.prr.ensemble.parameter"},  // 0 in the model: no ensemble
      {with("steep: {set: [problem.slope=0.2]}", "steep: {set: [problem.slope=red]}"),
       "suite.models.steep"},
      {with("steep: {set: [problem.slope=0.2]}", "steep: {config: no/such.yaml}"),
       "suite.models.steep.config"},
      {with("steep: {set: [problem.slope=0.2]}", "steep: {sets: []}"), "suite.models.steep.sets"},
      {with("time_limit: 5", "time_limit: -1"), "suite.time_limit"},
      {with("time_limit: 5", "time_limit: soon"), "suite.time_limit"},
  };
  for (const auto& [text, key] : cases) {
    if (key == "suite.models.steep" && text.find("prr") == std::string::npos) {
      EXPECT_NO_THROW(parse_suite(text, "bad.yaml", "", {}));
      continue;
    }
    try {
      (void)parse_suite(text, "bad.yaml", "", {});
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.key()).rfind(key, 0), 0u)
          << "expected " << key << ", got: " << e.what() << "\n"
          << text;
    }
  }
}

TEST(CompareSuite, TheShippedSuiteLoads) {
  const Suite s = load_suite(STRIDE_SOURCE_DIR "/bench/suites/solvers.yaml", {});
  EXPECT_EQ(s.models.size(), 5u);
  EXPECT_EQ(s.sizes, (std::vector<int>{10, 20, 40}));
  EXPECT_EQ(s.starts, start_kinds());  // the cart's near_gravity after the suite's six
  EXPECT_EQ(s.models[2].name, "cart");
  EXPECT_EQ(std::count(s.models[2].starts.begin(), s.models[2].starts.end(), "near_kappa"), 0);
  // Q's gait cycles, their instances moved in travel (level ground has no slope to move).
  EXPECT_EQ(s.models[3].name, "hopper");
  EXPECT_EQ(s.models[4].name, "biped");
  EXPECT_EQ(s.models[4].ensemble.parameter, "problem.distance");
  EXPECT_EQ(suite_instances(s).size(), 5u * 3u * 4u);
  for (const char* other :
       {"solvers_heldout.yaml", "solvers_plain.yaml", "strategies.yaml", "strategies_heldout.yaml",
        "paper_strategies.yaml", "strategies_slsqp.yaml", "strategies_heldout2.yaml", "gaits.yaml",
        "ceres_line_search.yaml"}) {
    EXPECT_NO_THROW((void)load_suite(std::string(STRIDE_SOURCE_DIR "/bench/suites/") + other, {}))
        << other;
  }
}

TEST(CompareSuite, AModelNamesItsOwnStartsAndAStrategyEntrantItsSection) {
  const Suite s = parse_suite(with("  steep: {set: [problem.slope=0.2]}",
                                   "  steep: {set: [problem.slope=0.2], starts: [naive, near_T]}") +
                                  "",
                              "good.yaml", "", {});
  EXPECT_EQ(s.models[1].starts, (std::vector<std::string>{"naive", "near_T"}));
  EXPECT_EQ(s.models[0].starts, (std::vector<std::string>{"naive", "near_coarse"}));
  EXPECT_EQ(s.starts, (std::vector<std::string>{"naive", "near_coarse", "near_T"}));
  const Suite t =
      parse_suite(with("{name: mine, backend: ceres, options: {rho_init: 100}}",
                       "{name: mine, backend: ceres, strategy: {type: two-stage, stage1: {N: 4}}}"),
                  "good.yaml", "", {});
  ASSERT_TRUE(t.solvers[2].runs_strategy());
  const RunConfig rc = entrant_config(suite_instances(t)[3], t.solvers[2]);  // prr, N = 8
  EXPECT_EQ(rc.backend, "ceres");
  EXPECT_EQ(rc.strategy.type, "two-stage");
  ASSERT_EQ(rc.preliminary.size(), 1u);
  EXPECT_EQ(rc.preliminary[0].N, 4);
  EXPECT_EQ(rc.problem.N, 8);
}

TEST(CompareSuite, NamesAreSafeFileNames) {
  for (const char* good : {"prr", "ipopt-mumps", "ceres+auto", "N20.v2", "A_b"}) {
    EXPECT_NO_THROW(check_safe_name(good, "k")) << good;
  }
  for (const std::string& bad :
       std::vector<std::string>{"", "..", ".", "../x", "a/b", "a\\b", ".hidden", "-x", "a b",
                                std::string(65, 'a'), std::string("a\0b", 3)}) {
    EXPECT_THROW(check_safe_name(bad, "k"), ConfigError) << bad;
    EXPECT_NO_THROW(check_safe_name(safe_name_from(bad), "k")) << bad;  // what stride derives
  }
  EXPECT_EQ(safe_name_from("my run"), "my_run");
  EXPECT_EQ(safe_name_from(".hidden"), "m.hidden");
}

}  // namespace
}  // namespace stride::compare
