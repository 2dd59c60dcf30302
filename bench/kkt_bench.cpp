// stride_bench_kkt: the real KKT matrices of the reference problem, factorized and solved by
// stride's SparseLdlt and by MUMPS (its C API with Ipopt 3.11's settings) side by side.
//
// The matrices are captured at start-up from Ipopt solves of the PRR benchmark (slope pi/30,
// naive guess) with linear_solver = stride: the matrix of the last factorization after a few
// iterations (early: restoration or close to it), after 150, and at the end of a converged solve;
// N = 50, 200 and 2000 (N = 2000 without the converged one: a solve there takes minutes), and
// the cart double pendulum at N = 200 (after 10 and 150 iterations). Each
// benchmark reports the inertia found, delayed pivots and the relative residual of one solve
// (before any refinement), and the run ends with a table of stride / MUMPS time ratios and of
// stride's time at N = 50 and 2000 against N = 200 (issue G's targets).
//
// stride factorizes with its settings under Ipopt (backends::kStridePivotTolerance and
// kStrideZeroPivotTolerance). This machine's speed swings by 30 % from minute to minute, so one
// run is one draw: run with --benchmark_repetitions=9 --benchmark_enable_random_interleaving=true
// and the tables use each benchmark's median over the repetitions.

#include <benchmark/benchmark.h>
#include <dmumps_c.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "stride/backends/solver.hpp"
#include "stride/linalg/sparse_ldlt.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace {

using stride::backends::KktMatrix;

struct Captured {
  std::string name;
  KktMatrix matrix;
  int ipopt_iterations = 0;
};

/// The matrix of the last factorization of an Ipopt solve stopped after max_iter iterations.
Captured capture(int N, int max_iter, bool cart_pendulum = false) {
  stride::problem::ProblemConfig config;
  config.N = N;
  if (cart_pendulum) {  // the settings of the derivative tests' cart case, on a longer grid
    using stride::problem::ProblemConfig;
    config.model = stride::problem::cart_double_pendulum();
    config.T = 2.0;
    config.q_initial = {0.0, 0.3, -0.2};
    config.q_lower = {-ProblemConfig::kInf, -ProblemConfig::kInf, -ProblemConfig::kInf};
    config.q_upper = {ProblemConfig::kInf, ProblemConfig::kInf, ProblemConfig::kInf};
    config.u_max = {100.0};
    config.slope = 0.0;
  }
  stride::problem::CollocationNlp nlp(config);
  stride::backends::SolveOptions o;
  o.options["linear_solver"] = std::string("stride");
  o.options["max_iter"] = std::int64_t{max_iter};
  Captured c;
  o.on_kkt_matrix = [&](const KktMatrix& m) { c.matrix = m; };
  const stride::backends::SolveResult r = stride::backends::make_ipopt_solver()->solve(nlp, o);
  c.ipopt_iterations = r.iterations;
  c.name = std::string(cart_pendulum ? "cart_pendulum_" : "") + "N" + std::to_string(N) + "_it" +
           (max_iter >= 5000 ? std::string("last") : std::to_string(max_iter));
  return c;
}

std::vector<double> right_hand_side(int n) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> b(n);
  for (double& x : b) x = u(rng);
  return b;
}

/// ||A x - b||_inf / (||A||_inf ||x||_inf + ||b||_inf) for a matrix given as triplets of one
/// triangle.
double relative_residual(const KktMatrix& a, const std::vector<double>& x,
                         const std::vector<double>& b) {
  std::vector<double> r(b), row_sum(a.n, 0.0);
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    const int i = a.rows[k], j = a.cols[k];
    const double v = a.values[k];
    r[i] -= v * x[j];
    row_sum[i] += std::fabs(v);
    if (i != j) {
      r[j] -= v * x[i];
      row_sum[j] += std::fabs(v);
    }
  }
  auto norm = [](const std::vector<double>& v) {
    double m = 0;
    for (const double y : v) m = std::max(m, std::fabs(y));
    return m;
  };
  return norm(r) / (norm(row_sum) * norm(x) + norm(b));
}

