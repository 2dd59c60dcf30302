// The README's library example, built against an installed stride (find_package) by
// scripts/run-tests.sh, so the README's code cannot rot: record a function and take its exact
// Hessian; then transcribe the paper's problem and solve it with Ipopt.
#include <cmath>
#include <cstdio>
#include <stride/ad/derivatives.hpp>
#include <stride/ad/recorder.hpp>
#include <stride/backends/solver.hpp>
#include <stride/problem/collocation_nlp.hpp>
#include <vector>

int main() {
  namespace ad = stride::ad;
  // 1. f(x) = x0^2 sin(x1), recorded once; its exact sparse Hessian at a point.
  const ad::Tape tape = ad::record(2, 0, [](const std::vector<ad::Var>& x, const auto&) {
    return std::vector<ad::Var>{x[0] * x[0] * sin(x[1])};
  });
  ad::SparseHessian hessian(tape);
  auto workspace = hessian.make_workspace();
  const std::vector<double> x{1.5, 0.3}, weights{1.0};
  std::vector<double> h(hessian.pattern().nnz());  // lower triangle, row by row
  if (!hessian.evaluate(x, {}, weights, h, workspace).ok) return 1;
  std::printf("Hessian of x0^2 sin(x1): %.6f %.6f %.6f\n", h[0], h[1], h[2]);

  // 2. The paper's problem on a coarser grid, solved by Ipopt with exact derivatives.
  stride::problem::ProblemConfig config;  // every value of the spec by default
  config.N = 40;
  stride::problem::CollocationNlp nlp(config);
  stride::backends::SolveOptions options;
  options.options["max_iter"] = std::int64_t{3000};
  const stride::backends::SolveResult result =
      stride::backends::make_ipopt_solver()->solve(nlp, options);
  std::printf("%s after %d iterations: J = %.6f\n",
              std::string(stride::backends::status_name(result.status)).c_str(), result.iterations,
              result.objective);

  const double expect[3] = {2 * std::sin(0.3), 2 * 1.5 * std::cos(0.3), -1.5 * 1.5 * std::sin(0.3)};
  for (int k = 0; k < 3; ++k) {
    if (h.size() != 3 || std::fabs(h[k] - expect[k]) > 1e-14) return 1;
  }
  return result.converged() ? 0 : 1;
}
