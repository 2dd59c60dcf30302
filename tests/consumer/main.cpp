// The README's library example, built against an installed stride (find_package) by
// scripts/run-tests.sh; a test checks that the README shows exactly the lines between the
// markers, so the README's code cannot rot.
#include <stdlib.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stride/ad/derivatives.hpp>
#include <stride/ad/recorder.hpp>
#include <stride/backends/solver.hpp>
#include <stride/compare/run.hpp>
#include <stride/compare/suite.hpp>
#include <stride/problem/collocation_nlp.hpp>
#include <stride/strategies/registry.hpp>
#include <stride/study/grid.hpp>
#include <stride/study/report.hpp>
#include <stride/study/runner.hpp>
#include <vector>

int main() {
  // [readme]
  namespace ad = stride::ad;
  // Record f(x) = x0^2 sin(x1) once; its exact sparse Hessian at a point.
  const ad::Tape tape = ad::record(2, 0, [](const std::vector<ad::Var>& x, const auto&) {
    return std::vector<ad::Var>{x[0] * x[0] * sin(x[1])};
  });
  ad::SparseHessian hessian(tape);
  auto workspace = hessian.make_workspace();
  const std::vector<double> x{1.5, 0.3}, weights{1.0};
  std::vector<double> h(hessian.pattern().nnz());  // the lower triangle, row by row
  const bool ok = hessian.evaluate(x, {}, weights, h, workspace).ok;

  // The paper's problem on a coarser grid, solved by Ipopt with exact derivatives.
  stride::problem::ProblemConfig config;  // every value of the spec by default
  config.N = 40;
  stride::problem::CollocationNlp nlp(config);
  const auto result = stride::backends::make_ipopt_solver()->solve(nlp, {});
  std::printf("%s after %d iterations, J = %.6f\n",
              std::string(stride::backends::status_name(result.status)).c_str(), result.iterations,
              result.objective);
  // [readme]

  const double expect[3] = {2 * std::sin(0.3), 2 * 1.5 * std::cos(0.3), -1.5 * 1.5 * std::sin(0.3)};
  if (!ok || h.size() != 3) return 1;
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(h[k] - expect[k]) > 1e-14) return 1;
  }
  // A strategy by its name, through the registry, as `stride solve --strategy two-stage` runs it.
  namespace st = stride::strategies;
  st::StrategyOptions two_stage;
  two_stage.type = "two-stage";
  const std::vector<stride::problem::ProblemConfig> first{st::two_stage_first(config)};
  const st::StrategyRun run =
      st::run_strategy({.problem = config, .preliminary = first, .options = two_stage});
  std::printf("%s by %s: %d iterations over %zu stages\n",
              run.result.converged() ? "converged" : "not converged", two_stage.type.c_str(),
              run.result.iterations(), run.result.stages.size());

  // A two-cell study in-process (no `stride` binary): its solves on two threads, its report.
  namespace study = stride::study;
  std::string scratch = (std::filesystem::temp_directory_path() / "stride_consumer_XXXXXX");
  if (!mkdtemp(scratch.data())) return 1;
  const study::Grid grid =
      study::parse_grid("base: {N: 10}\nslopes: [0.05, 0.1]\n", "two.yaml", {});
  study::RunnerOptions runner;
  runner.jobs = 2;
  const study::StudyRun cells = study::run_study(grid, grid.cells, 1, scratch + "/cells", runner);
  study::write_report(scratch, cells.results, false);
  bool study_converged = cells.results.size() == 2;
  for (const auto& r : cells.results) study_converged = study_converged && r.status == "converged";
  const bool report = std::filesystem::exists(scratch + "/study.md");
  std::printf("study: %zu cells, %s, report %s\n", cells.results.size(),
              study_converged ? "all converged" : "NOT all converged",
              report ? "written" : "MISSING");

  // A one-problem comparison: Ipopt and SLSQP on the PRR at N = 10, judged by one KKT test.
  namespace cmp = stride::compare;
  const cmp::Suite suite =
      cmp::parse_suite("models:\n  prr: {}\nN: [10]\nstarts: [naive]\nsolvers: [ipopt, slsqp]\n",
                       "one.yaml", "", {});
  const cmp::SuiteRun compared = cmp::run_suite(suite, cmp::suite_instances(suite));
  for (const cmp::CompareRow& row : compared.rows) {
    std::printf("compare: %s %s, KKT test %s\n", row.solver.c_str(), row.status.c_str(),
                row.kkt_passed ? "passed" : "failed");
  }
  std::filesystem::remove_all(scratch);
  std::printf(
      "consumer: find_package(stride) works; Hessian exact, the reference problem solved, a "
      "strategy run by name, a study and a comparison run in-process\n");
  return result.converged() && run.result.converged() && study_converged && report &&
                 compared.rows.size() == 2 && !compared.interrupted
             ? 0
             : 1;
}
