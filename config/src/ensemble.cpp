#include "stride/config/ensemble.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

#include "stride/problem/config_error.hpp"
#include "stride/problem/near_miss.hpp"

namespace stride::config {

using problem::ConfigError;

void check_ensemble(const Ensemble& e, const std::string& instances_key,
                    const std::string& scale_key) {
  if (e.instances < 1 || e.instances > Ensemble::kMaxInstances) {
    throw ConfigError(instances_key, std::to_string(e.instances),
                      "an integer in [1, " + std::to_string(Ensemble::kMaxInstances) + "]");
  }
  if (!(e.scale > 0 && e.scale <= Ensemble::kMaxScale)) {
    throw ConfigError(
        scale_key, num(e.scale),
        "a relative perturbation in (0, " + num(Ensemble::kMaxScale) + "], e.g. 1e-12");
  }
}

std::string ensemble_allowed() {
  return "an integer in [1, " + std::to_string(Ensemble::kMaxInstances) +
         "], or {instances, scale, parameter}";
}

Ensemble read_ensemble(const YAML::Node& n, const std::string& key, Ensemble e) {
  if (!n) return e;
  const auto scalar_text = [](const YAML::Node& x) {
    return x.IsScalar() ? x.as<std::string>() : std::string("(not a scalar)");
  };
  if (n.IsScalar()) {
    try {
      e.instances = n.as<int>();
    } catch (const YAML::Exception&) {
      throw ConfigError(key, scalar_text(n),
                        "a number of instances, or {instances, scale, parameter}");
    }
    return e;
  }
  if (!n.IsMap()) {
    throw ConfigError(key, "(not a scalar or map)",
                      "a number of instances, or {instances, scale, parameter}");
  }
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    try {
      if (k == "instances") {
        e.instances = kv.second.as<int>();
      } else if (k == "scale") {
        e.scale = kv.second.as<double>();
      } else if (k == "parameter") {
        e.parameter = kv.second.as<std::string>();
      } else {
        static const std::vector<std::string> known{"instances", "scale", "parameter"};
        throw ConfigError(
            key + "." + k, "(present)",
            "a known key: instances, scale, parameter" + problem::did_you_mean(k, known));
      }
    } catch (const YAML::Exception&) {
      throw ConfigError(key + "." + k, scalar_text(kv.second),
                        k == "instances" ? "an integer"
                        : k == "scale"   ? "a number"
                                         : "a configuration key, e.g. problem.slope");
    }
  }
  return e;
}

/// The single real number at dotted `key` of a configuration, if there is one.
std::optional<double> number_at(const RunConfig& config, const std::string& key) {
  YAML::Node node = YAML::Load(to_yaml(config));
  std::istringstream parts(key);
  std::string part;
  while (std::getline(parts, part, '.')) {
    const YAML::Node& map = node;
    if (!map.IsMap() || !map[part]) return std::nullopt;
    node.reset(map[part]);  // reset, not assignment: assigning a Node writes through it
  }
  if (!node.IsScalar()) return std::nullopt;
  try {
    const double v = node.as<double>();
    return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

std::string num(double v, int precision) {
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}

}  // namespace stride::config
