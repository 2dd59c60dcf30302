#pragma once
// `stride compare`: the same NLP instances, from the same starts, through every solver — a
// suite file's (compare_suite.hpp) or the command line's sizes, backends and starts over one
// configuration.

#include <string>
#include <vector>

namespace stride::apps {

struct CompareOptions {
  std::string config;             // YAML file, empty: the spec's reference problem
  std::string suite;              // a suite file instead of config, sizes, backends and starts
  std::vector<std::string> sets;  // key=value overrides of every problem and the solvers
  std::string out = "out/compare";
  std::vector<int> sizes{25, 50, 100, 200};
  /// Solvers: the backends by name, or any built-in entrant (compare_suite.hpp).
  std::vector<std::string> backends{"ipopt", "slsqp", "ceres"};
  std::vector<std::string> starts{"naive", "relaxed"};
  /// Strategies each backend also runs from the naive guess (entrants <backend>-<strategy>);
  /// "single" is the plain entrant, from every start.
  std::vector<std::string> strategies{"single"};
  int ensemble = 1;               // instances per size (the command line's suite)
  double time_limit = 120;        // seconds per solve
  bool time_limit_given = false;  // given on the command line: it wins over a suite file's
  bool quiet = false;
};

/// Writes compare.md, compare.csv, compare.json, profile.csv, the pictures profile.png and
/// convergence.png, and each run's trajectory.csv under runs/ (named by the model, N, instance,
/// start and solver: names checked safe, never a path out of `out`). Exit codes: 0 (whatever
/// the solvers did: their outcomes are the result), 2 bad input (everything is checked before
/// the first solve), 130 interrupted (nothing written).
int run_compare(const CompareOptions& options);

}  // namespace stride::apps
