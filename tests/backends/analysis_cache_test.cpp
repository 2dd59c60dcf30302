// backends::AnalysisCache, the store behind SolveOptions::analysis_cache: one solver per
// pattern and options, the oldest dropped beyond its capacity, a solver taken only by a request
// of exactly its pattern and options.

#include "analysis_cache.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace stride::backends {
namespace {

/// An analysed and factorized solver of the n x n tridiagonal pattern (diagonal 4, off -1).
std::unique_ptr<linalg::SparseLdlt> tridiagonal(int n, linalg::LdltOptions options = {}) {
  std::vector<int> rows, cols;
  std::vector<double> values;
  for (int i = 0; i < n; ++i) {
    rows.push_back(i);
    cols.push_back(i);
    values.push_back(4);
    if (i + 1 < n) {
      rows.push_back(i + 1);
      cols.push_back(i);
      values.push_back(-1);
    }
  }
  auto s = std::make_unique<linalg::SparseLdlt>(options);
  EXPECT_EQ(s->analyse(n, rows, cols), linalg::LdltStatus::kOk);
  EXPECT_EQ(s->factorize(values), linalg::LdltStatus::kOk);
  return s;
}

std::vector<int> tridiagonal_rows(int n) {
  std::vector<int> r;
  for (int i = 0; i < n; ++i) {
    r.push_back(i);
    if (i + 1 < n) r.push_back(i + 1);
  }
  return r;
}

std::vector<int> tridiagonal_cols(int n) {
  std::vector<int> c;
  for (int i = 0; i < n; ++i) {
    c.push_back(i);
    if (i + 1 < n) c.push_back(i);
  }
  return c;
}

TEST(AnalysisCache, KeepsOneSolverPerPatternAndHandsItOnlyToTheSamePatternAndOptions) {
  // Ipopt analyses its restoration system at every entry into restoration: the copies must
  // not push the other grids' solvers out.
  AnalysisCache cache;
  cache.put(tridiagonal(5));
  cache.put(tridiagonal(5));
  cache.put(tridiagonal(5));
  EXPECT_EQ(cache.size(), 1u);
  linalg::LdltOptions other;
  other.amalgamation = 4;
  EXPECT_EQ(cache.take(5, tridiagonal_rows(5), tridiagonal_cols(5), other), nullptr);
  EXPECT_EQ(cache.take(6, tridiagonal_rows(6), tridiagonal_cols(6), {}), nullptr);
  linalg::LdltOptions tighter;
  tighter.pivot_tolerance = 0.1;  // the pivot tolerance is each factorization's own
  auto taken = cache.take(5, tridiagonal_rows(5), tridiagonal_cols(5), tighter);
  ASSERT_NE(taken, nullptr);
  EXPECT_EQ(taken->options().pivot_tolerance, 0.1);
  EXPECT_EQ(cache.size(), 0u);
  cache.put(tridiagonal(5, other));  // other options: another entry
  cache.put(std::move(taken));
  EXPECT_EQ(cache.size(), 2u);
}

TEST(AnalysisCache, BeyondItsCapacityTheOldestGoes) {
  AnalysisCache cache;
  const int extra = 2;
  for (int n = 1; n <= static_cast<int>(AnalysisCache::kCapacity) + extra; ++n) {
    cache.put(tridiagonal(n));
  }
  EXPECT_EQ(cache.size(), AnalysisCache::kCapacity);
  EXPECT_EQ(cache.take(1, tridiagonal_rows(1), tridiagonal_cols(1), {}), nullptr);
  EXPECT_EQ(cache.take(2, tridiagonal_rows(2), tridiagonal_cols(2), {}), nullptr);
  EXPECT_NE(cache.take(3, tridiagonal_rows(3), tridiagonal_cols(3), {}), nullptr);
}

}  // namespace
}  // namespace stride::backends
