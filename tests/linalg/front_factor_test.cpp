// The dense front kernel on its own (linalg/src/front_factor.hpp): the Bunch-Kaufman choice a
// root front falls back on when no pivot passes the threshold test, and 2x2 pivots of either
// determinant sign, each checked by rebuilding the front from L and D and against a dense
// eigen-decomposition.
//
// Through SparseLdlt the fallback is out of reach for finite input: with u <= 0.5 the column
// holding a root front's largest entry always passes the 1x1 or the 2x2 test. Here the kernel is
// called with u = 1, where the test fails often, so each of Bunch-Kaufman's branches is taken.

#include "front_factor.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using stride::linalg::detail::factor_front;
using stride::linalg::detail::FrontCounts;
using stride::linalg::detail::Pivot;

struct Factored {
  FrontCounts counts;
  Eigen::MatrixXd rebuilt;   // P A Pᵀ rebuilt as L D Lᵀ, in the front's final order
  Eigen::MatrixXd permuted;  // P A Pᵀ from the input
  std::vector<Pivot> pivots;
};

/// Factorizes the whole of `a` as one root front (every column fully summed, must finish).
Factored factor_root(const Eigen::MatrixXd& a, double u) {
  const int m = static_cast<int>(a.rows());
  std::vector<double> front(static_cast<std::size_t>(m) * m, 0.0);
  for (int j = 0; j < m; ++j) {
    for (int i = j; i < m; ++i) front[i + static_cast<std::size_t>(j) * m] = a(i, j);
  }
  std::vector<int> index(m);
  for (int i = 0; i < m; ++i) index[i] = i;
  std::vector<double> zero_threshold(m, 0.0);
  std::vector<double> work(2 * static_cast<std::size_t>(m) + 1);
  Factored out;
  out.counts = factor_front({front.data(), m, m, m, index.data(), zero_threshold.data()}, u,
                            /*must_finish=*/true, out.pivots, work.data());
  Eigen::MatrixXd l = Eigen::MatrixXd::Identity(m, m), d = Eigen::MatrixXd::Zero(m, m);
  const double unit = a.cwiseAbs().maxCoeff();
  for (int j = 0; j < m; ++j) {
    for (int i = j + 1; i < m; ++i) l(i, j) = front[i + static_cast<std::size_t>(j) * m];
  }
  for (int k = 0; k < m; ++k) {
    const Pivot& p = out.pivots[k];
    if (p.kind == Pivot::kOne) {
      d(k, k) = 1 / p.inv11;
    } else if (p.kind == Pivot::kFirstOfTwo) {
      // Inverted in units of the matrix's largest entry, as the kernel does (no overflow).
      Eigen::Matrix2d inv;
      inv << p.inv11, p.inv21, p.inv21, p.inv22;
      d.block<2, 2>(k, k) = (inv * unit).inverse() * unit;
    }
  }
  out.rebuilt = l * d * l.transpose();
  out.permuted.resize(m, m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) out.permuted(i, j) = a(index[i], index[j]);
  }
  return out;
}

void expect_dense_inertia(const FrontCounts& c, const Eigen::MatrixXd& a, const std::string& what) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  int positive = 0;
  for (int i = 0; i < ev.size(); ++i) positive += ev[i] > 0;
  EXPECT_EQ(c.positive, positive) << what;
  EXPECT_EQ(c.negative, ev.size() - positive) << what;
  EXPECT_EQ(c.zero, 0) << what;
}

TEST(FrontFactor, ARootFrontWithNoAcceptablePivotTakesBunchKaufmansChoiceAndStaysExact) {
  // Dense random matrices with small diagonals: with u = 1 a 1x1 pivot passes only where the
  // diagonal is its column's largest entry, so most root fronts force some pivots.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> uniform(-1, 1);
  int forced = 0, forced_fronts = 0, two_by_two = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int m = 2 + trial % 11;
    Eigen::MatrixXd a(m, m);
    for (int j = 0; j < m; ++j) {
      for (int i = j; i < m; ++i) a(i, j) = a(j, i) = uniform(rng) * (i == j ? 0.3 : 1.0);
    }
    const std::string what = "trial " + std::to_string(trial);
    const Factored f = factor_root(a, 1.0);
    ASSERT_FALSE(f.counts.not_finite) << what;
    EXPECT_EQ(f.counts.eliminated, m) << what;  // a root finishes whatever the test says
    expect_dense_inertia(f.counts, a, what);
    EXPECT_LE((f.rebuilt - f.permuted).cwiseAbs().maxCoeff(), 1e-12 * a.cwiseAbs().maxCoeff())
        << what;
    forced += f.counts.forced;
    forced_fronts += f.counts.forced > 0;
    two_by_two += f.counts.two_by_two;
  }
  EXPECT_GE(forced_fronts, 30);  // the fallback was the usual path here, not an accident
  EXPECT_GT(forced, forced_fronts);
  EXPECT_GT(two_by_two, 0);
}

