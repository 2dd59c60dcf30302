#pragma once
// Points and small problems the transcription's tests share: a random point around the naive
// guess, and the cart + double pendulum on a short grid.

#include <random>
#include <vector>

#include "stride/problem/collocation_nlp.hpp"

namespace stride::testing {

/// Around the naive guess, inside the bounds, with some contact, sliding and torque (contact
/// points above and below the ground).
inline std::vector<double> random_point(const problem::CollocationNlp& nlp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  std::vector<double> x(nlp.initial_point().begin(), nlp.initial_point().end());
  const problem::Layout& L = nlp.layout();
  for (std::size_t k = 0; k <= L.intervals(); ++k) {
    for (std::size_t i = 0; i < L.dof(); ++i) {
      x[L.q(k, i)] += 0.1 * d(rng);
      x[L.qd(k, i)] = 0.5 * d(rng);
    }
    if (k == L.intervals()) break;
    for (std::size_t j = 0; j < L.actuated(); ++j) x[L.u(k, j)] = 20 * d(rng);
    for (std::size_t c = 0; c < L.contacts(); ++c) {
      x[L.ft(k, c)] = 10 * d(rng);
      x[L.fn(k, c)] = 30 * (1 + d(rng));
    }
  }
  return x;
}

/// The cart + double pendulum through the same transcription, on N intervals of 0.1 s, on flat
/// ground, its joints free.
inline problem::ProblemConfig short_cart(int N) {
  problem::ProblemConfig c;
  c.model = problem::cart_double_pendulum();
  c.N = N;
  c.T = 0.1 * N;
  c.q_initial = {0.0, 0.3, -0.2};
  c.q_lower = {-problem::ProblemConfig::kInf, -problem::ProblemConfig::kInf,
               -problem::ProblemConfig::kInf};
  c.q_upper = {problem::ProblemConfig::kInf, problem::ProblemConfig::kInf,
               problem::ProblemConfig::kInf};
  c.u_max = {100.0};
  c.slope = 0.0;
  return c;
}

}  // namespace stride::testing