/// MUMPS as Ipopt 3.11 drives it (IpMumpsSolverInterface.cpp).
class Mumps {
 public:
  explicit Mumps(const KktMatrix& a) : a_(a) {
    id_.job = -1;
    id_.par = 1;
    id_.sym = 2;
    id_.comm_fortran = -987654;
    dmumps_c(&id_);
    id_.icntl[0] = id_.icntl[1] = id_.icntl[2] = -1;
    id_.icntl[3] = 0;
    id_.icntl[5] = 7;   // ICNTL(6): permuting/scaling
    id_.icntl[6] = 7;   // ICNTL(7): ordering chosen by MUMPS
    id_.icntl[7] = 77;  // ICNTL(8): scaling chosen by MUMPS
    id_.icntl[9] = 0;   // ICNTL(10): no refinement
    id_.icntl[12] = 1;  // ICNTL(13): proper inertia
    id_.icntl[13] = 1000;
    id_.cntl[0] = 1e-6;  // Ipopt's mumps_pivtol
    rows_.resize(a.rows.size());
    cols_.resize(a.rows.size());
    for (std::size_t k = 0; k < a.rows.size(); ++k) {
      rows_[k] = a.rows[k] + 1;
      cols_[k] = a.cols[k] + 1;
    }
    values_ = a.values;
    id_.n = a.n;
    id_.nnz = static_cast<MUMPS_INT8>(a.rows.size());
    id_.irn = rows_.data();
    id_.jcn = cols_.data();
    id_.a = values_.data();
    id_.job = 1;
    dmumps_c(&id_);
  }
  ~Mumps() {
    id_.job = -2;
    dmumps_c(&id_);
  }
  Mumps(const Mumps&) = delete;
  Mumps& operator=(const Mumps&) = delete;

  int factorize() {
    std::copy(a_.values.begin(), a_.values.end(), values_.begin());
    id_.job = 2;
    dmumps_c(&id_);
    return id_.infog[0];
  }
  void solve(std::vector<double>& b) {
    id_.rhs = b.data();
    id_.nrhs = 1;
    id_.lrhs = a_.n;
    id_.job = 3;
    dmumps_c(&id_);
  }
  int negative() const { return id_.infog[11]; }
  int delayed() const { return id_.infog[12]; }

 private:
  const KktMatrix& a_;
  DMUMPS_STRUC_C id_{};
  std::vector<MUMPS_INT> rows_, cols_;
  std::vector<double> values_;
};

/// stride's solver as Ipopt's adapter sets it up (the pivot tolerance at Ipopt's start value).
stride::linalg::SparseLdlt ipopt_ldlt() {
  stride::linalg::LdltOptions o;
  o.pivot_tolerance = stride::backends::kStridePivotTolerance;
  o.zero_pivot_tolerance = stride::backends::kStrideZeroPivotTolerance;
  return stride::linalg::SparseLdlt(o);
}

void BM_KktFactorizeStride(benchmark::State& state, const Captured* c) {
  const KktMatrix& a = c->matrix;
  stride::linalg::SparseLdlt ldlt = ipopt_ldlt();
  ldlt.analyse(a.n, a.rows, a.cols);
  ldlt.factorize(a.values);
  for (auto _ : state) benchmark::DoNotOptimize(ldlt.factorize(a.values));
  const std::vector<double> b = right_hand_side(a.n);
  std::vector<double> x = b;
  ldlt.solve(x.data(), 1, a.n);
  state.counters["n"] = a.n;
  state.counters["negative"] = ldlt.inertia().negative;
  state.counters["zero"] = ldlt.inertia().zero;
  state.counters["delayed"] = ldlt.stats().delayed_pivots;
  state.counters["two_by_two"] = ldlt.stats().two_by_two_pivots;
  state.counters["nnz_l"] = static_cast<double>(ldlt.stats().nnz_l);
  state.counters["mflop"] = ldlt.stats().flops * 1e-6;
  state.counters["residual"] = relative_residual(a, x, b);
  x = b;
  state.counters["residual_refined"] = ldlt.solve_refined(x.data(), 3);
}

