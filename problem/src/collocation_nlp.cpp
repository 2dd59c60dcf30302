#include "stride/problem/collocation_nlp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "stride/ad/recorder.hpp"
#include "stride/problem/least_squares.hpp"
#include "stride/problem/names.hpp"

namespace stride::problem {
namespace {

using ad::Var;

bool same(std::span<const double> a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), b.size() * sizeof(double)) == 0;
}

void check_size(const char* what, std::size_t got, std::size_t want) {
  if (got != want) {
    throw std::invalid_argument(std::string("stride::problem::CollocationNlp: ") + what + " has " +
                                std::to_string(got) + " entries, expected " + std::to_string(want));
  }
}

/// The parameters of every tape: the stages' (parameter_vector), then the final-state cost's
/// where there is one (final_cost_parameters).
std::vector<double> all_parameters(const ProblemConfig& c) {
  std::vector<double> p = parameter_vector(c);
  if (c.has_final_cost()) {
    const std::vector<double> f = final_cost_parameters(c);
    p.insert(p.end(), f.begin(), f.end());
  }
  return p;
}

}  // namespace

ad::StageBlock final_cost_block(const Layout& layout, std::size_t first_parameter, bool residuals) {
  const std::size_t n = layout.dof();
  auto tape = std::make_shared<ad::Tape>(
      ad::record(2 * n, 4 * n, [&](const std::vector<Var>& z, const std::vector<Var>& p) {
        if (residuals) return final_cost_residuals<Var>(n, z, p);
        return std::vector<Var>{final_cost_function<Var>(n, z, p)};
      }));
  ad::StageBlock block{tape, 1, {}, {}, {}};
  for (std::size_t i = 0; i < 2 * n; ++i) {
    block.input_map.push_back(static_cast<std::uint32_t>(layout.q(layout.intervals(), 0) + i));
  }
  for (std::size_t i = 0; i < 4 * n; ++i) {
    block.param_map.push_back(static_cast<std::uint32_t>(first_parameter + i));
  }
  return block;
}

ad::StageBlock periodic_block(const Layout& layout) {
  const std::size_t n = layout.dof();
  // Inputs: the first node's (q, qd), then the last's; outputs: last minus first, entry by
  // entry (linear: nothing in the Hessian).
  auto tape = std::make_shared<ad::Tape>(
      ad::record(4 * n, 0, [&](const std::vector<Var>& z, const std::vector<Var>&) {
        std::vector<Var> rows;
        for (std::size_t i = 0; i < 2 * n; ++i) rows.push_back(z[2 * n + i] - z[i]);
        return rows;
      }));
  ad::StageBlock block{tape, 1, {}, {}, {}};
  for (const std::size_t k : {std::size_t{0}, layout.intervals()}) {
    for (std::size_t i = 0; i < 2 * n; ++i) {
      block.input_map.push_back(static_cast<std::uint32_t>(layout.q(k, i)));
    }
  }
  for (std::size_t r = 0; r < 2 * n; ++r) {
    block.output_map.push_back(static_cast<std::int64_t>(1 + layout.periodic_q_row(r)));
  }
  return block;
}

