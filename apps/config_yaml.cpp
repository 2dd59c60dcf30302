// to_yaml: the effective configuration of a run as YAML that load_run_config reads back to the
// same RunConfig (tested), for --print-config and each output directory's config.yaml.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "run_config.hpp"
#include "strategy_registry.hpp"

namespace stride::apps {
namespace {

using problem::ProblemConfig;

/// The shortest text that reads back as exactly x, always recognisable as a real number (a
/// solver option 1.0 written "1" would come back an integer): 0.1, 1.0, 1e-08, -.inf.
std::string number_text(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

void number(YAML::Emitter& e, const char* key, double x) {
  e << YAML::Key << key << YAML::Value << number_text(x);
}

void numbers(YAML::Emitter& e, const char* key, const std::vector<double>& v) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double x : v) e << number_text(x);
  e << YAML::EndSeq;
}

void chain(YAML::Emitter& e, const problem::PlanarChain& c) {
  e << YAML::BeginMap;
  e << YAML::Key << "base" << YAML::Value << YAML::Flow << YAML::BeginMap;
  number(e, "x", c.base_x);
  number(e, "y", c.base_y);
  number(e, "angle", c.base_angle);
  e << YAML::EndMap;
  e << YAML::Key << "joints" << YAML::Value << YAML::BeginSeq;
  for (const problem::Joint& j : c.joints) {
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "coordinate" << YAML::Value << j.coordinate;
    e << YAML::Key << "type" << YAML::Value
      << (j.type == problem::JointType::kPrismatic ? "prismatic" : "revolute");
    numbers(e, "offset", {j.offset_x, j.offset_y});
    number(e, "angle_offset", j.angle_offset);
    numbers(e, "axis", {j.axis_x, j.axis_y});
    e << YAML::Key << "actuated" << YAML::Value << (j.actuated ? "true" : "false");
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "links" << YAML::Value << YAML::BeginSeq;
  for (const problem::Link& l : c.links) {
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "name" << YAML::Value << l.name;
    number(e, "mass", l.mass);
    number(e, "length", l.length);
    numbers(e, "com", {l.com_x, l.com_y});
    number(e, "inertia", l.inertia);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "contacts" << YAML::Value << YAML::BeginSeq;
  for (const problem::ContactPoint& p : c.contacts) {
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "name" << YAML::Value << p.name;
    e << YAML::Key << "link" << YAML::Value << p.link;
    numbers(e, "point", {p.x, p.y});
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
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
  e << YAML::Key << "N" << YAML::Value << c.N;
  number(e, "T", c.T);
  number(e, "slope", c.slope);
  number(e, "gravity", c.gravity);
  number(e, "distance", c.distance);
  e << YAML::Key << "travel_joint" << YAML::Value << c.travel_joint;
  e << YAML::Key << "contact" << YAML::Value << YAML::Flow << YAML::BeginMap;
  number(e, "f0", c.contact.f0);
  number(e, "kappa", c.contact.kappa);
  number(e, "mu", c.contact.mu);
  number(e, "vhat", c.contact.vhat);
  e << YAML::EndMap;
  e << YAML::Key << "weights" << YAML::Value << YAML::Flow << YAML::BeginMap;
  number(e, "control", c.weights.control);
  number(e, "acceleration", c.weights.acceleration);
  number(e, "sliding", c.weights.sliding);
  number(e, "control_rate", c.weights.control_rate);
  number(e, "force_rate", c.weights.force_rate);
  e << YAML::EndMap;
  numbers(e, "q_initial", c.q_initial);
  numbers(e, "qd_initial", c.qd_initial);
  if (c.q_final) numbers(e, "q_final", *c.q_final);  // absent: q_initial + distance
  numbers(e, "qd_final", c.qd_final);
  numbers(e, "q_lower", c.q_lower);
  numbers(e, "q_upper", c.q_upper);
  numbers(e, "qd_max", c.qd_max);
  numbers(e, "u_max", c.u_max);
  number(e, "fn_min", c.fn_min);
  e << YAML::EndMap;
}

void options_map(YAML::Emitter& e, const char* name, const backends::OptionMap& m) {
  if (m.empty()) return;
  e << YAML::Key << name << YAML::Value << YAML::BeginMap;
  for (const auto& [key, value] : m) {
    e << YAML::Key << key << YAML::Value;
    if (const auto* d = std::get_if<double>(&value)) {
      e << number_text(*d);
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
  e << YAML::Key << "backend" << YAML::Value << r.backend;
  e << YAML::Key << "log" << YAML::Value << (r.solver_log ? "solver" : "progress");
  if (!r.option_file.empty()) e << YAML::Key << "option_file" << YAML::Value << r.option_file;
  options_map(e, "ipopt", r.ipopt);
  options_map(e, "slsqp", r.slsqp);
  options_map(e, "ceres", r.ceres);
  e << YAML::EndMap;

  if (!r.warm_start.empty()) e << YAML::Key << "warm_start" << YAML::Value << r.warm_start;

  e << YAML::Key << "strategy" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "type" << YAML::Value << r.strategy;
  e << YAML::Key << "warm_start_mode" << YAML::Value << r.warm_start_mode;
  e << YAML::Key << "physical_transfer" << YAML::Value << (r.physical_transfer ? "true" : "false");
  e << YAML::Key << "predict" << YAML::Value << (r.predict ? "true" : "false");
  // The stages in full: read back over the problem, they give the same stages.
  if (strategy_kind(r.strategy) == StrategyKind::kTwoStage && r.preliminary.size() == 1) {
    e << YAML::Key << "stage1" << YAML::Value;
    problem_map(e, r.preliminary[0], r.model_name);
  } else if (strategy_kind(r.strategy) == StrategyKind::kContinuation) {
    e << YAML::Key << "stages" << YAML::Value << YAML::BeginSeq;
    for (const ProblemConfig& stage : r.preliminary) problem_map(e, stage, r.model_name);
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace stride::apps
