#include "front_factor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

// The kernel is compiled twice, for AVX2 and for any x86-64, and the loader picks one for the
// CPU at hand: 4-wide vectors are ~10 % faster on the PRR matrices, yet the binary stays
// portable. No FMA: without contraction both versions round identically, so a solve's iterates
// do not depend on the machine's vector width.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define STRIDE_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#define STRIDE_INLINE_KERNEL __attribute__((always_inline)) inline
#else
#define STRIDE_VECTOR_CLONES
#define STRIDE_INLINE_KERNEL inline
#endif

namespace stride::linalg::detail {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Bunch-Kaufman's constant: it bounds the growth of a forced pivot's entries.
const double kBunchKaufmanAlpha = (1.0 + std::sqrt(17.0)) / 8.0;

class Front {
 public:
  explicit Front(FrontView v) : v_(v) {}

  double& at(int i, int j) {
    return i >= j ? v_.a[i + static_cast<std::size_t>(j) * v_.ld]
                  : v_.a[j + static_cast<std::size_t>(i) * v_.ld];
  }
  double* column(int j) { return v_.a + static_cast<std::size_t>(j) * v_.ld; }
  int m() const { return v_.m; }
  int fully_summed() const { return v_.fully_summed; }
  /// Pivot k's column of W = L D, rows [fully_summed, m) only (entry 0 is row fully_summed):
  /// what the deferred update of the contribution block needs (update_contribution_block).
  double* w_column(int k) { return w_ + static_cast<std::size_t>(k) * (v_.m - v_.fully_summed); }
  void set_w(double* w) { w_ = w; }

  /// Exchanges rows and columns x and y (both fully summed) in the lower triangle, as LAPACK's
  /// dsytf2 does, together with their indices; the eliminated columns' rows move too.
  void swap(int x, int y) {
    if (x == y) return;
    if (x > y) std::swap(x, y);
    std::swap(at(x, x), at(y, y));
    for (int i = 0; i < x; ++i) std::swap(at(x, i), at(y, i));
    for (int i = x + 1; i < y; ++i) std::swap(at(i, x), at(y, i));
    for (int i = y + 1; i < v_.m; ++i) std::swap(at(i, x), at(i, y));
    std::swap(v_.index[x], v_.index[y]);
    std::swap(v_.zero_threshold[x], v_.zero_threshold[y]);
  }

  /// Largest |a(i, j)| over rows i in [k, m) other than j and `skip` (a fully summed row or
  /// -1); with `partner`, also the row of the largest among the fully summed ones, i in
  /// [k, fully_summed). Row j's part left of the diagonal is strided, the rest is column j's.
  double column_max(int k, int j, int skip, int* partner = nullptr, double* partner_abs = nullptr) {
    const std::size_t ld = static_cast<std::size_t>(v_.ld);
    const int p = v_.fully_summed, m = v_.m;
    double best_fs = 0;
    int arg_fs = -1;
    for (int i = k; i < j; ++i) {
      const double x = std::fabs(v_.a[j + i * ld]);
      if (i != skip && x > best_fs) {
        best_fs = x;
        arg_fs = i;
      }
    }
    const double* c = v_.a + j * ld;
    for (int i = j + 1; i < p; ++i) {
      const double x = std::fabs(c[i]);
      if (i != skip && x > best_fs) {
        best_fs = x;
        arg_fs = i;
      }
    }
    // The contribution-block rows: usually the most, and never `skip`; four running maxima
    // keep the loop free of a serial dependence.
    double b0 = 0, b1 = 0, b2 = 0, b3 = 0;
    int i = std::max(j + 1, p);
    for (; i + 3 < m; i += 4) {
      b0 = std::max(b0, std::fabs(c[i]));
      b1 = std::max(b1, std::fabs(c[i + 1]));
      b2 = std::max(b2, std::fabs(c[i + 2]));
      b3 = std::max(b3, std::fabs(c[i + 3]));
    }
    for (; i < m; ++i) b0 = std::max(b0, std::fabs(c[i]));
    if (partner) *partner = arg_fs;
    if (partner_abs) *partner_abs = best_fs;
    return std::max(std::max(best_fs, b0), std::max(std::max(b1, b2), b3));
  }