CollocationNlp::CollocationNlp(ProblemConfig config, ad::BatchOptions batch_options)
    : config_(std::move(config)), layout_((config_.validate(), Layout(config_))) {
  const auto t0 = std::chrono::steady_clock::now();
  params_ = all_parameters(config_);
  const PlanarChain& chain = config_.model;
  const std::size_t n = layout_.dof(), m = layout_.actuated(), c = layout_.contacts();
  const std::size_t N = layout_.intervals();
  const std::size_t cps = layout_.constraints_per_stage();
  const std::size_t np = parameter_vector(config_).size();  // the stages'

  auto stage = std::make_shared<ad::Tape>(ad::record(
      layout_.stage_window(), np, [&](const std::vector<Var>& z, const std::vector<Var>& p) {
        return stage_function<Var>(chain, z, p);
      }));
  std::vector<std::uint32_t> all_params(np);
  std::iota(all_params.begin(), all_params.end(), 0u);
  ad::StageBlock stages{stage, N, {}, {}, all_params};
  stages.input_map.reserve(N * layout_.stage_window());
  for (std::size_t k = 0; k < N; ++k) {
    for (std::size_t i = 0; i < layout_.stage_window(); ++i) {
      stages.input_map.push_back(static_cast<std::uint32_t>(layout_.stage_input(k, i)));
    }
    for (std::size_t r = 0; r < cps; ++r) {
      stages.output_map.push_back(static_cast<std::int64_t>(1 + k * cps + r));
    }
    stages.output_map.push_back(0);  // the stage's objective terms
  }
  std::vector<ad::StageBlock> blocks{stages};
  const CouplingWindow window(m, c);
  if (window.side_size() > 0) {
    auto coupling = std::make_shared<ad::Tape>(
        ad::record(window.size(), np, [&](const std::vector<Var>& z, const std::vector<Var>& p) {
          return std::vector<Var>{coupling_function<Var>(m, c, z, p)};
        }));
    ad::StageBlock pairs{coupling, N - 1, {}, {}, all_params};
    for (std::size_t k = 0; k + 1 < N; ++k) {
      const std::vector<std::uint32_t> inputs = coupling_inputs(layout_, k);
      pairs.input_map.insert(pairs.input_map.end(), inputs.begin(), inputs.end());
      pairs.output_map.push_back(0);
    }
    blocks.push_back(std::move(pairs));
  }
  if (config_.has_final_cost()) {
    blocks.push_back(final_cost_block(layout_, np, false));
    blocks.back().output_map.push_back(0);
  }
  if (layout_.periodic()) blocks.push_back(periodic_block(layout_));
  batch_ =
      std::make_unique<ad::BatchFunction>(layout_.num_variables(), 1 + layout_.num_constraints(),
                                          params_.size(), std::move(blocks), batch_options);

  // The constraint Jacobian is the batch Jacobian without row 0 (the objective gradient).
  const SparsityPattern& all = batch_->jacobian_pattern();
  gradient_entries_ = all.row_begin[1];
  jac_pattern_.rows = layout_.num_constraints();
  jac_pattern_.cols = layout_.num_variables();
  jac_pattern_.row_begin.assign(all.row_begin.begin() + 1, all.row_begin.end());
  for (auto& r : jac_pattern_.row_begin) r -= static_cast<std::uint32_t>(gradient_entries_);
  jac_pattern_.col.assign(all.col.begin() + static_cast<std::ptrdiff_t>(gradient_entries_),
                          all.col.end());
  setup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  apply_configuration();

  y_.resize(1 + layout_.num_constraints());
  jac_all_.resize(all.nnz());
  weights_.resize(1 + layout_.num_constraints());

  // Names.
  const auto act = chain.actuated_joints();
  var_names_.resize(layout_.num_variables());
  con_names_.resize(layout_.num_constraints());
  const auto suffix = [&](std::size_t a) { return contact_suffix(chain, a); };
  for (std::size_t k = 0; k <= N; ++k) {
    const std::string at = "[" + std::to_string(k) + "]";
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& q = chain.joints[i].coordinate;
      var_names_[layout_.q(k, i)] = q + at;
      var_names_[layout_.qd(k, i)] = rate_name(q) + at;
      if (k == N && layout_.periodic()) {
        con_names_[layout_.periodic_q_row(i)] = "periodic_" + q;
        con_names_[layout_.periodic_qd_row(i)] = "periodic_" + rate_name(q);
      }
      if (k < N) {
        con_names_[layout_.kinematic_row(k, i)] = "kin_" + q + at;
        con_names_[layout_.dynamic_row(k, i)] = "dyn_" + q + at;
      }
    }
    if (k == N) break;
    for (std::size_t j = 0; j < m; ++j) {
      var_names_[layout_.u(k, j)] = control_name(chain.joints[act[j]].coordinate) + at;
    }
    for (std::size_t a = 0; a < c; ++a) {
      var_names_[layout_.ft(k, a)] = "ft" + suffix(a) + at;
      var_names_[layout_.fn(k, a)] = "fn" + suffix(a) + at;
      con_names_[layout_.normal_contact_row(k, a)] = "contact_fn" + suffix(a) + at;
      con_names_[layout_.tangential_contact_row(k, a)] = "contact_ft" + suffix(a) + at;
    }
  }
}

