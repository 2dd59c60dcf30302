// stride_bench_ad: gradient, sparse Jacobian and sparse Lagrangian Hessian on standard functions,
// through stride's tape and, where Debian's libadolc-dev is present, through ADOL-C's own
// vector-mode sweeps with the very compression seeds stride's colourings produce.
//
// Names: BM_<Function><Driver>_<implementation>; implementations:
//   stride         derivative tapes (the compressed sweeps recorded once, replayed per call)
//   stride_interp  the same star-coloured forward-over-reverse interpreted on doubles per call
//   stride_sweep   one interpreted reverse sweep (gradients)
//   adolc          ADOL-C 2.7: gradient(), fov_forward, hov_wk_forward + hos_ov_reverse
// After the runs a table prints time(stride) / time(adolc) for every pair.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ad_functions.hpp"
#include "prr_like_transcription.hpp"
#include "stride/ad/batch.hpp"
#include "stride/ad/derivatives.hpp"
#include "stride/ad/recorder.hpp"

#ifdef STRIDE_HAVE_ADOLC
#include <adolc/adalloc.h>
#include <adolc/adolc.h>

// ADOL-C 2.7.2's tanh picks its formula by the sign of the argument at taping time and returns
// NaN far on the other side; this exp-based form cannot overflow and branches on the tape.
inline adouble friction_tanh(const adouble& v) {
  adouble e = exp(-2.0 * fabs(v));
  adouble t = (1.0 - e) / (1.0 + e);
  adouble r;
  condassign(r, v, t, adouble(-t));
  return r;
}
inline adouble softplus2(const adouble& z) {
  adouble pos;
  condassign(pos, z, z, adouble(0.0));
  return pos + log(1.0 + exp(-fabs(z) * std::log(2.0))) / std::log(2.0);
}
#endif

namespace {

using stride::ad::Var;
namespace ad = stride::ad;
namespace st = stride::testing;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<double> random_vector(std::size_t n, unsigned seed, double lo, double hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<double> v(n);
  for (auto& x : v) x = d(rng);
  return v;
}

// ---------------------------------------------------------------------------------------------
// One function instance, everything stride needs, built once per (function, size).

enum class Fn { kRosenbrock, kRosenbrockResiduals, kBandedTrig, kPrrBatch };

struct Instance {
  std::size_t n = 0, m = 0;
  std::vector<double> x, p, w;
  double record_s = 0, derivative_setup_s = 0;
  // Monolithic tape (all but kPrrBatch).
  ad::Tape tape, vjp_tape;
  std::unique_ptr<ad::SparseJacobian> jac;
  std::unique_ptr<ad::SparseHessian> hess;
  std::unique_ptr<ad::InterpretedHessian> interp;
  // Batch (kPrrBatch): all outputs, and the constraints alone (the NLP's Jacobian).
  std::unique_ptr<ad::BatchFunction> batch, constraints;
  std::vector<double> result;
};

Instance& instance(Fn fn, std::size_t size) {
  static std::map<std::pair<int, std::size_t>, std::unique_ptr<Instance>> cache;
  auto& slot = cache[{static_cast<int>(fn), size}];
  if (slot) return *slot;
  slot = std::make_unique<Instance>();
  Instance& in = *slot;
  auto t0 = std::chrono::steady_clock::now();
  switch (fn) {
    case Fn::kRosenbrock:
      in.tape = ad::record(size, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
        return std::vector<Var>{stride::bench::rosenbrock(x)};
      });
      in.x = random_vector(size, 1, -1.2, 1.2);
      break;
    case Fn::kRosenbrockResiduals:
      in.tape = ad::record(size, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
        return stride::bench::rosenbrock_residuals(x);
      });
      in.x = random_vector(size, 2, -1.2, 1.2);
      break;
    case Fn::kBandedTrig:
      in.tape = ad::record(size, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
        return stride::bench::banded_trig(x);
      });
      in.x = random_vector(size, 3, -1.0, 1.0);
      break;
    case Fn::kPrrBatch: {
      const st::PrrLikeLayout lay{size};
      in.n = lay.num_vars();
      in.m = lay.num_outputs();
      in.p = st::prr_like_params();
      in.x = random_vector(in.n, 4, -0.5, 0.5);
      in.w = random_vector(in.m, 5, -1.0, 1.0);
      in.batch = std::make_unique<ad::BatchFunction>(in.n, in.m, in.p.size(),
                                                     st::prr_like_blocks(lay, true));
      in.constraints = std::make_unique<ad::BatchFunction>(in.n, in.m, in.p.size(),
                                                           st::prr_like_blocks(lay, false),
                                                           ad::BatchOptions{1, true, false});
      in.derivative_setup_s = seconds_since(t0);
      return in;
    }
  }
  in.record_s = seconds_since(t0);
  in.n = in.tape.num_inputs();
  in.m = in.tape.num_outputs();
  in.w = random_vector(in.m, 6, -1.0, 1.0);
  if (fn == Fn::kRosenbrock) in.w = {1.0};
  t0 = std::chrono::steady_clock::now();
  in.vjp_tape = ad::make_vjp_tape(in.tape);
  if (fn != Fn::kRosenbrock) in.jac = std::make_unique<ad::SparseJacobian>(in.tape);
  if (fn != Fn::kRosenbrockResiduals) {
    in.hess = std::make_unique<ad::SparseHessian>(in.tape);
    in.interp = std::make_unique<ad::InterpretedHessian>(in.tape);
  }
  in.derivative_setup_s = seconds_since(t0);
  return in;
}

