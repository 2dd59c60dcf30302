// The definition behind SolveOptions::analysis_cache: stride's linear solvers kept between
// solves, each with the symbolic analysis of the pattern it last factorized. Private to
// backends/.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <span>

#include "stride/backends/solver.hpp"
#include "stride/linalg/sparse_ldlt.hpp"

namespace stride::backends {

class AnalysisCache {
 public:
  /// A kept solver that last analysed exactly this pattern with these options (the pivot
  /// tolerance aside: every factorization sets its own), taken out of the cache; null if none.
  std::unique_ptr<linalg::SparseLdlt> take(int n, std::span<const int> rows,
                                           std::span<const int> cols,
                                           const linalg::LdltOptions& options);
  /// Keeps `solver` for a later take(), unless one of the same pattern and options is kept
  /// already; beyond kCapacity the oldest kept is dropped.
  void put(std::unique_ptr<linalg::SparseLdlt> solver);
  std::size_t size() const;

  /// An auto run meets four patterns (N/4 and N, each with its restoration phase's; one solver
  /// kept per pattern): two more leave room for a chain on other grids.
  static constexpr std::size_t kCapacity = 6;

 private:
  mutable std::mutex mutex_;
  std::deque<std::unique_ptr<linalg::SparseLdlt>> kept_;
};

}  // namespace stride::backends
