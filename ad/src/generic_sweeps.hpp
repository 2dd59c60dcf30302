#pragma once
// The derivative sweeps of a tape, written once as templates on the scalar T.
//
// With T = double they are the interpreted first- and second-order drivers (forward tangents,
// reverse adjoints, forward-over-reverse second-order adjoints). With T = Var, run inside a
// RecordingScope, the very same sweeps *record* themselves: the result is a derivative tape
// whose outputs are Jacobian or Hessian entries, simplified by the recorder (zeros and ones
// folded, common subexpressions shared, everything no entry needs dropped). One set of
// derivative rules therefore serves both, and the tests that check one check the other.
//
// Zero wins: the products of a tangent or adjoint with a partial that can be singular at a
// finite argument (sqrt at 0, log at 0, pow, ...) use azmul, and the selection ops (min, max,
// if_else) select instead of multiplying by 0/1, so an untaken branch's inf or NaN never leaks
// into a derivative.

#include <cmath>
#include <span>
#include <vector>

#include "op_eval.hpp"
#include "stride/ad/scalar_math.hpp"
#include "stride/ad/tape.hpp"
#include "stride/ad/var.hpp"

namespace stride::ad::detail {

inline double select_positive(double c, double t, double f) { return c > 0.0 ? t : f; }
inline double select_non_negative(double c, double t, double f) { return c >= 0.0 ? t : f; }
inline Var select_positive(const Var& c, const Var& t, const Var& f) {
  return record_op(Op::kIfPositive, c, t, f);
}
inline Var select_non_negative(const Var& c, const Var& t, const Var& f) {
  return record_op(Op::kIfNonNegative, c, t, f);
}

inline double apply_generic(Op op, double a, double b, double c) { return apply_op(op, a, b, c); }
inline Var apply_generic(Op op, const Var& a, const Var& b, const Var& c) {
  switch (arity(op)) {
    case 1:
      return record_op(op, a);
    case 2:
      return record_op(op, a, b);
    default:
      return record_op(op, a, b, c);
  }
}

inline bool is_zero(double x) { return x == 0.0; }
inline bool is_zero(const Var& x) { return x.is_constant() && x.constant_value() == 0.0; }

/// Ops whose partial derivatives can be inf or NaN at finite arguments.
constexpr bool has_singular_partials(Op op) {
  switch (op) {
    case Op::kDiv:
    case Op::kPow:
    case Op::kPowConst:
    case Op::kLog:
    case Op::kLog2:
    case Op::kLog1p:
    case Op::kSqrt:
    case Op::kTan:
    case Op::kAtan2:
      return true;
    default:
      return false;
  }
}

constexpr bool is_selection(Op op) {
  return op == Op::kMin || op == Op::kMax || op == Op::kIfPositive || op == Op::kIfNonNegative;
}

/// First partials d0 = dz/du, d1 = dz/dw and second partials h00, h01, h11 of z = op(u, w).
template <class T>
struct Partials {
  T d0{0.0}, d1{0.0}, h00{0.0}, h01{0.0}, h11{0.0};
};

template <class T>
void local_partials(Op op, const T& z, const T& u, const T& w, Partials<T>& p) {
  using std::cos;
  using std::cosh;
  using std::log;
  using std::pow;
  using std::sin;
  using std::sinh;
  p = Partials<T>{};
  switch (op) {
    case Op::kAdd:
      p.d0 = 1.0;
      p.d1 = 1.0;
      break;
    case Op::kSub:
      p.d0 = 1.0;
      p.d1 = -1.0;
      break;
    case Op::kMul:
    case Op::kAzMul:
      p.d0 = w;
      p.d1 = u;
      p.h01 = 1.0;
      break;
    case Op::kDiv: {
      const T r = 1.0 / w;
      p.d0 = r;
      p.d1 = -(z * r);
      p.h01 = -(r * r);
      p.h11 = 2.0 * (z * (r * r));
      break;
    }
    case Op::kPow: {
      const T lu = log(u);
      const T pm1 = pow(u, w - 1.0);
      p.d0 = w * pm1;
      p.d1 = z * lu;
      p.h00 = w * ((w - 1.0) * pow(u, w - 2.0));
      p.h01 = pm1 * (1.0 + w * lu);
      p.h11 = z * (lu * lu);
      break;
    }
    case Op::kPowConst:
      p.d0 = w * pow(u, w - 1.0);
      p.h00 = w * ((w - 1.0) * pow(u, w - 2.0));
      break;
    case Op::kAtan2: {
      const T r = u * u + w * w;
      const T r2 = r * r;
      p.d0 = w / r;
      p.d1 = -(u / r);
      p.h00 = -2.0 * (u * w) / r2;
      p.h01 = (u * u - w * w) / r2;
      p.h11 = 2.0 * (u * w) / r2;
      break;
    }
    case Op::kNeg:
      p.d0 = -1.0;
      break;
    case Op::kSquare:
      p.d0 = 2.0 * u;
      p.h00 = 2.0;
      break;
    case Op::kSin:
      p.d0 = cos(u);
      p.h00 = -z;
      break;
    case Op::kCos:
      p.d0 = -sin(u);
      p.h00 = -z;
      break;
    case Op::kTan:
      p.d0 = 1.0 + z * z;
      p.h00 = 2.0 * (z * p.d0);
      break;
    case Op::kExp:
      p.d0 = z;
      p.h00 = z;
      break;
    case Op::kLog:
      p.d0 = 1.0 / u;
      p.h00 = -(p.d0 * p.d0);
      break;
    case Op::kLog2:
      p.d0 = 1.0 / (kLn2 * u);
      p.h00 = -(p.d0 / u);
      break;
    case Op::kExp2:
      p.d0 = kLn2 * z;
      p.h00 = kLn2 * p.d0;
      break;
    case Op::kLog1p:
      p.d0 = 1.0 / (1.0 + u);
      p.h00 = -(p.d0 * p.d0);
      break;
    case Op::kExpm1:
      p.d0 = z + 1.0;
      p.h00 = p.d0;
      break;
    case Op::kSqrt:
      p.d0 = 0.5 / z;
      p.h00 = -0.5 * (p.d0 / u);
      break;
    case Op::kTanh:
      p.d0 = 1.0 - z * z;
      p.h00 = -2.0 * (z * p.d0);
      break;
    case Op::kSinh:
      p.d0 = cosh(u);
      p.h00 = z;
      break;
    case Op::kCosh:
      p.d0 = sinh(u);
      p.h00 = z;
      break;
    case Op::kAbs:
      p.d0 = sign(u);
      break;
    case Op::kSign:
      break;
    case Op::kSoftplus2: {
      const T s = sigmoid2(u);
      p.d0 = s;
      p.h00 = kLn2 * (s * (1.0 - s));
      break;
    }
    case Op::kSigmoid2:
      p.d0 = kLn2 * (z * (1.0 - z));
      p.h00 = kLn2 * (p.d0 * (1.0 - 2.0 * z));
      break;
    default:  // selections are handled by the sweeps; inputs, params, constants have none
      break;
  }
}

template <class T>
class GenericSweeps {
 public:
  explicit GenericSweeps(const Tape& tape)
      : tape_(tape),
        value_(tape.num_nodes()),
        partial_(tape.num_nodes()),
        adjoint_(tape.num_nodes()),
        tangent_(tape.num_nodes()),
        adjoint2_(tape.num_nodes()) {}

