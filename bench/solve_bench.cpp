// stride_bench_solve: the spec's reference solve (N = 200, slope pi/30, naive guess, Ipopt +
// MUMPS, exact Hessian), timed with the split between derivative evaluations and Ipopt's own
// work, under a few Ipopt option sets that change how its linear algebra behaves.
//
// One solve per run (a solve takes seconds): --benchmark_repetitions gives spread.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace {

using stride::backends::OptionMap;

struct Variant {
  const char* name;
  OptionMap options;
};

const std::vector<Variant>& variants() {
  static const std::vector<Variant> v = {
      {"spec_defaults", {}},
      {"mumps_pivtol_1e-8", {{"mumps_pivtol", 1e-8}}},
      {"mu_adaptive", {{"mu_strategy", std::string("adaptive")}}},
      {"mumps_mem_400", {{"mumps_mem_percent", std::int64_t{400}}}},
      {"no_scaling", {{"nlp_scaling_method", std::string("none")}}},
  };
  return v;
}

void BM_ReferenceSolve(benchmark::State& state, const Variant* variant, double slope) {
  stride::problem::ProblemConfig config;
  config.slope = slope;
  stride::backends::SolveResult r;
  for (auto _ : state) {
    stride::problem::CollocationNlp nlp(config);
    stride::backends::SolveOptions o;
    o.options = variant->options;
    r = stride::backends::make_ipopt_solver()->solve(nlp, o);
  }
  state.counters["converged"] = r.converged() ? 1 : 0;
  state.counters["iterations"] = r.iterations;
  state.counters["objective"] = r.objective;
  state.counters["eval_s"] = r.timings.eval_wall_s();
  state.counters["ipopt_s"] = r.timings.solver_wall_s();
  state.counters["ipopt_ms_per_iter"] = 1e3 * r.timings.solver_wall_s() / std::max(1, r.iterations);
  state.counters["eval_share"] = r.timings.eval_wall_s() / r.timings.wall_s;
  state.counters["hess_us_per_call"] =
      1e6 * r.timings.hess.wall_s / std::max<std::int64_t>(1, r.timings.hess.calls);
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& v : variants()) {
    benchmark::RegisterBenchmark(("BM_ReferenceSolve/" + std::string(v.name)).c_str(),
                                 BM_ReferenceSolve, &v, M_PI / 30)
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
