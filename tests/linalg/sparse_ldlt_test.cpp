// SparseLdlt against a dense eigen-decomposition: inertia and residuals on seeded random sparse
// symmetric indefinite matrices, KKT matrices with a zero (2,2) block, matrices that need 2x2
// pivots, singular ones, extreme scaling, duplicates, both triangles, refactorization, bad input.

#include "stride/linalg/sparse_ldlt.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

using stride::linalg::Inertia;
using stride::linalg::LdltStatus;
using stride::linalg::SparseLdlt;

/// A symmetric matrix as triplets of its lower triangle, and its dense twin.
struct Sym {
  int n = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;

  void add(int i, int j, double v) {
    rows.push_back(std::max(i, j));
    cols.push_back(std::min(i, j));
    values.push_back(v);
  }
  Eigen::MatrixXd dense() const {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      a(rows[k], cols[k]) += values[k];
      if (rows[k] != cols[k]) a(cols[k], rows[k]) += values[k];
    }
    return a;
  }
};

/// The inertia of a dense symmetric matrix; eigenvalues within tol * ||A|| count as zero.
Inertia dense_inertia(const Eigen::MatrixXd& a, double tol = 1e-10) {
  Inertia in;
  if (a.rows() == 0) return in;
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  const double scale = std::max(ev.cwiseAbs().maxCoeff(), 1e-300);
  for (int i = 0; i < ev.size(); ++i) {
    if (std::fabs(ev[i]) <= tol * scale) {
      ++in.zero;
    } else {
      (ev[i] > 0 ? in.positive : in.negative) += 1;
    }
  }
  return in;
}

/// The smallest |eigenvalue| over the largest: how far from singular.
double separation(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return ev.cwiseAbs().minCoeff() / ev.cwiseAbs().maxCoeff();
}

/// A random sparse symmetric indefinite matrix: a random pattern with ~density entries per row,
/// values in [-1, 1], a diagonal of mixed signs (some exactly zero).
Sym random_symmetric(int n, double per_row, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> pick(0, std::max(0, n - 1));
  Sym s;
  s.n = n;
  for (int i = 0; i < n; ++i) {
    const double d = u(rng);
    if (std::fabs(d) > 0.2) s.add(i, i, 2 * d);  // about one in five diagonals stays zero
  }
  const int off = static_cast<int>(per_row * n / 2);
  for (int k = 0; k < off; ++k) {
    const int i = pick(rng), j = pick(rng);
    if (i != j) s.add(i, j, u(rng));
  }
  return s;
}

/// A KKT matrix [H Jᵀ; J 0] with H sparse, positive definite and banded, J m x nx random sparse
/// with a full-rank diagonal part: inertia (nx, m, 0).
Sym random_kkt(int nx, int m, std::mt19937& rng, double h_scale = 1.0) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> pick(0, nx - 1);
  Sym s;
  s.n = nx + m;
  for (int i = 0; i < nx; ++i) {
    s.add(i, i, h_scale * (4 + u(rng)));
    if (i + 1 < nx) s.add(i + 1, i, h_scale * u(rng));
  }
  for (int r = 0; r < m; ++r) {
    s.add(nx + r, (r * nx) / m, 1.5 + u(rng) * 0.5);  // keeps J of full row rank
    for (int k = 0; k < 3; ++k) s.add(nx + r, pick(rng), u(rng));
  }
  return s;
}

double relative_residual(const Eigen::MatrixXd& a, const Eigen::VectorXd& x,
                         const Eigen::VectorXd& b) {
  const double denom =
      a.cwiseAbs().rowwise().sum().maxCoeff() * x.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff();
  return (a * x - b).cwiseAbs().maxCoeff() / denom;
}

void expect_same_inertia(const Inertia& got, const Inertia& want, const std::string& what) {
  EXPECT_EQ(got.positive, want.positive) << what;
  EXPECT_EQ(got.negative, want.negative) << what;
  EXPECT_EQ(got.zero, want.zero) << what;
}

/// Factorizes s, checks inertia against the dense eigenvalues and the refined residual.
void check_matrix(const Sym& s, const std::string& what, double residual_tol = 1e-10,
                  const stride::linalg::LdltOptions& options = {}) {
  SparseLdlt ldlt(options);
  ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk) << what;
  const LdltStatus st = ldlt.factorize(s.values);
  const Eigen::MatrixXd a = s.dense();
  const Inertia want = dense_inertia(a);
  expect_same_inertia(ldlt.inertia(), want, what);
  EXPECT_EQ(st, want.zero > 0 ? LdltStatus::kSingular : LdltStatus::kOk) << what;
  if (want.zero > 0) return;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd b(s.n);
  for (int i = 0; i < s.n; ++i) b[i] = u(rng);
  Eigen::VectorXd x = b;
  ldlt.solve_refined(x.data(), 5);
  EXPECT_LE(relative_residual(a, x, b), residual_tol) << what;
}

TEST(SparseLdlt, RandomSymmetricIndefiniteMatricesOfSize1To500HaveTheDenseInertia) {
  std::mt19937 rng(20261215);
  int checked = 0;
  for (const int n : {1, 2, 3, 5, 8, 13, 30, 64, 100, 200, 350, 500}) {
    int accepted = 0;
    for (int attempt = 0; attempt < 30 && accepted < 3; ++attempt) {
      Sym s = random_symmetric(n, 4.0, rng);
      // Keep only matrices whose inertia is unambiguous in double precision.
      if (s.rows.empty() || separation(s.dense()) < 1e-9) continue;
      check_matrix(s, "n = " + std::to_string(n) + " attempt " + std::to_string(attempt));
      ++accepted;
    }
    checked += accepted;
  }
  EXPECT_EQ(checked, 36);
}

