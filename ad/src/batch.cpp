#include "stride/ad/batch.hpp"

#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "interpreter.hpp"

namespace stride::ad {
namespace {

constexpr int L = BatchFunction::kLanes;

[[noreturn]] void bad_block(std::size_t b, const std::string& what) {
  throw std::invalid_argument("stride::ad::BatchFunction: block " + std::to_string(b) + ": " +
                              what);
}

std::vector<double> lane_workspace(const Program& prog) {
  std::vector<double> w(static_cast<std::size_t>(prog.num_slots) * L, 0.0);
  for (std::size_t s = 0; s < prog.num_fixed; ++s) {
    for (int l = 0; l < L; ++l) w[s * L + l] = prog.fixed_init[s];
  }
  return w;
}

}  // namespace

struct BatchFunction::Block {
  StageBlock spec;
  std::size_t n_in = 0, n_p = 0, n_out = 0;
  std::unique_ptr<SparseJacobian> jac;
  std::unique_ptr<SparseHessian> hess;
  std::size_t value_offset = 0, jac_offset = 0, hess_offset = 0;
  std::vector<std::vector<double>> ws_value, ws_jac, ws_hess;  // one per thread chunk

  const Program& program(Kind k) const {
    switch (k) {
      case Kind::kValues:
        return spec.tape->program();
      case Kind::kJacobian:
        return jac->derivative_tape().program();
      default:
        return hess->derivative_tape().program();
    }
  }
  std::vector<double>& workspace(Kind k, std::size_t chunk) {
    switch (k) {
      case Kind::kValues:
        return ws_value[chunk];
      case Kind::kJacobian:
        return ws_jac[chunk];
      default:
        return ws_hess[chunk];
    }
  }
  std::size_t outputs_per_stage(Kind k) const {
    switch (k) {
      case Kind::kValues:
        return n_out;
      case Kind::kJacobian:
        return jac->pattern().nnz();
      default:
        return hess->pattern().nnz();
    }
  }

