#include "ad_demo.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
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
  const std::size_t n = nlp.num_variables(), m = nlp.num_constraints();
  const ad::BlockStats stage = nlp.batch().stats()[0];

  // A random point near the paper's naive guess, and random multipliers.
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> d(-1, 1);
  std::vector<double> x(nlp.initial_point().begin(), nlp.initial_point().end());
  for (auto& v : x) v += 0.05 * d(rng);
  std::vector<double> lambda(m);
  for (auto& v : lambda) v = d(rng);
  const double sigma = 1.0;

  const auto& jp = nlp.jacobian_pattern();
  const auto& hp = nlp.hessian_pattern();
  std::vector<double> g(m), grad(n), jac(jp.nnz()), hess(hp.nnz());
  double f = 0;
  const ad::EvalStatus statuses[] = {nlp.objective(x, f), nlp.constraints(x, g),
                                     nlp.gradient(x, grad), nlp.jacobian(x, jac),
                                     nlp.hessian(x, sigma, lambda, hess)};
  for (const auto& s : statuses) {
    if (!s.ok) {
      std::fprintf(stderr, "stride ad-demo: evaluation failed: %s\n", nlp.describe(s).c_str());
      return exit_status(ExitCode::kFailed);
    }
  }

  // Fourth-order central differences on every 7th column.
  const problem::FdReport fd =
      problem::check_with_finite_differences(nlp, x, sigma, lambda, {.column_stride = 7});
  const double jac_err = fd.jacobian.error, grad_err = fd.gradient.error,
               hess_err = fd.hessian.error;

  // Timings; the NLP caches on x, so alternate between two points.
  std::vector<double> x2 = x;
  x2[1] += 1e-4;
  auto at = [&](int r) -> const std::vector<double>& { return r % 2 ? x2 : x; };
  const double t_f = time_per_call(o.repeat, [&](int r) { nlp.objective(at(r), f); });
  const double t_g = time_per_call(o.repeat, [&](int r) { nlp.constraints(at(r), g); });
  const double t_jac = time_per_call(o.repeat, [&](int r) { nlp.jacobian(at(r), jac); });
  const double t_hess =
      time_per_call(o.repeat, [&](int r) { nlp.hessian(at(r), sigma, lambda, hess); });

  std::printf(
      "stride ad-demo: the PRR benchmark NLP (docs/problem.md), N = %d, %d "
      "thread(s)\n",
      o.stages, o.threads);
  std::printf("  variables %zu, constraints %zu\n", n, m);
  std::printf(
      "  stage tape %zu operations; derivative tapes: Jacobian %zu ops (%u colours), "
      "Hessian %zu ops (%u colours)\n",
      stage.value_ops, stage.jacobian_ops, stage.jacobian_colors, stage.hessian_ops,
      stage.hessian_colors);
  std::printf("  set-up (recording, patterns, derivative tapes): %.2f ms\n",
              1e3 * nlp.setup_seconds());
  std::printf("  %-34s %10s %12s\n", "evaluation", "nonzeros", "time/call");
  std::printf("  %-34s %10s %10.1f us\n", "objective f", "-", 1e6 * t_f);
  std::printf("  %-34s %10zu %10.1f us\n", "constraints g", m, 1e6 * t_g);
  std::printf("  %-34s %10zu %10.1f us\n", "constraint Jacobian (+ grad f)", jac.size(),
              1e6 * t_jac);
  std::printf("  %-34s %10zu %10.1f us\n", "Lagrangian Hessian, lower", hess.size(), 1e6 * t_hess);
  std::printf(
      "  worst |AD - FD| / (1 + |AD|), 4th-order central differences, every 7th column:\n"
      "    Jacobian %.1e, gradient %.1e, Hessian %.1e\n",
      jac_err, grad_err, hess_err);

  nlohmann::json j;
  j["stride_version"] = STRIDE_VERSION;
  j["problem"] = "prr-benchmark";  // ad-demo always times the spec's robot
  j["N"] = o.stages;
  j["threads"] = o.threads;
  j["n_variables"] = n;
  j["n_constraints"] = m;
  j["jac_nnz"] = jac.size();
  j["hess_nnz"] = hess.size();
  j["stage_tape_ops"] = stage.value_ops;
  j["jacobian_tape_ops"] = stage.jacobian_ops;
  j["hessian_tape_ops"] = stage.hessian_ops;
  j["jacobian_colors"] = stage.jacobian_colors;
  j["hessian_colors"] = stage.hessian_colors;
  j["setup_s"] = nlp.setup_seconds();
  j["time_per_call_s"] = {
      {"objective", t_f}, {"constraints", t_g}, {"jacobian", t_jac}, {"hessian", t_hess}};
  j["fd_max_rel_error"] = {{"jacobian", jac_err}, {"gradient", grad_err}, {"hessian", hess_err}};
  const bool ok = fd.ok();
  j["derivatives_ok"] = ok;

  OutputDir out(o.out);
  std::ofstream(out.file("ad_demo.json")) << j.dump(2) << "\n";
  out.commit();
  std::printf("  wrote %s/ad_demo.json\n", o.out.c_str());
  if (!ok) {
    std::fprintf(stderr, "stride ad-demo: derivatives disagree with finite differences\n");
    return exit_status(ExitCode::kFailed);
  }
  return exit_status(ExitCode::kDone);
}

}  // namespace stride::apps
