// The grid and suite files' key tables (study::grid_keys, compare::suite_*_keys) hold the keys
// their readers take, no more and no fewer: a file with every key of the table reads, a key
// the table lacks is refused naming the known ones and the nearest, a key given twice is
// refused; docs/config.md is the generated reference, those tables included.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "command_line.hpp"
#include "stride/compare/suite.hpp"
#include "stride/problem/config_error.hpp"
#include "stride/study/grid.hpp"

namespace stride {
namespace {

using problem::ConfigError;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> names(const std::vector<config::ConfigKey>& keys) {
  std::vector<std::string> out;
  for (const auto& k : keys) out.push_back(k.key);
  return out;
}

TEST(InputFiles, AGridWithEveryKeyOfItsTableReads) {
  // One value per key of grid_keys(), in the table's order: the test fails when a key is added
  // to the reader and not to the table (refused) or to the table and not here.
  const std::string text =
      "base: {N: 10}\nreference: true\nslopes: [0.05, 0.1]\nN1: [5]\nkappa_factor: [0.5]\n"
      "vhat_factor: [2]\nauto: true\nrace: false\nensemble: 2\nbackends: [ipopt, slsqp]\n";
  EXPECT_EQ(names(study::grid_keys()),
            (std::vector<std::string>{"base", "reference", "slopes", "N1", "kappa_factor",
                                      "vhat_factor", "auto", "race", "ensemble", "backends"}));
  const study::Grid g = study::parse_grid(text, "all.yaml", {});
  EXPECT_EQ(g.cells.size(), 2u * 2u * 3u);  // backends x slopes x (single, auto, two-stage)
  EXPECT_EQ(g.ensemble.instances, 2);
}

TEST(InputFiles, AGridKeyNotInTheTableOrGivenTwiceIsRefusedNamingIt) {
  const std::string near = error_of([] { study::parse_grid("slope: [0.1]\n", "g.yaml", {}); });
  EXPECT_NE(near.find("grid.slope = (present)"), std::string::npos) << near;
  EXPECT_NE(near.find("did you mean slopes?"), std::string::npos) << near;
  const std::string twice =
      error_of([] { study::parse_grid("auto: true\nauto: false\n", "g.yaml", {}); });
  EXPECT_NE(twice.find("grid.auto = (given twice)"), std::string::npos) << twice;
}

TEST(InputFiles, ASuiteWithEveryKeyOfItsTablesReads) {
  EXPECT_EQ(
      names(compare::suite_keys()),
      (std::vector<std::string>{"models", "N", "starts", "ensemble", "solvers", "time_limit"}));
  EXPECT_EQ(names(compare::suite_model_keys()),
            (std::vector<std::string>{"config", "set", "ensemble", "starts"}));
  EXPECT_EQ(names(compare::suite_solver_keys()),
            (std::vector<std::string>{"name", "backend", "options", "strategy"}));
  const std::string text =
      "models:\n  prr: {config: " + std::string(STRIDE_SOURCE_DIR) +
      "/examples/reference.yaml, set: [problem.T=6], ensemble: {instances: 2}, starts: "
      "[naive]}\nN: [10]\nstarts: [naive]\nensemble: 1\nsolvers: [ipopt, {name: tight, "
      "backend: slsqp, options: {max_eval: 100}, strategy: single}]\ntime_limit: 30\n";
  const compare::Suite s = compare::parse_suite(text, "all.yaml", "", {});
  EXPECT_EQ(s.models.size(), 1u);
  EXPECT_EQ(s.solvers.size(), 2u);
  EXPECT_EQ(s.time_limit, 30);
}

TEST(InputFiles, ASuiteKeyNotInItsTableIsRefusedWithTheNearest) {
  const std::string e = error_of([] {
    compare::parse_suite("models: {prr: {}}\nN: [10]\nsolvers: [ipopt]\ntime_limits: 3\n", "s.yaml",
                         "", {});
  });
  EXPECT_NE(e.find("suite.time_limits = (present)"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean time_limit?"), std::string::npos) << e;
  const std::string m = error_of([] {
    compare::parse_suite("models: {prr: {sets: []}}\nN: [10]\nsolvers: [ipopt]\n", "s.yaml", "",
                         {});
  });
  EXPECT_NE(m.find("suite.models.prr.sets = (present)"), std::string::npos) << m;
}

TEST(InputFiles, DocsConfigIsTheGeneratedReferenceWithTheGridAndSuiteFiles) {
  std::ifstream in(std::string(STRIDE_SOURCE_DIR) + "/docs/config.md");
  const std::string committed((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
  const std::string generated = apps::input_reference_markdown();
  EXPECT_EQ(committed, generated)
      << "docs/config.md is stale: regenerate it with stride config-reference > docs/config.md";
  EXPECT_NE(generated.find("## Study grid files"), std::string::npos);
  EXPECT_NE(generated.find("## Comparison suite files"), std::string::npos);
}

}  // namespace
}  // namespace stride
