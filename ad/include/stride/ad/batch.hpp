#pragma once
// `BatchFunction`: one or more stage tapes, each replayed over many stages ("map"), summed into
// one global function F: R^num_vars -> R^num_outputs, with its sparse Jacobian and the exact
// sparse Hessian of w^T F, lower triangle.
//
// This is how a transcription gets its speed: a stage function of a few hundred operations is
// recorded once, its derivative tapes are generated once, and every call replays them over the N
// stages, L stages per interpreter pass (SIMD lanes), optionally on several threads.
//
// Layout of a block (tape with n inputs, n_p parameters, m outputs, over S stages):
//   input_map[s * n + i]   global variable read by input i of stage s (distinct within a stage)
//   output_map[s * m + k]  global output that output k of stage s is added to, or -1 to drop it
//   param_map[j]           global parameter read by tape parameter j (shared by all stages)
// F_r(x) = sum over (block, s, k) with output_map = r of y_k(stage s). Several contributions to
// one output (an objective summed over stages) or one derivative entry (a variable shared by
// neighbouring stages) are summed in a fixed order: results are bit-identical whatever the
// thread count.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "stride/ad/derivatives.hpp"
#include "stride/ad/sparsity.hpp"
#include "stride/ad/tape.hpp"

namespace stride::ad {

struct StageBlock {
  std::shared_ptr<const Tape> tape;
  std::size_t num_stages = 0;
  std::vector<std::uint32_t> input_map;
  std::vector<std::int64_t> output_map;
  std::vector<std::uint32_t> param_map;
};

struct BatchOptions {
  int threads = 1;       // threads across stages; 1 runs on the calling thread
  bool jacobian = true;  // generate the Jacobian tapes
  bool hessian = true;   // generate the Hessian tapes
};

/// Sizes of one block's tapes, for reports and benchmarks.
struct BlockStats {
  std::size_t stages = 0;
  std::size_t value_ops = 0, jacobian_ops = 0, hessian_ops = 0;
  std::size_t jacobian_nnz = 0, hessian_nnz = 0;
  std::uint32_t jacobian_colors = 0, hessian_colors = 0;
  std::size_t bytes = 0;
};

class BatchFunction {
 public:
  static constexpr int kLanes = 4;

  BatchFunction(std::size_t num_vars, std::size_t num_outputs, std::size_t num_params,
                std::vector<StageBlock> blocks, BatchOptions options = {});
  ~BatchFunction();
  BatchFunction(BatchFunction&&) noexcept;

  std::size_t num_vars() const { return num_vars_; }
  std::size_t num_outputs() const { return num_outputs_; }
  std::size_t num_params() const { return num_params_; }

  EvalStatus values(std::span<const double> x, std::span<const double> p, std::span<double> y);

  const SparsityPattern& jacobian_pattern() const { return jac_pattern_; }
  EvalStatus jacobian(std::span<const double> x, std::span<const double> p,
                      std::span<double> values);

  /// Lower triangle of the Hessian of sum_r w_r F_r.
  const SparsityPattern& hessian_pattern() const { return hess_pattern_; }
  EvalStatus hessian(std::span<const double> x, std::span<const double> p,
                     std::span<const double> w, std::span<double> values);

  std::vector<BlockStats> stats() const;

 private:
  struct Block;
  struct Assembly {  // global[g] = sum of buffer[source[k]], k in [begin[g], begin[g+1])
    std::vector<std::uint32_t> begin, source;
    bool one_to_one = false;
  };
  enum class Kind { kValues, kJacobian, kHessian };

  EvalStatus run(Kind kind, std::span<const double> x, std::span<const double> p,
                 std::span<const double> w, std::span<double> out);
  EvalStatus locate_failure(Kind kind, std::span<const double> x, std::span<const double> p,
                            std::span<const double> w) const;

  std::size_t num_vars_, num_outputs_, num_params_;
  BatchOptions options_;
  std::vector<std::unique_ptr<Block>> blocks_;
  SparsityPattern jac_pattern_, hess_pattern_;
  Assembly value_asm_, jac_asm_, hess_asm_;
  std::vector<double> value_buf_, jac_buf_, hess_buf_;
  struct Threads;
  std::unique_ptr<Threads> threads_;
};

}  // namespace stride::ad