TEST(SparseLdlt, KktMatricesWithAZeroBlockHaveInertiaNxPlusMMinus) {
  std::mt19937 rng(3);
  for (const auto& [nx, m] :
       std::vector<std::pair<int, int>>{{2, 1}, {10, 4}, {60, 30}, {300, 150}}) {
    const Sym s = random_kkt(nx, m, rng);
    SparseLdlt ldlt;
    ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk);
    expect_same_inertia(ldlt.inertia(), {nx, m, 0}, std::to_string(nx) + "x" + std::to_string(m));
    check_matrix(s, "kkt " + std::to_string(nx));
  }
}

TEST(SparseLdlt, ZeroDiagonalsNeedTwoByTwoPivots) {
  // [[0, 1], [1, 0]] blocks, spread over the matrix and coupled weakly: no 1x1 pivot exists.
  Sym s;
  s.n = 40;
  for (int k = 0; k < 20; ++k) s.add(k, 39 - k, 1.0 + k);
  for (int k = 0; k + 1 < 20; ++k) s.add(k, k + 1, 1e-3);
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk);
  expect_same_inertia(ldlt.inertia(), {20, 20, 0}, "swap blocks");
  EXPECT_GE(ldlt.stats().two_by_two_pivots, 1);
  check_matrix(s, "swap blocks");
}

TEST(SparseLdlt, ARankDeficientJacobianIsReportedSingular) {
  std::mt19937 rng(11);
  Sym s = random_kkt(30, 10, rng);
  // Row 9 of J becomes a copy of row 8: the KKT matrix loses one negative eigenvalue to zero.
  Sym t;
  t.n = s.n;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    if (s.rows[k] == 30 + 9) continue;
    t.add(s.rows[k], s.cols[k], s.values[k]);
    if (s.rows[k] == 30 + 8) t.add(30 + 9, s.cols[k], s.values[k]);
  }
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.analyse(t.n, t.rows, t.cols), LdltStatus::kOk);
  EXPECT_EQ(ldlt.factorize(t.values), LdltStatus::kSingular);
  expect_same_inertia(ldlt.inertia(), {30, 9, 1}, "duplicate row");
  // The system is consistent for a right-hand side in the range: the solve still works.
  const Eigen::MatrixXd a = t.dense();
  Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(t.n, -1, 1);
  const Eigen::VectorXd b = a * x0;
  Eigen::VectorXd x = b;
  ldlt.solve(x.data(), 1, t.n);
  EXPECT_LE(relative_residual(a, x, b), 1e-10);
}

TEST(SparseLdlt, EntriesScaledFrom1eMinus12To1e12KeepTheirInertia) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> e(-6, 6);
  for (int rep = 0; rep < 4; ++rep) {
    Sym s = random_kkt(40, 15, rng);
    std::vector<double> d(s.n);
    for (double& di : d) di = std::pow(10.0, e(rng));  // D A D: entries from 1e-12 to 1e12
    for (std::size_t k = 0; k < s.rows.size(); ++k) s.values[k] *= d[s.rows[k]] * d[s.cols[k]];
    SparseLdlt ldlt;
    ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk) << rep;
    expect_same_inertia(ldlt.inertia(), {40, 15, 0}, "scaled " + std::to_string(rep));
    // The residual of the scaled system, relative to its own scale.
    const Eigen::MatrixXd a = s.dense();
    Eigen::VectorXd b = a * Eigen::VectorXd::Ones(s.n);
    Eigen::VectorXd x = b;
    ldlt.solve_refined(x.data(), 5);
    EXPECT_LE(relative_residual(a, x, b), 1e-10) << rep;
  }
}

TEST(SparseLdlt, DuplicatesAreSummedAndBothTrianglesAreOneEntry) {
  std::mt19937 rng(9);
  const Sym s = random_kkt(20, 8, rng);
  // The same matrix, each entry split into two halves, one given in the upper triangle.
  Sym split;
  split.n = s.n;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    split.rows.push_back(s.rows[k]);
    split.cols.push_back(s.cols[k]);
    split.values.push_back(0.5 * s.values[k]);
    split.rows.push_back(s.cols[k]);
    split.cols.push_back(s.rows[k]);
    split.values.push_back(0.5 * s.values[k]);
  }
  SparseLdlt a, b;
  ASSERT_EQ(a.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  ASSERT_EQ(b.analyse(split.n, split.rows, split.cols), LdltStatus::kOk);
  ASSERT_EQ(a.factorize(s.values), LdltStatus::kOk);
  ASSERT_EQ(b.factorize(split.values), LdltStatus::kOk);
  EXPECT_EQ(a.stats().nnz_a, b.stats().nnz_a);
  Eigen::VectorXd xa = Eigen::VectorXd::Ones(s.n), xb = xa;
  a.solve(xa.data(), 1, s.n);
  b.solve(xb.data(), 1, s.n);
  EXPECT_LE((xa - xb).cwiseAbs().maxCoeff(), 1e-12 * xa.cwiseAbs().maxCoeff());
}

TEST(SparseLdlt, RefactorizingTheSamePatternWithNewValues) {
  std::mt19937 rng(13);
  Sym s = random_kkt(50, 20, rng);
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  std::uniform_real_distribution<double> u(0.5, 2);
  for (int rep = 0; rep < 5; ++rep) {
    for (double& v : s.values) v *= u(rng);
    ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk);
    const Eigen::MatrixXd a = s.dense();
    expect_same_inertia(ldlt.inertia(), dense_inertia(a), "rep " + std::to_string(rep));
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(s.n, 1, 2);
    Eigen::VectorXd x = b;
    ldlt.solve_refined(x.data(), 5);
    EXPECT_LE(relative_residual(a, x, b), 1e-10);
  }
}

TEST(SparseLdlt, SeveralRightHandSidesAtOnce) {
  std::mt19937 rng(17);
  const Sym s = random_kkt(30, 12, rng);
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk);
  const int ld = s.n + 3;
  Eigen::MatrixXd b = Eigen::MatrixXd::Random(ld, 4);
  Eigen::MatrixXd x = b;
  ldlt.solve(x.data(), 4, ld);
  const Eigen::MatrixXd a = s.dense();
  for (int r = 0; r < 4; ++r) {
    EXPECT_LE(relative_residual(a, x.col(r).head(s.n), b.col(r).head(s.n)), 1e-9) << r;
    EXPECT_EQ(x.col(r).tail(3), b.col(r).tail(3)) << "rows past n are not touched";
  }
}

