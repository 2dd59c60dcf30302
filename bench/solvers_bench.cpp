// stride_bench_solvers: the solver comparison of `stride compare` at small sizes, as a Google
// Benchmark report. Each backend solves the reference problem (slope pi/30) at N intervals from
// two starts: the paper's naive guess and Ipopt's solution of the same grid with the contact
// relaxed (kappa/8, 8 vhat; computed once, outside the timing). One solve per run; counters
// carry the outcome (converged, iterations, outer loops, objective, max constraint violation).
//
//   build/bench/stride_bench_solvers --benchmark_out=bench/results/cpp_stride_bench_solvers.json

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace {

using stride::backends::SolveOptions;
using stride::backends::SolveResult;
using stride::backends::WarmStart;
using stride::problem::CollocationNlp;
using stride::problem::ProblemConfig;

constexpr double kTimeLimit = 30;  // seconds per solve

const WarmStart& relaxed_start(int N) {
  static std::map<int, WarmStart> cache;
  auto it = cache.find(N);
  if (it == cache.end()) {
    ProblemConfig relaxed;
    relaxed.N = N;
    relaxed.contact.kappa /= 8;
    relaxed.contact.vhat *= 8;
    CollocationNlp nlp(relaxed);
    WarmStart w;
    w.x = stride::backends::make_ipopt_solver()->solve(nlp, {}).x;
    it = cache.emplace(N, std::move(w)).first;
  }
  return it->second;
}

void BM_Solve(benchmark::State& state, const std::string& backend, const std::string& start) {
  ProblemConfig config;
  config.N = static_cast<int>(state.range(0));
  const WarmStart* warm = start == "relaxed" ? &relaxed_start(config.N) : nullptr;
  SolveResult r;
  for (auto _ : state) {
    CollocationNlp nlp(config);
    SolveOptions o;
    o.time_limit_s = kTimeLimit;
    o.warm_start = warm;
    r = stride::backends::make_solver(backend)->solve(nlp, o);
  }
  state.counters["converged"] = r.converged() ? 1 : 0;
  state.counters["iterations"] = r.iterations;
  state.counters["outer_iterations"] = r.outer_iterations;
  state.counters["objective"] = r.objective;
  state.counters["violation"] = r.constraint_violation;
  state.counters["cpu_s"] = r.timings.cpu_s;
  state.SetLabel(std::string(stride::backends::status_name(r.status)));
}

}  // namespace

int main(int argc, char** argv) {
  for (const std::string start : {"naive", "relaxed"}) {
    for (const auto& backend : stride::backends::backend_names()) {
      benchmark::RegisterBenchmark(("BM_Solve/" + backend + "/" + start).c_str(), BM_Solve, backend,
                                   start)
          ->Arg(10)
          ->Arg(20)
          ->Arg(40)
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