Fn fn_of(const benchmark::State& state) { return static_cast<Fn>(state.range(0)); }
std::size_t size_of(const benchmark::State& state) {
  return static_cast<std::size_t>(state.range(1));
}

// ---------------------------------------------------------------------------------------------
// stride

void BM_Gradient_stride(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  // Gradient of w^T y by the recorded reverse sweep: params (p, w).
  std::vector<double> pw = in.p;
  pw.insert(pw.end(), in.w.begin(), in.w.end());
  std::vector<double> g(in.n);
  auto ws = in.vjp_tape.make_workspace();
  for (auto _ : state) {
    in.vjp_tape.evaluate(in.x, pw, g, ws);
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["tape_ops"] = static_cast<double>(in.vjp_tape.num_operations());
  in.result = g;
}

void BM_Gradient_stride_sweep(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  ad::Sweeps sweeps(in.tape);
  std::vector<double> g(in.n);
  for (auto _ : state) {
    sweeps.vjp(in.x, in.p, in.w, g);
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["tape_ops"] = static_cast<double>(in.tape.num_operations());
}

void BM_Jacobian_stride(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  if (in.constraints) {
    std::vector<double> v(in.constraints->jacobian_pattern().nnz());
    for (auto _ : state) {
      in.constraints->jacobian(in.x, in.p, v);
      benchmark::DoNotOptimize(v.data());
    }
    const auto s = in.constraints->stats()[0];
    state.counters["nnz"] = static_cast<double>(v.size());
    state.counters["colors"] = s.jacobian_colors;
    state.counters["stage_tape_ops"] = static_cast<double>(s.jacobian_ops);
    in.result = v;
    return;
  }
  std::vector<double> v(in.jac->pattern().nnz());
  auto ws = in.jac->make_workspace();
  for (auto _ : state) {
    in.jac->evaluate(in.x, in.p, v, ws);
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["nnz"] = static_cast<double>(v.size());
  state.counters["colors"] = in.jac->num_colors();
  state.counters["tape_ops"] = static_cast<double>(in.jac->derivative_tape().num_operations());
  in.result = v;
}

void BM_Hessian_stride(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  if (in.batch) {
    std::vector<double> v(in.batch->hessian_pattern().nnz());
    for (auto _ : state) {
      in.batch->hessian(in.x, in.p, in.w, v);
      benchmark::DoNotOptimize(v.data());
    }
    const auto s = in.batch->stats()[0];
    state.counters["nnz"] = static_cast<double>(v.size());
    state.counters["colors"] = s.hessian_colors;
    state.counters["stage_tape_ops"] = static_cast<double>(s.hessian_ops);
    state.counters["setup_s"] = in.derivative_setup_s;
    in.result = v;
    return;
  }
  std::vector<double> v(in.hess->pattern().nnz());
  auto ws = in.hess->make_workspace();
  for (auto _ : state) {
    in.hess->evaluate(in.x, in.p, in.w, v, ws);
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["nnz"] = static_cast<double>(v.size());
  state.counters["colors"] = in.hess->num_colors();
  state.counters["tape_ops"] = static_cast<double>(in.hess->derivative_tape().num_operations());
  state.counters["setup_s"] = in.derivative_setup_s;
  in.result = v;
}

void BM_Hessian_stride_interp(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  std::vector<double> v(in.interp->pattern().nnz());
  for (auto _ : state) {
    in.interp->evaluate(in.x, in.p, in.w, v);
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["nnz"] = static_cast<double>(v.size());
  state.counters["colors"] = in.interp->num_colors();
}

void BM_Values_stride(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  std::vector<double> y(in.m);
  for (auto _ : state) {
    in.batch->values(in.x, in.p, y);
    benchmark::DoNotOptimize(y.data());
  }
  state.counters["stage_tape_ops"] = static_cast<double>(in.batch->stats()[0].value_ops);
}

void BM_Hessian_stride_2threads(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  static std::map<std::size_t, std::unique_ptr<ad::BatchFunction>> threaded;
  auto& b = threaded[size_of(state)];
  if (!b) {
    b = std::make_unique<ad::BatchFunction>(in.n, in.m, in.p.size(),
                                            st::prr_like_blocks({size_of(state)}, true),
                                            ad::BatchOptions{2, false, true});
  }
  std::vector<double> v(b->hessian_pattern().nnz());
  for (auto _ : state) {
    b->hessian(in.x, in.p, in.w, v);
    benchmark::DoNotOptimize(v.data());
  }
}

// ---------------------------------------------------------------------------------------------
// ADOL-C, driven the way its sparse drivers work inside, with stride's seeds.

#ifdef STRIDE_HAVE_ADOLC

short next_tag() {
  static short tag = 1;
  return tag++;
}

struct AdolcInstance {
  short tag = 0;
  int n = 0, m = 0;
  // Compressed Jacobian: fov_forward with seed S (n x p); entry e = Y[row][color].
  int jp = 0;
  double** jseed = nullptr;
  double** jY = nullptr;
  std::vector<unsigned> jrow, jcolor;
  // Compressed Hessian: hov_wk_forward + hos_ov_reverse with star seed; entry e = Z[color][row][1].
  int hp = 0;
  double*** hX = nullptr;
  double*** hY = nullptr;
  double** hU = nullptr;
  double*** hZ = nullptr;
  std::vector<unsigned> hrow, hcolor;
  std::vector<double> y;
};

template <class F>
short tape_adolc(int n, const std::vector<double>& x, F&& f, int& m) {
  const short tag = next_tag();
  trace_on(tag, 1);
  std::vector<adouble> ax(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) ax[static_cast<std::size_t>(i)] <<= x[static_cast<std::size_t>(i)];
  std::vector<adouble> ay = f(ax);
  std::vector<double> y(ay.size());
  for (std::size_t i = 0; i < ay.size(); ++i) ay[i] >>= y[i];
  trace_off();
  m = static_cast<int>(ay.size());
  return tag;
}

void release(AdolcInstance& a) {
  removeTape(a.tag, ADOLC_REMOVE_COMPLETELY);
  if (a.jseed) myfree2(a.jseed);
  if (a.jY) myfree2(a.jY);
  if (a.hX) myfree3(a.hX);
  if (a.hY) myfree3(a.hY);
  if (a.hZ) myfree3(a.hZ);
  if (a.hU) myfree2(a.hU);
}

/// One ADOL-C tape alive at a time: with many large tapes resident, ADOL-C 2.7 slows down by
/// orders of magnitude (measured: the N = 200 Hessian from 7.7 ms to 1.5 s), so each function is
/// measured in a clean state, as a user with one tape would see it.
AdolcInstance& adolc_instance(Fn fn, std::size_t size, bool constraints_only = false) {
  static std::tuple<int, std::size_t, bool> key{-1, 0, false};
  static std::unique_ptr<AdolcInstance> slot;
  const std::tuple<int, std::size_t, bool> want{static_cast<int>(fn), size, constraints_only};
  if (slot && key == want) return *slot;
  if (slot) release(*slot);
  key = want;
  slot = std::make_unique<AdolcInstance>();
  AdolcInstance& a = *slot;
  Instance& in = instance(fn, size);
  a.n = static_cast<int>(in.n);
  switch (fn) {
    case Fn::kRosenbrock:
      a.tag = tape_adolc(
          a.n, in.x,
          [](const std::vector<adouble>& x) {
            return std::vector<adouble>{stride::bench::rosenbrock(x)};
          },
          a.m);
      break;
    case Fn::kRosenbrockResiduals:
      a.tag = tape_adolc(
          a.n, in.x,
          [](const std::vector<adouble>& x) { return stride::bench::rosenbrock_residuals(x); },
          a.m);
      break;
    case Fn::kBandedTrig:
      a.tag = tape_adolc(
          a.n, in.x, [](const std::vector<adouble>& x) { return stride::bench::banded_trig(x); },
          a.m);
      break;
    case Fn::kPrrBatch: {
      const st::PrrLikeLayout lay{size};
      const auto p = in.p;
      a.tag = tape_adolc(
          a.n, in.x,
          [&](const std::vector<adouble>& x) {
            std::vector<adouble> ap(p.size());
            for (std::size_t i = 0; i < p.size(); ++i) ap[i] = p[i];
            return st::prr_like_transcription(lay, x, ap, !constraints_only);
          },
          a.m);
      break;
    }
  }
  a.y.resize(static_cast<std::size_t>(a.m));
  // Jacobian seed from stride's column colouring of the same pattern.
  const ad::SparsityPattern* jpat = nullptr;
  if (in.jac) jpat = &in.jac->pattern();
  if (in.constraints && constraints_only) jpat = &in.constraints->jacobian_pattern();
  if (jpat) {
    // The batch's constraint rows start at 1 (row 0, the objective, is empty there).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
    const std::uint32_t shift = (in.constraints && constraints_only) ? 1 : 0;
    for (const auto& [i, j] : jpat->entries()) e.emplace_back(i - shift, j);
    const auto pat = ad::SparsityPattern::from_entries(static_cast<std::size_t>(a.m), in.n, e);
    const ad::Coloring c = ad::color_jacobian_columns(pat);
    a.jp = static_cast<int>(c.num_colors);
    a.jseed = myalloc2(a.n, a.jp);
    a.jY = myalloc2(a.m, a.jp);
    for (int i = 0; i < a.n; ++i) {
      for (int k = 0; k < a.jp; ++k)
        a.jseed[i][k] =
            c.color[static_cast<std::size_t>(i)] == static_cast<unsigned>(k) ? 1.0 : 0.0;
    }
    for (const auto& [i, j] : pat.entries()) {
      a.jrow.push_back(i);
      a.jcolor.push_back(c.color[j]);
    }
  }
  const ad::SparsityPattern* hpat = nullptr;
  if (in.hess) hpat = &in.hess->pattern();
  if (in.batch && !constraints_only) hpat = &in.batch->hessian_pattern();
  if (hpat) {
    const ad::Coloring c = ad::star_color(*hpat);
    const ad::HessianRecovery r = ad::star_recovery(*hpat, c);
    a.hp = static_cast<int>(c.num_colors);
    a.hX = myalloc3(a.n, a.hp, 1);
    a.hY = myalloc3(a.m, a.hp, 1);
    a.hZ = myalloc3(a.hp, a.n, 2);  // [p][n][2], as sparse_hess allocates it
    a.hU = myalloc2(a.m, 2);
    for (int i = 0; i < a.n; ++i) {
      for (int k = 0; k < a.hp; ++k)
        a.hX[i][k][0] =
            c.color[static_cast<std::size_t>(i)] == static_cast<unsigned>(k) ? 1.0 : 0.0;
    }
    for (int i = 0; i < a.m; ++i) {
      a.hU[i][0] = in.w[static_cast<std::size_t>(i)];
      a.hU[i][1] = 0.0;
    }
    a.hrow = r.row;
    a.hcolor = r.color;
  }
  return a;
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return INFINITY;
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::fabs(a[i] - b[i]) / (1.0 + std::fabs(b[i])));
  }
  return worst;
}

void check_against_stride(benchmark::State& state, const std::vector<double>& got,
                          const std::vector<double>& stride_result) {
  if (stride_result.empty()) return;  // the stride run did not happen first
  const double d = max_rel_diff(got, stride_result);
  state.counters["max_rel_diff_vs_stride"] = d;
  if (!(d < 1e-8)) {
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (std::fabs(got[i] - stride_result[i]) > 1e-8 * (1 + std::fabs(stride_result[i]))) {
        std::fprintf(stderr, "first difference at %zu of %zu: adolc %.17g stride %.17g\n", i,
                     got.size(), got[i], stride_result[i]);
        break;
      }
    }
    state.SkipWithError("ADOL-C and stride disagree: not the same function");
  }
}

void BM_Gradient_adolc(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  AdolcInstance& a = adolc_instance(fn_of(state), size_of(state));
  std::vector<double> g(in.n);
  std::vector<double> u = in.w;
  for (auto _ : state) {
    zos_forward(a.tag, a.m, a.n, 1, in.x.data(), a.y.data());
    fos_reverse(a.tag, a.m, a.n, u.data(), g.data());
    benchmark::DoNotOptimize(g.data());
  }
  check_against_stride(state, g, in.result);
}

void BM_Jacobian_adolc(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  AdolcInstance& a = adolc_instance(fn_of(state), size_of(state), in.constraints != nullptr);
  std::vector<double> v(a.jrow.size());
  for (auto _ : state) {
    fov_forward(a.tag, a.m, a.n, a.jp, in.x.data(), a.jseed, a.y.data(), a.jY);
    for (std::size_t e = 0; e < v.size(); ++e) v[e] = a.jY[a.jrow[e]][a.jcolor[e]];
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["nnz"] = static_cast<double>(v.size());
  state.counters["colors"] = a.jp;
  if (!in.constraints) check_against_stride(state, v, in.result);
}

void BM_Hessian_adolc(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  AdolcInstance& a = adolc_instance(fn_of(state), size_of(state));
  std::vector<double> v(a.hrow.size());
  for (auto _ : state) {
    hov_wk_forward(a.tag, a.m, a.n, 1, 2, a.hp, in.x.data(), a.hX, a.y.data(), a.hY);
    hos_ov_reverse(a.tag, a.m, a.n, 1, a.hp, a.hU, a.hZ);
    for (std::size_t e = 0; e < v.size(); ++e) v[e] = a.hZ[a.hcolor[e]][a.hrow[e]][1];
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["nnz"] = static_cast<double>(v.size());
  state.counters["colors"] = a.hp;
  check_against_stride(state, v, in.result);
}

void BM_Values_adolc(benchmark::State& state) {
  Instance& in = instance(fn_of(state), size_of(state));
  AdolcInstance& a = adolc_instance(fn_of(state), size_of(state));
  for (auto _ : state) {
    zos_forward(a.tag, a.m, a.n, 0, in.x.data(), a.y.data());
    benchmark::DoNotOptimize(a.y.data());
  }
}
#endif  // STRIDE_HAVE_ADOLC

// ---------------------------------------------------------------------------------------------
// Registration: the same (function, size) pairs for every implementation.

struct Size {
  const char* label;
  Fn fn;
  std::int64_t n;
};

void register_all() {
  using Fnc = void (*)(benchmark::State&);
  auto reg = [](const std::string& what, const Size& s, const char* impl, Fnc f) {
    benchmark::RegisterBenchmark(("BM_" + std::string(s.label) + what + "_" + impl).c_str(), f)
        ->Args({static_cast<std::int64_t>(s.fn), s.n})
        ->Unit(benchmark::kMicrosecond);
  };
  // Grouped by function and size, stride first (ADOL-C results are checked against it).
  const Size all[] = {{"Rosenbrock", Fn::kRosenbrock, 1000},
                      {"Rosenbrock", Fn::kRosenbrock, 10000},
                      {"Rosenbrock", Fn::kRosenbrock, 100000},
                      {"RosenbrockResiduals", Fn::kRosenbrockResiduals, 1000},
                      {"RosenbrockResiduals", Fn::kRosenbrockResiduals, 10000},
                      {"RosenbrockResiduals", Fn::kRosenbrockResiduals, 100000},
                      {"BandedTrig", Fn::kBandedTrig, 10000},
                      {"PrrStages", Fn::kPrrBatch, 200},
                      {"PrrStages", Fn::kPrrBatch, 2000}};
  for (const auto& s : all) {
    const bool prr = s.fn == Fn::kPrrBatch;
    if (s.fn == Fn::kRosenbrock || s.fn == Fn::kBandedTrig) {
      reg("Gradient", s, "stride", BM_Gradient_stride);
      reg("Gradient", s, "stride_sweep", BM_Gradient_stride_sweep);
#ifdef STRIDE_HAVE_ADOLC
      reg("Gradient", s, "adolc", BM_Gradient_adolc);
#endif
    }
    if (s.fn != Fn::kRosenbrock) {
      reg("Jacobian", s, "stride", BM_Jacobian_stride);
#ifdef STRIDE_HAVE_ADOLC
      reg("Jacobian", s, "adolc", BM_Jacobian_adolc);
#endif
    }
    if (s.fn != Fn::kRosenbrockResiduals) {
      reg("Hessian", s, "stride", BM_Hessian_stride);
      if (!prr) reg("Hessian", s, "stride_interp", BM_Hessian_stride_interp);
      if (prr) reg("Hessian", s, "stride_2threads", BM_Hessian_stride_2threads);
#ifdef STRIDE_HAVE_ADOLC
      reg("Hessian", s, "adolc", BM_Hessian_adolc);
#endif
    }
    if (prr) {
      reg("Values", s, "stride", BM_Values_stride);
#ifdef STRIDE_HAVE_ADOLC
      reg("Values", s, "adolc", BM_Values_adolc);
#endif
    }
  }
}

/// The console table as usual, then time(stride) / time(adolc) for every pair.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      if (r.error_occurred || r.run_type != Run::RT_Iteration) continue;
      times_[r.benchmark_name()] = r.GetAdjustedRealTime();
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\n%-52s %12s %12s %8s\n", "benchmark", "stride", "adolc", "ratio");
    for (const auto& [name, t] : times_) {
      const auto pos = name.find("_stride/");
      if (pos == std::string::npos) continue;
      std::string other = name;
      other.replace(pos, 8, "_adolc/");
      const auto it = times_.find(other);
      if (it == times_.end()) continue;
      std::string label = name;
      label.erase(pos, 7);
      std::printf("%-52s %10.1fus %10.1fus %8.3f\n", label.c_str(), t, it->second, t / it->second);
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
#ifdef STRIDE_HAVE_ADOLC
  // ADOL-C's Taylor buffer, tuned on the PRR-like N = 200 Hessian here: 2^21 entries gave
  // 7-11 ms per call; the default 2^19 spills Taylor coefficients to disk (13 ms) and 2^22 or
  // more is slower still (47 ms: the buffer is set up at every sweep). Its timings are noisy.
  if (!std::ifstream(".adolcrc")) std::ofstream(".adolcrc") << "\"TBUFSIZE\" = \"2097152\"\n";
#endif
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