void BM_KktFactorizeMumps(benchmark::State& state, const Captured* c) {
  Mumps mumps(c->matrix);
  mumps.factorize();
  for (auto _ : state) benchmark::DoNotOptimize(mumps.factorize());
  const std::vector<double> b = right_hand_side(c->matrix.n);
  std::vector<double> x = b;
  mumps.solve(x);
  state.counters["n"] = c->matrix.n;
  state.counters["negative"] = mumps.negative();
  state.counters["delayed"] = mumps.delayed();
  state.counters["residual"] = relative_residual(c->matrix, x, b);
}

void BM_KktSolveStride(benchmark::State& state, const Captured* c) {
  const KktMatrix& a = c->matrix;
  stride::linalg::SparseLdlt ldlt = ipopt_ldlt();
  ldlt.analyse(a.n, a.rows, a.cols);
  ldlt.factorize(a.values);
  const std::vector<double> b = right_hand_side(a.n);
  std::vector<double> x;
  for (auto _ : state) {
    x = b;
    ldlt.solve(x.data(), 1, a.n);
    benchmark::DoNotOptimize(x.data());
  }
}

void BM_KktSolveMumps(benchmark::State& state, const Captured* c) {
  Mumps mumps(c->matrix);
  mumps.factorize();
  const std::vector<double> b = right_hand_side(c->matrix.n);
  std::vector<double> x;
  for (auto _ : state) {
    x = b;
    mumps.solve(x);
    benchmark::DoNotOptimize(x.data());
  }
}

/// Prints as usual and keeps each benchmark's times, for the ratio tables at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration) {
        times_[r.run_name.str()].push_back(r.GetAdjustedRealTime());
      } else if (r.aggregate_name == "median" || r.aggregate_name == "min") {
        // --benchmark_report_aggregates_only: only the statistics arrive
        aggregates_[r.aggregate_name][r.run_name.str()] = r.GetAdjustedRealTime();
        repetitions_[r.run_name.str()] = static_cast<std::size_t>(r.repetitions);
      }
    }
  }
  /// The median over the repetitions of a benchmark (one run: its time); -1 when it did not run.
  double median(const std::string& name) const { return statistic("median", name); }
  /// The fastest repetition: on a machine whose speed swings, the least disturbed.
  double min(const std::string& name) const { return statistic("min", name); }
  double statistic(const std::string& which, const std::string& name) const {
    if (const auto a = aggregates_.find(which); a != aggregates_.end()) {
      if (const auto m = a->second.find(name); m != a->second.end()) return m->second;
    }
    const auto it = times_.find(name);
    if (it == times_.end()) return -1;
    std::vector<double> t = it->second;
    std::sort(t.begin(), t.end());
    const std::size_t n = t.size();
    if (which == "min") return t.front();
    return n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
  }
  std::size_t repetitions(const std::string& name) const {
    if (const auto r = repetitions_.find(name); r != repetitions_.end()) return r->second;
    const auto it = times_.find(name);
    return it == times_.end() ? 0 : it->second.size();
  }

 private:
  std::map<std::string, std::vector<double>> times_;
  std::map<std::string, std::map<std::string, double>> aggregates_;  // statistic -> name -> ms
  std::map<std::string, std::size_t> repetitions_;
};

