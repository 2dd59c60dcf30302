#include "analysis_cache.hpp"

namespace stride::backends {

std::shared_ptr<AnalysisCache> make_analysis_cache() { return std::make_shared<AnalysisCache>(); }

namespace {

bool same_options(linalg::LdltOptions a, const linalg::LdltOptions& b) {
  a.pivot_tolerance = b.pivot_tolerance;  // every factorization sets its own
  return a == b;
}

}  // namespace

std::unique_ptr<linalg::SparseLdlt> AnalysisCache::take(int n, std::span<const int> rows,
                                                        std::span<const int> cols,
                                                        const linalg::LdltOptions& options) {
  const std::lock_guard lock(mutex_);
  for (auto it = kept_.begin(); it != kept_.end(); ++it) {
    if (same_options((*it)->options(), options) && (*it)->analysed_with(n, rows, cols)) {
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
  // One per pattern: Ipopt analyses its restoration system anew at every entry into the
  // restoration phase, and a solve with many entries would otherwise push every other grid's
  // solver out. The one kept is the one take() would return.
  for (const auto& kept : kept_) {
    if (same_options(kept->options(), solver->options()) && kept->same_pattern_as(*solver)) return;
  }
  kept_.push_back(std::move(solver));
  while (kept_.size() > kCapacity) kept_.pop_front();
}

std::size_t AnalysisCache::size() const {
  const std::lock_guard lock(mutex_);
  return kept_.size();
}

}  // namespace stride::backends
