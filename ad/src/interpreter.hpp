#pragma once
// The value interpreter: one tight loop over a compiled Program, one switch per instruction,
// evaluating L independent lanes at once (L = 1 for a single evaluation; L > 1 for batch
// evaluation of one tape over many stages, which divides the dispatch cost by L and lets the
// compiler vectorise the arithmetic). Slots are laid out slot-major: lane l of slot s is
// w[s * L + l]. Arguments are read into locals before the result is written, so an instruction
// may safely write a slot it also reads.

#include <cmath>

#include "stride/ad/scalar_math.hpp"
#include "stride/ad/tape.hpp"

namespace stride::ad::detail {

template <int L>
void run_program(const Program& program, double* w) {
  for (const Instruction& in : program.code) {
    double* d = w + static_cast<std::size_t>(in.dst) * L;
    const double* pa = w + static_cast<std::size_t>(in.a) * L;
    double t[L];
#define STRIDE_UNARY(CODE, EXPR)  \
  case Op::CODE: {                \
    for (int l = 0; l < L; ++l) { \
      const double a = pa[l];     \
      t[l] = (EXPR);              \
    }                             \
    break;                        \
  }
#define STRIDE_BINARY(CODE, EXPR)                              \
  case Op::CODE: {                                             \
    const double* pb = w + static_cast<std::size_t>(in.b) * L; \
    for (int l = 0; l < L; ++l) {                              \
      const double a = pa[l];                                  \
      const double b = pb[l];                                  \
      t[l] = (EXPR);                                           \
    }                                                          \
    break;                                                     \
  }
#define STRIDE_TERNARY(CODE, EXPR)                             \
  case Op::CODE: {                                             \
    const double* pb = w + static_cast<std::size_t>(in.b) * L; \
    const double* pc = w + static_cast<std::size_t>(in.c) * L; \
    for (int l = 0; l < L; ++l) {                              \
      const double a = pa[l];                                  \
      const double b = pb[l];                                  \
      const double c = pc[l];                                  \
      t[l] = (EXPR);                                           \
    }                                                          \
    break;                                                     \
  }
    switch (in.op) {
      case Op::kSinCos: {  // two results: sin to dst, cos straight into slot b
        double* pc = w + static_cast<std::size_t>(in.b) * L;
        for (int l = 0; l < L; ++l) {
          double s, c;
          ::sincos(pa[l], &s, &c);
          t[l] = s;
          pc[l] = c;
        }
        break;
      }
        STRIDE_BINARY(kAdd, a + b)
        STRIDE_BINARY(kSub, a - b)
        STRIDE_BINARY(kMul, a * b)
        STRIDE_BINARY(kAzMul, (a == 0.0 || b == 0.0) ? 0.0 : a * b)
        STRIDE_BINARY(kDiv, a / b)
        STRIDE_BINARY(kPow, std::pow(a, b))
        STRIDE_BINARY(kPowConst, std::pow(a, b))
        STRIDE_BINARY(kAtan2, std::atan2(a, b))
        STRIDE_BINARY(kMin, a <= b ? a : b)
        STRIDE_BINARY(kMax, a >= b ? a : b)
        STRIDE_UNARY(kNeg, -a)
        STRIDE_UNARY(kSquare, a * a)
        STRIDE_UNARY(kSin, std::sin(a))
        STRIDE_UNARY(kCos, std::cos(a))
        STRIDE_UNARY(kTan, std::tan(a))
        STRIDE_UNARY(kExp, std::exp(a))
        STRIDE_UNARY(kLog, std::log(a))
        STRIDE_UNARY(kLog2, std::log2(a))
        STRIDE_UNARY(kExp2, std::exp2(a))
        STRIDE_UNARY(kLog1p, std::log1p(a))
        STRIDE_UNARY(kExpm1, std::expm1(a))
        STRIDE_UNARY(kSqrt, std::sqrt(a))
        STRIDE_UNARY(kTanh, std::tanh(a))
        STRIDE_UNARY(kSinh, std::sinh(a))
        STRIDE_UNARY(kCosh, std::cosh(a))
        STRIDE_UNARY(kAbs, std::fabs(a))
        STRIDE_UNARY(kSign, sign(a))
        STRIDE_UNARY(kSoftplus2, softplus2(a))
        STRIDE_UNARY(kSigmoid2, sigmoid2(a))
        STRIDE_TERNARY(kIfPositive, a > 0.0 ? b : c)
        STRIDE_TERNARY(kIfNonNegative, a >= 0.0 ? b : c)
      default:
        for (int l = 0; l < L; ++l) t[l] = std::nan("");
        break;
    }
#undef STRIDE_UNARY
#undef STRIDE_BINARY
#undef STRIDE_TERNARY
    for (int l = 0; l < L; ++l) d[l] = t[l];
  }
}

}  // namespace stride::ad::detail