  const Tape& tape() const { return tape_; }

  /// Values of all nodes at (x, p); constants enter as constants, so that with T = Var the
  /// recorder folds them.
  void forward_values(std::span<const T> x, std::span<const T> p) {
    const auto nodes = tape_.nodes();
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Node& nd = nodes[k];
      switch (nd.op) {
        case Op::kInput:
          value_[k] = x[nd.a];
          break;
        case Op::kParam:
          value_[k] = p[nd.a];
          break;
        case Op::kConst:
          value_[k] = T(tape_.constant(static_cast<std::uint32_t>(k)));
          break;
        default: {
          const int ar = arity(nd.op);
          value_[k] = apply_generic(nd.op, value_[nd.a], ar >= 2 ? value_[nd.b] : value_[nd.a],
                                    ar >= 3 ? value_[nd.c] : value_[nd.a]);
        }
      }
    }
    const std::size_t first = tape_.first_operation();
    for (std::size_t k = first; k < nodes.size(); ++k) {
      const Node& nd = nodes[k];
      if (is_selection(nd.op)) continue;
      const int ar = arity(nd.op);
      local_partials(nd.op, value_[k], value_[nd.a], ar >= 2 ? value_[nd.b] : value_[nd.a],
                     partial_[k]);
    }
  }

  /// Adjoints of all nodes for output weights `w` (one reverse sweep): adjoint(input i) is
  /// the i-th component of w^T J.
  void reverse(std::span<const T> w) {
    const auto nodes = tape_.nodes();
    for (auto& a : adjoint_) a = T(0.0);
    const auto outs = tape_.outputs();
    for (std::size_t i = 0; i < outs.size(); ++i) adjoint_[outs[i]] += w[i];
    for (std::size_t k = nodes.size(); k-- > tape_.first_operation();) {
      const T zbar = adjoint_[k];
      if (is_zero(zbar)) continue;
      propagate_adjoint(k, zbar, adjoint_);
    }
  }

