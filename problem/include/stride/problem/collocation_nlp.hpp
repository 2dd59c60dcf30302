#pragma once
// The PRR benchmark (or any planar chain) transcribed into an `Nlp`: one stage tape and one
// coupling tape replayed over the stages by ad::BatchFunction, whose outputs are the objective
// (row 0) and the 2(n+c)N constraints. Its Jacobian row 0 is the objective gradient; the rest is
// the constraint Jacobian, so one batch Jacobian serves both (cached on x).

#include <memory>
#include <vector>

#include "stride/ad/batch.hpp"
#include "stride/problem/config.hpp"
#include "stride/problem/nlp.hpp"
#include "stride/problem/transcription.hpp"

namespace stride::problem {

class CollocationNlp final : public Nlp {
 public:
  /// Validates the configuration (ConfigError on a bad value), records the tapes and patterns.
  explicit CollocationNlp(ProblemConfig config, ad::BatchOptions batch = {});

  /// Whether the two configurations record the same tapes: the same model, number of intervals
  /// and presence of the final-state cost (everything else — horizon, slope, contact, weights,
  /// bounds — is a tape parameter or a bound).
  static bool same_recording(const ProblemConfig& a, const ProblemConfig& b);
  /// Becomes the transcription of `config`, keeping the recorded tapes, patterns and colourings:
  /// new parameters, bounds and naive guess; the evaluation caches and the least-squares form
  /// are dropped. std::invalid_argument unless same_recording(config, config()); ConfigError on a
  /// bad value (nothing changed then). Why: a continuation that tightens the contact on one grid
  /// changes only parameters, and recording and colouring again costs ~2.4 ms at N = 200 per
  /// stage.
  void reconfigure(ProblemConfig config);

  const ProblemConfig& config() const { return config_; }
  const Layout& layout() const { return layout_; }
  std::span<const double> parameters() const { return params_; }
  const ad::BatchFunction& batch() const { return *batch_; }
  /// Recording, sparsity, colouring and derivative-tape generation (s).
  double setup_seconds() const { return setup_s_; }

  std::size_t num_variables() const override { return layout_.num_variables(); }
  std::size_t num_constraints() const override { return layout_.num_constraints(); }
  std::span<const double> variable_lower() const override { return x_lower_; }
  std::span<const double> variable_upper() const override { return x_upper_; }
  std::span<const double> constraint_lower() const override { return g_bound_; }
  std::span<const double> constraint_upper() const override { return g_bound_; }
  std::span<const double> initial_point() const override { return x0_; }
  void set_initial_point(std::span<const double> x0);

  EvalStatus objective(std::span<const double> x, double& f) override;
  EvalStatus gradient(std::span<const double> x, std::span<double> grad) override;
  EvalStatus constraints(std::span<const double> x, std::span<double> g) override;
  const SparsityPattern& jacobian_pattern() const override { return jac_pattern_; }
  EvalStatus jacobian(std::span<const double> x, std::span<double> values) override;
  const SparsityPattern& hessian_pattern() const override;
  EvalStatus hessian(std::span<const double> x, double sigma, std::span<const double> lambda,
                     std::span<double> values) override;

  /// Built on first use (its tapes are recorded then): problem/least_squares.hpp.
  LeastSquaresObjective* least_squares() override;

  std::string variable_name(std::size_t i) const override;
  std::string constraint_name(std::size_t j) const override;
  std::string describe(const EvalStatus& status) const override;

 private:
  void apply_configuration();  // bounds and naive guess from config_
  EvalStatus ensure_values(std::span<const double> x);
  EvalStatus ensure_jacobian(std::span<const double> x);

  ProblemConfig config_;
  Layout layout_;
  std::vector<double> params_;
  std::unique_ptr<ad::BatchFunction> batch_;
  double setup_s_ = 0;
  std::vector<double> x_lower_, x_upper_, g_bound_, x0_;
  SparsityPattern jac_pattern_;
  std::size_t gradient_entries_ = 0;  // entries of batch Jacobian row 0
  std::vector<double> y_, jac_all_, weights_;
  std::vector<double> values_x_, jac_x_;
  bool values_valid_ = false, jac_valid_ = false;
  EvalStatus values_status_, jac_status_;
  std::vector<std::string> var_names_, con_names_;
  std::unique_ptr<LeastSquaresObjective> least_squares_;
};

/// The final-state cost's block of a transcription's batch function
/// (ProblemConfig::has_final_cost): one stage whose inputs are the final node (q[N], qd[N]) and
/// whose 4n parameters start at `first_parameter` (final_cost_parameters); its output,
/// final_cost_function or with `residuals` the 2n final_cost_residuals, is for the caller to map.
ad::StageBlock final_cost_block(const Layout& layout, std::size_t first_parameter, bool residuals);

/// A periodic problem's boundary rows (Layout::periodic_q_row, periodic_qd_row) as a block of
/// one stage: the last node's (q, qd) less the first's, mapped to its rows.
ad::StageBlock periodic_block(const Layout& layout);

/// The recordings of a run, one per model and grid: each stage of a strategy, and the app that
/// writes the stages' outputs, reconfigures the recording of its grid
/// (CollocationNlp::same_recording) instead of recording it again. A reference from get() is
/// valid while the pool lives, and holds the configuration of the last get() on that grid. Not
/// for two threads at once.
class RecordingPool {
 public:
  /// The transcription of `config`: its grid's recording reconfigured to it, or a new one.
  CollocationNlp& get(const ProblemConfig& config);
  /// How many grids have been recorded.
  std::size_t size() const { return nlps_.size(); }

 private:
  std::vector<std::unique_ptr<CollocationNlp>> nlps_;
};

}  // namespace stride::problem
