#include "stride/ad/derivatives.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "generic_sweeps.hpp"

namespace stride::ad {
namespace {

void check_size(const char* fn, const char* what, std::size_t got, std::size_t want) {
  if (got != want) {
    throw std::invalid_argument(std::string("stride::ad::") + fn + ": " + what + " has size " +
                                std::to_string(got) + ", expected " + std::to_string(want));
  }
}

EvalStatus check_finite(std::span<const double> v) {
  EvalStatus s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      s.ok = false;
      s.output = static_cast<std::int64_t>(i);
      break;
    }
  }
  return s;
}

}  // namespace

Sweeps::Sweeps(const Tape& tape)
    : tape_(&tape),
      sweeps_(std::make_unique<detail::GenericSweeps<double>>(tape)),
      seed_(std::max(tape.num_inputs(), tape.num_outputs()), 0.0) {}
Sweeps::~Sweeps() = default;
Sweeps::Sweeps(Sweeps&&) noexcept = default;

EvalStatus Sweeps::gradient(std::span<const double> x, std::span<const double> p,
                            std::size_t output, std::span<double> grad) {
  check_size("Sweeps::gradient", "x", x.size(), tape_->num_inputs());
  check_size("Sweeps::gradient", "grad", grad.size(), tape_->num_inputs());
  if (output >= tape_->num_outputs()) throw std::out_of_range("Sweeps::gradient: output index");
  sweeps_->forward_values(x, p);
  std::span<double> w(seed_.data(), tape_->num_outputs());
  std::fill(w.begin(), w.end(), 0.0);
  w[output] = 1.0;
  sweeps_->reverse(w);
  for (std::size_t j = 0; j < grad.size(); ++j) grad[j] = sweeps_->adjoint(j);
  return check_finite(grad);
}

EvalStatus Sweeps::jvp(std::span<const double> x, std::span<const double> p,
                       std::span<const double> xdot, std::span<double> ydot) {
  check_size("Sweeps::jvp", "xdot", xdot.size(), tape_->num_inputs());
  check_size("Sweeps::jvp", "ydot", ydot.size(), tape_->num_outputs());
  sweeps_->forward_values(x, p);
  sweeps_->tangent(xdot);
  const auto outs = tape_->outputs();
  for (std::size_t i = 0; i < ydot.size(); ++i) ydot[i] = sweeps_->tangent_at(outs[i]);
  return check_finite(ydot);
}

EvalStatus Sweeps::vjp(std::span<const double> x, std::span<const double> p,
                       std::span<const double> ybar, std::span<double> xbar) {
  check_size("Sweeps::vjp", "ybar", ybar.size(), tape_->num_outputs());
  check_size("Sweeps::vjp", "xbar", xbar.size(), tape_->num_inputs());
  sweeps_->forward_values(x, p);
  sweeps_->reverse(ybar);
  for (std::size_t j = 0; j < xbar.size(); ++j) xbar[j] = sweeps_->adjoint(j);
  return check_finite(xbar);
}

EvalStatus Sweeps::hvp(std::span<const double> x, std::span<const double> p,
                       std::span<const double> w, std::span<const double> xdot,
                       std::span<double> out) {
  check_size("Sweeps::hvp", "w", w.size(), tape_->num_outputs());
  check_size("Sweeps::hvp", "xdot", xdot.size(), tape_->num_inputs());
  check_size("Sweeps::hvp", "out", out.size(), tape_->num_inputs());
  sweeps_->forward_values(x, p);
  sweeps_->reverse(w);
  sweeps_->tangent(xdot);
  sweeps_->second_order_reverse();
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = sweeps_->adjoint2(j);
  return check_finite(out);
}

// ---------------------------------------------------------------------------------------------

