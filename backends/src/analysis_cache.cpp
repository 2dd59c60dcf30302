#include "analysis_cache.hpp"

namespace stride::backends {

std::shared_ptr<AnalysisCache> make_analysis_cache() { return std::make_shared<AnalysisCache>(); }

std::unique_ptr<linalg::SparseLdlt> AnalysisCache::take(int n, std::span<const int> rows,
                                                        std::span<const int> cols,
                                                        const linalg::LdltOptions& options) {
  const std::lock_guard lock(mutex_);
  for (auto it = kept_.begin(); it != kept_.end(); ++it) {
    linalg::LdltOptions kept_options = (*it)->options();
    kept_options.pivot_tolerance = options.pivot_tolerance;
    if (kept_options == options && (*it)->analysed_with(n, rows, cols)) {
      std::unique_ptr<linalg::SparseLdlt> solver = std::move(*it);
      kept_.erase(it);
      solver->set_pivot_tolerance(options.pivot_tolerance);
      return solver;
    }
  }
  return nullptr;
}

void AnalysisCache::put(std::unique_ptr<linalg::SparseLdlt> solver) {
  if (!solver) return;
  const std::lock_guard lock(mutex_);
  kept_.push_back(std::move(solver));
  while (kept_.size() > kCapacity) kept_.pop_front();
}

std::size_t AnalysisCache::size() const {
  const std::lock_guard lock(mutex_);
  return kept_.size();
}

}  // namespace stride::backends