std::string ratio_text(double a, double b) {
  if (a < 0 || b <= 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", a / b);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  // --kkt_sizes=50,200 captures only those sizes (the default: 50, 200, 2000).
  std::vector<int> sizes{50, 200, 2000};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--kkt_sizes=", 0) != 0) continue;
    sizes.clear();
    for (std::size_t at = 12; at < arg.size();) {
      const std::size_t comma = std::min(arg.find(',', at), arg.size());
      sizes.push_back(std::stoi(arg.substr(at, comma - at)));
      at = comma + 1;
    }
    std::rotate(argv + i, argv + i + 1, argv + argc);
    --argc;
    --i;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::vector<Captured> matrices;
  for (const int N : sizes) {
    const std::vector<int> its =
        N >= 1000 ? std::vector<int>{10, 100} : std::vector<int>{10, 150, 5000};
    for (const int it : its) matrices.push_back(capture(N, it));
  }
  // The same transcription of another robot (the cart carrying a double pendulum, with its
  // contact): the solver is not tuned to the PRR's pattern.
  if (std::find(sizes.begin(), sizes.end(), 200) != sizes.end()) {
    for (const int it : {10, 150}) matrices.push_back(capture(200, it, true));
  }
  for (const Captured& c : matrices) {
    std::fprintf(stderr, "captured %s: n = %d, %zu entries (Ipopt stopped after %d)\n",
                 c.name.c_str(), c.matrix.n, c.matrix.rows.size(), c.ipopt_iterations);
  }
  const auto fastest = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
  };
  for (const Captured& c : matrices) {
    benchmark::RegisterBenchmark(("BM_KktFactorize/stride/" + c.name).c_str(),
                                 BM_KktFactorizeStride, &c)
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", fastest);
    benchmark::RegisterBenchmark(("BM_KktFactorize/mumps/" + c.name).c_str(), BM_KktFactorizeMumps,
                                 &c)
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", fastest);
    benchmark::RegisterBenchmark(("BM_KktSolve/stride/" + c.name).c_str(), BM_KktSolveStride, &c)
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", fastest);
    benchmark::RegisterBenchmark(("BM_KktSolve/mumps/" + c.name).c_str(), BM_KktSolveMumps, &c)
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", fastest);
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  // Ratios of medians over the repetitions, and of the fastest repetitions.
  const auto ratios = [&](const std::string& a, const std::string& b) {
    return ratio_text(reporter.median(a), reporter.median(b)) + " | " +
           ratio_text(reporter.min(a), reporter.min(b));
  };
  std::printf(
      "\n| matrix | runs | factorize stride / mumps, median | min | solve stride / mumps, median "
      "| min |\n|---|---|---|---|---|---|\n");
  for (const Captured& c : matrices) {
    std::printf(
        "| %s | %zu | %s | %s |\n", c.name.c_str(),
        reporter.repetitions("BM_KktFactorize/stride/" + c.name),
        ratios("BM_KktFactorize/stride/" + c.name, "BM_KktFactorize/mumps/" + c.name).c_str(),
        ratios("BM_KktSolve/stride/" + c.name, "BM_KktSolve/mumps/" + c.name).c_str());
  }
  // Growth with N: stride's factorization at N = 50 and 2000 against an N = 200 matrix of the
  // same stage of a solve (N = 2000's last capture is at iteration 100, against N = 200's at
  // 150; targets: <= 0.3x and <= 12x).
  std::printf(
      "\n| stride factorization | against | time ratio, median | min |\n|---|---|---|---|\n");
  for (const auto& [small_or_large, reference] :
       std::vector<std::pair<std::string, std::string>>{{"N50_it10", "N200_it10"},
                                                        {"N50_it150", "N200_it150"},
                                                        {"N50_itlast", "N200_itlast"},
                                                        {"N2000_it10", "N200_it10"},
                                                        {"N2000_it100", "N200_it150"}}) {
    std::printf(
        "| %s | %s | %s |\n", small_or_large.c_str(), reference.c_str(),
        ratios("BM_KktFactorize/stride/" + small_or_large, "BM_KktFactorize/stride/" + reference)
            .c_str());
  }
  benchmark::Shutdown();
  return 0;
}