SparseJacobian::SparseJacobian(const Tape& f, JacobianMode mode) : pattern_(jacobian_sparsity(f)) {
  // Colouring costs grow with the square of row (or column) lengths; skip a hopeless one
  // (a dense gradient row has n column colours but a single row colour).
  constexpr double kMaxColoringCost = 2e8;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> te;
  for (const auto& [i, j] : pattern_.entries()) te.emplace_back(j, i);
  const SparsityPattern transposed =
      SparsityPattern::from_entries(pattern_.cols, pattern_.rows, std::move(te));
  const bool forward_ok = column_coloring_cost(pattern_) <= kMaxColoringCost;
  const bool reverse_ok = column_coloring_cost(transposed) <= kMaxColoringCost;
  bool want_fwd = mode == JacobianMode::kForward || (mode == JacobianMode::kAuto && forward_ok);
  const bool want_rev =
      mode == JacobianMode::kReverse || (mode == JacobianMode::kAuto && reverse_ok);
  if (!want_fwd && !want_rev) want_fwd = true;  // both expensive: forward it is
  Coloring fwd, rev;
  if (want_fwd) fwd = color_jacobian_columns(pattern_);
  if (want_rev) rev = color_jacobian_columns(transposed);
  reverse_ = !want_fwd || (want_rev && rev.num_colors < fwd.num_colors);
  coloring_ = reverse_ ? std::move(rev) : std::move(fwd);
  tape_ = make_jacobian_tape(f, pattern_, coloring_, reverse_);
}

DerivativeWorkspace SparseJacobian::make_workspace() const { return {tape_.make_workspace(), {}}; }

EvalStatus SparseJacobian::evaluate(std::span<const double> x, std::span<const double> p,
                                    std::span<double> values, DerivativeWorkspace& ws) const {
  check_size("SparseJacobian::evaluate", "values", values.size(), pattern_.nnz());
  return tape_.evaluate(x, p, values, ws.tape);
}

SparseHessian::SparseHessian(const Tape& f)
    : pattern_(hessian_sparsity(f)),
      coloring_(star_color(pattern_)),
      tape_(make_hessian_tape(f, pattern_, coloring_)) {}

DerivativeWorkspace SparseHessian::make_workspace() const {
  return {tape_.make_workspace(), std::vector<double>(tape_.num_params(), 0.0)};
}

EvalStatus SparseHessian::evaluate(std::span<const double> x, std::span<const double> p,
                                   std::span<const double> w, std::span<double> values,
                                   DerivativeWorkspace& ws) const {
  const std::size_t np = tape_.num_params() - w.size();
  check_size("SparseHessian::evaluate", "p", p.size(), np);
  check_size("SparseHessian::evaluate", "values", values.size(), pattern_.nnz());
  ws.params.resize(tape_.num_params());
  std::copy(p.begin(), p.end(), ws.params.begin());
  std::copy(w.begin(), w.end(), ws.params.begin() + static_cast<std::ptrdiff_t>(np));
  return tape_.evaluate(x, ws.params, values, ws.tape);
}

InterpretedHessian::InterpretedHessian(const Tape& f)
    : tape_(&f),
      pattern_(hessian_sparsity(f)),
      coloring_(star_color(pattern_)),
      recovery_(star_recovery(pattern_, coloring_)),
      entries_of_color_(coloring_.num_colors),
      sweeps_(std::make_unique<detail::GenericSweeps<double>>(f)),
      seed_(f.num_inputs(), 0.0) {
  for (std::uint32_t e = 0; e < recovery_.color.size(); ++e) {
    entries_of_color_[recovery_.color[e]].push_back(e);
  }
}
InterpretedHessian::~InterpretedHessian() = default;

EvalStatus InterpretedHessian::evaluate(std::span<const double> x, std::span<const double> p,
                                        std::span<const double> w, std::span<double> values) {
  check_size("InterpretedHessian::evaluate", "w", w.size(), tape_->num_outputs());
  check_size("InterpretedHessian::evaluate", "values", values.size(), pattern_.nnz());
  sweeps_->forward_values(x, p);
  sweeps_->reverse(w);
  for (std::uint32_t c = 0; c < coloring_.num_colors; ++c) {
    for (std::size_t j = 0; j < seed_.size(); ++j) seed_[j] = coloring_.color[j] == c ? 1.0 : 0.0;
    sweeps_->tangent(seed_);
    sweeps_->second_order_reverse();
    for (auto e : entries_of_color_[c]) values[e] = sweeps_->adjoint2(recovery_.row[e]);
  }
  return check_finite(values);
}

}  // namespace stride::ad
