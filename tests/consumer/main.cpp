// The README's library example, built against an installed stride (find_package) by
// scripts/run-tests.sh; a test checks that the README shows exactly the lines between the
// markers, so the README's code cannot rot.
#include <cmath>
#include <cstdio>
#include <stride/ad/derivatives.hpp>
#include <stride/ad/recorder.hpp>
#include <stride/backends/solver.hpp>
#include <stride/problem/collocation_nlp.hpp>
#include <stride/strategies/registry.hpp>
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
  std::printf(
      "consumer: find_package(stride) works; Hessian exact, the reference problem solved, a "
      "strategy run by name\n");
  return result.converged() && run.result.converged() ? 0 : 1;
}
