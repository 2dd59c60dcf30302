#pragma once
// Derivative drivers on a recorded tape.
//
// `Sweeps` interprets the tape directly (one reverse sweep for a gradient, one forward sweep
// for a Jacobian-vector product, forward over reverse for a Hessian-vector product).
//
// `SparseJacobian` and `SparseHessian` compute their pattern once, compress it by colouring,
// and then *record the compressed sweeps themselves* into a derivative tape (see
// ad/src/generic_sweeps.hpp): a flat tape whose outputs are exactly the non-zero entries, in
// pattern order, simplified by the recorder. Each call replays that tape: no per-direction
// overhead, no recovery step, no allocation. `InterpretedHessian` is the classic alternative —
// the same star-coloured forward-over-reverse sweeps run on doubles at every call, as ADOL-C
// and CppAD do — kept for comparison in bench/ and as an independent check in tests/.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "stride/ad/coloring.hpp"
#include "stride/ad/sparsity.hpp"
#include "stride/ad/tape.hpp"

namespace stride::ad {

namespace detail {
template <class T>
class GenericSweeps;
}

/// Interpreted first- and second-order sweeps over one tape (which must outlive this object).
/// Buffers are sized once; calls allocate nothing.
class Sweeps {
 public:
  explicit Sweeps(const Tape& tape);
  ~Sweeps();
  Sweeps(Sweeps&&) noexcept;

  /// grad = d y[output] / dx, by one reverse sweep.
  EvalStatus gradient(std::span<const double> x, std::span<const double> p, std::size_t output,
                      std::span<double> grad);
  /// ydot = J xdot.
  EvalStatus jvp(std::span<const double> x, std::span<const double> p, std::span<const double> xdot,
                 std::span<double> ydot);
  /// xbar = ybar^T J.
  EvalStatus vjp(std::span<const double> x, std::span<const double> p, std::span<const double> ybar,
                 std::span<double> xbar);
  /// out = (sum_i w_i d2y_i/dx2) xdot.
  EvalStatus hvp(std::span<const double> x, std::span<const double> p, std::span<const double> w,
                 std::span<const double> xdot, std::span<double> out);

 private:
  const Tape* tape_;
  std::unique_ptr<detail::GenericSweeps<double>> sweeps_;
  std::vector<double> seed_;
};

/// A derivative tape with its parameter buffer; evaluation allocates nothing after the first.
struct DerivativeWorkspace {
  Workspace tape;
  std::vector<double> params;
};

enum class JacobianMode { kAuto, kForward, kReverse };

class SparseJacobian {
 public:
  /// kAuto compresses columns (forward) or rows (reverse), whichever needs fewer colours.
  explicit SparseJacobian(const Tape& f, JacobianMode mode = JacobianMode::kAuto);

  const SparsityPattern& pattern() const { return pattern_; }
  std::uint32_t num_colors() const { return coloring_.num_colors; }
  bool reverse_mode() const { return reverse_; }
  const Coloring& coloring() const { return coloring_; }
  /// Inputs x, parameters p; outputs the pattern's entries in CSR order.
  const Tape& derivative_tape() const { return tape_; }

  DerivativeWorkspace make_workspace() const;
  EvalStatus evaluate(std::span<const double> x, std::span<const double> p,
                      std::span<double> values, DerivativeWorkspace& ws) const;

 private:
  SparsityPattern pattern_;
  Coloring coloring_;
  bool reverse_ = false;
  Tape tape_;
};

/// Exact sparse Hessian of the weighted sum of outputs sum_i w_i y_i (the Lagrangian when
/// y = (f, g) and w = (sigma, lambda)), lower triangle.
class SparseHessian {
 public:
  explicit SparseHessian(const Tape& f);

  const SparsityPattern& pattern() const { return pattern_; }
  std::uint32_t num_colors() const { return coloring_.num_colors; }
  const Coloring& coloring() const { return coloring_; }
  /// Inputs x, parameters (p, w); outputs the lower-triangle entries in CSR order.
  const Tape& derivative_tape() const { return tape_; }

  DerivativeWorkspace make_workspace() const;
  EvalStatus evaluate(std::span<const double> x, std::span<const double> p,
                      std::span<const double> w, std::span<double> values,
                      DerivativeWorkspace& ws) const;

 private:
  SparsityPattern pattern_;
  Coloring coloring_;
  Tape tape_;
};

/// Star-coloured forward-over-reverse on doubles at every call (the ADOL-C way).
class InterpretedHessian {
 public:
  explicit InterpretedHessian(const Tape& f);
  ~InterpretedHessian();
  const SparsityPattern& pattern() const { return pattern_; }
  std::uint32_t num_colors() const { return coloring_.num_colors; }
  EvalStatus evaluate(std::span<const double> x, std::span<const double> p,
                      std::span<const double> w, std::span<double> values);

 private:
  const Tape* tape_;
  SparsityPattern pattern_;
  Coloring coloring_;
  HessianRecovery recovery_;
  std::vector<std::vector<std::uint32_t>> entries_of_color_;
  std::unique_ptr<detail::GenericSweeps<double>> sweeps_;
  std::vector<double> seed_;
};

/// Derivative-tape generators (used by the drivers above and by batch evaluation).
/// Jacobian by column colours (forward) or row colours (reverse): (x; p) -> entries.
Tape make_jacobian_tape(const Tape& f, const SparsityPattern& pattern, const Coloring& coloring,
                        bool reverse);
/// Lower-triangle Hessian of w^T y: (x; p, w) -> entries.
Tape make_hessian_tape(const Tape& f, const SparsityPattern& lower, const Coloring& star);
/// Gradient of w^T y by one recorded reverse sweep: (x; p, w) -> n outputs.
Tape make_vjp_tape(const Tape& f);

}  // namespace stride::ad
