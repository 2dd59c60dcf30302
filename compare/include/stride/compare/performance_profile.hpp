#pragma once
// Dolan and Moré's performance profiles ("Benchmarking optimization software with performance
// profiles", Math. Programming 91, 2002). For problem p and solver s with time t_ps (infinite
// when s did not solve p), the ratio r_ps = t_ps / min_s t_ps; solver s's profile is
//   rho_s(tau) = |{p : r_ps <= tau}| / (number of problems),
// a step function of tau >= 1: rho_s(1) is the share of problems s was fastest on, rho_s at large
// tau the share it solved at all. A problem no solver solved counts against every solver.

#include <string>
#include <vector>

namespace stride::compare {

struct PerformanceProfile {
  std::vector<std::string> solvers;
  /// Every ratio at which some profile steps, ascending, from 1.
  std::vector<double> taus;
  /// fraction[s][i]: rho_s(taus[i]).
  std::vector<std::vector<double>> fraction;
  /// rho_s at a tau of one's choosing.
  double at(std::size_t solver, double tau) const;
};

/// Times below this count as this (s): a timer's noise must not make a 0.1 ms solve 10x faster
/// than a 1 ms one.
inline constexpr double kProfileTimeFloor = 1e-3;

/// times[p][s]: seconds solver s took on problem p, +infinity (or NaN) where it did not solve p.
/// Every row must hold one time per solver (std::invalid_argument otherwise).
PerformanceProfile performance_profile(const std::vector<std::vector<double>>& times,
                                       const std::vector<std::string>& solvers);

}  // namespace stride::compare
