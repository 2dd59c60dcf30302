// to_yaml: the effective configuration of a run as YAML that load_run_config reads back to the
// same RunConfig (tested), for --print-config and each output directory's config.yaml.

#include <yaml-cpp/yaml.h>

#include <string>

#include "run_keys.hpp"
#include "stride/config/key_yaml.hpp"
#include "stride/config/run_config.hpp"
#include "stride/mpc/mpc_keys.hpp"
#include "stride/problem/config_keys.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::config {
namespace {

using problem::ProblemConfig;

/// The chain as data: its own keys, then each joint, link and contact point as a flow map.
void chain(YAML::Emitter& e, const problem::PlanarChain& c) {
  e << YAML::BeginMap;
  write_keys(e, problem::chain_keys(), c);
  const auto elements = [&](const char* name, const auto& list, const auto& keys) {
    e << YAML::Key << name << YAML::Value << YAML::BeginSeq;
    for (const auto& element : list) {
      e << YAML::Flow << YAML::BeginMap;
      write_keys(e, keys, element);
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  };
  elements("joints", c.joints, problem::joint_keys());
  elements("links", c.links, problem::link_keys());
  elements("contacts", c.contacts, problem::contact_point_keys());
  e << YAML::EndMap;
}

/// Every problem key. `model_name` prr or cart_double_pendulum is written as the name when the
/// chain is that built-in one, anything else as the chain itself.
void problem_map(YAML::Emitter& e, const ProblemConfig& c, const std::string& model_name) {
  e << YAML::BeginMap;
  e << YAML::Key << "model" << YAML::Value;
  if (model_name == "prr" && c.model == problem::prr_chain()) {
    e << "prr";
  } else if (model_name == "cart_double_pendulum" && c.model == problem::cart_double_pendulum()) {
    e << "cart_double_pendulum";
  } else {
    chain(e, c.model);
  }
  write_keys(e, problem::problem_keys(), c);
  e << YAML::EndMap;
}

void options_map(YAML::Emitter& e, const std::string& name, const backends::OptionMap& m) {
  if (m.empty()) return;
  e << YAML::Key << name << YAML::Value << YAML::BeginMap;
  for (const auto& [key, value] : m) {
    e << YAML::Key << key << YAML::Value;
    if (const auto* d = std::get_if<double>(&value)) {
      e << problem::number_text(*d);
    } else if (const auto* i = std::get_if<std::int64_t>(&value)) {
      e << *i;
    } else {
      e << YAML::DoubleQuoted << std::get<std::string>(value);
    }
  }
  e << YAML::EndMap;
}

}  // namespace

std::string to_yaml(const RunConfig& r) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "problem" << YAML::Value;
  problem_map(e, r.problem, r.model_name);

  e << YAML::Key << "solver" << YAML::Value << YAML::BeginMap;
  write_keys(e, run_keys(), r, "solver.");
  for (const std::string& name : backends::backend_names()) {
    options_map(e, name, r.backend_options(name));
  }
  e << YAML::EndMap;

  for (const auto& k : run_keys()) {
    if (k.name.find('.') == std::string::npos) write_key(e, k, r);  // warm_start
  }

  e << YAML::Key << "strategy" << YAML::Value << YAML::BeginMap;
  write_keys(e, run_keys(), r, "strategy.");
  // The stages in full: read back over the problem, they give the same stages.
  if (strategies::strategy_kind(r.strategy.type) == strategies::StrategyKind::kTwoStage &&
      r.preliminary.size() == 1) {
    e << YAML::Key << "stage1" << YAML::Value;
    problem_map(e, r.preliminary[0], r.model_name);
  } else if (strategies::strategy_kind(r.strategy.type) ==
             strategies::StrategyKind::kContinuation) {
    e << YAML::Key << "stages" << YAML::Value << YAML::BeginSeq;
    for (const ProblemConfig& stage : r.preliminary) problem_map(e, stage, r.model_name);
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
  if (r.mpc_given) {
    e << YAML::Key << "mpc" << YAML::Value << YAML::BeginMap;
    write_keys(e, run_keys(), r, "mpc.");
    if (!r.mpc.pushes.empty()) {
      e << YAML::Key << "pushes" << YAML::Value << YAML::BeginSeq;
      for (const mpc::Push& p : r.mpc.pushes) {
        e << YAML::Flow << YAML::BeginMap;
        write_keys(e, mpc::push_keys(), p);
        e << YAML::EndMap;
      }
      e << YAML::EndSeq;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace stride::config