  double zero_threshold(int j) const { return v_.zero_threshold[j]; }

 private:
  FrontView v_;
  double* w_ = nullptr;
};

/// The power of two that brings |x| near 1 (1 for zero or non-finite x). Scaling by it is exact
/// short of overflow and underflow, so a pivot test on scaled entries decides exactly as on the
/// entries themselves, while products of entries near the bottom of the double range (1e-165
/// squared is 0) keep their value: a front that was not equilibrated is judged by its shape,
/// not by where its entries sit in the exponent range.
STRIDE_INLINE_KERNEL double unit_scale(double x) {
  return x > 0 && std::isfinite(x) ? std::scalbn(1.0, -std::ilogb(x)) : 1.0;
}

STRIDE_INLINE_KERNEL void count_sign(double d, FrontCounts& c) {
  // A NaN compares false and would count as negative: flag it instead of trusting its sign.
  if (!std::isfinite(d)) c.not_finite = true;
  (d > 0 ? c.positive : c.negative) += 1;
}

STRIDE_INLINE_KERNEL void eliminate_zero(Front& f, int k, std::vector<Pivot>& pivots,
                                         FrontCounts& c) {
  double* ck = f.column(k);
  for (int i = k + 1; i < f.m(); ++i) ck[i] = 0;
  std::fill(f.w_column(k), f.w_column(k) + (f.m() - f.fully_summed()), 0.0);
  pivots.push_back({Pivot::kZero, 0, 0, 0});
  ++c.zero;
}

STRIDE_INLINE_KERNEL void eliminate_one(Front& f, int k, std::vector<Pivot>& pivots,
                                        FrontCounts& c) {
  const int m = f.m(), p = f.fully_summed();
  double* ck = f.column(k);
  const double inv = 1.0 / ck[k];
  // The fully summed columns now; the contribution block's in update_contribution_block().
  for (int j = k + 1; j < p; ++j) {
    const double s = ck[j] * inv;
    if (s == 0) continue;  // amalgamated fronts hold many explicit zeros
    double* cj = f.column(j);
    for (int i = j; i < m; ++i) cj[i] -= s * ck[i];
  }
  std::copy(ck + p, ck + m, f.w_column(k));
  for (int i = k + 1; i < m; ++i) ck[i] *= inv;
  pivots.push_back({Pivot::kOne, inv, 0, 0});
  if (!std::isfinite(inv)) c.not_finite = true;
  count_sign(ck[k], c);
  c.flops += static_cast<double>(m - k - 1) * (m - k) + (m - k - 1);
}

STRIDE_INLINE_KERNEL void eliminate_two(Front& f, int k, std::vector<Pivot>& pivots, FrontCounts& c,
                                        double* work) {
  const int m = f.m();
  double* c0 = f.column(k);
  double* c1 = f.column(k + 1);
  const double a11 = c0[k], a21 = c0[k + 1], a22 = c1[k + 1];
  // The block's inverse from its entries in units of the largest (unit_scale): the same bits
  // as unscaled arithmetic wherever that neither overflows nor underflows.
  const double t = unit_scale(std::max({std::fabs(a11), std::fabs(a21), std::fabs(a22)}));
  const double b11 = a11 * t, b21 = a21 * t, b22 = a22 * t;
  const double det = b11 * b22 - b21 * b21;
  const double i11 = b22 / det * t, i21 = -b21 / det * t, i22 = b11 / det * t;
  double* l0 = work;
  double* l1 = work + m;
  for (int i = k + 2; i < m; ++i) {
    l0[i] = i11 * c0[i] + i21 * c1[i];
    l1[i] = i21 * c0[i] + i22 * c1[i];
  }
  const int p = f.fully_summed();
  for (int j = k + 2; j < p; ++j) {
    const double w0 = c0[j], w1 = c1[j];
    if (w0 == 0 && w1 == 0) continue;
    double* cj = f.column(j);
    for (int i = j; i < m; ++i) cj[i] -= l0[i] * w0 + l1[i] * w1;
  }
  std::copy(c0 + p, c0 + m, f.w_column(k));  // k + 2 <= p: both columns are fully summed
  std::copy(c1 + p, c1 + m, f.w_column(k + 1));
  for (int i = k + 2; i < m; ++i) {
    c0[i] = l0[i];
    c1[i] = l1[i];
  }
  c0[k + 1] = 0;  // L is the identity within a 2x2 block; D holds the coupling
  pivots.push_back({Pivot::kFirstOfTwo, i11, i21, i22});
  pivots.push_back({Pivot::kSecondOfTwo, 0, 0, 0});
  // An overflowed determinant leaves finite but meaningless inverse entries (0 from x / inf).
  if (!(std::isfinite(a11) && std::isfinite(a21) && std::isfinite(a22) && std::isfinite(det) &&
        std::isfinite(i11) && std::isfinite(i21) && std::isfinite(i22))) {
    c.not_finite = true;
  }
  if (det < 0) {
    ++c.positive;
    ++c.negative;
  } else {
    (a11 + a22 > 0 ? c.positive : c.negative) += 2;
  }
  ++c.two_by_two;
  c.flops += 2.0 * (m - k - 2) * (m - k - 1) + 6.0 * (m - k - 2);
}

/// Whether the 2x2 block of columns j and r is an acceptable pivot: not nearly singular, and
/// its L entries bounded by 1/u (Duff and Reid's test).
/// Both sides of each test are products of two entries: they are compared in units of |a21|
/// (unit_scale), so that entries whose products underflow are judged as their scaled twins.
STRIDE_INLINE_KERNEL bool two_by_two_passes(Front& f, int k, int j, int r, double u) {
  const double t = unit_scale(std::fabs(f.at(r, j)));
  const double a11 = f.at(j, j) * t, a21 = f.at(r, j) * t, a22 = f.at(r, r) * t;
  const double det = a11 * a22 - a21 * a21;
  const double scale = std::max(std::fabs(a11 * a22), a21 * a21);
  if (!(std::fabs(det) > 4 * kEps * scale)) return false;
  const double gj = f.column_max(k, j, r) * t, gr = f.column_max(k, r, j) * t;
  const double ad = std::fabs(det);
  return u * (std::fabs(a22) * gj + std::fabs(a21) * gr) <= ad &&
         u * (std::fabs(a21) * gj + std::fabs(a11) * gr) <= ad;
}

/// Moves columns j and r to k and k + 1.
STRIDE_INLINE_KERNEL void move_pair(Front& f, int k, int j, int r) {
  f.swap(k, j);
  if (r == k) r = j;
  f.swap(k + 1, r);
}

/// Bunch-Kaufman's choice at column k, for a front with nowhere to delay to. Returns the size
/// of the pivot taken (1 or 2).
STRIDE_INLINE_KERNEL int forced_pivot(Front& f, int k, std::vector<Pivot>& pivots, FrontCounts& c,
                                      double* work) {
  int r = -1;
  double r_abs = 0;
  const double lambda_raw = f.column_max(k, k, -1, &r, &r_abs);
  // In units of lambda (unit_scale): akk sigma against lambda^2 must not be 0 >= 0 when the
  // front's entries are so small that their products underflow.
  const double t = unit_scale(lambda_raw), lambda = lambda_raw * t;
  const double akk = std::fabs(f.at(k, k)) * t;
  if (r < 0 || akk >= kBunchKaufmanAlpha * lambda) {
    eliminate_one(f, k, pivots, c);
    return 1;
  }
  const double sigma = f.column_max(k, r, -1) * t;
  if (akk * sigma >= kBunchKaufmanAlpha * lambda * lambda) {
    eliminate_one(f, k, pivots, c);
    return 1;
  }
  if (std::fabs(f.at(r, r)) * t >= kBunchKaufmanAlpha * sigma) {
    f.swap(k, r);
    eliminate_one(f, k, pivots, c);
    return 1;
  }
  const double det = (f.at(k, k) * t) * (f.at(r, r) * t) - (f.at(r, k) * t) * (f.at(r, k) * t);
  if (det == 0) {  // cannot happen in exact arithmetic after the tests above; be safe
    eliminate_zero(f, k, pivots, c);
    return 1;
  }
  f.swap(k + 1, r);
  eliminate_two(f, k, pivots, c, work);
  return 2;
}

/// C -= L W^T over the contribution block C (rows and columns [p, m)) for the np pivots
/// eliminated, W = L D. Deferred to one pass, four pivots at a time, so each entry of C is
/// loaded and stored once per four pivots instead of once per pivot: C is most of a front's
/// updates, and memory traffic, not arithmetic, bounds them.
STRIDE_INLINE_KERNEL void update_contribution_block(Front& f, int np) {
  const int m = f.m(), p = f.fully_summed();
  for (int j = p; j < m; ++j) {
    double* cj = f.column(j);
    int k = 0;
    for (; k + 3 < np; k += 4) {
      const double w0 = f.w_column(k)[j - p], w1 = f.w_column(k + 1)[j - p];
      const double w2 = f.w_column(k + 2)[j - p], w3 = f.w_column(k + 3)[j - p];
      if (w0 == 0 && w1 == 0 && w2 == 0 && w3 == 0) continue;
      const double *l0 = f.column(k), *l1 = f.column(k + 1);
      const double *l2 = f.column(k + 2), *l3 = f.column(k + 3);
      for (int i = j; i < m; ++i) cj[i] -= (l0[i] * w0 + l1[i] * w1) + (l2[i] * w2 + l3[i] * w3);
    }
    for (; k < np; ++k) {
      const double w0 = f.w_column(k)[j - p];
      if (w0 == 0) continue;
      const double* l0 = f.column(k);
      for (int i = j; i < m; ++i) cj[i] -= l0[i] * w0;
    }
  }
}

}  // namespace

