// The comparison's engine called in-process, as a C++ user would (compare_run.hpp): every run of
// a suite in order with its row judged, the observer told of each, nothing printed or written;
// a stop ends it; a backend's refused option ends it with the message.

#include "stride/compare/run.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "stride/backends/kkt_check.hpp"

namespace stride::compare {
namespace {

Suite small_suite(const std::string& solvers) {
  return parse_suite("models:\n  prr: {}\nN: [6]\nstarts: [naive, relaxed]\nsolvers: " + solvers +
                         "\ntime_limit: 20\n",
                     "small.yaml", "", {});
}

TEST(RunSuite, RunsEveryInstanceStartAndEntrantInOrderAndJudgesEachRow) {
  const Suite suite = small_suite("[ipopt, {name: ipopt-auto, backend: ipopt, strategy: auto}]");
  const std::vector<Instance> instances = suite_instances(suite);
  std::vector<std::string> seen;
  SuiteObserver observer;
  observer.on_row = [&](const SuiteProgress& p, const CompareRow& row, const Instance&,
                        problem::CollocationNlp& judge, const backends::SolveResult& r) {
    EXPECT_EQ(p.done, seen.size() + 1);
    EXPECT_EQ(p.entrant.name, row.solver);
    ASSERT_EQ(r.x.size(), judge.num_variables());
    // Judged by the common test on the instance's own NLP, whatever the backend said.
    EXPECT_EQ(row.kkt_passed, backends::kkt_check(judge, r.x).passed()) << row.solver;
    seen.push_back(row.start + " " + row.solver);
  };
  const SuiteRun run = run_suite(suite, instances, observer);
  // The strategy entrant runs from the naive guess only.
  EXPECT_EQ(seen, (std::vector<std::string>{"naive ipopt", "naive ipopt-auto", "relaxed ipopt"}));
  ASSERT_EQ(run.rows.size(), 3u);
  EXPECT_EQ(run.total, 3u);
  EXPECT_FALSE(run.interrupted);
  EXPECT_FALSE(run.invalid_option);
  for (const CompareRow& row : run.rows) EXPECT_TRUE(row.kkt_evaluated) << row.solver;
}

TEST(RunSuite, AStopEndsItAndARefusedOptionEndsItWithTheMessage) {
  const Suite suite = small_suite("[ipopt]");
  const std::atomic<bool> stop{true};
  SuiteObserver observer;
  observer.stop = &stop;
  const SuiteRun stopped = run_suite(suite, suite_instances(suite), observer);
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_TRUE(stopped.rows.empty());
  EXPECT_EQ(stopped.total, 2u);

  // The suite's reader checks options; one set afterwards reaches the backend.
  Suite refused = small_suite("[{name: bad, backend: ipopt}]");
  refused.solvers[0].options["mu_strategy"] = std::string("sometimes");
  const SuiteRun r = run_suite(refused, suite_instances(refused));
  ASSERT_TRUE(r.invalid_option);
  EXPECT_NE(r.invalid_option->find("solver bad (solver.ipopt)"), std::string::npos)
      << *r.invalid_option;
  EXPECT_TRUE(r.rows.empty());
}

}  // namespace
}  // namespace stride::compare
