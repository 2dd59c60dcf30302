#include "stride/ad/op.hpp"

namespace stride::ad {

std::string_view op_name(Op op) {
  switch (op) {
    case Op::kInput:
      return "input";
    case Op::kParam:
      return "param";
    case Op::kConst:
      return "const";
    case Op::kAdd:
      return "add";
    case Op::kSub:
      return "sub";
    case Op::kMul:
      return "mul";
    case Op::kAzMul:
      return "azmul";
    case Op::kDiv:
      return "div";
    case Op::kPow:
      return "pow";
    case Op::kPowConst:
      return "pow_const";
    case Op::kAtan2:
      return "atan2";
    case Op::kMin:
      return "min";
    case Op::kMax:
      return "max";
    case Op::kNeg:
      return "neg";
    case Op::kSquare:
      return "square";
    case Op::kSin:
      return "sin";
    case Op::kCos:
      return "cos";
    case Op::kTan:
      return "tan";
    case Op::kExp:
      return "exp";
    case Op::kLog:
      return "log";
    case Op::kLog2:
      return "log2";
    case Op::kExp2:
      return "exp2";
    case Op::kLog1p:
      return "log1p";
    case Op::kExpm1:
      return "expm1";
    case Op::kSqrt:
      return "sqrt";
    case Op::kTanh:
      return "tanh";
    case Op::kSinh:
      return "sinh";
    case Op::kCosh:
      return "cosh";
    case Op::kAbs:
      return "abs";
    case Op::kSign:
      return "sign";
    case Op::kSoftplus2:
      return "softplus2";
    case Op::kSigmoid2:
      return "sigmoid2";
    case Op::kIfPositive:
      return "if_positive";
    case Op::kIfNonNegative:
      return "if_non_negative";
    case Op::kSinCos:
      return "sincos";
    case Op::kCount:
      break;
  }
  return "unknown";
}

}  // namespace stride::ad
