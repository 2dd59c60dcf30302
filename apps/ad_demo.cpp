#include "ad_demo.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "output_dir.hpp"
#include "prr_like_transcription.hpp"
#include "stride/ad/batch.hpp"

namespace stride::apps {
namespace {

using Clock = std::chrono::steady_clock;
namespace st = stride::testing;

double seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Best of five batches of `repeat` calls: seconds per call.
template <class F>
double time_per_call(int repeat, F&& f) {
  double best = INFINITY;
  for (int batch = 0; batch < 5; ++batch) {
    const auto t0 = Clock::now();
    for (int r = 0; r < repeat; ++r) f();
    best = std::min(best, seconds(t0) / repeat);
  }
  return best;
}

}  // namespace

int run_ad_demo(const AdDemoOptions& o) {
  const st::PrrLikeLayout lay{static_cast<std::size_t>(o.stages)};
  const std::size_t n = lay.num_vars(), m = lay.num_outputs();
  const std::vector<double> p = st::prr_like_params();

  const auto t_setup = Clock::now();
  ad::BatchFunction fn(n, m, p.size(), st::prr_like_blocks(lay),
                       ad::BatchOptions{o.threads, true, true});
  const double setup_s = seconds(t_setup);
  const ad::BlockStats stage = fn.stats()[0];

  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> d(-0.5, 0.5);
  std::vector<double> x(n), w(m);
  for (auto& v : x) v = d(rng);
  for (auto& v : w) v = 2 * d(rng);

  std::vector<double> y(m), jac(fn.jacobian_pattern().nnz()), hess(fn.hessian_pattern().nnz());
  ad::EvalStatus st_v = fn.values(x, p, y), st_j = fn.jacobian(x, p, jac),
                 st_h = fn.hessian(x, p, w, hess);
  if (!st_v.ok || !st_j.ok || !st_h.ok) {
    std::fprintf(stderr, "stride ad-demo: evaluation failed: %s\n",
                 (!st_v.ok   ? st_v
                  : !st_j.ok ? st_j
                             : st_h)
                     .message()
                     .c_str());
    return 1;
  }

  // Finite-difference checks: the Jacobian column by column from values, the Hessian column by
  // column from the Jacobian (w^T J), both by central differences.
  double jac_err = 0, hess_err = 0;
  {
    std::vector<double> yp(m), ym(m), jp(jac.size()), jm(jac.size());
    const auto& jpat = fn.jacobian_pattern();
    const auto& hpat = fn.hessian_pattern();
    std::vector<double> gp(n), gm(n);
    const double h = 1e-6;
    for (std::size_t j = 0; j < n; j += 7) {  // every 7th column
      const double xj = x[j];
      x[j] = xj + h;
      fn.values(x, p, yp);
      fn.jacobian(x, p, jp);
      x[j] = xj - h;
      fn.values(x, p, ym);
      fn.jacobian(x, p, jm);
      x[j] = xj;
      for (std::size_t i = 0; i < m; ++i) {
        const double fd = (yp[i] - ym[i]) / (2 * h);
        const auto e = jpat.find(i, j);
        const double ad_v = e >= 0 ? jac[static_cast<std::size_t>(e)] : 0.0;
        jac_err = std::max(jac_err, std::fabs(fd - ad_v) / (1 + std::fabs(ad_v)));
      }
      // Gradient of w^T y at x +- h e_j from the Jacobians.
      std::fill(gp.begin(), gp.end(), 0.0);
      std::fill(gm.begin(), gm.end(), 0.0);
      for (std::size_t i = 0; i < m; ++i) {
        for (auto k = jpat.row_begin[i]; k < jpat.row_begin[i + 1]; ++k) {
          gp[jpat.col[k]] += w[i] * jp[k];
          gm[jpat.col[k]] += w[i] * jm[k];
        }
      }
      for (std::size_t i = 0; i < n; ++i) {
        const double fd = (gp[i] - gm[i]) / (2 * h);
        const auto e = i >= j ? hpat.find(i, j) : hpat.find(j, i);
        const double ad_v = e >= 0 ? hess[static_cast<std::size_t>(e)] : 0.0;
        hess_err = std::max(hess_err, std::fabs(fd - ad_v) / (1 + std::fabs(ad_v)));
      }
    }
  }

  const double t_values = time_per_call(o.repeat, [&] { fn.values(x, p, y); });
  const double t_jac = time_per_call(o.repeat, [&] { fn.jacobian(x, p, jac); });
  const double t_hess = time_per_call(o.repeat, [&] { fn.hessian(x, p, w, hess); });

  std::printf("stride ad-demo: PRR-like transcription, N = %d stages, %d thread(s)\n", o.stages,
              o.threads);
  std::printf("  variables %zu, outputs %zu (objective + %zu constraints)\n", n, m, m - 1);
  std::printf(
      "  stage tape: %zu operations; derivative tapes: Jacobian %zu ops (%u colours), "
      "Hessian %zu ops (%u colours)\n",
      stage.value_ops, stage.jacobian_ops, stage.jacobian_colors, stage.hessian_ops,
      stage.hessian_colors);
  std::printf("  set-up (recording + patterns + derivative tapes): %.2f ms\n", 1e3 * setup_s);
  std::printf("  %-32s %10s %12s\n", "driver", "nonzeros", "time/call");
  std::printf("  %-32s %10zu %10.1f us\n", "values", m, 1e6 * t_values);
  std::printf("  %-32s %10zu %10.1f us\n", "sparse Jacobian", jac.size(), 1e6 * t_jac);
  std::printf("  %-32s %10zu %10.1f us\n", "Lagrangian Hessian (lower)", hess.size(), 1e6 * t_hess);
  std::printf("  max relative error vs central differences: Jacobian %.1e, Hessian %.1e\n", jac_err,
              hess_err);

  nlohmann::json j;
  j["stride_version"] = STRIDE_VERSION;
  j["function"] = "prr_like_transcription";
  j["stages"] = o.stages;
  j["threads"] = o.threads;
  j["n_variables"] = n;
  j["n_outputs"] = m;
  j["jac_nnz"] = jac.size();
  j["hess_nnz"] = hess.size();
  j["stage_tape_ops"] = stage.value_ops;
  j["jacobian_tape_ops"] = stage.jacobian_ops;
  j["hessian_tape_ops"] = stage.hessian_ops;
  j["jacobian_colors"] = stage.jacobian_colors;
  j["hessian_colors"] = stage.hessian_colors;
  j["setup_s"] = setup_s;
  j["time_per_call_s"] = {{"values", t_values}, {"jacobian", t_jac}, {"hessian", t_hess}};
  j["fd_max_rel_error"] = {{"jacobian", jac_err}, {"hessian", hess_err}};
  const bool ok = jac_err < 1e-5 && hess_err < 1e-4;
  j["derivatives_ok"] = ok;

  OutputDir out(o.out);
  std::ofstream(out.file("ad_demo.json")) << j.dump(2) << "\n";
  out.commit();
  std::printf("  wrote %s/ad_demo.json\n", o.out.c_str());
  if (!ok) {
    std::fprintf(stderr, "stride ad-demo: derivatives disagree with finite differences\n");
    return 1;
  }
  return 0;
}

}  // namespace stride::apps