STRIDE_VECTOR_CLONES FrontCounts factor_front(FrontView view, double u, bool must_finish,
                                              std::vector<Pivot>& pivots, double* work) {
  Front f(view);
  f.set_w(work + 2 * static_cast<std::size_t>(view.m));
  FrontCounts c;
  const int p = view.fully_summed;
  int k = 0;
  while (k < p) {
    int taken = 0;
    for (int j = k; j < p && taken == 0; ++j) {
      int r = -1;
      double r_abs = 0;
      const double amax = f.column_max(k, j, -1, &r, &r_abs);
      const double ad = std::fabs(f.at(j, j));
      if (std::max(ad, amax) <= f.zero_threshold(j)) {
        f.swap(k, j);
        eliminate_zero(f, k, pivots, c);
        taken = 1;
      } else if (ad > 0 && ad >= u * amax) {
        f.swap(k, j);
        eliminate_one(f, k, pivots, c);
        taken = 1;
      } else if (r >= 0 && r_abs > 0 && two_by_two_passes(f, k, j, r, u)) {
        move_pair(f, k, j, r);
        eliminate_two(f, k, pivots, c, work);
        taken = 2;
      }
    }
    if (taken == 0) {
      if (!must_finish) break;  // the rest is delayed to the parent
      taken = forced_pivot(f, k, pivots, c, work);
      ++c.forced;
    }
    k += taken;
  }
  update_contribution_block(f, k);
  c.eliminated = k;
  return c;
}

}  // namespace stride::linalg::detail