TEST(SparseLdlt, NonFiniteValuesAreAnErrorNotACrash) {
  Sym s;
  s.n = 3;
  s.add(0, 0, 1);
  s.add(1, 1, 2);
  s.add(2, 1, 1);
  s.add(2, 2, 3);
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    std::vector<double> v = s.values;
    v[2] = bad;
    EXPECT_EQ(ldlt.factorize(v), LdltStatus::kNotFinite);
  }
  EXPECT_EQ(ldlt.factorize(s.values), LdltStatus::kOk);
}

TEST(SparseLdlt, BadPatternsAndCallsOutOfOrderAreRefused) {
  SparseLdlt ldlt;
  const std::vector<double> one{1.0};
  EXPECT_EQ(ldlt.factorize(one), LdltStatus::kNotAnalysed);
  const std::vector<int> r{0, 3}, c{0, 0};
  EXPECT_EQ(ldlt.analyse(3, r, c), LdltStatus::kBadPattern);
  const std::vector<int> neg{-1};
  EXPECT_EQ(ldlt.analyse(3, neg, neg), LdltStatus::kBadPattern);
  EXPECT_EQ(ldlt.analyse(-1, {}, {}), LdltStatus::kBadPattern);
  const std::vector<int> z{0};
  ASSERT_EQ(ldlt.analyse(1, z, z), LdltStatus::kOk);
  EXPECT_EQ(ldlt.factorize(std::vector<double>{1.0, 2.0}), LdltStatus::kNotAnalysed);
}

TEST(SparseLdlt, SizesZeroAndOne) {
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.analyse(0, {}, {}), LdltStatus::kOk);
  ASSERT_EQ(ldlt.factorize({}), LdltStatus::kOk);
  expect_same_inertia(ldlt.inertia(), {0, 0, 0}, "n = 0");

  const std::vector<int> z{0};
  ASSERT_EQ(ldlt.analyse(1, z, z), LdltStatus::kOk);
  for (const double v : {-3.0, 0.5}) {
    ASSERT_EQ(ldlt.factorize(std::vector<double>{v}), LdltStatus::kOk);
    expect_same_inertia(ldlt.inertia(), {v > 0 ? 1 : 0, v < 0 ? 1 : 0, 0}, "n = 1");
    double x = 6;
    ldlt.solve(&x, 1, 1);
    EXPECT_DOUBLE_EQ(x, 6 / v);
  }
  EXPECT_EQ(ldlt.factorize(std::vector<double>{0.0}), LdltStatus::kSingular);
  expect_same_inertia(ldlt.inertia(), {0, 0, 1}, "n = 1, zero");
  // A structurally empty diagonal: n = 2 with no entries at all.
  ASSERT_EQ(ldlt.analyse(2, {}, {}), LdltStatus::kOk);
  EXPECT_EQ(ldlt.factorize({}), LdltStatus::kSingular);
  expect_same_inertia(ldlt.inertia(), {0, 0, 2}, "n = 2, empty");
}

TEST(SparseLdlt, AmalgamationDoesNotChangeTheInertiaAndBoundsTheFronts) {
  std::mt19937 rng(21);
  const Sym s = random_kkt(120, 50, rng);
  for (const int nemin : {1, 4, 16, 64}) {
    SparseLdlt ldlt({.amalgamation = nemin});
    ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk);
    expect_same_inertia(ldlt.inertia(), {120, 50, 0}, "nemin " + std::to_string(nemin));
    if (nemin > 1) {
      EXPECT_LT(ldlt.stats().fronts, s.n);
    }
  }
}

