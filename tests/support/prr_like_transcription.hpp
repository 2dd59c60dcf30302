#pragma once
// The PRR-like stage replayed over a transcription-shaped layout (see prr_like_stage.hpp):
// per stage 10 variables (q, qd, u, fC), a final node of 6; the stage function reads stage k
// and the states of stage k+1; a coupling term reads the controls and forces of neighbouring
// stages. Output 0 is the objective, outputs 1 + 8k + i the constraints of stage k.
// Two forms of the same function: stride stage blocks for ad::BatchFunction, and a plain
// template over all stages (the reference, and the form a monolithic AD tool tapes).

#include <memory>
#include <vector>

#include "prr_like_stage.hpp"
#include "stride/ad/batch.hpp"
#include "stride/ad/recorder.hpp"

namespace stride::testing {

struct PrrLikeLayout {
  std::size_t stages;
  std::size_t num_vars() const { return 10 * stages + 6; }
  std::size_t num_outputs() const { return 1 + 8 * stages; }
};

/// Variation of controls and forces between neighbouring stages; params (h).
template <class T>
T prr_like_coupling(const std::vector<T>& z, const T& h) {
  T s = T(0.0);
  for (int i = 0; i < 4; ++i) {
    const T d = (z[4 + i] - z[i]) / h;
    s += d * d;
  }
  return h * 1e-3 * s;
}

inline std::vector<ad::StageBlock> prr_like_blocks(const PrrLikeLayout& lay,
                                                   bool with_objective = true) {
  using ad::Var;
  auto stage = std::make_shared<ad::Tape>(ad::record(
      16, 6,
      [](const std::vector<Var>& z, const std::vector<Var>& p) { return prr_like_stage(z, p); }));
  auto coupling = std::make_shared<ad::Tape>(
      ad::record(8, 1, [](const std::vector<Var>& z, const std::vector<Var>& p) {
        return std::vector<Var>{prr_like_coupling(z, p[0])};
      }));
  ad::StageBlock a{stage, lay.stages, {}, {}, {0, 1, 2, 3, 4, 5}};
  for (std::size_t k = 0; k < lay.stages; ++k) {
    for (std::uint32_t i = 0; i < 10; ++i)
      a.input_map.push_back(static_cast<std::uint32_t>(10 * k + i));
    for (std::uint32_t i = 0; i < 6; ++i) {
      a.input_map.push_back(static_cast<std::uint32_t>(10 * (k + 1) + i));
    }
    for (int i = 0; i < 8; ++i) a.output_map.push_back(static_cast<std::int64_t>(1 + 8 * k + i));
    a.output_map.push_back(with_objective ? 0 : -1);
  }
  std::vector<ad::StageBlock> blocks{a};
  if (with_objective) {
    ad::StageBlock b{coupling, lay.stages - 1, {}, {}, {0}};
    for (std::size_t k = 0; k + 1 < lay.stages; ++k) {
      for (std::uint32_t i = 0; i < 4; ++i) {
        b.input_map.push_back(static_cast<std::uint32_t>(10 * k + 6 + i));
      }
      for (std::uint32_t i = 0; i < 4; ++i) {
        b.input_map.push_back(static_cast<std::uint32_t>(10 * (k + 1) + 6 + i));
      }
      b.output_map.push_back(0);
    }
    blocks.push_back(b);
  }
  return blocks;
}

/// All outputs at once: y[0] objective (if with_objective), then the 8 constraints per stage.
template <class T>
std::vector<T> prr_like_transcription(const PrrLikeLayout& lay, const std::vector<T>& x,
                                      const std::vector<T>& p, bool with_objective = true) {
  std::vector<T> y;
  y.reserve(lay.num_outputs());
  T objective = T(0.0);
  std::vector<T> z(16), c(8);
  std::vector<T> stage_out;
  std::vector<T> constraints;
  constraints.reserve(8 * lay.stages);
  for (std::size_t k = 0; k < lay.stages; ++k) {
    for (std::size_t i = 0; i < 10; ++i) z[i] = x[10 * k + i];
    for (std::size_t i = 0; i < 6; ++i) z[10 + i] = x[10 * (k + 1) + i];
    stage_out = prr_like_stage(z, p);
    for (int i = 0; i < 8; ++i) constraints.push_back(stage_out[i]);
    objective += stage_out[8];
  }
  for (std::size_t k = 0; k + 1 < lay.stages; ++k) {
    for (std::size_t i = 0; i < 4; ++i) {
      c[i] = x[10 * k + 6 + i];
      c[4 + i] = x[10 * (k + 1) + 6 + i];
    }
    objective += prr_like_coupling(c, p[0]);
  }
  if (with_objective) y.push_back(objective);
  for (auto& v : constraints) y.push_back(v);
  return y;
}

}  // namespace stride::testing
