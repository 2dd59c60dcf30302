// The dense kernel of the multifrontal factorization: partial LDLᵀ of one front with 1x1 and
// 2x2 pivots chosen by a threshold test. Private to linalg/.
#pragma once

#include <vector>

namespace stride::linalg::detail {

/// How one eliminated pivot of a front is stored. For a 2x2 pivot the first of its two
/// records holds the inverse of D's block, [inv11 inv21; inv21 inv22]; the second has kind
/// kSecondOfTwo. A zero pivot has D⁻¹ = 0: its solution component is set to zero.
struct Pivot {
  enum Kind : unsigned char { kOne, kFirstOfTwo, kSecondOfTwo, kZero };
  Kind kind = kOne;
  double inv11 = 0, inv21 = 0, inv22 = 0;
};

struct FrontCounts {
  int eliminated = 0;
  int positive = 0, negative = 0, zero = 0;
  int two_by_two = 0;
  int forced = 0;  // pivots (1x1 or 2x2) taken by forced_pivot()
  double flops = 0;
  /// A pivot was NaN or infinite (overflow in the updates): its sign means nothing, so neither
  /// does the inertia.
  bool not_finite = false;
};

/// A dense symmetric front: column-major, leading dimension ld, lower triangle valid. Its first
/// `fully_summed` rows/columns may be eliminated; the rest form the contribution block.
struct FrontView {
  double* a;
  int m;
  int ld;
  int fully_summed;
  int* index;              // the front's global indices, swapped with its rows and columns
  double* zero_threshold;  // per fully summed column: at or below it, the column is zero
};

/// Eliminates as many fully summed columns as pass the threshold test with tolerance u; the
/// others stay, moved to the end of the fully summed block, for the parent front. A root front
/// (`must_finish`, no parent to delay to) eliminates all: when no pivot passes the test, it takes
/// the Bunch-Kaufman choice. On return the first `eliminated` columns of the front hold L
/// (unit diagonal implied; within a 2x2 block the sub-diagonal entry is zero), and `pivots`
/// has one record per eliminated column appended. `work` is scratch of at least
/// 2 m + fully_summed (m - fully_summed) doubles.
FrontCounts factor_front(FrontView front, double u, bool must_finish, std::vector<Pivot>& pivots,
                         double* work);

}  // namespace stride::linalg::detail
