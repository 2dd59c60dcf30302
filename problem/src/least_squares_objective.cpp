// CollocationNlp's least-squares objective: the residuals of problem/least_squares.hpp, one stage
// tape and one coupling tape replayed by a BatchFunction like the NLP's own.

#include <numeric>

#include "stride/ad/recorder.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/least_squares.hpp"

namespace stride::problem {
namespace {

using ad::Var;

class CollocationLeastSquares final : public LeastSquaresObjective {
 public:
  CollocationLeastSquares(const ProblemConfig& config, const Layout& layout,
                          std::span<const double> params)
      : params_(params.begin(), params.end()) {
    const PlanarChain& chain = config.model;
    const std::size_t n = layout.dof(), m = layout.actuated(), c = layout.contacts();
    const std::size_t N = layout.intervals(), np = params_.size();
    const std::size_t per_stage = m + n + c;
    const CouplingWindow window(m, c);
    const std::size_t w = window.side_size();  // coupling_residuals: one per control and force
    std::vector<std::uint32_t> all_params(np);
    std::iota(all_params.begin(), all_params.end(), 0u);

    auto stage = std::make_shared<ad::Tape>(ad::record(
        layout.stage_window(), np, [&](const std::vector<Var>& z, const std::vector<Var>& p) {
          return stage_residuals<Var>(chain, z, p);
        }));
    ad::StageBlock stages{stage, N, {}, {}, all_params};
    for (std::size_t k = 0; k < N; ++k) {
      for (std::size_t i = 0; i < layout.stage_window(); ++i) {
        stages.input_map.push_back(static_cast<std::uint32_t>(layout.stage_input(k, i)));
      }
      for (std::size_t r = 0; r < per_stage; ++r) {
        stages.output_map.push_back(static_cast<std::int64_t>(k * per_stage + r));
      }
    }
    std::vector<ad::StageBlock> blocks{stages};
    num_residuals_ = N * per_stage;
    if (w > 0 && N > 1) {
      auto coupling = std::make_shared<ad::Tape>(
          ad::record(window.size(), np, [&](const std::vector<Var>& z, const std::vector<Var>& p) {
            return coupling_residuals<Var>(m, c, z, p);
          }));
      ad::StageBlock pairs{coupling, N - 1, {}, {}, all_params};
      for (std::size_t k = 0; k + 1 < N; ++k) {
        const std::vector<std::uint32_t> inputs = coupling_inputs(layout, k);
        pairs.input_map.insert(pairs.input_map.end(), inputs.begin(), inputs.end());
        for (std::size_t j = 0; j < w; ++j) {
          pairs.output_map.push_back(static_cast<std::int64_t>(num_residuals_ + k * w + j));
        }
      }
      blocks.push_back(std::move(pairs));
      num_residuals_ += (N - 1) * w;
    }
    if (config.has_final_cost()) {
      blocks.push_back(final_cost_block(layout, np - 4 * n, true));
      for (std::size_t i = 0; i < 2 * n; ++i) {
        blocks.back().output_map.push_back(static_cast<std::int64_t>(num_residuals_ + i));
      }
      num_residuals_ += 2 * n;
    }
    batch_ = std::make_unique<ad::BatchFunction>(layout.num_variables(), num_residuals_, np,
                                                 std::move(blocks));
  }

  std::size_t num_residuals() const override { return num_residuals_; }
  const SparsityPattern& residual_jacobian_pattern() const override {
    return batch_->jacobian_pattern();
  }
  EvalStatus residuals(std::span<const double> x, std::span<double> r) override {
    return batch_->values(x, params_, r);
  }
  EvalStatus residual_jacobian(std::span<const double> x, std::span<double> values) override {
    return batch_->jacobian(x, params_, values);
  }

 private:
  std::vector<double> params_;
  std::size_t num_residuals_ = 0;
  std::unique_ptr<ad::BatchFunction> batch_;
};

}  // namespace

LeastSquaresObjective* CollocationNlp::least_squares() {
  if (!least_squares_) {
    least_squares_ = std::make_unique<CollocationLeastSquares>(config_, layout_, params_);
  }
  return least_squares_.get();
}

}  // namespace stride::problem