  /// Stages [s_begin, s_end), L per interpreter pass; the lanes past s_end repeat the last stage.
  void evaluate(Kind kind, std::size_t s_begin, std::size_t s_end, std::span<const double> x,
                std::span<const double> p, std::span<const double> w, double* out,
                std::size_t chunk) {
    const Program& prog = program(kind);
    double* slots = workspace(kind, chunk).data();
    const std::size_t n_res = outputs_per_stage(kind);
    for (std::size_t j = 0; j < n_p; ++j) {
      const double v = p[spec.param_map[j]];
      for (int l = 0; l < L; ++l) slots[(n_in + j) * L + l] = v;
    }
    for (std::size_t s0 = s_begin; s0 < s_end; s0 += L) {
      std::size_t stage[L];
      for (int l = 0; l < L; ++l) stage[l] = std::min(s0 + l, s_end - 1);
      for (std::size_t i = 0; i < n_in; ++i) {
        for (int l = 0; l < L; ++l) slots[i * L + l] = x[spec.input_map[stage[l] * n_in + i]];
      }
      if (kind == Kind::kHessian) {
        const std::size_t base = n_in + n_p;
        for (std::size_t k = 0; k < n_out; ++k) {
          for (int l = 0; l < L; ++l) {
            const std::int64_t r = spec.output_map[stage[l] * n_out + k];
            slots[(base + k) * L + l] = r >= 0 ? w[static_cast<std::size_t>(r)] : 0.0;
          }
        }
      }
      detail::run_program<L>(prog, slots);
      const int lanes = static_cast<int>(std::min<std::size_t>(L, s_end - s0));
      for (std::size_t o = 0; o < n_res; ++o) {
        const double* src = slots + static_cast<std::size_t>(prog.output_slots[o]) * L;
        for (int l = 0; l < lanes; ++l) out[(s0 + l) * n_res + o] = src[l];
      }
    }
  }
};

struct BatchFunction::Threads {
  explicit Threads(int n) : arena(n) {}
  tbb::task_arena arena;
};

namespace {

/// Builds the gather lists from (destination, source) pairs listed in a fixed order.
template <class Assembly>
Assembly make_assembly(std::size_t num_dest, const std::vector<std::uint32_t>& dest,
                       const std::vector<std::uint32_t>& source) {
  Assembly a;
  a.begin.assign(num_dest + 1, 0);
  for (auto d : dest) ++a.begin[d + 1];
  for (std::size_t g = 0; g < num_dest; ++g) a.begin[g + 1] += a.begin[g];
  a.source.resize(source.size());
  std::vector<std::uint32_t> fill(a.begin.begin(), a.begin.end() - 1);
  for (std::size_t k = 0; k < dest.size(); ++k) a.source[fill[dest[k]]++] = source[k];
  a.one_to_one = source.size() == num_dest;
  for (std::size_t g = 0; a.one_to_one && g < num_dest; ++g) {
    a.one_to_one = a.begin[g + 1] - a.begin[g] == 1;
  }
  return a;
}

}  // namespace

BatchFunction::BatchFunction(std::size_t num_vars, std::size_t num_outputs, std::size_t num_params,
                             std::vector<StageBlock> blocks, BatchOptions options)
    : num_vars_(num_vars), num_outputs_(num_outputs), num_params_(num_params), options_(options) {
  if (options_.threads < 1) {
    throw std::invalid_argument("stride::ad::BatchFunction: threads = " +
                                std::to_string(options_.threads) + ", must be >= 1");
  }
  const std::size_t chunks = static_cast<std::size_t>(options_.threads);
  std::vector<std::uint32_t> stamp(num_vars, 0);
  std::uint32_t stamp_id = 0;
  std::size_t value_total = 0, jac_total = 0, hess_total = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    auto blk = std::make_unique<Block>();
    blk->spec = std::move(blocks[b]);
    const StageBlock& sb = blk->spec;
    if (!sb.tape) bad_block(b, "no tape");
    blk->n_in = sb.tape->num_inputs();
    blk->n_p = sb.tape->num_params();
    blk->n_out = sb.tape->num_outputs();
    if (sb.input_map.size() != sb.num_stages * blk->n_in) {
      bad_block(b, "input_map has " + std::to_string(sb.input_map.size()) + " entries, expected " +
                       std::to_string(sb.num_stages * blk->n_in));
    }
    if (sb.output_map.size() != sb.num_stages * blk->n_out) {
      bad_block(b, "output_map has " + std::to_string(sb.output_map.size()) +
                       " entries, expected " + std::to_string(sb.num_stages * blk->n_out));
    }
    if (sb.param_map.size() != blk->n_p) {
      bad_block(b, "param_map has " + std::to_string(sb.param_map.size()) +
                       " entries, the tape has " + std::to_string(blk->n_p) + " parameters");
    }
    for (std::size_t s = 0; s < sb.num_stages; ++s) {
      ++stamp_id;
      for (std::size_t i = 0; i < blk->n_in; ++i) {
        const auto v = sb.input_map[s * blk->n_in + i];
        if (v >= num_vars) bad_block(b, "input_map value " + std::to_string(v) + " >= num_vars");
        if (stamp[v] == stamp_id) {
          bad_block(b, "stage " + std::to_string(s) + " reads variable " + std::to_string(v) +
                           " twice; stage inputs must be distinct");
        }
        stamp[v] = stamp_id;
      }
    }
    for (auto r : sb.output_map) {
      if (r < -1 || r >= static_cast<std::int64_t>(num_outputs)) {
        bad_block(b, "output_map value " + std::to_string(r) + " outside [-1, num_outputs)");
      }
    }
    for (auto j : sb.param_map) {
      if (j >= num_params) bad_block(b, "param_map value " + std::to_string(j) + " >= num_params");
    }
    if (options_.jacobian) blk->jac = std::make_unique<SparseJacobian>(*sb.tape);
    if (options_.hessian) blk->hess = std::make_unique<SparseHessian>(*sb.tape);
    blk->value_offset = value_total;
    value_total += sb.num_stages * blk->n_out;
    if (blk->jac) {
      blk->jac_offset = jac_total;
      jac_total += sb.num_stages * blk->jac->pattern().nnz();
    }
    if (blk->hess) {
      blk->hess_offset = hess_total;
      hess_total += sb.num_stages * blk->hess->pattern().nnz();
    }
    for (std::size_t c = 0; c < chunks; ++c) {
      blk->ws_value.push_back(lane_workspace(blk->program(Kind::kValues)));
      if (blk->jac) blk->ws_jac.push_back(lane_workspace(blk->program(Kind::kJacobian)));
      if (blk->hess) blk->ws_hess.push_back(lane_workspace(blk->program(Kind::kHessian)));
    }
    blocks_.push_back(std::move(blk));
  }
  value_buf_.assign(value_total, 0.0);
  jac_buf_.assign(jac_total, 0.0);
  hess_buf_.assign(hess_total, 0.0);

