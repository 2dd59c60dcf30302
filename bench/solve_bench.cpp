// stride_bench_solve: the spec's reference solve (N = 200, naive guess, Ipopt, exact Hessian)
// with each of Ipopt's linear solvers, MUMPS and stride's own LDLᵀ, on an ensemble of
// instances: a solve is one draw from a heavy tail (the slope moved by a few ulps can change
// the iteration count 3x), so each slope is solved at 8 instances within 1e-12 (relative) of
// it, both solvers back to back, and the summary gives the median and the worst.
//
// One solve per benchmark. Flags beyond Google Benchmark's:
//   --instances=K      instances per slope (default 8)
//   --slopes=a,b,...   slopes as divisors of pi (default 60,30,15: pi/60, pi/30, pi/15)
//   --N=n              intervals (default 200; 2000 for the large case)
//   --summary=path     also write the summary as JSON
// The MUMPS option variants of session C stay selectable (BM_MumpsVariant, filtered out by
// default: --benchmark_filter=MumpsVariant runs them).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace {

using stride::backends::OptionMap;
using stride::backends::SolveResult;

struct Settings {
  int instances = 8;
  std::vector<int> slope_divisors = {60, 30, 15};
  int N = 200;
  std::string summary_path;
};

/// One solve's figures, kept for the summary.
struct Draw {
  bool converged = false;
  int iterations = 0;
  double objective = 0;
  double wall_s = 0;
  double ms_per_iteration = 0;
  double factorizations_per_iteration = 0;  // stride's solver only (MUMPS does not say)
  double factorization_share = 0;           // Ipopt's factorization timer / wall (stride only)
};

std::map<std::string, std::vector<Draw>>& draws() {
  static std::map<std::string, std::vector<Draw>> d;
  return d;
}

/// Instance k of a slope: moved by k * 1.25e-13 relative, so 8 instances span < 1e-12.
double instance_slope(int divisor, int k) {
  return std::numbers::pi / divisor * (1 + 1.25e-13 * k);
}

SolveResult solve(int N, double slope, const std::string& linear_solver, const OptionMap& extra) {
  stride::problem::ProblemConfig config;
  config.N = N;
  config.slope = slope;
  stride::problem::CollocationNlp nlp(config);
  stride::backends::SolveOptions o;
  o.options = extra;
  o.options["linear_solver"] = linear_solver;
  return stride::backends::make_ipopt_solver()->solve(nlp, o);
}

void report(benchmark::State& state, const SolveResult& r) {
  state.counters["converged"] = r.converged() ? 1 : 0;
  state.counters["iterations"] = r.iterations;
  state.counters["objective"] = r.objective;
  state.counters["ms_per_iter"] = 1e3 * r.timings.wall_s / std::max(1, r.iterations);
  if (r.linear_solver.factorizations >= 0) {
    state.counters["fact_share"] = r.linear_solver.factorization_wall_s / r.timings.wall_s;
    state.counters["fact_per_iter"] =
        static_cast<double>(r.linear_solver.factorizations) / std::max(1, r.iterations);
  }
}

void BM_Ensemble(benchmark::State& state, int N, int divisor, int k, std::string linear_solver) {
  SolveResult r;
  for (auto _ : state) r = solve(N, instance_slope(divisor, k), linear_solver, {});
  report(state, r);
  Draw d;
  d.converged = r.converged();
  d.iterations = r.iterations;
  d.objective = r.objective;
  d.wall_s = r.timings.wall_s;
  d.ms_per_iteration = 1e3 * r.timings.wall_s / std::max(1, r.iterations);
  d.factorization_share = r.linear_solver.factorization_wall_s >= 0
                              ? r.linear_solver.factorization_wall_s / r.timings.wall_s
                              : NAN;
  d.factorizations_per_iteration =
      r.linear_solver.factorizations >= 0
          ? static_cast<double>(r.linear_solver.factorizations) / std::max(1, r.iterations)
          : NAN;
  draws()["N" + std::to_string(N) + " pi/" + std::to_string(divisor) + " " + linear_solver]
      .push_back(d);
}

struct Variant {
  const char* name;
  OptionMap options;
};

void BM_MumpsVariant(benchmark::State& state, const Variant* variant) {
  SolveResult r;
  for (auto _ : state) r = solve(200, std::numbers::pi / 30, "mumps", variant->options);
  report(state, r);
}

