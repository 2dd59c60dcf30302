#include "stride/compare/performance_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace stride::compare {

double PerformanceProfile::at(std::size_t solver, double tau) const {
  const auto it = std::upper_bound(taus.begin(), taus.end(), tau);
  if (it == taus.begin()) return 0;
  return fraction.at(solver)[static_cast<std::size_t>(it - taus.begin()) - 1];
}

PerformanceProfile performance_profile(const std::vector<std::vector<double>>& times,
                                       const std::vector<std::string>& solvers) {
  const std::size_t S = solvers.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> ratio(S);
  for (std::size_t p = 0; p < times.size(); ++p) {
    if (times[p].size() != S) {
      throw std::invalid_argument("performance_profile: problem " + std::to_string(p) + " has " +
                                  std::to_string(times[p].size()) + " times for " +
                                  std::to_string(S) + " solvers");
    }
    double best = inf;
    for (const double t : times[p]) {
      if (std::isfinite(t)) best = std::min(best, std::max(t, kProfileTimeFloor));
    }
    for (std::size_t s = 0; s < S; ++s) {
      const double t = times[p][s];
      ratio[s].push_back(std::isfinite(t) ? std::max(t, kProfileTimeFloor) / best : inf);
    }
  }
  PerformanceProfile out;
  out.solvers = solvers;
  for (const auto& r : ratio) {
    for (const double x : r) {
      if (std::isfinite(x)) out.taus.push_back(x);
    }
  }
  out.taus.push_back(1.0);
  std::sort(out.taus.begin(), out.taus.end());
  out.taus.erase(std::unique(out.taus.begin(), out.taus.end()), out.taus.end());
  const double n = static_cast<double>(times.size());
  for (std::size_t s = 0; s < S; ++s) {
    std::vector<double> sorted = ratio[s];
    std::sort(sorted.begin(), sorted.end());
    std::vector<double> f;
    for (const double tau : out.taus) {
      const auto solved = std::upper_bound(sorted.begin(), sorted.end(), tau) - sorted.begin();
      f.push_back(n > 0 ? static_cast<double>(solved) / n : 0.0);
    }
    out.fraction.push_back(std::move(f));
  }
  return out;
}

}  // namespace stride::compare
