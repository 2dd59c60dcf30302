// stride_bench_trees: what a model's size costs, for three models whose trees grow: the spec's
// PRR (3 coordinates, a chain), Gym's hopper (6: a floating base and one leg) and walker2d (9:
// two legs from the torso, a tree), the last two read from examples/ (their gait cycles), each
// at N = 40 and N = 200:
//   - BM_Constraints, BM_Jacobian, BM_Hessian: one call of each derivative driver at a random
//     point (fixed seed), with its time per interval as a counter (us_per_interval);
//   - BM_IpoptIteration: Ipopt from the naive guess for a fixed 30 iterations (max_iter 30), on
//     stride's LDLT (third argument 0, the default) and on MUMPS (1), its wall time per
//     iteration (ms_per_iter) and, for stride's, the factorizations' share and delayed pivots
//     per factorization: the per-iteration cost of the whole solver, evaluations and KKT solves.
// Results: bench/results/cpp_trees/ (run: ./build/bench/stride_bench_trees).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "stride/backends/solver.hpp"
#include "stride/config/run_config.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace {

using stride::problem::CollocationNlp;
using stride::problem::ProblemConfig;

enum Model { kPrr, kHopper, kWalker2d };

const char* model_name(int m) {
  static const char* names[] = {"prr", "hopper", "walker2d"};
  return names[m];
}

ProblemConfig model_config(int m, int N) {
  const std::string n = "problem.N=" + std::to_string(N);
  if (m == kPrr) return stride::config::load_run_config("", {n}).problem;
  const std::string file = std::string(STRIDE_SOURCE_DIR) + "/examples/" + model_name(m) + ".yaml";
  return stride::config::load_run_config(file, {n}).problem;
}

struct Instance {
  std::unique_ptr<CollocationNlp> nlp;
  std::vector<double> x, lambda;
};

Instance& instance(int m, int N) {
  static std::map<std::pair<int, int>, Instance> cache;
  Instance& in = cache[{m, N}];
  if (in.nlp) return in;
  in.nlp = std::make_unique<CollocationNlp>(model_config(m, N));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-1, 1);
  in.x.assign(in.nlp->initial_point().begin(), in.nlp->initial_point().end());
  for (auto& v : in.x) v += 0.1 * d(rng);
  in.lambda.resize(in.nlp->num_constraints());
  for (auto& v : in.lambda) v = d(rng);
  return in;
}

void sizes(benchmark::State& state, const Instance& in) {
  state.counters["dof"] = static_cast<double>(in.nlp->layout().dof());
  state.counters["n"] = static_cast<double>(in.nlp->num_variables());
  state.counters["m"] = static_cast<double>(in.nlp->num_constraints());
}

/// The time of one call per interval: a rate counter is divided by the elapsed time, and
/// inverted it is the elapsed time per (call x interval), printed in seconds.
void per_interval(benchmark::State& state, int N) {
  state.counters["time_per_interval"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * N,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Constraints(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), N = static_cast<int>(state.range(1));
  Instance& in = instance(m, N);
  std::vector<double> g(in.nlp->num_constraints());
  std::vector<double> x2 = in.x;
  x2[0] += 1e-9;
  bool flip = false;
  for (auto _ : state) {
    in.nlp->constraints((flip = !flip) ? in.x : x2, g);  // the NLP caches on x: alternate
    benchmark::DoNotOptimize(g.data());
  }
  state.SetLabel(model_name(m));
  sizes(state, in);
  per_interval(state, N);
}

void BM_Jacobian(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), N = static_cast<int>(state.range(1));
  Instance& in = instance(m, N);
  std::vector<double> v(in.nlp->jacobian_pattern().nnz());
  std::vector<double> x2 = in.x;
  x2[0] += 1e-9;
  bool flip = false;
  for (auto _ : state) {
    in.nlp->jacobian((flip = !flip) ? in.x : x2, v);
    benchmark::DoNotOptimize(v.data());
  }
  state.SetLabel(model_name(m));
  sizes(state, in);
  state.counters["jac_nnz"] = static_cast<double>(v.size());
  per_interval(state, N);
}

void BM_Hessian(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), N = static_cast<int>(state.range(1));
  Instance& in = instance(m, N);
  std::vector<double> v(in.nlp->hessian_pattern().nnz());
  for (auto _ : state) {
    in.nlp->hessian(in.x, 1.0, in.lambda, v);  // not cached: every call works
    benchmark::DoNotOptimize(v.data());
  }
  const auto s = in.nlp->batch().stats()[0];
  state.SetLabel(model_name(m));
  sizes(state, in);
  state.counters["hess_nnz"] = static_cast<double>(v.size());
  state.counters["stage_tape_ops"] = static_cast<double>(s.hessian_ops);
  state.counters["colors"] = s.hessian_colors;
  per_interval(state, N);
}

void BM_IpoptIteration(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), N = static_cast<int>(state.range(1));
  const bool mumps = state.range(2) == 1;
  const ProblemConfig config = model_config(m, N);
  stride::backends::SolveResult r;
  for (auto _ : state) {
    CollocationNlp nlp(config);
    stride::backends::SolveOptions o;
    o.options["max_iter"] = std::int64_t{30};
    o.options["linear_solver"] = std::string(mumps ? "mumps" : "stride");
    r = stride::backends::make_ipopt_solver()->solve(nlp, o);
  }
  state.SetLabel(std::string(model_name(m)) + (mumps ? " mumps" : " stride"));
  state.counters["iterations"] = r.iterations;
  state.counters["ms_per_iter"] = 1e3 * r.timings.wall_s / std::max(1, r.iterations);
  const auto& ls = r.linear_solver;
  if (ls.factorizations > 0 && r.timings.wall_s > 0) {
    state.counters["fact_share"] = ls.factorization_wall_s / r.timings.wall_s;
    state.counters["delayed_per_fact"] =
        static_cast<double>(ls.delayed_pivots) / static_cast<double>(ls.factorizations);
  }
}

void models_and_sizes(benchmark::internal::Benchmark* b) {
  for (const int m : {kPrr, kHopper, kWalker2d}) {
    for (const int N : {40, 200}) b->Args({m, N});
  }
}

void models_sizes_and_solvers(benchmark::internal::Benchmark* b) {
  for (const int m : {kPrr, kHopper, kWalker2d}) {
    for (const int N : {40, 200}) {
      for (const int solver : {0, 1}) b->Args({m, N, solver});
    }
  }
}

BENCHMARK(BM_Constraints)->Apply(models_and_sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Jacobian)->Apply(models_and_sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Hessian)->Apply(models_and_sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IpoptIteration)
    ->Apply(models_sizes_and_solvers)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
