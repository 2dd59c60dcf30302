#pragma once
// What `stride compare` runs: a suite of problem instances (models x grid sizes x ensemble
// instances), the kinds of start every solver gets on each, and the solvers (named entrants: a
// backend with its options). Read from a suite file, or made from the command line's --sizes,
// --backends and --starts over one configuration.
//
// A suite file (YAML), every key checked (an unknown key, a key given twice, a wrong type, an
// empty list is an error naming it):
//
//   models:                     # name: {config: FILE (relative to the suite file; default the
//     prr: {}                   #   spec's problem), set: [KEY=VALUE, ...], ensemble: {...},
//     cart: {config: ../../examples/cart-double-pendulum.yaml,      # starts: [...] (default
//            ensemble: {parameter: problem.distance}}               #   the suite's)}
//   N: [10, 20, 40]
//   starts: [naive, relaxed, near_kappa, near_coarse, near_distance, near_T]
//   ensemble: {instances: 4, scale: 1e-12, parameter: problem.slope}   # or ensemble: 4
//   solvers: [ipopt, ipopt-mumps, ipopt-lbfgs, slsqp, ceres,   # or {name, backend, options,
//             {name: ceres-auto, backend: ceres, strategy: auto}]   #   strategy}
//   time_limit: 60              # seconds per solve (each solve of a strategy's)
//
// A model's ensemble overrides the suite's key by key. Instance k of a model solves it with the
// ensemble's parameter times (1 + k scale), as `stride study` does. Model and solver names are
// file names of runs/ (safe_name), so they cannot lead a file out of the output directory.
//
// A solver with a strategy (any of the registry's, written as a configuration writes its
// `strategy` section: a word, or a map such as {type: two-stage, stage1: {N: 20}}) runs that
// strategy on its own backend from the naive guess: its row is the strategy's answer, its time
// and iterations every stage's. It has rows for the naive start only.

#include <string>
#include <vector>

#include "stride/config/config_reference.hpp"
#include "stride/config/ensemble.hpp"
#include "stride/config/run_config.hpp"

namespace stride::compare {

/// A solver as the comparison names it: a backend and the options it runs with (over the
/// configuration's own solver.<backend> options).
struct Entrant {
  std::string name, backend;
  backends::OptionMap options;
  /// The strategy section as YAML (flow) text; empty: one solve from every start.
  std::string strategy{};
  bool runs_strategy() const { return !strategy.empty(); }
};

/// The entrants every suite may name without defining them: ipopt (stride's LDLᵀ), ipopt-mumps,
/// ipopt-lbfgs (a limited-memory Hessian), slsqp, ceres, and the SLSQP and Ceres adapters as they
/// were before their tuning, slsqp-plain and ceres-plain (for before/after tables).
const std::vector<Entrant>& builtin_entrants();

/// The kinds of start, in the order reports list them. `naive`: the paper's guess; `relaxed`:
/// Ipopt's optimum of the same grid at kappa/8, 8 vhat (x only); `near_*`: Ipopt's optimum of a
/// neighbouring problem with its multipliers: kappa/2 (near_kappa), the N/2 grid interpolated
/// (near_coarse), distance or T 5 % longer (near_distance, near_T), gravity 5 % stronger
/// (near_gravity: a neighbour for models whose optimum kappa does not move).
const std::vector<std::string>& start_kinds();

/// Throws ConfigError naming `key` unless every kind of `starts` is known and given once.
void check_start_kinds(const std::vector<std::string>& starts, const std::string& key);

/// Throws ConfigError(key, name, ...) unless `name` can name a file of its own in a directory:
/// 1-64 characters of letters, digits, '.', '_', '+' and '-', starting with a letter or digit
/// (so no '/', no "..", nothing hidden, nothing empty).
void check_safe_name(const std::string& name, const std::string& key);
/// `text` made such a name (each other character replaced by '_', cut to 64, an 'm' before a
/// first character that may not start one): for names stride derives, e.g. from a file's stem.
std::string safe_name_from(std::string text);

struct SuiteModel {
  std::string name;
  std::string config;             // a configuration file, empty: the spec's problem
  std::vector<std::string> sets;  // overrides over the file
  config::Ensemble ensemble{};
  std::vector<std::string> starts;  // its kinds of start (the suite's unless it names its own)
};

struct Suite {
  std::string source;  // the suite file, empty: the command line
  std::vector<SuiteModel> models;
  std::vector<int> sizes;
  std::vector<std::string> starts;  // every model's, in the order reports list them
  std::vector<Entrant> solvers;
  double time_limit = 120;
};

/// One problem of the suite: a model at a grid size, instance k of its ensemble.
struct Instance {
  std::string model;
  int N = 0, k = 0;
  double parameter_value = 0;  // the ensemble parameter as this instance solves it
  config::RunConfig config;
  std::vector<std::string> sets;    // the overrides of the model's file that make it
  std::string config_file;          // that file (empty: the spec's problem)
  std::vector<std::string> starts;  // the model's kinds of start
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

/// The configuration a strategy entrant runs on `instance`: the instance's, with the entrant's
/// backend and strategy section. ConfigError naming what is wrong.
config::RunConfig entrant_config(const Instance& instance, const Entrant& entrant);

/// The keys of a suite file, of each of its models and of each solver given as a map: checked
/// by its reader and listed in docs/config.md.
const std::vector<config::ConfigKey>& suite_keys();
const std::vector<config::ConfigKey>& suite_model_keys();
const std::vector<config::ConfigKey>& suite_solver_keys();
/// docs/config.md's section on suite files: the three tables.
std::string suite_reference_markdown();

/// The checks every suite passes before anything is solved, a suite file's or the command
/// line's: safe and distinct names, every instance's configuration loaded (the first and the
/// most perturbed of each model and N), every entrant's options as its backend reads them, every
/// strategy entrant's configuration on each model and N. Throws ConfigError naming the key.
void check_suite(const Suite& suite);

}  // namespace stride::compare
