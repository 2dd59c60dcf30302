#pragma once
// What `stride compare` runs: a suite of problem instances (models x grid sizes x ensemble
// instances), the kinds of start every solver gets on each, and the solvers (named entrants: a
// backend with its options). Read from a suite file, or made from the command line's --sizes,
// --backends and --starts over one configuration.
//
// A suite file (YAML), every key checked (an unknown key, a wrong type, an empty list is an error
// naming it):
//
//   models:                     # name: {config: FILE (relative to the suite file; default the
//     prr: {}                   #   spec's problem), set: [KEY=VALUE, ...], ensemble: {...}}
//     cart: {config: ../../examples/cart-double-pendulum.yaml,
//            ensemble: {parameter: problem.distance}}
//   N: [10, 20, 40]
//   starts: [naive, relaxed, near_kappa, near_coarse, near_distance, near_T]
//   ensemble: {instances: 4, scale: 1e-12, parameter: problem.slope}   # or ensemble: 4
//   solvers: [ipopt, ipopt-mumps, ipopt-lbfgs, slsqp, ceres]   # or {name, backend, options}
//   time_limit: 60              # seconds per solve
//
// A model's ensemble overrides the suite's key by key. Instance k of a model solves it with the
// ensemble's parameter times (1 + k scale), as `stride study` does.

#include <string>
#include <vector>

#include "run_config.hpp"
#include "study_grid.hpp"

namespace stride::apps {

/// A solver as the comparison names it: a backend and the options it runs with (over the
/// configuration's own solver.<backend> options).
struct Entrant {
  std::string name, backend;
  backends::OptionMap options;
};

/// The entrants every suite may name without defining them: ipopt (stride's LDLᵀ), ipopt-mumps,
/// ipopt-lbfgs (a limited-memory Hessian), slsqp, ceres, and the SLSQP and Ceres adapters as they
/// were before their tuning, slsqp-plain and ceres-plain (for before/after tables).
const std::vector<Entrant>& builtin_entrants();

/// The kinds of start, in the order reports list them. `naive`: the paper's guess; `relaxed`:
/// Ipopt's optimum of the same grid at kappa/8, 8 vhat (x only); `near_*`: Ipopt's optimum of a
/// neighbouring problem with its multipliers: kappa/2 (near_kappa), the N/2 grid interpolated
/// (near_coarse), distance or T 5 % longer (near_distance, near_T).
const std::vector<std::string>& start_kinds();

struct SuiteModel {
  std::string name;
  std::string config;             // a configuration file, empty: the spec's problem
  std::vector<std::string> sets;  // overrides over the file
  Ensemble ensemble{};
};

struct Suite {
  std::string source;  // the suite file, empty: the command line
  std::vector<SuiteModel> models;
  std::vector<int> sizes;
  std::vector<std::string> starts;
  std::vector<Entrant> solvers;
  double time_limit = 120;
};

/// One problem of the suite: a model at a grid size, instance k of its ensemble.
struct Instance {
  std::string model;
  int N = 0, k = 0;
  double parameter_value = 0;  // the ensemble parameter as this instance solves it
  RunConfig config;
};

/// The suite in a suite file; `sets` (the command line's --set) apply to every model after its
/// own. Throws ConfigError naming the key for anything wrong, before anything is solved: every
/// instance's configuration is loaded once to check it.
Suite load_suite(const std::string& path, const std::vector<std::string>& sets);
/// The same from the YAML text of a suite file whose directory is `dir` (model configs are
/// found relative to it); `name` stands for it in messages.
Suite parse_suite(const std::string& text, const std::string& name, const std::string& dir,
                  const std::vector<std::string>& sets);

/// Every instance of the suite, models in the file's order, then N, then k.
std::vector<Instance> suite_instances(const Suite& suite);

}  // namespace stride::apps
