#pragma once
// The operation codes of a stride tape.
//
// A tape is a flat list of nodes in SSA form: node k = op(arg a, arg b, arg c), where the
// arguments are indices of earlier nodes. Inputs, parameters and constants are nodes without
// arguments. The same codes are used by the recorder, the interpreters and every sweep.

#include <cstdint>
#include <string_view>

namespace stride::ad {

enum class Op : std::uint8_t {
  kInput,  // differentiated tape input
  kParam,  // tape input that is not differentiated (stiffness, step length, multipliers...)
  kConst,  // a constant folded into the tape
  // binary
  kAdd,
  kSub,
  kMul,
  kAzMul,  // "zero wins" product: 0 if either factor is 0 (so 0 * inf = 0), a * b otherwise
  kDiv,
  kPow,       // u^w, both variable
  kPowConst,  // u^c, c a constant node (its partial is never formed)
  kAtan2,     // atan2(u, w)
  kMin,
  kMax,
  // unary
  kNeg,
  kSquare,
  kSin,
  kCos,
  kTan,
  kExp,
  kLog,
  kLog2,
  kExp2,
  kLog1p,
  kExpm1,
  kSqrt,
  kTanh,
  kSinh,
  kCosh,
  kAbs,
  kSign,       // -1, 0, +1: the derivative of abs, itself with zero derivative
  kSoftplus2,  // log2(1 + 2^u), evaluated without overflow
  kSigmoid2,   // 1 / (1 + 2^-u): the derivative of softplus2
  // ternary
  kIfPositive,     // a > 0 ? b : c
  kIfNonNegative,  // a >= 0 ? b : c
  // compiled programs only (never a tape node)
  kSinCos,  // slot[dst] = sin(slot[a]), slot[b] = cos(slot[a])
  kCount
};

inline constexpr int kNumOps = static_cast<int>(Op::kCount);

/// Number of node arguments an op reads (0 for inputs, parameters and constants).
constexpr int arity(Op op) {
  if (op <= Op::kConst) return 0;
  if (op <= Op::kMax) return 2;
  if (op <= Op::kSigmoid2) return 1;
  if (op == Op::kSinCos) return 1;
  return 3;
}

constexpr bool is_commutative(Op op) {
  return op == Op::kAdd || op == Op::kMul || op == Op::kAzMul || op == Op::kMin || op == Op::kMax;
}

/// True for ops whose value is piecewise linear in every argument: their second derivatives
/// vanish, so they never create Hessian entries.
constexpr bool is_piecewise_linear(Op op) {
  switch (op) {
    case Op::kAdd:
    case Op::kSub:
    case Op::kNeg:
    case Op::kMin:
    case Op::kMax:
    case Op::kAbs:
    case Op::kSign:
    case Op::kIfPositive:
    case Op::kIfNonNegative:
      return true;
    default:
      return false;
  }
}

std::string_view op_name(Op op);

}  // namespace stride::ad
