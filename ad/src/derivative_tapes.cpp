// Derivative tapes: the compressed sweeps of generic_sweeps.hpp run with the recording scalar.

#include <vector>

#include "generic_sweeps.hpp"
#include "stride/ad/derivatives.hpp"
#include "stride/ad/recorder.hpp"

namespace stride::ad {
namespace {

std::vector<std::vector<std::uint32_t>> group_by_color(const std::vector<std::uint32_t>& key,
                                                       std::uint32_t num_colors) {
  std::vector<std::vector<std::uint32_t>> groups(num_colors);
  for (std::uint32_t e = 0; e < key.size(); ++e) groups[key[e]].push_back(e);
  return groups;
}

}  // namespace

Tape make_jacobian_tape(const Tape& f, const SparsityPattern& pattern, const Coloring& coloring,
                        bool reverse) {
  Recorder rec;
  RecordingScope scope(rec);
  const auto x = rec.add_inputs(f.num_inputs());
  const auto p = rec.add_params(f.num_params());
  detail::GenericSweeps<Var> sweeps(f);
  sweeps.forward_values(x, p);

  const auto entries = pattern.entries();
  std::vector<std::uint32_t> entry_color(entries.size());
  for (std::size_t e = 0; e < entries.size(); ++e) {
    entry_color[e] = coloring.color[reverse ? entries[e].first : entries[e].second];
  }
  const auto groups = group_by_color(entry_color, coloring.num_colors);
  std::vector<Var> out(entries.size());
  const auto outs = f.outputs();
  for (std::uint32_t c = 0; c < coloring.num_colors; ++c) {
    if (reverse) {
      std::vector<Var> w(f.num_outputs(), Var(0.0));
      for (std::size_t i = 0; i < w.size(); ++i) {
        if (coloring.color[i] == c) w[i] = Var(1.0);
      }
      sweeps.reverse(w);
      for (auto e : groups[c]) out[e] = sweeps.adjoint(entries[e].second);
    } else {
      std::vector<Var> xdot(f.num_inputs(), Var(0.0));
      for (std::size_t j = 0; j < xdot.size(); ++j) {
        if (coloring.color[j] == c) xdot[j] = Var(1.0);
      }
      sweeps.tangent(xdot);
      for (auto e : groups[c]) out[e] = sweeps.tangent_at(outs[entries[e].first]);
    }
  }
  return rec.finish(out);
}

Tape make_hessian_tape(const Tape& f, const SparsityPattern& lower, const Coloring& star) {
  const HessianRecovery recovery = star_recovery(lower, star);
  Recorder rec;
  RecordingScope scope(rec);
  const auto x = rec.add_inputs(f.num_inputs());
  const auto pw = rec.add_params(f.num_params() + f.num_outputs());
  const std::span<const Var> p(pw.data(), f.num_params());
  const std::span<const Var> w(pw.data() + f.num_params(), f.num_outputs());
  detail::GenericSweeps<Var> sweeps(f);
  sweeps.forward_values(x, p);
  sweeps.reverse(w);

  const auto groups = group_by_color(recovery.color, star.num_colors);
  std::vector<Var> out(lower.nnz());
  std::vector<Var> xdot(f.num_inputs());
  for (std::uint32_t c = 0; c < star.num_colors; ++c) {
    if (groups[c].empty()) continue;
    for (std::size_t j = 0; j < xdot.size(); ++j) xdot[j] = Var(star.color[j] == c ? 1.0 : 0.0);
    sweeps.tangent(xdot);
    sweeps.second_order_reverse();
    for (auto e : groups[c]) out[e] = sweeps.adjoint2(recovery.row[e]);
  }
  return rec.finish(out);
}

Tape make_vjp_tape(const Tape& f) {
  Recorder rec;
  RecordingScope scope(rec);
  const auto x = rec.add_inputs(f.num_inputs());
  const auto pw = rec.add_params(f.num_params() + f.num_outputs());
  detail::GenericSweeps<Var> sweeps(f);
  sweeps.forward_values(x, std::span<const Var>(pw.data(), f.num_params()));
  sweeps.reverse(std::span<const Var>(pw.data() + f.num_params(), f.num_outputs()));
  std::vector<Var> out(f.num_inputs());
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = sweeps.adjoint(j);
  return rec.finish(out);
}

}  // namespace stride::ad