TEST(SparseLdlt, EquilibrationOnAndOffGiveTheSameInertiaAndSolution) {
  std::mt19937 rng(23);
  for (int rep = 0; rep < 4; ++rep) {
    const Sym s = random_kkt(60, 25, rng);
    SparseLdlt on({.equilibrate = true}), off({.equilibrate = false});
    ASSERT_EQ(on.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(off.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(on.factorize(s.values), LdltStatus::kOk);
    ASSERT_EQ(off.factorize(s.values), LdltStatus::kOk);
    expect_same_inertia(on.inertia(), off.inertia(), "rep " + std::to_string(rep));
    Eigen::VectorXd x_on = Eigen::VectorXd::LinSpaced(s.n, -1, 1), x_off = x_on;
    on.solve(x_on.data(), 1, s.n);
    off.solve(x_off.data(), 1, s.n);
    EXPECT_LE((x_on - x_off).cwiseAbs().maxCoeff(), 1e-9 * x_off.cwiseAbs().maxCoeff()) << rep;
  }
}

TEST(SparseLdlt, BarrierSizedDiagonalsAreBalancedByEquilibrationNotDelayed) {
  // An interior-point KKT matrix late in a solve: variables at their bounds carry barrier
  // terms of 1e10 on H's diagonal. Unscaled, the constraint columns next to them fail the
  // threshold test and are delayed; equilibrated, they pivot where they are.
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(0, 1);
  for (int rep = 0; rep < 3; ++rep) {
    Sym s = random_kkt(150, 60, rng);
    std::vector<bool> at_bound(150);
    for (int i = 0; i < 150; ++i) at_bound[i] = u(rng) < 0.4;
    for (std::size_t k = 0; k < s.rows.size(); ++k) {
      if (s.rows[k] == s.cols[k] && s.rows[k] < 150 && at_bound[s.rows[k]]) s.values[k] += 1e10;
    }
    SparseLdlt on({.equilibrate = true}), off({.equilibrate = false});
    ASSERT_EQ(on.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(off.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(on.factorize(s.values), LdltStatus::kOk);
    ASSERT_EQ(off.factorize(s.values), LdltStatus::kOk);
    const std::string what = "rep " + std::to_string(rep);
    expect_same_inertia(on.inertia(), {150, 60, 0}, what);
    expect_same_inertia(off.inertia(), {150, 60, 0}, what);
    EXPECT_LE(on.stats().delayed_pivots, off.stats().delayed_pivots) << what;
    const Eigen::MatrixXd a = s.dense();
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(s.n, 1, 2);
    Eigen::VectorXd x = b;
    on.solve_refined(x.data(), 5);
    EXPECT_LE(relative_residual(a, x, b), 1e-10) << what;
  }
}

TEST(SparseLdlt, EquilibrationWarmStartedFromTheLastCallGivesTheSameSolution) {
  // With the warm start, equilibrate() starts from the previous factorization's scaling: the
  // answer to the same matrix may differ in rounding only, whatever was factorized before.
  std::mt19937 rng(31);
  const Sym first = random_kkt(80, 30, rng);
  Sym second = first;
  for (std::size_t k = 0; k < second.values.size(); ++k) second.values[k] *= 1 + 1e3 * (k % 7);
  SparseLdlt fresh, warm;
  ASSERT_EQ(fresh.analyse(first.n, first.rows, first.cols), LdltStatus::kOk);
  ASSERT_EQ(warm.analyse(first.n, first.rows, first.cols), LdltStatus::kOk);
  ASSERT_EQ(warm.factorize(second.values), LdltStatus::kOk);
  ASSERT_EQ(warm.factorize(first.values), LdltStatus::kOk);
  ASSERT_EQ(fresh.factorize(first.values), LdltStatus::kOk);
  expect_same_inertia(warm.inertia(), fresh.inertia(), "warm");
  Eigen::VectorXd x_warm = Eigen::VectorXd::LinSpaced(first.n, 1, 3), x_fresh = x_warm;
  warm.solve(x_warm.data(), 1, first.n);
  fresh.solve(x_fresh.data(), 1, first.n);
  EXPECT_LE((x_warm - x_fresh).cwiseAbs().maxCoeff(), 1e-9 * x_fresh.cwiseAbs().maxCoeff());
}

TEST(SparseLdlt, AColdEquilibrationDoesNotDependOnWhatWasFactorizedBefore) {
  // Without the warm start, from D = 1 at every call: the same matrix gives the same factors,
  // bit for bit.
  std::mt19937 rng(37);
  const Sym first = random_kkt(80, 30, rng);
  Sym second = first;
  for (std::size_t k = 0; k < second.values.size(); ++k) second.values[k] *= 1 + 1e3 * (k % 5);
  const stride::linalg::LdltOptions cold{.equilibration_warm_start = false};
  SparseLdlt fresh(cold), used(cold);
  ASSERT_EQ(fresh.analyse(first.n, first.rows, first.cols), LdltStatus::kOk);
  ASSERT_EQ(used.analyse(first.n, first.rows, first.cols), LdltStatus::kOk);
  ASSERT_EQ(used.factorize(first.values), LdltStatus::kOk);  // the same tree as `fresh`'s
  ASSERT_EQ(used.factorize(second.values), LdltStatus::kOk);
  ASSERT_EQ(used.factorize(first.values), LdltStatus::kOk);
  ASSERT_EQ(fresh.factorize(first.values), LdltStatus::kOk);
  Eigen::VectorXd x_used = Eigen::VectorXd::LinSpaced(first.n, 1, 3), x_fresh = x_used;
  used.solve(x_used.data(), 1, first.n);
  fresh.solve(x_fresh.data(), 1, first.n);
  EXPECT_EQ(x_used, x_fresh);
  EXPECT_EQ(used.stats().delayed_pivots, fresh.stats().delayed_pivots);
}

TEST(SparseLdlt, PairingForLessFillKeepsTheInertiaAndTheResidual) {
  // LdltOptions::pairing_fill_ratio picks another partner for a zero diagonal: the factors
  // change, the inertia and the solution may not. KKT matrices (zero constraint block) and
  // matrices of [[0, 1], [1, 0]]-like couples.
  std::mt19937 rng(41);
  for (const double ratio : {0.1, 0.5, 1.0}) {
    const stride::linalg::LdltOptions options{.pairing_fill_ratio = ratio, .pairing_search = false};
    for (const auto& [nx, m] : std::vector<std::pair<int, int>>{{10, 4}, {60, 30}, {200, 90}}) {
      const Sym s = random_kkt(nx, m, rng);
      SparseLdlt ldlt(options);
      ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
      ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk);
      expect_same_inertia(ldlt.inertia(), {nx, m, 0}, "ratio " + std::to_string(ratio));
      check_matrix(s, "kkt " + std::to_string(nx) + " ratio " + std::to_string(ratio), 1e-10,
                   options);
    }
  }
}

TEST(SparseLdlt, PairingSearchKeepsTheCheapestTreeWhenItSavesEnough) {
  // LdltOptions::pairing_search orders each distinct pairing of the rules 0, 0.05, 0.1, 0.3 and
  // 1 and keeps the cheapest tree if it predicts less than pairing_search_gain times the flops
  // of pairing_fill_ratio's (here 0): with gain 1 always the cheapest, with 0 never another,
  // with the default the cheapest only when it saves enough. The inertia and the solution are
  // those of the matrix whichever tree is kept.
  std::mt19937 rng(47);
  for (const auto& [nx, m] : std::vector<std::pair<int, int>>{{10, 4}, {60, 30}, {200, 90}}) {
    const Sym s = random_kkt(nx, m, rng);
    const std::string what = "kkt " + std::to_string(nx) + " x " + std::to_string(m);
    const std::vector<double> rules{0.0, 0.05, 0.1, 0.3, 1.0};
    std::vector<double> alone_flops;
    for (const double ratio : rules) {
      SparseLdlt alone({.pairing_fill_ratio = ratio, .pairing_search = false});
      ASSERT_EQ(alone.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
      ASSERT_EQ(alone.factorize(s.values), LdltStatus::kOk);
      EXPECT_EQ(alone.stats().pairing_rules_tried, 1) << what;
      alone_flops.push_back(alone.stats().flops_predicted);
    }
    const double first = alone_flops[0];
    const double cheapest = *std::min_element(alone_flops.begin(), alone_flops.end());
    for (const double gain : {1.0, 0.0, stride::linalg::LdltOptions{}.pairing_search_gain}) {
      const stride::linalg::LdltOptions options{.pairing_search_gain = gain};
      SparseLdlt searched(options);
      ASSERT_EQ(searched.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
      ASSERT_EQ(searched.factorize(s.values), LdltStatus::kOk);
      const stride::linalg::LdltStats& st = searched.stats();
      const std::string where = what + " gain " + std::to_string(gain);
      EXPECT_GE(st.pairing_rules_tried, 1) << where;
      EXPECT_LE(st.pairing_rules_tried, 5) << where;
      EXPECT_EQ(st.flops_predicted, cheapest < gain * first ? cheapest : first) << where;
      const auto rule = std::find(rules.begin(), rules.end(), st.pairing_fill_ratio);
      ASSERT_NE(rule, rules.end()) << where;
      EXPECT_EQ(st.flops_predicted, alone_flops[rule - rules.begin()])
          << where << ": the rule reported is the rule of the tree kept";
      expect_same_inertia(searched.inertia(), {nx, m, 0}, where);
      check_matrix(s, where, 1e-10, options);
    }
  }
  // Without a zero diagonal there is nothing to pair and nothing to search.
  const Sym spd = random_kkt(50, 0, rng);
  SparseLdlt plain;
  ASSERT_EQ(plain.analyse(spd.n, spd.rows, spd.cols), LdltStatus::kOk);
  ASSERT_EQ(plain.factorize(spd.values), LdltStatus::kOk);
  EXPECT_EQ(plain.stats().pairing_rules_tried, 0);
}

TEST(SparseLdlt, PredictedFlopsAreThoseOfAFactorizationWithOnly1x1PivotsAndNoDelays) {
  // A positive definite matrix pivots 1x1 in order and delays nothing, so the symbolic phase's
  // prediction (the figure the pairing search compares) is the count of the numeric phase.
  std::mt19937 rng(53);
  for (const int n : {1, 30, 300}) {
    Sym s = random_kkt(n, 0, rng);
    std::uniform_int_distribution<int> pick(0, n - 1);
    for (int k = 0; k < n; ++k) {  // a few couplings beyond the band, kept diagonally dominant
      const int i = pick(rng), j = pick(rng);
      if (i != j) s.add(i, j, 0.1);
    }
    SparseLdlt ldlt;
    ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk);
    ASSERT_EQ(ldlt.stats().delayed_pivots, 0);
    ASSERT_EQ(ldlt.stats().two_by_two_pivots, 0);
    EXPECT_EQ(ldlt.stats().flops, ldlt.stats().flops_predicted) << "n " << n;
  }
}

TEST(SparseLdlt, AWarmPassThatDelaysTooManyPivotsIsRedoneFromAColdScaling) {
  // Unpaired zero diagonals are delayed front after front: with the guard at its floor (16
  // delays) the warm pass stops and the factorization is redone from D = 1, with the same
  // inertia and a solution as good. The redo runs to the end whatever it delays.
  std::mt19937 rng(43);
  const Sym s = random_kkt(400, 200, rng);
  stride::linalg::LdltOptions options{.pair_zero_diagonals = false, .cold_restart_delays = 1e-9};
  SparseLdlt guarded(options);
  ASSERT_EQ(guarded.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  ASSERT_EQ(guarded.factorize(s.values), LdltStatus::kOk);
  ASSERT_GT(guarded.stats().delayed_pivots, 16);  // the redo's own delays, not cut short
  EXPECT_EQ(guarded.stats().cold_restarts, 1);
  expect_same_inertia(guarded.inertia(), {400, 200, 0}, "guarded");
  check_matrix(s, "guarded", 1e-10, options);
  // The default guard (n/2) leaves an ordinary KKT matrix alone.
  SparseLdlt plain;
  ASSERT_EQ(plain.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  ASSERT_EQ(plain.factorize(s.values), LdltStatus::kOk);
  ASSERT_EQ(plain.factorize(s.values), LdltStatus::kOk);
  EXPECT_EQ(plain.stats().cold_restarts, 0);
}

}  // namespace

TEST(SparseLdlt, AnalysingTheSamePatternAgainKeepsTheSymbolicPhaseAndForgetsTheFactors) {
  // A chain of solves of one pattern pays for the ordering and the tree once. After the second
  // analyse() the object behaves as a fresh one that was given the same first matrix: the same
  // factors bit for bit (equilibration from D = 1 again), the same counts.
  std::mt19937 rng(53);
  const Sym first = random_kkt(120, 50, rng);
  Sym other = first;
  for (std::size_t k = 0; k < other.values.size(); ++k) other.values[k] *= 1 + 1e2 * (k % 3);
  SparseLdlt fresh, reused;
  ASSERT_EQ(fresh.analyse(first.n, first.rows, first.cols), LdltStatus::kOk);
  ASSERT_EQ(fresh.factorize(first.values), LdltStatus::kOk);
  ASSERT_EQ(reused.analyse(first.n, first.rows, first.cols), LdltStatus::kOk);
  EXPECT_FALSE(reused.stats().symbolic_reused);
  ASSERT_EQ(reused.factorize(first.values), LdltStatus::kOk);
  ASSERT_EQ(reused.factorize(other.values), LdltStatus::kOk);  // a warm D, other factors
  EXPECT_TRUE(reused.analysed_with(first.n, first.rows, first.cols));
  ASSERT_EQ(reused.analyse(first.n, first.rows, first.cols), LdltStatus::kOk);
  EXPECT_TRUE(reused.stats().symbolic_reused);
  EXPECT_EQ(reused.stats().flops, 0);
  EXPECT_EQ(reused.inertia().positive + reused.inertia().negative, 0);
  ASSERT_EQ(reused.factorize(first.values), LdltStatus::kOk);
  EXPECT_EQ(reused.stats().fronts, fresh.stats().fronts);
  EXPECT_EQ(reused.stats().flops, fresh.stats().flops);
  EXPECT_EQ(reused.stats().delayed_pivots, fresh.stats().delayed_pivots);
  expect_same_inertia(reused.inertia(), fresh.inertia(), "reused");
  Eigen::VectorXd x_reused = Eigen::VectorXd::LinSpaced(first.n, -1, 2), x_fresh = x_reused;
  reused.solve(x_reused.data(), 1, first.n);
  fresh.solve(x_fresh.data(), 1, first.n);
  EXPECT_EQ(x_reused, x_fresh);
}

TEST(SparseLdlt, AKeptTreeServesOtherValuesOfThePatternAndAnotherPatternIsAnalysedAfresh) {
  // The tree was chosen on the first matrix (its zero diagonals and couplings); kept for a
  // matrix of other values, it still gives that matrix's exact inertia and solution. Another
  // pattern (more triplets, the same in another order, another n) is analysed from scratch.
  std::mt19937 rng(59);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto& [nx, m] : std::vector<std::pair<int, int>>{{12, 5}, {90, 40}, {250, 110}}) {
    const std::string what = "kkt " + std::to_string(nx);
    const Sym s = random_kkt(nx, m, rng);
    SparseLdlt ldlt;
    ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk);
    Sym changed = s;
    for (double& v : changed.values) v *= 1 + 0.5 * u(rng);
    ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_TRUE(ldlt.stats().symbolic_reused) << what;
    ASSERT_EQ(ldlt.factorize(changed.values), LdltStatus::kOk);
    const Eigen::MatrixXd a = changed.dense();
    expect_same_inertia(ldlt.inertia(), dense_inertia(a), what);
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(s.n, 1, 2), x = b;
    ldlt.solve_refined(x.data(), 5);
    EXPECT_LE(relative_residual(a, x, b), 1e-10) << what;

    Sym regularized = s;  // delta_c on the constraint block: more triplets
    for (int r = 0; r < m; ++r) regularized.add(nx + r, nx + r, -1e-3 * (1.5 + u(rng)));
    Sym swapped = s;  // the same entries, values arriving in another order
    std::swap(swapped.rows[0], swapped.rows[1]);
    std::swap(swapped.cols[0], swapped.cols[1]);
    EXPECT_FALSE(ldlt.analysed_with(regularized.n, regularized.rows, regularized.cols)) << what;
    EXPECT_FALSE(ldlt.analysed_with(swapped.n, swapped.rows, swapped.cols)) << what;
    EXPECT_FALSE(ldlt.analysed_with(s.n + 1, s.rows, s.cols)) << what;
    ASSERT_EQ(ldlt.analyse(regularized.n, regularized.rows, regularized.cols), LdltStatus::kOk);
    EXPECT_FALSE(ldlt.stats().symbolic_reused) << what;
    check_matrix(regularized, what + " regularized");
    ASSERT_EQ(ldlt.factorize(regularized.values), LdltStatus::kOk);
    expect_same_inertia(ldlt.inertia(), dense_inertia(regularized.dense()), what);
  }
}

// Issue K, linalg at its edges: finite input that turns non-finite inside the factorization is
// an error, never kOk with an inertia read off NaN signs; options out of range are refused.

TEST(SparseLdlt, FiniteDuplicatesThatSumToInfinityAreNotFinite) {
  Sym s;
  s.n = 2;
  s.add(0, 0, 1e308);
  s.add(0, 0, 1e308);  // summed: inf
  s.add(1, 0, 1);
  s.add(1, 1, -1);
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  EXPECT_EQ(ldlt.factorize(s.values), LdltStatus::kNotFinite);
}

TEST(SparseLdlt, AWarmScalingThatOverflowsANewMatrixIsRedoneCold) {
  // The first matrix's entries are ~1e-300: its D is ~1e150. The second's are ~1e300, and
  // D A D warm-started from the first D overflows; scaled from D = 1 it is an ordinary matrix.
  Sym tiny;
  tiny.n = 2;
  tiny.add(0, 0, 2e-300);
  tiny.add(1, 0, 1e-300);
  tiny.add(1, 1, -2e-300);
  Sym huge = tiny;
  huge.values = {2e300, 1e300, -2e300};
  SparseLdlt ldlt({.equilibration_warm_start = true});
  ASSERT_EQ(ldlt.analyse(tiny.n, tiny.rows, tiny.cols), LdltStatus::kOk);
  ASSERT_EQ(ldlt.factorize(tiny.values), LdltStatus::kOk);
  expect_same_inertia(ldlt.inertia(), {1, 1, 0}, "tiny");
  ASSERT_EQ(ldlt.factorize(huge.values), LdltStatus::kOk);
  expect_same_inertia(ldlt.inertia(), {1, 1, 0}, "huge after tiny");
  Eigen::VectorXd b(2);
  b << 1e300, -1e300;
  Eigen::VectorXd x = b;
  ldlt.solve(x.data(), 1, 2);
  EXPECT_LE(relative_residual(huge.dense(), x, b), 1e-14);
}

TEST(SparseLdlt, APivotThatOverflowsWithoutScalingIsNotFinite) {
  // Unscaled, either diagonal 2e293 passes u = 1e-8 against 1e301 as a 1x1 pivot, and the
  // update of the other, 2e293 - 1e602 / 2e293, overflows: its sign would be a guess.
  // Equilibrated, the same matrix factorizes.
  Sym s;
  s.n = 2;
  s.add(0, 0, 2e293);
  s.add(1, 0, 1e301);
  s.add(1, 1, 2e293);
  SparseLdlt unscaled({.equilibrate = false});
  ASSERT_EQ(unscaled.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  EXPECT_EQ(unscaled.factorize(s.values), LdltStatus::kNotFinite);
  SparseLdlt scaled;
  ASSERT_EQ(scaled.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  ASSERT_EQ(scaled.factorize(s.values), LdltStatus::kOk);
  expect_same_inertia(scaled.inertia(), {1, 1, 0}, "equilibrated");
}

TEST(SparseLdlt, ATwoByTwoPivotWhoseDeterminantOverflowsIsInvertedInUnitsOfItsLargestEntry) {
  // [1e-300 1e200; 1e200 1]: the determinant 1e-300 - 1e400 overflows, and its inverse used to
  // be zeros (then reported kNotFinite). In units of 1e200 it is -1: the block is inverted
  // there, unscaled as well as equilibrated.
  Sym s;
  s.n = 2;
  s.add(0, 0, 1e-300);
  s.add(1, 0, 1e200);
  s.add(1, 1, 1);
  for (const bool equilibrate : {false, true}) {
    SparseLdlt ldlt({.equilibrate = equilibrate});
    ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk) << equilibrate;
    expect_same_inertia(ldlt.inertia(), {1, 1, 0}, "2x2");
    // A x = (1e200, 1) has the solution x = (0, 1).
    std::vector<double> x{1e200, 1};
    ldlt.solve(x.data(), 1, 2);
    EXPECT_NEAR(x[0], 0.0, 1e-199) << equilibrate;
    EXPECT_NEAR(x[1], 1.0, 1e-15) << equilibrate;
  }
}

TEST(SparseLdlt, OptionsOutOfRangeAreRefusedNamingTheField) {
  using stride::linalg::LdltOptions;
  EXPECT_EQ(stride::linalg::ldlt_options_error({}), "");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<LdltOptions, std::string>> bad{
      {{.pivot_tolerance = 0.7}, "pivot_tolerance"},
      {{.pivot_tolerance = nan}, "pivot_tolerance"},
      {{.zero_pivot_tolerance = -1}, "zero_pivot_tolerance"},
      {{.amalgamation = 0}, "amalgamation"},
      {{.pairing_fill_ratio = 1.5}, "pairing_fill_ratio"},  // wrote partner[-1] before
      {{.pairing_search_gain = -0.1}, "pairing_search_gain"},
      {{.equilibration_sweeps = -1}, "equilibration_sweeps"},
      {{.equilibration_tolerance = 0.5}, "equilibration_tolerance"},
      {{.cold_restart_delays = -1}, "cold_restart_delays"},
  };
  std::mt19937 rng(61);
  const Sym s = random_kkt(20, 8, rng);
  for (const auto& [options, field] : bad) {
    const std::string e = stride::linalg::ldlt_options_error(options);
    EXPECT_NE(e.find("LdltOptions::" + field + " = "), std::string::npos) << e;
    EXPECT_NE(e.find("allowed"), std::string::npos) << e;
    SparseLdlt ldlt(options);
    EXPECT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kBadOptions) << field;
    EXPECT_EQ(ldlt.factorize(s.values), LdltStatus::kNotAnalysed) << field;
  }
  // A tolerance set out of range after the analysis is refused at the factorization.
  SparseLdlt later;
  ASSERT_EQ(later.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  later.set_pivot_tolerance(2);
  EXPECT_EQ(later.factorize(s.values), LdltStatus::kBadOptions);
  later.set_pivot_tolerance(1e-6);
  EXPECT_EQ(later.factorize(s.values), LdltStatus::kOk);
  // The largest fill ratio allowed, 1, pairs each zero diagonal with its largest coupling.
  check_matrix(s, "fill ratio 1", 1e-10, {.pairing_fill_ratio = 1, .pairing_search = false});
}

TEST(SparseLdlt, TheLargestFrontIsTheOneFactorizedDelaysIncluded) {
  // Unpaired zero diagonals are delayed up the tree: the fronts that receive them are larger
  // than the symbolic phase predicted. Without delays the two agree.
  std::mt19937 rng(67);
  const Sym s = random_kkt(200, 100, rng);
  SparseLdlt delaying({.pair_zero_diagonals = false, .equilibration_warm_start = false});
  ASSERT_EQ(delaying.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  ASSERT_EQ(delaying.factorize(s.values), LdltStatus::kOk);
  ASSERT_GT(delaying.stats().delayed_pivots, 0);
  EXPECT_GT(delaying.stats().largest_front, delaying.stats().largest_front_predicted);
  const Sym spd = random_kkt(200, 0, rng);
  SparseLdlt plain;
  ASSERT_EQ(plain.analyse(spd.n, spd.rows, spd.cols), LdltStatus::kOk);
  ASSERT_EQ(plain.factorize(spd.values), LdltStatus::kOk);
  ASSERT_EQ(plain.stats().delayed_pivots, 0);
  EXPECT_EQ(plain.stats().largest_front, plain.stats().largest_front_predicted);
}

TEST(SparseLdlt, MatricesAbove600RowsHaveTheDenseInertia) {
  // Larger fronts and deeper trees than the other random tests reach.
  std::mt19937 rng(71);
  for (const int n : {700, 1000}) {
    check_matrix(random_symmetric(n, 4, rng), "random n " + std::to_string(n), 1e-9);
  }
  check_matrix(random_kkt(600, 300, rng), "kkt 600 x 300");
}

TEST(SparseLdlt, AnArrowMatrixDelaysEveryLeafToTheRootAndKeepsItsInertia) {
  // Small diagonals of both signs, each coupled only to the last row: with u = 0.1 no leaf can
  // pivot (|d| < u |b|), so every column is delayed into the root, which then holds them all.
  const int n = 200;
  Sym s;
  s.n = n;
  for (int i = 0; i + 1 < n; ++i) {
    s.add(i, i, (i % 2 ? 1e-3 : -1e-3) * (1 + 0.001 * i));
    s.add(n - 1, i, 1 + 0.01 * i);
  }
  s.add(n - 1, n - 1, 2);
  const stride::linalg::LdltOptions options{.pivot_tolerance = 0.1, .amalgamation = 1};
  SparseLdlt ldlt(options);
  ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
  ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk);
  EXPECT_GE(ldlt.stats().delayed_pivots, n / 2);
  EXPECT_GT(ldlt.stats().largest_front, ldlt.stats().largest_front_predicted);
  check_matrix(s, "arrow", 1e-10, options);
}

TEST(SparseLdlt, TheIpoptBackendsTolerancesKeepTheDenseInertia) {
  // Under Ipopt stride factorizes with u = 1e-6 and zero pivots below 1e-20 (backends/), not
  // with these defaults: nonsingular matrices keep their inertia and residual there too.
  const stride::linalg::LdltOptions backend{.pivot_tolerance = 1e-6, .zero_pivot_tolerance = 1e-20};
  std::mt19937 rng(73);
  for (const int n : {5, 40, 300}) {
    check_matrix(random_kkt(n, n / 2, rng), "kkt " + std::to_string(n), 1e-10, backend);
    const Sym s = random_symmetric(n, 3, rng);
    if (separation(s.dense()) > 1e-8) {
      check_matrix(s, "random " + std::to_string(n), 1e-9, backend);
    }
  }
}

TEST(SparseLdlt, AMatrixNearTheBottomOfTheDoubleRangeFactorizesWithoutEquilibration) {
  // Without equilibration the pivot tests see the entries as given: a nonsingular matrix whose
  // entries' products underflow (1e-170 squared is 0) came back kNotFinite, its 2x2 blocks
  // judged singular and a zero forced as a 1x1 pivot. It keeps its dense inertia now.
  std::mt19937 rng(31);
  const stride::linalg::LdltOptions raw{.pivot_tolerance = 0.5, .equilibrate = false};
  for (const double scale : {1e-160, 1e-170, 1e-200}) {
    Sym s;
    s.n = 2;
    s.add(1, 0, scale);  // [0 s; s 0]
    SparseLdlt ldlt(raw);
    ASSERT_EQ(ldlt.analyse(s.n, s.rows, s.cols), LdltStatus::kOk);
    ASSERT_EQ(ldlt.factorize(s.values), LdltStatus::kOk) << scale;
    expect_same_inertia(ldlt.inertia(), {1, 1, 0}, "[0 s; s 0]");
    Sym r = random_symmetric(40, 3, rng);
    const Inertia want = dense_inertia(r.dense());
    if (want.zero > 0) continue;
    for (double& v : r.values) v *= scale;
    SparseLdlt big(raw);
    ASSERT_EQ(big.analyse(r.n, r.rows, r.cols), LdltStatus::kOk);
    ASSERT_EQ(big.factorize(r.values), LdltStatus::kOk) << scale;
    expect_same_inertia(big.inertia(), want, "random 40 scaled");
  }
}

TEST(SparseLdlt, TheBackendsZeroToleranceCountsRoundoffPivotsOfARankDeficientJacobianAsNonzero) {
  // What the choice of 1e-20 under Ipopt means (backends/solver.hpp, kStrideZeroPivotTolerance;
  // docs/experiments.md): J of full row rank but for one row, 0.7 times another. The pivot that
  // should be zero is roundoff, ~1e-16 of its column: at 1e-20 it counts with its sign, so the
  // matrix comes back kOk, regular to Ipopt (no constraint perturbation), with the inertia of a
  // full-rank J (nx, m, 0) or one positive too many (which Ipopt corrects); at 1e-13 it is the
  // zero it is, with the dense inertia. Never anything else: no lost positive eigenvalue.
  int regular = 0, positive_extra = 0;
  for (int seed = 0; seed < 40; ++seed) {
    std::mt19937 rng(100 + seed);
    const int nx = 20 + seed % 30, m = 5 + seed % 10;
    const Sym s = random_kkt(nx, m, rng);
    Sym t;
    t.n = s.n;
    for (std::size_t k = 0; k < s.rows.size(); ++k) {
      if (s.rows[k] == nx + m - 1) continue;
      t.add(s.rows[k], s.cols[k], s.values[k]);
      if (s.rows[k] == nx + m - 2) t.add(nx + m - 1, s.cols[k], 0.7 * s.values[k]);
    }
    const std::string what = "seed " + std::to_string(seed);
    ASSERT_EQ(dense_inertia(t.dense()).zero, 1) << what;
    for (const double zero_tolerance : {1e-20, 1e-13}) {
      SparseLdlt ldlt({.pivot_tolerance = 1e-6, .zero_pivot_tolerance = zero_tolerance});
      ASSERT_EQ(ldlt.analyse(t.n, t.rows, t.cols), LdltStatus::kOk) << what;
      const LdltStatus st = ldlt.factorize(t.values);
      const Inertia in = ldlt.inertia();
      if (zero_tolerance == 1e-13) {
        EXPECT_EQ(st, LdltStatus::kSingular) << what;
        expect_same_inertia(in, {nx, m - 1, 1}, what);
      } else if (st == LdltStatus::kOk) {
        ASSERT_EQ(in.zero, 0) << what;
        ASSERT_TRUE((in.positive == nx && in.negative == m) ||
                    (in.positive == nx + 1 && in.negative == m - 1))
            << what << ": " << in.positive << " " << in.negative;
        (in.positive == nx ? regular : positive_extra) += 1;
      } else {
        EXPECT_EQ(st, LdltStatus::kSingular) << what;  // an exact zero now and then
        expect_same_inertia(in, {nx, m - 1, 1}, what);
      }
    }
  }
  EXPECT_GE(regular + positive_extra, 30);  // at 1e-20 most come back kOk
}
