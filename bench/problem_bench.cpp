// stride_bench_problem: the PRR NLP of the spec at N = 200 and N = 2000 — objective, constraints,
// gradient, constraint Jacobian and Lagrangian Hessian per call — and the one-off set-up
// (recording, sparsity, colouring, derivative tapes).

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>

#include "stride/problem/collocation_nlp.hpp"

namespace {

using stride::problem::CollocationNlp;
using stride::problem::ProblemConfig;

struct Instance {
  std::unique_ptr<CollocationNlp> nlp;
  std::vector<double> x, lambda;
};

Instance& instance(int N, int threads = 1) {
  static std::map<std::pair<int, int>, Instance> cache;
  Instance& in = cache[{N, threads}];
  if (in.nlp) return in;
  ProblemConfig c;
  c.N = N;
  in.nlp = std::make_unique<CollocationNlp>(c, stride::ad::BatchOptions{threads, true, true});
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-1, 1);
  in.x.assign(in.nlp->initial_point().begin(), in.nlp->initial_point().end());
  for (auto& v : in.x) v += 0.1 * d(rng);
  in.lambda.resize(in.nlp->num_constraints());
  for (auto& v : in.lambda) v = d(rng);
  return in;
}

// Evaluations are cached on x inside the NLP; alternate between two points so every call works.
void BM_PrrObjective(benchmark::State& state) {
  Instance& in = instance(static_cast<int>(state.range(0)));
  std::vector<double> x2 = in.x;
  x2[1] += 1e-3;
  double f = 0;
  bool flip = false;
  for (auto _ : state) {
    in.nlp->objective((flip = !flip) ? in.x : x2, f);
    benchmark::DoNotOptimize(&f);
  }
}

void BM_PrrConstraints(benchmark::State& state) {
  Instance& in = instance(static_cast<int>(state.range(0)));
  std::vector<double> x2 = in.x, g(in.nlp->num_constraints());
  x2[1] += 1e-3;
  bool flip = false;
  for (auto _ : state) {
    in.nlp->constraints((flip = !flip) ? in.x : x2, g);
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["m"] = static_cast<double>(g.size());
}

void BM_PrrJacobian(benchmark::State& state) {
  Instance& in = instance(static_cast<int>(state.range(0)));
  std::vector<double> x2 = in.x, v(in.nlp->jacobian_pattern().nnz());
  x2[1] += 1e-3;
  bool flip = false;
  for (auto _ : state) {
    in.nlp->jacobian((flip = !flip) ? in.x : x2, v);
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["nnz"] = static_cast<double>(v.size());
  state.counters["stage_tape_ops"] = static_cast<double>(in.nlp->batch().stats()[0].jacobian_ops);
}

void BM_PrrGradient(benchmark::State& state) {
  Instance& in = instance(static_cast<int>(state.range(0)));
  std::vector<double> x2 = in.x, g(in.nlp->num_variables());
  x2[1] += 1e-3;
  bool flip = false;
  for (auto _ : state) {
    in.nlp->gradient((flip = !flip) ? in.x : x2, g);
    benchmark::DoNotOptimize(g.data());
  }
}

void BM_PrrHessian(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(1));
  Instance& in = instance(static_cast<int>(state.range(0)), threads);
  std::vector<double> v(in.nlp->hessian_pattern().nnz());
  for (auto _ : state) {
    in.nlp->hessian(in.x, 1.0, in.lambda, v);
    benchmark::DoNotOptimize(v.data());
  }
  const auto s = in.nlp->batch().stats()[0];
  state.counters["nnz"] = static_cast<double>(v.size());
  state.counters["stage_tape_ops"] = static_cast<double>(s.hessian_ops);
  state.counters["colors"] = s.hessian_colors;
}

void BM_PrrSetup(benchmark::State& state) {
  ProblemConfig c;
  c.N = static_cast<int>(state.range(0));
  double last = 0;
  for (auto _ : state) {
    CollocationNlp nlp(c);
    last = nlp.setup_seconds();
    benchmark::ClobberMemory();  // (DoNotOptimize on a double miscompiles with GCC 12)
  }
  state.counters["tapes_patterns_s"] = last;
}

BENCHMARK(BM_PrrObjective)->Arg(200)->Arg(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PrrConstraints)->Arg(200)->Arg(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PrrGradient)->Arg(200)->Arg(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PrrJacobian)->Arg(200)->Arg(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PrrHessian)
    ->Args({200, 1})
    ->Args({2000, 1})
    ->Args({200, 2})
    ->Args({2000, 2})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PrrSetup)->Arg(200)->Arg(2000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
