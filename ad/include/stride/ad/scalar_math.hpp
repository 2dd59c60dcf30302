#pragma once
// Numerically stable scalar functions shared by model code (templated on the scalar) and by the
// tape's interpreters, plus the double overloads of the tape's conditional, so the same template
// runs with `double` and with `stride::ad::Var`.

#include <cmath>
#include <numbers>

namespace stride::ad {

inline constexpr double kLn2 = std::numbers::ln2;

/// log2(1 + 2^z) for any z without overflow: max(z, 0) + log2(1 + 2^-|z|).
inline double softplus2(double z) {
  return (z > 0.0 ? z : 0.0) + std::log1p(std::exp2(-std::fabs(z))) / kLn2;
}

/// 1 / (1 + 2^-z), the derivative of softplus2; 2^-z may overflow to +inf, giving exactly 0.
inline double sigmoid2(double z) {
  if (z >= 0.0) return 1.0 / (1.0 + std::exp2(-z));
  const double e = std::exp2(z);
  return e / (1.0 + e);
}

inline double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }
inline double square(double x) { return x * x; }
/// "Zero wins" product (CppAD's azmul): 0 when either factor is 0, even if the other is inf.
inline double azmul(double a, double b) { return (a == 0.0 || b == 0.0) ? 0.0 : a * b; }

/// Comparisons that the tape records. For doubles they are plain bools; for `Var` they are a
/// recorded difference so that `if_else` chooses its branch again at every replay.
inline bool greater(double a, double b) { return a > b; }
inline bool greater_equal(double a, double b) { return a >= b; }
inline bool less(double a, double b) { return a < b; }
inline bool less_equal(double a, double b) { return a <= b; }
inline double if_else(bool condition, double if_true, double if_false) {
  return condition ? if_true : if_false;
}

}  // namespace stride::ad