  // Values: every stage output with a destination.
  {
    std::vector<std::uint32_t> dest, src;
    for (const auto& blk : blocks_) {
      for (std::size_t k = 0; k < blk->spec.output_map.size(); ++k) {
        const auto r = blk->spec.output_map[k];
        if (r < 0) continue;
        dest.push_back(static_cast<std::uint32_t>(r));
        src.push_back(static_cast<std::uint32_t>(blk->value_offset + k));
      }
    }
    value_asm_ = make_assembly<Assembly>(num_outputs_, dest, src);
  }
  // Jacobian and Hessian: local entries mapped to global (row, col), then to pattern positions.
  auto build = [&](bool hessian, SparsityPattern& pattern, Assembly& assembly) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> rc;
    std::vector<std::uint32_t> src;
    for (const auto& blk : blocks_) {
      const SparsityPattern& local = hessian ? blk->hess->pattern() : blk->jac->pattern();
      const auto entries = local.entries();
      const std::size_t base = hessian ? blk->hess_offset : blk->jac_offset;
      const StageBlock& sb = blk->spec;
      for (std::size_t s = 0; s < sb.num_stages; ++s) {
        for (std::size_t e = 0; e < entries.size(); ++e) {
          const auto [i, j] = entries[e];
          std::uint32_t r, c;
          if (hessian) {
            const auto gi = sb.input_map[s * blk->n_in + i], gj = sb.input_map[s * blk->n_in + j];
            r = std::max(gi, gj);
            c = std::min(gi, gj);
          } else {
            const auto row = sb.output_map[s * blk->n_out + i];
            if (row < 0) continue;
            r = static_cast<std::uint32_t>(row);
            c = sb.input_map[s * blk->n_in + j];
          }
          rc.emplace_back(r, c);
          src.push_back(static_cast<std::uint32_t>(base + s * entries.size() + e));
        }
      }
    }
    pattern = SparsityPattern::from_entries(hessian ? num_vars_ : num_outputs_, num_vars_, rc);
    std::vector<std::uint32_t> dest(rc.size());
    for (std::size_t k = 0; k < rc.size(); ++k) {
      dest[k] = static_cast<std::uint32_t>(pattern.find(rc[k].first, rc[k].second));
    }
    assembly = make_assembly<Assembly>(pattern.nnz(), dest, src);
  };
  if (options_.jacobian) build(false, jac_pattern_, jac_asm_);
  if (options_.hessian) build(true, hess_pattern_, hess_asm_);
  if (options_.threads > 1) threads_ = std::make_unique<Threads>(options_.threads);
}

BatchFunction::~BatchFunction() = default;
BatchFunction::BatchFunction(BatchFunction&&) noexcept = default;

EvalStatus BatchFunction::run(Kind kind, std::span<const double> x, std::span<const double> p,
                              std::span<const double> w, std::span<double> out) {
  auto check = [](const char* what, std::size_t got, std::size_t want) {
    if (got != want) {
      throw std::invalid_argument(std::string("stride::ad::BatchFunction: ") + what + " has size " +
                                  std::to_string(got) + ", expected " + std::to_string(want));
    }
  };
  check("x", x.size(), num_vars_);
  check("p", p.size(), num_params_);
  if ((kind == Kind::kJacobian && !options_.jacobian) ||
      (kind == Kind::kHessian && !options_.hessian)) {
    throw std::logic_error("stride::ad::BatchFunction: derivative tapes were not generated");
  }
  std::vector<double>& buf =
      kind == Kind::kValues ? value_buf_ : (kind == Kind::kJacobian ? jac_buf_ : hess_buf_);
  const Assembly& as =
      kind == Kind::kValues ? value_asm_ : (kind == Kind::kJacobian ? jac_asm_ : hess_asm_);
  check("output", out.size(), as.begin.size() - 1);
  if (kind == Kind::kHessian) check("w", w.size(), num_outputs_);

  const std::size_t chunks = static_cast<std::size_t>(options_.threads);
  auto do_chunk = [&](std::size_t c) {
    for (auto& blk : blocks_) {
      // Chunk boundaries fall on lane groups, so the grouping of stages into interpreter
      // passes, and hence every result, is the same for any thread count.
      const std::size_t groups = (blk->spec.num_stages + L - 1) / L;
      const std::size_t g0 = groups * c / chunks, g1 = groups * (c + 1) / chunks;
      const std::size_t s0 = g0 * L, s1 = std::min(g1 * L, blk->spec.num_stages);
      if (s0 >= s1) continue;
      const std::size_t offset = kind == Kind::kValues     ? blk->value_offset
                                 : kind == Kind::kJacobian ? blk->jac_offset
                                                           : blk->hess_offset;
      blk->evaluate(kind, s0, s1, x, p, w, buf.data() + offset, c);
    }
  };
  if (chunks == 1) {
    do_chunk(0);
  } else {
    threads_->arena.execute([&] {
      tbb::parallel_for(
          std::size_t{0}, chunks, [&](std::size_t c) { do_chunk(c); }, tbb::static_partitioner());
    });
  }

  // Gather in a fixed order; x * 0 is 0 for finite x and NaN otherwise, so one sum tells.
  double probe = 0.0;
  const double* b = buf.data();
  if (as.one_to_one) {
    for (std::size_t g = 0; g < out.size(); ++g) {
      out[g] = b[as.source[g]];
      probe += out[g] * 0.0;
    }
  } else {
    for (std::size_t g = 0; g < out.size(); ++g) {
      double v = 0.0;
      for (auto k = as.begin[g]; k < as.begin[g + 1]; ++k) v += b[as.source[k]];
      out[g] = v;
      probe += v * 0.0;
    }
  }
  if (probe == 0.0) return {};
  return locate_failure(kind, x, p, w);
}

