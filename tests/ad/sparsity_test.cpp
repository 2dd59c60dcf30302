// Jacobian and Hessian sparsity patterns exact on functions of known structure (nothing missing,
// nothing spurious), and the colourings that compress them.

#include "stride/ad/sparsity.hpp"

#include <gtest/gtest.h>

#include <random>

#include "stride/ad/coloring.hpp"
#include "stride/ad/recorder.hpp"

namespace stride::ad {
namespace {

using Entries = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

SparsityPattern pattern(std::size_t r, std::size_t c, Entries e) {
  return SparsityPattern::from_entries(r, c, std::move(e));
}

constexpr std::uint32_t kN = 12;

Tape banded() {  // y_i = x_{i-1} x_i + sin(x_{i+1})
  return record(kN, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    std::vector<Var> y(kN);
    for (std::uint32_t i = 0; i < kN; ++i) {
      Var yi = 0.0;
      if (i > 0) yi += x[i - 1] * x[i];
      if (i + 1 < kN) yi += sin(x[i + 1]);
      if (i == 0) yi += x[0];
      y[i] = yi;
    }
    return y;
  });
}

TEST(Sparsity, BandedIsExact) {
  const Tape t = banded();
  Entries jac, hes;
  for (std::uint32_t i = 0; i < kN; ++i) {
    if (i > 0) jac.emplace_back(i, i - 1);
    jac.emplace_back(i, i);
    if (i + 1 < kN) jac.emplace_back(i, i + 1);
    if (i > 0) hes.emplace_back(i, i - 1);
    if (i > 0) hes.emplace_back(i, i);  // sin(x_i) appears in y_{i-1}
  }
  EXPECT_EQ(jacobian_sparsity(t), pattern(kN, kN, jac));
  const SparsityPattern h = hessian_sparsity(t);
  EXPECT_EQ(h, pattern(kN, kN, hes));
  const Coloring cols = color_jacobian_columns(jacobian_sparsity(t));
  EXPECT_EQ(cols.num_colors, 3u);
  EXPECT_TRUE(is_column_orthogonal(jacobian_sparsity(t), cols));
  const Coloring star = star_color(h);
  EXPECT_TRUE(is_star_coloring(h, star));
  EXPECT_EQ(star.num_colors, 3u);  // the optimum for a path
}

TEST(Sparsity, ArrowheadIsExactAndStarColoredWithTwoColors) {
  const Tape t = record(kN, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    Var f = 0.0;
    for (std::uint32_t i = 1; i < kN; ++i) f += x[0] * sin(x[i]);
    return std::vector<Var>{f};
  });
  Entries jac, hes;
  for (std::uint32_t i = 0; i < kN; ++i) jac.emplace_back(0, i);
  for (std::uint32_t i = 1; i < kN; ++i) {
    hes.emplace_back(i, 0);
    hes.emplace_back(i, i);
  }
  EXPECT_EQ(jacobian_sparsity(t), pattern(1, kN, jac));
  const SparsityPattern h = hessian_sparsity(t);
  EXPECT_EQ(h, pattern(kN, kN, hes));  // no (0, 0): f is linear in x_0
  const Coloring star = star_color(h);
  EXPECT_TRUE(is_star_coloring(h, star));
  EXPECT_EQ(star.num_colors, 2u);
  EXPECT_EQ(color_jacobian_rows(jacobian_sparsity(t)).num_colors, 1u);
}

TEST(Sparsity, BlockDiagonalIsExact) {
  const Tape t = record(kN, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    std::vector<Var> y;
    for (std::uint32_t b = 0; b < kN / 2; ++b) y.push_back(exp(x[2 * b] * x[2 * b + 1]));
    return y;
  });
  Entries jac, hes;
  for (std::uint32_t b = 0; b < kN / 2; ++b) {
    jac.emplace_back(b, 2 * b);
    jac.emplace_back(b, 2 * b + 1);
    hes.emplace_back(2 * b, 2 * b);
    hes.emplace_back(2 * b + 1, 2 * b);
    hes.emplace_back(2 * b + 1, 2 * b + 1);
  }
  EXPECT_EQ(jacobian_sparsity(t), pattern(kN / 2, kN, jac));
  const SparsityPattern h = hessian_sparsity(t);
  EXPECT_EQ(h, pattern(kN, kN, hes));
  const Coloring star = star_color(h);
  EXPECT_TRUE(is_star_coloring(h, star));
  EXPECT_EQ(star.num_colors, 2u);
  EXPECT_EQ(color_jacobian_columns(jacobian_sparsity(t)).num_colors, 2u);
}

