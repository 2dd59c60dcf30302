#pragma once
// What `stride solve` runs: the problem, the solver and its options, a warm start — read from a
// YAML file and `--set key=value` overrides, checked strictly (unknown keys, wrong types and
// out-of-range values are errors naming the key). The keys are registered once, in
// problem/config_keys.hpp (problem.*), run_keys.hpp (solver.*, warm_start, strategy.*) and each
// backend's Solver::options() (solver.<backend>.*); docs/config.md lists them all.

#include <map>
#include <string>
#include <vector>

#include "stride/backends/solver.hpp"
#include "stride/mpc/controller.hpp"
#include "stride/problem/config.hpp"
#include "stride/strategies/registry.hpp"

namespace YAML {
class Node;
}

namespace stride::config {

using problem::ConfigError;

struct RunConfig {
  problem::ProblemConfig problem;
  /// strategy.*: its type, a name of strategies::strategy_table(), and how its stages are handed
  /// on; `preliminary`: the stages before the problem (strategies::Preliminary).
  strategies::StrategyOptions strategy;
  std::vector<problem::ProblemConfig> preliminary;
  std::string backend = "ipopt";
  /// solver.<backend>: the options given for each backend (backends::backend_names()), by name.
  std::map<std::string, backends::OptionMap> solver_options;
  /// The options given for a backend (default: the selected one; none given: an empty map).
  const backends::OptionMap& backend_options(const std::string& name = "") const;
  std::string option_file;
  bool solver_log = false;
  std::string warm_start;  // path to a trajectory.csv, empty: the naive guess
  /// problem.model as given: prr (the default), cart_double_pendulum, or custom (a chain as data).
  std::string model_name = "prr";
  /// The mpc section (`stride mpc`); written out only when given (or when an mpc run writes it).
  mpc::MpcOptions mpc;
  bool mpc_given = false;
};

/// Reads `path` (empty: the defaults) and applies the `key=value` overrides in order. Throws
/// ConfigError, and nothing else for any text: the option file named must be readable, and the
/// problem (and every stage's) must fit in this machine's memory.
RunConfig load_run_config(const std::string& path, const std::vector<std::string>& overrides);

/// Throws ConfigError when the mpc section does not fit the problem (a period of at least T, a
/// plant step above the period, a push on a link the model lacks or after T). The reader calls it
/// when the section is given; `stride mpc` also when it is not (the defaults against the problem).
void check_mpc(const RunConfig& r);

/// The request that runs `rc`'s strategy with `solve` for every solve, from `start` (null: the
/// naive guess), recording into `recordings` (null: the run's own). It refers to `rc`.
strategies::StrategyRequest strategy_request(const RunConfig& rc,
                                             const backends::SolveOptions& solve,
                                             const strategies::StartPoint* start = nullptr,
                                             problem::RecordingPool* recordings = nullptr);

/// When setting up `c`'s NLP (recording, patterns, colouring) is expected to take more than a
/// few seconds, a line saying so, for the user to read before a long silence; otherwise empty.
/// The recording of an interval grows as the cube of the model's coordinates.
std::string setup_notice(const problem::ProblemConfig& c);
/// The same from YAML text; `name` stands for it in messages. Relative paths in the text
/// (warm_start, solver.option_file) are resolved against config_path's directory when it is
/// given, as load_run_config does for its file; --set's paths stay the current directory's.
RunConfig parse_run_config_text(const std::string& text, const std::string& name,
                                const std::vector<std::string>& overrides,
                                const std::string& config_path = "");

/// The effective configuration as YAML text (for summaries and reproducibility).
std::string to_yaml(const RunConfig& config);

}  // namespace stride::config
