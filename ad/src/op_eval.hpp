#pragma once
// The value of one operation on doubles: used by constant folding, by the diagnostic SSA replay
// and as the reference the fast interpreter is tested against.

#include <cmath>

#include "stride/ad/op.hpp"
#include "stride/ad/scalar_math.hpp"

namespace stride::ad::detail {

inline double apply_op(Op op, double a, double b, double c) {
  switch (op) {
    case Op::kAdd:
      return a + b;
    case Op::kSub:
      return a - b;
    case Op::kMul:
      return a * b;
    case Op::kAzMul:
      return (a == 0.0 || b == 0.0) ? 0.0 : a * b;
    case Op::kDiv:
      return a / b;
    case Op::kPow:
      return std::pow(a, b);
    case Op::kPowConst:
      return std::pow(a, b);
    case Op::kAtan2:
      return std::atan2(a, b);
    case Op::kMin:
      return a <= b ? a : b;
    case Op::kMax:
      return a >= b ? a : b;
    case Op::kNeg:
      return -a;
    case Op::kSquare:
      return a * a;
    case Op::kSin:
      return std::sin(a);
    case Op::kCos:
      return std::cos(a);
    case Op::kTan:
      return std::tan(a);
    case Op::kExp:
      return std::exp(a);
    case Op::kLog:
      return std::log(a);
    case Op::kLog2:
      return std::log2(a);
    case Op::kExp2:
      return std::exp2(a);
    case Op::kLog1p:
      return std::log1p(a);
    case Op::kExpm1:
      return std::expm1(a);
    case Op::kSqrt:
      return std::sqrt(a);
    case Op::kTanh:
      return std::tanh(a);
    case Op::kSinh:
      return std::sinh(a);
    case Op::kCosh:
      return std::cosh(a);
    case Op::kAbs:
      return std::fabs(a);
    case Op::kSign:
      return sign(a);
    case Op::kSoftplus2:
      return softplus2(a);
    case Op::kSigmoid2:
      return sigmoid2(a);
    case Op::kIfPositive:
      return a > 0.0 ? b : c;
    case Op::kIfNonNegative:
      return a >= 0.0 ? b : c;
    default:
      return std::nan("");
  }
}

}  // namespace stride::ad::detail