bool CollocationNlp::same_recording(const ProblemConfig& a, const ProblemConfig& b) {
  return a.model == b.model && a.N == b.N && a.has_final_cost() == b.has_final_cost() &&
         a.periodic == b.periodic;
}

void CollocationNlp::reconfigure(ProblemConfig config) {
  if (!same_recording(config, config_)) {
    throw std::invalid_argument(
        "stride::problem::CollocationNlp::reconfigure: another model or number of intervals (N " +
        std::to_string(config.N) + ", recorded for " + std::to_string(config_.N) +
        "): record a new CollocationNlp");
  }
  config.validate();
  config_ = std::move(config);
  params_ = all_parameters(config_);
  apply_configuration();
  values_valid_ = jac_valid_ = false;
  least_squares_.reset();  // it holds a copy of the parameters
}

CollocationNlp& RecordingPool::get(const ProblemConfig& config) {
  for (const auto& nlp : nlps_) {
    if (!CollocationNlp::same_recording(nlp->config(), config)) continue;
    nlp->reconfigure(config);
    return *nlp;
  }
  nlps_.push_back(std::make_unique<CollocationNlp>(config));
  return *nlps_.back();
}

void CollocationNlp::apply_configuration() {
  const std::size_t n = layout_.dof(), m = layout_.actuated(), c = layout_.contacts();
  const std::size_t N = layout_.intervals();
  // Bounds: joint, speed, torque limits; fixed initial and final states (or a box around the
  // final one; a periodic problem: only the travelling coordinate's first value, its boundary
  // rows tie the rest) and fixed first controls; fn >= fn_min.
  const double inf = ProblemConfig::kInf;
  x_lower_.assign(layout_.num_variables(), -inf);
  x_upper_.assign(layout_.num_variables(), inf);
  const std::vector<double> qf = config_.final_configuration();
  const std::vector<double> exact(n, 0.0);
  const std::vector<double>& q_tol = config_.q_final_tolerance.value_or(exact);
  const std::vector<double>& qd_tol = config_.qd_final_tolerance.value_or(exact);
  for (std::size_t k = 0; k <= N; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      double ql = config_.q_lower[i], qu = config_.q_upper[i];
      double vl = -config_.qd_max[i], vu = config_.qd_max[i];
      const bool periodic = layout_.periodic();
      if (k == 0 && (!periodic || i == config_.travel_joint)) ql = qu = config_.q_initial[i];
      if (k == 0 && !periodic) vl = vu = config_.qd_initial[i];
      if (k == N && !periodic) {
        ql = std::max(ql, qf[i] - q_tol[i]), qu = std::min(qu, qf[i] + q_tol[i]);
        vl = std::max(vl, config_.qd_final[i] - qd_tol[i]);
        vu = std::min(vu, config_.qd_final[i] + qd_tol[i]);
      }
      x_lower_[layout_.q(k, i)] = ql;
      x_upper_[layout_.q(k, i)] = qu;
      x_lower_[layout_.qd(k, i)] = vl;
      x_upper_[layout_.qd(k, i)] = vu;
    }
    if (k == N) break;
    const bool fixed = (k + 1) * m <= config_.u_fixed.size();
    for (std::size_t j = 0; j < m; ++j) {
      x_lower_[layout_.u(k, j)] = fixed ? config_.u_fixed[k * m + j] : -config_.u_max[j];
      x_upper_[layout_.u(k, j)] = fixed ? config_.u_fixed[k * m + j] : config_.u_max[j];
    }
    for (std::size_t a = 0; a < c; ++a) x_lower_[layout_.fn(k, a)] = config_.fn_min;
  }
  g_bound_.assign(layout_.num_constraints(), 0.0);
  if (layout_.periodic()) g_bound_[layout_.periodic_q_row(config_.travel_joint)] = config_.distance;
  x0_ = naive_guess(config_);
}