  /// Tangents of all nodes along the input direction xdot.
  void tangent(std::span<const T> xdot) {
    const auto nodes = tape_.nodes();
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Node& nd = nodes[k];
      switch (nd.op) {
        case Op::kInput:
          tangent_[k] = xdot[nd.a];
          break;
        case Op::kParam:
        case Op::kConst:
          tangent_[k] = T(0.0);
          break;
        default:
          tangent_[k] = tangent_of(k);
      }
    }
  }

  /// Second-order adjoints (forward over reverse) after reverse() and tangent(): at input i,
  /// the i-th component of (sum_j w_j Hess y_j) xdot.
  void second_order_reverse() {
    const auto nodes = tape_.nodes();
    for (auto& a : adjoint2_) a = T(0.0);
    for (std::size_t k = nodes.size(); k-- > tape_.first_operation();) {
      const Node& nd = nodes[k];
      const T& zbar = adjoint_[k];
      const T zdbar = adjoint2_[k];
      if (is_selection(nd.op)) {
        if (!is_zero(zdbar)) propagate_adjoint(k, zdbar, adjoint2_);
        continue;
      }
      const bool zb = !is_zero(zbar);
      if (!zb && is_zero(zdbar)) continue;
      const Partials<T>& p = partial_[k];
      const bool singular = has_singular_partials(nd.op);
      const int ar = arity(nd.op);
      const T& ud = tangent_[nd.a];
      if (ar == 1) {
        T contrib = mul(singular, zdbar, p.d0);
        if (zb) contrib += mul(singular, zbar, mul(singular, p.h00, ud));
        adjoint2_[nd.a] += contrib;
      } else {
        const T& wd = tangent_[nd.b];
        T cu = mul(singular, zdbar, p.d0);
        T cw = mul(singular, zdbar, p.d1);
        if (zb) {
          cu += mul(singular, zbar, mul(singular, p.h00, ud) + mul(singular, p.h01, wd));
          cw += mul(singular, zbar, mul(singular, p.h01, ud) + mul(singular, p.h11, wd));
        }
        adjoint2_[nd.a] += cu;
        adjoint2_[nd.b] += cw;
      }
    }
  }

  const T& value(std::size_t k) const { return value_[k]; }
  const T& adjoint(std::size_t k) const { return adjoint_[k]; }
  const T& tangent_at(std::size_t k) const { return tangent_[k]; }
  const T& adjoint2(std::size_t k) const { return adjoint2_[k]; }

 private:
  static T mul(bool zero_wins, const T& a, const T& b) {
    if (zero_wins) return azmul(a, b);
    return a * b;
  }

  T tangent_of(std::size_t k) const {
    const Node& nd = tape_.nodes()[k];
    const T& ua = tangent_[nd.a];
    switch (nd.op) {
      case Op::kMin:
        return select_non_negative(value_[nd.b] - value_[nd.a], ua, tangent_[nd.b]);
      case Op::kMax:
        return select_non_negative(value_[nd.a] - value_[nd.b], ua, tangent_[nd.b]);
      case Op::kIfPositive:
        return select_positive(value_[nd.a], tangent_[nd.b], tangent_[nd.c]);
      case Op::kIfNonNegative:
        return select_non_negative(value_[nd.a], tangent_[nd.b], tangent_[nd.c]);
      default:
        break;
    }
    const Partials<T>& p = partial_[k];
    const bool singular = has_singular_partials(nd.op);
    if (arity(nd.op) == 1) return is_zero(ua) ? T(0.0) : mul(singular, p.d0, ua);
    const T& wa = tangent_[nd.b];
    T r(0.0);
    if (!is_zero(ua)) r = mul(singular, p.d0, ua);
    if (!is_zero(wa)) r += mul(singular, p.d1, wa);
    return r;
  }

  void propagate_adjoint(std::size_t k, const T& zbar, std::vector<T>& adj) const {
    const Node& nd = tape_.nodes()[k];
    switch (nd.op) {
      case Op::kMin: {
        const T c = value_[nd.b] - value_[nd.a];
        adj[nd.a] += select_non_negative(c, zbar, T(0.0));
        adj[nd.b] += select_non_negative(c, T(0.0), zbar);
        return;
      }
      case Op::kMax: {
        const T c = value_[nd.a] - value_[nd.b];
        adj[nd.a] += select_non_negative(c, zbar, T(0.0));
        adj[nd.b] += select_non_negative(c, T(0.0), zbar);
        return;
      }
      case Op::kIfPositive:
        adj[nd.b] += select_positive(value_[nd.a], zbar, T(0.0));
        adj[nd.c] += select_positive(value_[nd.a], T(0.0), zbar);
        return;
      case Op::kIfNonNegative:
        adj[nd.b] += select_non_negative(value_[nd.a], zbar, T(0.0));
        adj[nd.c] += select_non_negative(value_[nd.a], T(0.0), zbar);
        return;
      default:
        break;
    }
    const Partials<T>& p = partial_[k];
    const bool singular = has_singular_partials(nd.op);
    adj[nd.a] += mul(singular, zbar, p.d0);
    if (arity(nd.op) == 2) adj[nd.b] += mul(singular, zbar, p.d1);
  }

  const Tape& tape_;
  std::vector<T> value_;
  std::vector<Partials<T>> partial_;
  std::vector<T> adjoint_, tangent_, adjoint2_;
};

}  // namespace stride::ad::detail