TEST(FrontFactor, BunchKaufmansTwoByTwoIsTakenWhereNeitherColumnCanPivotAlone) {
  // With u = 1 no diagonal passes (each is below its column's largest entry 0.8), nor does a
  // 2x2 block with its largest partner; Bunch-Kaufman takes the first column with the third as
  // a 2x2 pivot, and the last column is left alone.
  Eigen::MatrixXd a(3, 3);
  a << 0.5, 0.8, 0.8,  //
      0.8, 0.5, 0.5,   //
      0.8, 0.5, 0.3;
  const Factored f = factor_root(a, 1.0);
  EXPECT_EQ(f.counts.forced, 1);
  EXPECT_EQ(f.pivots[0].kind, Pivot::kFirstOfTwo);
  EXPECT_EQ(f.counts.two_by_two, 1);
  expect_dense_inertia(f.counts, a, "3x3");
  EXPECT_LE((f.rebuilt - f.permuted).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(FrontFactor, TwoByTwoPivotsOfPositiveDeterminantCountTwoOfTheTracesSign) {
  // [1 3; 3 10]: the diagonal 1 fails u = 0.5 against 3, the block passes (det = 1 > 0), and
  // both of its eigenvalues are positive; negated, both are negative. A small coupling to a
  // third row keeps the block inside a larger front.
  for (const double sign : {1.0, -1.0}) {
    Eigen::MatrixXd a(3, 3);
    a << 1, 3, 0.01,  //
        3, 10, 0.02,  //
        0.01, 0.02, -4;
    a.topLeftCorner<2, 2>() *= sign;
    const Factored f = factor_root(a, 0.5);
    const std::string what = sign > 0 ? "positive block" : "negative block";
    EXPECT_EQ(f.counts.two_by_two, 1) << what;
    EXPECT_EQ(f.counts.forced, 0) << what;
    EXPECT_EQ(f.pivots[0].kind, Pivot::kFirstOfTwo) << what;
    expect_dense_inertia(f.counts, a, what);
    EXPECT_EQ(f.counts.positive, sign > 0 ? 2 : 0) << what;
    EXPECT_LE((f.rebuilt - f.permuted).cwiseAbs().maxCoeff(), 1e-13) << what;
  }
}

TEST(FrontFactor, PivotTestsJudgeAFrontNearTheBottomOfTheDoubleRangeByItsShape) {
  // [0 s; s 0] with s = 1e-200 is nonsingular with inertia (1, 1), but s^2 underflows to 0: a
  // test on unscaled products saw a singular 2x2 block, forced a 1x1 pivot of 0 and reported an
  // infinite pivot. Scaled by a power of two, the block passes as [0 1; 1 0] does.
  for (const double s : {1.0, 1e-160, 1e-200, 1e-300}) {
    Eigen::MatrixXd a(2, 2);
    a << 0, s, s, 0;
    const Factored f = factor_root(a, 0.5);
    const std::string what = "s = " + std::to_string(std::log10(s));
    EXPECT_FALSE(f.counts.not_finite) << what;
    EXPECT_EQ(f.counts.forced, 0) << what;
    EXPECT_EQ(f.counts.two_by_two, 1) << what;
    EXPECT_EQ(f.counts.positive, 1) << what;
    EXPECT_EQ(f.counts.negative, 1) << what;
    EXPECT_LE((f.rebuilt - f.permuted).cwiseAbs().maxCoeff(), 1e-15 * s) << what;
  }
  // A random 12 x 12 front scaled by 1e-170 pivots exactly as the unscaled one.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::MatrixXd a(12, 12);
  for (int j = 0; j < 12; ++j) {
    for (int i = j; i < 12; ++i) a(i, j) = a(j, i) = uniform(rng) * (i == j ? 0.1 : 1.0);
  }
  const Factored unit = factor_root(a, 0.5), tiny = factor_root(1e-170 * a, 0.5);
  EXPECT_EQ(tiny.counts.two_by_two, unit.counts.two_by_two);
  EXPECT_EQ(tiny.counts.forced, 0);
  EXPECT_EQ(tiny.counts.positive, unit.counts.positive);
  EXPECT_EQ(tiny.counts.negative, unit.counts.negative);
  for (std::size_t k = 0; k < unit.pivots.size(); ++k)
    EXPECT_EQ(tiny.pivots[k].kind, unit.pivots[k].kind);
}

}  // namespace
