#pragma once
// `stride compare`: the same NLP instances, from the same start, through every backend.

#include <string>
#include <vector>

namespace stride::apps {

struct CompareOptions {
  std::string config;             // YAML file, empty: the spec's reference problem
  std::vector<std::string> sets;  // key=value overrides of the base problem and the solvers
  std::string out = "out/compare";
  std::vector<int> sizes{25, 50, 100, 200};
  std::vector<std::string> backends{"ipopt", "slsqp", "ceres"};
  /// "naive": the paper's naive guess; "relaxed": Ipopt's solution of the same grid with the
  /// contact relaxed (kappa/8, 8 vhat), a good start that isolates local convergence.
  std::vector<std::string> starts{"naive", "relaxed"};
  double time_limit = 120;  // seconds per solve
  bool quiet = false;
};

/// Writes compare.md, compare.json, compare.png and each run's trajectory.csv under runs/.
/// Exit codes: 0 (whatever the solvers did: their outcomes are the result), 2 bad input.
int run_compare(const CompareOptions& options);

}  // namespace stride::apps