void CollocationNlp::set_initial_point(std::span<const double> x0) {
  check_size("initial point", x0.size(), layout_.num_variables());
  x0_.assign(x0.begin(), x0.end());
}

EvalStatus CollocationNlp::ensure_values(std::span<const double> x) {
  check_size("x", x.size(), layout_.num_variables());
  if (values_valid_ && same(x, values_x_)) return values_status_;
  values_status_ = batch_->values(x, params_, y_);
  if (!values_status_.ok) values_status_.context = describe(values_status_);
  values_x_.assign(x.begin(), x.end());
  values_valid_ = true;
  return values_status_;
}

EvalStatus CollocationNlp::ensure_jacobian(std::span<const double> x) {
  check_size("x", x.size(), layout_.num_variables());
  if (jac_valid_ && same(x, jac_x_)) return jac_status_;
  jac_status_ = batch_->jacobian(x, params_, jac_all_);
  if (!jac_status_.ok)
    jac_status_.context = "first-derivative tape of stage " + std::to_string(jac_status_.stage);
  jac_x_.assign(x.begin(), x.end());
  jac_valid_ = true;
  return jac_status_;
}

EvalStatus CollocationNlp::objective(std::span<const double> x, double& f) {
  const EvalStatus s = ensure_values(x);
  f = y_[0];
  return s;
}

EvalStatus CollocationNlp::constraints(std::span<const double> x, std::span<double> g) {
  check_size("g", g.size(), layout_.num_constraints());
  const EvalStatus s = ensure_values(x);
  std::copy(y_.begin() + 1, y_.end(), g.begin());
  return s;
}

EvalStatus CollocationNlp::gradient(std::span<const double> x, std::span<double> grad) {
  check_size("gradient", grad.size(), layout_.num_variables());
  const EvalStatus s = ensure_jacobian(x);
  std::fill(grad.begin(), grad.end(), 0.0);
  const auto& cols = batch_->jacobian_pattern().col;
  for (std::size_t e = 0; e < gradient_entries_; ++e) grad[cols[e]] = jac_all_[e];
  return s;
}

EvalStatus CollocationNlp::jacobian(std::span<const double> x, std::span<double> values) {
  check_size("Jacobian values", values.size(), jac_pattern_.nnz());
  const EvalStatus s = ensure_jacobian(x);
  std::copy(jac_all_.begin() + static_cast<std::ptrdiff_t>(gradient_entries_), jac_all_.end(),
            values.begin());
  return s;
}

const SparsityPattern& CollocationNlp::hessian_pattern() const { return batch_->hessian_pattern(); }

EvalStatus CollocationNlp::hessian(std::span<const double> x, double sigma,
                                   std::span<const double> lambda, std::span<double> values) {
  check_size("x", x.size(), layout_.num_variables());
  check_size("lambda", lambda.size(), layout_.num_constraints());
  weights_[0] = sigma;
  std::copy(lambda.begin(), lambda.end(), weights_.begin() + 1);
  EvalStatus s = batch_->hessian(x, params_, weights_, values);
  if (!s.ok) s.context = "second-derivative tape of stage " + std::to_string(s.stage);
  return s;
}

std::string CollocationNlp::variable_name(std::size_t i) const {
  return i < var_names_.size() ? var_names_[i] : "x[" + std::to_string(i) + "]";
}

std::string CollocationNlp::constraint_name(std::size_t j) const {
  return j < con_names_.size() ? con_names_[j] : "g[" + std::to_string(j) + "]";
}

std::string CollocationNlp::describe(const EvalStatus& status) const {
  if (status.ok) return "ok";
  if (status.stage < 0 || status.output < 0) return status.message();
  // Value tapes: output k of stage s is constraint row s * cps + k, or the objective (last).
  const std::size_t cps = layout_.constraints_per_stage();
  const auto s = static_cast<std::size_t>(status.stage),
             k = static_cast<std::size_t>(status.output);
  if (k < cps) return "constraint " + constraint_name(s * cps + k);
  return "objective terms of stage " + std::to_string(s);
}

}  // namespace stride::problem
