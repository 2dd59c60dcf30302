#include "ad_demo.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <vector>

#include "exit_codes.hpp"
#include "stride/io/output_dir.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/fd_check.hpp"

namespace stride::apps {

using io::OutputDir;

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Best of five batches of `repeat` calls: seconds per call.
template <class F>
double time_per_call(int repeat, F&& f) {
  double best = INFINITY;
  for (int batch = 0; batch < 5; ++batch) {
    const auto t0 = Clock::now();
    for (int r = 0; r < repeat; ++r) f(r);
    best = std::min(best, seconds(t0) / repeat);
  }
  return best;
}

/// What the demo measured on the NLP.
struct Measured {
  std::size_t n = 0, m = 0, jac_nnz = 0, hess_nnz = 0;
  ad::BlockStats stage;
  double setup_s = 0;
  double t_f = 0, t_g = 0, t_jac = 0, t_hess = 0;  // time per call (s)
  double jac_err = 0, grad_err = 0, hess_err = 0;  // worst relative error against FD
  bool ok = false;                                 // every derivative agrees
};

/// Every derivative at a random point near the naive guess, against finite differences, and
/// timed. Empty when an evaluation fails (its message printed).
std::optional<Measured> measure(problem::CollocationNlp& nlp, const AdDemoOptions& o) {
  Measured r;
  r.n = nlp.num_variables();
  r.m = nlp.num_constraints();
  r.stage = nlp.batch().stats()[0];
  r.setup_s = nlp.setup_seconds();
  // A random point near the paper's naive guess, and random multipliers.
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> d(-1, 1);
  std::vector<double> x(nlp.initial_point().begin(), nlp.initial_point().end());
  for (auto& v : x) v += 0.05 * d(rng);
  std::vector<double> lambda(r.m);
  for (auto& v : lambda) v = d(rng);
  const double sigma = 1.0;

  std::vector<double> g(r.m), grad(r.n), jac(nlp.jacobian_pattern().nnz()),
      hess(nlp.hessian_pattern().nnz());
  r.jac_nnz = jac.size();
  r.hess_nnz = hess.size();
  double f = 0;
  const ad::EvalStatus statuses[] = {nlp.objective(x, f), nlp.constraints(x, g),
                                     nlp.gradient(x, grad), nlp.jacobian(x, jac),
                                     nlp.hessian(x, sigma, lambda, hess)};
  for (const auto& s : statuses) {
    if (!s.ok) {
      std::fprintf(stderr, "stride ad-demo: evaluation failed: %s\n", nlp.describe(s).c_str());
      return std::nullopt;
    }
  }
  // Fourth-order central differences on every 7th column.
  const problem::FdReport fd =
      problem::check_with_finite_differences(nlp, x, sigma, lambda, {.column_stride = 7});
  r.jac_err = fd.jacobian.error, r.grad_err = fd.gradient.error, r.hess_err = fd.hessian.error;
  r.ok = fd.ok();

  // Timings; the NLP caches on x, so alternate between two points.
  std::vector<double> x2 = x;
  x2[1] += 1e-4;
  auto at = [&](int k) -> const std::vector<double>& { return k % 2 ? x2 : x; };
  r.t_f = time_per_call(o.repeat, [&](int k) { nlp.objective(at(k), f); });
  r.t_g = time_per_call(o.repeat, [&](int k) { nlp.constraints(at(k), g); });
  r.t_jac = time_per_call(o.repeat, [&](int k) { nlp.jacobian(at(k), jac); });
  r.t_hess = time_per_call(o.repeat, [&](int k) { nlp.hessian(at(k), sigma, lambda, hess); });
  return r;
}

void print_measured(const Measured& r, const AdDemoOptions& o) {
  std::printf(
      "stride ad-demo: the PRR benchmark NLP (docs/problem.md), N = %d, %d "
      "thread(s)\n",
      o.stages, o.threads);
  std::printf("  variables %zu, constraints %zu\n", r.n, r.m);
  std::printf(
      "  stage tape %zu operations; derivative tapes: Jacobian %zu ops (%u colours), "
      "Hessian %zu ops (%u colours)\n",
      r.stage.value_ops, r.stage.jacobian_ops, r.stage.jacobian_colors, r.stage.hessian_ops,
      r.stage.hessian_colors);
  std::printf("  set-up (recording, patterns, derivative tapes): %.2f ms\n", 1e3 * r.setup_s);
  std::printf("  %-34s %10s %12s\n", "evaluation", "nonzeros", "time/call");
  std::printf("  %-34s %10s %10.1f us\n", "objective f", "-", 1e6 * r.t_f);
  std::printf("  %-34s %10zu %10.1f us\n", "constraints g", r.m, 1e6 * r.t_g);
  std::printf("  %-34s %10zu %10.1f us\n", "constraint Jacobian (+ grad f)", r.jac_nnz,
              1e6 * r.t_jac);
  std::printf("  %-34s %10zu %10.1f us\n", "Lagrangian Hessian, lower", r.hess_nnz, 1e6 * r.t_hess);
  std::printf(
      "  worst |AD - FD| / (1 + |AD|), 4th-order central differences, every 7th column:\n"
      "    Jacobian %.1e, gradient %.1e, Hessian %.1e\n",
      r.jac_err, r.grad_err, r.hess_err);
}

nlohmann::json measured_json(const Measured& r, const AdDemoOptions& o) {
  nlohmann::json j;
  j["stride_version"] = STRIDE_VERSION;
  j["problem"] = "prr-benchmark";  // ad-demo always times the spec's robot
  j["N"] = o.stages;
  j["threads"] = o.threads;
  j["n_variables"] = r.n;
  j["n_constraints"] = r.m;
  j["jac_nnz"] = r.jac_nnz;
  j["hess_nnz"] = r.hess_nnz;
  j["stage_tape_ops"] = r.stage.value_ops;
  j["jacobian_tape_ops"] = r.stage.jacobian_ops;
  j["hessian_tape_ops"] = r.stage.hessian_ops;
  j["jacobian_colors"] = r.stage.jacobian_colors;
  j["hessian_colors"] = r.stage.hessian_colors;
  j["setup_s"] = r.setup_s;
  j["time_per_call_s"] = {
      {"objective", r.t_f}, {"constraints", r.t_g}, {"jacobian", r.t_jac}, {"hessian", r.t_hess}};
  j["fd_max_rel_error"] = {
      {"jacobian", r.jac_err}, {"gradient", r.grad_err}, {"hessian", r.hess_err}};
  j["derivatives_ok"] = r.ok;
  return j;
}

}  // namespace

int run_ad_demo(const AdDemoOptions& o) {
  try {
    OutputDir::check(o.out);
  } catch (const problem::ConfigError& e) {
    std::fprintf(stderr, "stride ad-demo: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }
  problem::ProblemConfig config;  // the spec's reference problem
  config.N = o.stages;
  problem::CollocationNlp nlp(config, ad::BatchOptions{o.threads, true, true});
  const std::optional<Measured> r = measure(nlp, o);
  if (!r) return exit_status(ExitCode::kFailed);
  print_measured(*r, o);
  OutputDir out(o.out);
  std::ofstream(out.file("ad_demo.json")) << measured_json(*r, o).dump(2) << "\n";
  out.commit();
  std::printf("  wrote %s/ad_demo.json\n", o.out.c_str());
  if (!r->ok) {
    std::fprintf(stderr, "stride ad-demo: derivatives disagree with finite differences\n");
    return exit_status(ExitCode::kFailed);
  }
  return exit_status(ExitCode::kDone);
}

}  // namespace stride::apps