EvalStatus BatchFunction::locate_failure(Kind kind, std::span<const double> x,
                                         std::span<const double> p,
                                         std::span<const double> w) const {
  for (const auto& blk : blocks_) {
    const StageBlock& sb = blk->spec;
    const Tape& tape = kind == Kind::kValues     ? *sb.tape
                       : kind == Kind::kJacobian ? blk->jac->derivative_tape()
                                                 : blk->hess->derivative_tape();
    std::vector<double> xs(blk->n_in), ps(tape.num_params());
    for (std::size_t j = 0; j < blk->n_p; ++j) ps[j] = p[sb.param_map[j]];
    for (std::size_t s = 0; s < sb.num_stages; ++s) {
      for (std::size_t i = 0; i < blk->n_in; ++i) xs[i] = x[sb.input_map[s * blk->n_in + i]];
      if (kind == Kind::kHessian) {
        for (std::size_t k = 0; k < blk->n_out; ++k) {
          const auto r = sb.output_map[s * blk->n_out + k];
          ps[blk->n_p + k] = r >= 0 ? w[static_cast<std::size_t>(r)] : 0.0;
        }
      }
      EvalStatus st = tape.diagnose(xs, ps);
      if (!st.ok) {
        st.stage = static_cast<std::int64_t>(s);
        return st;
      }
    }
  }
  EvalStatus st;  // a sum overflowed although every contribution is finite
  st.ok = false;
  return st;
}

EvalStatus BatchFunction::values(std::span<const double> x, std::span<const double> p,
                                 std::span<double> y) {
  return run(Kind::kValues, x, p, {}, y);
}

EvalStatus BatchFunction::jacobian(std::span<const double> x, std::span<const double> p,
                                   std::span<double> values) {
  return run(Kind::kJacobian, x, p, {}, values);
}

EvalStatus BatchFunction::hessian(std::span<const double> x, std::span<const double> p,
                                  std::span<const double> w, std::span<double> values) {
  return run(Kind::kHessian, x, p, w, values);
}

std::vector<BlockStats> BatchFunction::stats() const {
  std::vector<BlockStats> out;
  for (const auto& blk : blocks_) {
    BlockStats s;
    s.stages = blk->spec.num_stages;
    s.value_ops = blk->spec.tape->num_operations();
    s.bytes = blk->spec.tape->size_bytes();
    if (blk->jac) {
      s.jacobian_ops = blk->jac->derivative_tape().num_operations();
      s.jacobian_nnz = blk->jac->pattern().nnz();
      s.jacobian_colors = blk->jac->num_colors();
      s.bytes += blk->jac->derivative_tape().size_bytes();
    }
    if (blk->hess) {
      s.hessian_ops = blk->hess->derivative_tape().num_operations();
      s.hessian_nnz = blk->hess->pattern().nnz();
      s.hessian_colors = blk->hess->num_colors();
      s.bytes += blk->hess->derivative_tape().size_bytes();
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace stride::ad
