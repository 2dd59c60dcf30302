#pragma once
// `Var`: the recording scalar.
//
// Model code is written as a template on the scalar type. Run with `double` it computes values;
// run with `Var` inside a `Recorder` it records every operation onto that recorder's tape. A Var
// is either a compile-time constant (no node; arithmetic on constants is folded at recording
// time) or a reference to a node of the recorder active on this thread. Vars carry no value:
// the tape is symbolic and replays at any input. There are deliberately no comparison operators
// returning bool: a C++ `if` would freeze one branch into the tape; use `if_else(greater(a, b),
// t, f)`, which records the choice.

#include <cstdint>
#include <limits>

#include "stride/ad/op.hpp"
#include "stride/ad/scalar_math.hpp"

namespace stride::ad {

class Var {
 public:
  static constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();

  Var() = default;
  Var(double constant) : constant_(constant) {}  // NOLINT: implicit, as for double
  Var(int constant) : constant_(constant) {}     // NOLINT

  static Var from_node(std::uint32_t node) {
    Var v;
    v.node_ = node;
    return v;
  }

  bool is_constant() const { return node_ == kNoNode; }
  /// Valid only if is_constant().
  double constant_value() const { return constant_; }
  std::uint32_t node() const { return node_; }

  Var& operator+=(const Var& o);
  Var& operator-=(const Var& o);
  Var& operator*=(const Var& o);
  Var& operator/=(const Var& o);

 private:
  double constant_ = 0.0;
  std::uint32_t node_ = kNoNode;
};

/// Records `op` on the active recorder (folding constants and sharing repeated subexpressions).
Var record_op(Op op, const Var& a);
Var record_op(Op op, const Var& a, const Var& b);
Var record_op(Op op, const Var& a, const Var& b, const Var& c);

inline Var operator+(const Var& a, const Var& b) { return record_op(Op::kAdd, a, b); }
inline Var operator-(const Var& a, const Var& b) { return record_op(Op::kSub, a, b); }
inline Var operator*(const Var& a, const Var& b) { return record_op(Op::kMul, a, b); }
inline Var operator/(const Var& a, const Var& b) { return record_op(Op::kDiv, a, b); }
inline Var operator-(const Var& a) { return record_op(Op::kNeg, a); }
inline Var operator+(const Var& a) { return a; }
inline Var& Var::operator+=(const Var& o) { return *this = *this + o; }
inline Var& Var::operator-=(const Var& o) { return *this = *this - o; }
inline Var& Var::operator*=(const Var& o) { return *this = *this * o; }
inline Var& Var::operator/=(const Var& o) { return *this = *this / o; }

inline Var sin(const Var& a) { return record_op(Op::kSin, a); }
inline Var cos(const Var& a) { return record_op(Op::kCos, a); }
inline Var tan(const Var& a) { return record_op(Op::kTan, a); }
inline Var exp(const Var& a) { return record_op(Op::kExp, a); }
inline Var log(const Var& a) { return record_op(Op::kLog, a); }
inline Var log2(const Var& a) { return record_op(Op::kLog2, a); }
inline Var exp2(const Var& a) { return record_op(Op::kExp2, a); }
inline Var log1p(const Var& a) { return record_op(Op::kLog1p, a); }
inline Var expm1(const Var& a) { return record_op(Op::kExpm1, a); }
inline Var sqrt(const Var& a) { return record_op(Op::kSqrt, a); }
inline Var tanh(const Var& a) { return record_op(Op::kTanh, a); }
inline Var sinh(const Var& a) { return record_op(Op::kSinh, a); }
inline Var cosh(const Var& a) { return record_op(Op::kCosh, a); }
inline Var abs(const Var& a) { return record_op(Op::kAbs, a); }
inline Var fabs(const Var& a) { return record_op(Op::kAbs, a); }
inline Var sign(const Var& a) { return record_op(Op::kSign, a); }
inline Var square(const Var& a) { return record_op(Op::kSquare, a); }
inline Var softplus2(const Var& a) { return record_op(Op::kSoftplus2, a); }
inline Var sigmoid2(const Var& a) { return record_op(Op::kSigmoid2, a); }
/// "Zero wins" product: 0 when either factor is 0, even if the other is inf or NaN.
inline Var azmul(const Var& a, const Var& b) { return record_op(Op::kAzMul, a, b); }
inline Var atan2(const Var& y, const Var& x) { return record_op(Op::kAtan2, y, x); }
inline Var min(const Var& a, const Var& b) { return record_op(Op::kMin, a, b); }
inline Var max(const Var& a, const Var& b) { return record_op(Op::kMax, a, b); }
inline Var fmin(const Var& a, const Var& b) { return record_op(Op::kMin, a, b); }
inline Var fmax(const Var& a, const Var& b) { return record_op(Op::kMax, a, b); }
/// Variable base and exponent: derivative in the exponent is u^w log(u), NaN for u < 0.
inline Var pow(const Var& u, const Var& w) {
  if (w.is_constant()) return record_op(Op::kPowConst, u, w);
  return record_op(Op::kPow, u, w);
}
inline Var pow(const Var& u, double c) { return record_op(Op::kPowConst, u, Var(c)); }
inline Var pow(const Var& u, int c) { return record_op(Op::kPowConst, u, Var(c)); }
inline Var pow(double u, const Var& w) { return record_op(Op::kPow, Var(u), w); }

/// A recorded comparison: `difference > 0` (strict) or `difference >= 0`.
struct Condition {
  Var difference;
  bool strict;
};
inline Condition greater(const Var& a, const Var& b) { return {a - b, true}; }
inline Condition greater_equal(const Var& a, const Var& b) { return {a - b, false}; }
inline Condition less(const Var& a, const Var& b) { return {b - a, true}; }
inline Condition less_equal(const Var& a, const Var& b) { return {b - a, false}; }
/// `condition ? if_true : if_false`, decided again at every replay of the tape. The derivative
/// is that of the chosen branch; the condition itself is not differentiated.
inline Var if_else(const Condition& c, const Var& if_true, const Var& if_false) {
  return record_op(c.strict ? Op::kIfPositive : Op::kIfNonNegative, c.difference, if_true,
                   if_false);
}

}  // namespace stride::ad