TEST(Sparsity, DenseIsExact) {
  const Tape t = record(6, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    Var s = 0.0;
    for (const auto& xi : x) s += xi;
    return std::vector<Var>{square(s)};
  });
  Entries hes;
  for (std::uint32_t i = 0; i < 6; ++i) {
    for (std::uint32_t j = 0; j <= i; ++j) hes.emplace_back(i, j);
  }
  const SparsityPattern h = hessian_sparsity(t);
  EXPECT_EQ(h, pattern(6, 6, hes));
  EXPECT_EQ(star_color(h).num_colors, 6u);
}

TEST(Sparsity, OutputsThatDependOnNothingAndInputsNothingDependsOn) {
  const Tape t = record(4, 1, [](const std::vector<Var>& x, const std::vector<Var>& p) {
    return std::vector<Var>{x[0] * x[2], Var(3.0), p[0] * 2.0, x[2] + 1.0};
  });
  EXPECT_EQ(jacobian_sparsity(t), pattern(4, 4, {{0, 0}, {0, 2}, {3, 2}}));
  EXPECT_EQ(hessian_sparsity(t), pattern(4, 4, {{2, 0}}));
}

TEST(Sparsity, ConditionsAndSignAreNotDependencies) {
  const Tape t = record(4, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    return std::vector<Var>{if_else(greater(x[0] * x[1], Var(0.0)), x[2], x[3]), abs(x[0]) * x[1],
                            sign(x[2]) * x[3]};
  });
  EXPECT_EQ(jacobian_sparsity(t), pattern(3, 4, {{0, 2}, {0, 3}, {1, 0}, {1, 1}, {2, 3}}));
  EXPECT_EQ(hessian_sparsity(t), pattern(4, 4, {{1, 0}}));
}

TEST(Sparsity, NonlinearFunctionsOfParametersAddNoEntries) {
  const Tape t = record(2, 2, [](const std::vector<Var>& x, const std::vector<Var>& p) {
    return std::vector<Var>{exp(p[0] * p[1]) * x[0] + sin(p[1]) * x[1]};
  });
  EXPECT_EQ(hessian_sparsity(t).nnz(), 0u);
  EXPECT_EQ(jacobian_sparsity(t).nnz(), 2u);
}

TEST(Coloring, StarColoringIsValidOnRandomGraphs) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 60; ++trial) {
    const std::uint32_t n = 5 + rng() % 40;
    std::bernoulli_distribution edge(0.02 + 0.3 * (trial % 5) / 5.0);
    Entries e;
    for (std::uint32_t i = 0; i < n; ++i) {
      e.emplace_back(i, i);
      for (std::uint32_t j = 0; j < i; ++j) {
        if (edge(rng)) e.emplace_back(i, j);
      }
    }
    const SparsityPattern lower = SparsityPattern::from_entries(n, n, e);
    const Coloring c = star_color(lower);
    ASSERT_TRUE(is_star_coloring(lower, c)) << "trial " << trial;
    // Direct recovery must find every entry.
    const HessianRecovery r = star_recovery(lower, c);
    EXPECT_EQ(r.row.size(), lower.nnz());
    const Coloring cols = color_jacobian_columns(lower);
    EXPECT_TRUE(is_column_orthogonal(lower, cols));
  }
}

TEST(Coloring, CheckersRejectBadColorings) {
  const SparsityPattern path =
      SparsityPattern::from_entries(4, 4, {{1, 0}, {2, 1}, {3, 2}, {0, 0}, {1, 1}, {2, 2}, {3, 3}});
  Coloring two{{0, 1, 0, 1}, 2};  // proper, but the path itself is bicoloured
  EXPECT_FALSE(is_star_coloring(path, two));
  Coloring clash{{0, 0, 1, 2}, 3};
  EXPECT_FALSE(is_star_coloring(path, clash));
  EXPECT_FALSE(is_column_orthogonal(path, Coloring{{0, 0, 0, 0}, 1}));
}

}  // namespace
}  // namespace stride::ad