const std::vector<Variant>& mumps_variants() {
  static const std::vector<Variant> v = {
      {"mumps_pivtol_1e-8", {{"mumps_pivtol", 1e-8}}},
      {"mu_adaptive", {{"mu_strategy", std::string("adaptive")}}},
      {"mumps_mem_400", {{"mumps_mem_percent", std::int64_t{400}}}},
      {"no_scaling", {{"nlp_scaling_method", std::string("none")}}},
  };
  return v;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

template <class Field>
std::pair<double, double> median_and_worst(const std::vector<Draw>& ds, Field field) {
  std::vector<double> v;
  for (const Draw& d : ds) v.push_back(field(d));
  return {median(v), v.empty() ? NAN : *std::max_element(v.begin(), v.end())};
}

std::string json_number(double v) { return std::isnan(v) ? "null" : std::to_string(v); }

/// The summary: per (N, slope, solver), medians and worsts, as a table and optionally JSON.
void write_summary(const Settings& settings) {
  std::FILE* json = nullptr;
  if (!settings.summary_path.empty()) json = std::fopen(settings.summary_path.c_str(), "w");
  std::printf("\n%-22s %5s %13s %13s %15s %15s %11s %13s\n", "ensemble", "conv", "iters med/max",
              "wall s med/max", "ms/iter med/max", "J med/max", "fact/iter", "fact share");
  if (json) std::fprintf(json, "{\n  \"ensembles\": [\n");
  bool first = true;
  for (const auto& [name, ds] : draws()) {
    int converged = 0;
    for (const Draw& d : ds) converged += d.converged ? 1 : 0;
    const auto it = median_and_worst(ds, [](const Draw& d) { return double(d.iterations); });
    const auto wall = median_and_worst(ds, [](const Draw& d) { return d.wall_s; });
    const auto mspi = median_and_worst(ds, [](const Draw& d) { return d.ms_per_iteration; });
    const auto obj = median_and_worst(ds, [](const Draw& d) { return d.objective; });
    const auto fpi =
        median_and_worst(ds, [](const Draw& d) { return d.factorizations_per_iteration; });
    const auto share = median_and_worst(ds, [](const Draw& d) { return d.factorization_share; });
    std::printf(
        "%-22s %2d/%-2zu %6.0f/%-6.0f %6.2f/%-6.2f %7.2f/%-7.2f %7.4f/%-7.4f %11.2f %13.2f\n",
        name.c_str(), converged, ds.size(), it.first, it.second, wall.first, wall.second,
        mspi.first, mspi.second, obj.first, obj.second, fpi.first, share.first);
    if (json) {
      std::fprintf(json,
                   "%s    {\"ensemble\": \"%s\", \"instances\": %zu, \"converged\": %d, "
                   "\"iterations_median\": %.1f, \"iterations_worst\": %.0f, "
                   "\"wall_s_median\": %.4f, \"wall_s_worst\": %.4f, "
                   "\"ms_per_iteration_median\": %.4f, \"ms_per_iteration_worst\": %.4f, "
                   "\"objective_median\": %.6f, \"objective_worst\": %.6f, "
                   "\"factorizations_per_iteration_median\": %s, "
                   "\"factorization_share_median\": %s}",
                   first ? "" : ",\n", name.c_str(), ds.size(), converged, it.first, it.second,
                   wall.first, wall.second, mspi.first, mspi.second, obj.first, obj.second,
                   json_number(fpi.first).c_str(), json_number(share.first).c_str());
      first = false;
    }
  }
  if (json) {
    std::fprintf(json, "\n  ]\n}\n");
    std::fclose(json);
  }
}

std::vector<int> parse_divisors(const std::string& text) {
  std::vector<int> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t comma = text.find(',', at);
    out.push_back(std::stoi(text.substr(at, comma - at)));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return out;
}

/// Takes this bench's own flags out of argv (Google Benchmark refuses flags it does not know).
Settings take_settings(int& argc, char** argv) {
  Settings s;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* flag) -> const char* {
      const std::string prefix = std::string(flag) + "=";
      return a.rfind(prefix, 0) == 0 ? argv[i] + prefix.size() : nullptr;
    };
    if (const char* v = value("--instances")) {
      s.instances = std::max(1, std::atoi(v));
    } else if (const char* v = value("--slopes")) {
      s.slope_divisors = parse_divisors(v);
    } else if (const char* v = value("--N")) {
      s.N = std::max(1, std::atoi(v));
    } else if (const char* v = value("--summary")) {
      s.summary_path = v;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const Settings settings = take_settings(argc, argv);
  for (const int divisor : settings.slope_divisors) {
    for (int k = 0; k < settings.instances; ++k) {
      for (const char* linear_solver : {"mumps", "stride"}) {
        const std::string name = "BM_Ensemble/N" + std::to_string(settings.N) + "/pi_" +
                                 std::to_string(divisor) + "/" + std::to_string(k) + "/" +
                                 linear_solver;
        benchmark::RegisterBenchmark(name.c_str(), BM_Ensemble, settings.N, divisor, k,
                                     std::string(linear_solver))
            ->Iterations(1)
            ->Unit(benchmark::kSecond);
      }
    }
  }
  for (const auto& v : mumps_variants()) {
    benchmark::RegisterBenchmark(("BM_MumpsVariant/" + std::string(v.name)).c_str(),
                                 BM_MumpsVariant, &v)
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  }
  bool filtered = false;
  for (int i = 1; i < argc; ++i)
    filtered |= std::string(argv[i]).rfind("--benchmark_filter", 0) == 0;
  std::string default_filter = "--benchmark_filter=BM_Ensemble";
  std::vector<char*> args(argv, argv + argc);
  if (!filtered) args.push_back(default_filter.data());
  int n_args = static_cast<int>(args.size());
  benchmark::Initialize(&n_args, args.data());
  if (benchmark::ReportUnrecognizedArguments(n_args, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  write_summary(settings);
  return 0;
}
