#include "run_keys.hpp"

#include "stride/mpc/mpc_keys.hpp"

namespace stride::config {
namespace {

using problem::Key;
using problem::KeyValue;
using problem::ValueKind;

/// Empty text is how RunConfig says "none" for a path; the writer leaves an absent one out.
KeyValue path_value(const std::string& path) { return path.empty() ? KeyValue{} : KeyValue{path}; }
void set_path(std::string& path, const KeyValue& v) {
  path = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : std::string();
}

std::vector<Key<RunConfig>> make_run_keys() {
  using R = RunConfig;
  std::vector<Key<R>> keys{
      problem::key<R>(
          {.name = "solver.backend",
           .kind = ValueKind::kWord,
           .meaning = "the NLP solver",
           .words = backends::backend_names()},
          [](auto& r) -> auto& { return r.backend; }),
      problem::key<R>(
          {.name = "solver.log",
           .kind = ValueKind::kWord,
           .meaning = "stride's progress lines, or the solver's own log",
           .words = {"progress", "solver"}},
          [](const R& r) -> KeyValue { return std::string(r.solver_log ? "solver" : "progress"); },
          [](R& r, const KeyValue& v) { r.solver_log = std::get<std::string>(v) == "solver"; }),
      problem::key<R>(
          {.name = "solver.option_file",
           .kind = ValueKind::kPath,
           .meaning = "an Ipopt option file (ipopt.opt format), read before solver.ipopt; "
                      "relative: beside the configuration file",
           .default_note = "(none)"},
          [](const R& r) { return path_value(r.option_file); },
          [](R& r, const KeyValue& v) { set_path(r.option_file, v); }),
      problem::key<R>(
          {.name = "warm_start",
           .kind = ValueKind::kPath,
           .meaning = "start from an earlier trajectory.csv instead of the naive guess; "
                      "relative: beside the configuration file",
           .default_note = "(none)"},
          [](const R& r) { return path_value(r.warm_start); },
          [](R& r, const KeyValue& v) { set_path(r.warm_start, v); }),
  };
  // The strategy's own (strategies/registry.hpp).
  for (const Key<strategies::StrategyOptions>& k : strategies::strategy_keys()) {
    keys.push_back(problem::lifted<R>(
        k, "strategy.", [](auto& r) -> auto& { return r.strategy; }));
  }
  // The MPC's own (mpc/mpc_keys.hpp).
  for (const Key<mpc::MpcOptions>& k : mpc::mpc_keys()) {
    keys.push_back(problem::lifted<R>(
        k, "mpc.", [](auto& r) -> auto& { return r.mpc; }));
  }
  return keys;
}

}  // namespace

const std::vector<Key<RunConfig>>& run_keys() {
  static const std::vector<Key<RunConfig>> keys = make_run_keys();
  return keys;
}

const std::vector<std::string>& run_map_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k{"problem"};
    for (const std::string& name : backends::backend_names()) k.push_back("solver." + name);
    for (const char* rest : {"strategy.stage1", "strategy.stages", "mpc.pushes"}) k.push_back(rest);
    return k;
  }();
  return keys;
}

}  // namespace stride::config
