#include "compare_suite.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace stride::apps {
namespace {

namespace fs = std::filesystem;

/// More solves than a day of this machine is a mistake in the file, said at once.
constexpr double kMaxSolves = 100000;
/// Each (model, N) is loaded to check it: a bound on the checking too.
constexpr double kMaxGrids = 1000;

std::string scalar_text(const YAML::Node& n) {
  return n.IsScalar() ? n.as<std::string>() : std::string(n.IsMap() ? "(a map)" : "(a list)");
}

void check_keys(const YAML::Node& map, const std::string& where,
                const std::vector<std::string>& known) {
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::string list;
      for (const auto& x : known) list += (list.empty() ? "" : ", ") + x;
      throw ConfigError(where + k, "(present)", "a known key: " + list);
    }
  }
}

std::vector<std::string> read_strings(const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) {
    throw ConfigError(key, n.IsDefined() ? scalar_text(n) : "(missing)", "a non-empty list");
  }
  std::vector<std::string> v;
  for (const auto& x : n) {
    if (!x.IsScalar()) throw ConfigError(key, scalar_text(x), "a list of names");
    v.push_back(x.as<std::string>());
  }
  return v;
}

std::vector<int> read_sizes(const YAML::Node& n) {
  if (!n.IsSequence() || n.size() == 0) {
    throw ConfigError("suite.N", n.IsDefined() ? scalar_text(n) : "(missing)",
                      "a non-empty list of grid sizes");
  }
  std::vector<int> v;
  for (const auto& x : n) {
    int N = 0;
    try {
      N = x.as<int>();
    } catch (const YAML::Exception&) {
      throw ConfigError("suite.N", scalar_text(x), "integers in [2, 100000]");
    }
    if (N < 2 || N > 100000)
      throw ConfigError("suite.N", std::to_string(N), "integers in [2, 100000]");
    if (std::find(v.begin(), v.end(), N) != v.end()) {
      throw ConfigError("suite.N", std::to_string(N), "each size once");
    }
    v.push_back(N);
  }
  return v;
}

/// A solver entry: a built-in entrant's name, or {name, backend, options}.
Entrant read_entrant(const YAML::Node& n, std::size_t i) {
  const std::string key = "suite.solvers[" + std::to_string(i) + "]";
  if (n.IsScalar()) {
    const std::string name = n.as<std::string>();
    for (const Entrant& e : builtin_entrants()) {
      if (e.name == name) return e;
    }
    std::string list;
    for (const Entrant& e : builtin_entrants()) list += (list.empty() ? "" : ", ") + e.name;
    throw ConfigError(key, name, "a built-in solver (" + list + ") or {name, backend, options}");
  }
  if (!n.IsMap())
    throw ConfigError(key, scalar_text(n), "a solver name or {name, backend, options}");
  check_keys(n, key + ".", {"name", "backend", "options"});
  Entrant e;
  if (!n["name"] || !n["name"].IsScalar()) {
    throw ConfigError(key + ".name", n["name"] ? scalar_text(n["name"]) : "(missing)", "a name");
  }
  e.name = n["name"].as<std::string>();
  if (!n["backend"] || !n["backend"].IsScalar()) {
    throw ConfigError(key + ".backend", n["backend"] ? scalar_text(n["backend"]) : "(missing)",
                      "ipopt, slsqp or ceres");
  }
  e.backend = n["backend"].as<std::string>();
  const auto names = backends::backend_names();
  if (std::find(names.begin(), names.end(), e.backend) == names.end()) {
    throw ConfigError(key + ".backend", e.backend, "ipopt, slsqp or ceres");
  }
  if (const YAML::Node o = n["options"]) {
    if (!o.IsMap()) throw ConfigError(key + ".options", scalar_text(o), "a map of backend options");
    for (const auto& kv : o) {
      if (!kv.second.IsScalar()) {
        throw ConfigError(key + ".options." + kv.first.as<std::string>(), scalar_text(kv.second),
                          "a number or a word");
      }
      e.options[kv.first.as<std::string>()] =
          backends::parse_option_value(kv.second.as<std::string>());
    }
  }
  return e;
}

/// An ensemble made usable: checked ranges.
void check_ensemble(const Ensemble& e, const std::string& key) {
  if (e.instances < 1 || e.instances > Ensemble::kMaxInstances) {
    throw ConfigError(key + ".instances", std::to_string(e.instances),
                      "an integer in [1, " + std::to_string(Ensemble::kMaxInstances) + "]");
  }
  if (!(e.scale > 0 && e.scale <= 0.1)) {
    throw ConfigError(key + ".scale", num(e.scale),
                      "a relative perturbation in (0, 0.1], e.g. 1e-12");
  }
}

std::string resolve(const std::string& path, const std::string& dir) {
  if (path.empty() || fs::path(path).is_absolute() || dir.empty()) return path;
  return (fs::path(dir) / path).lexically_normal().string();
}

SuiteModel read_model(const std::string& name, const YAML::Node& n, const std::string& dir,
                      const Ensemble& suite_ensemble, const std::vector<std::string>& sets) {
  const std::string key = "suite.models." + name;
  SuiteModel m;
  m.name = name;
  m.ensemble = suite_ensemble;
  if (n.IsNull()) return m;
  if (!n.IsMap()) throw ConfigError(key, scalar_text(n), "a map {config, set, ensemble} or {}");
  check_keys(n, key + ".", {"config", "set", "ensemble"});
  if (const YAML::Node c = n["config"]) {
    if (!c.IsScalar()) throw ConfigError(key + ".config", scalar_text(c), "a file name");
    m.config = resolve(c.as<std::string>(), dir);
    std::error_code ec;
    if (!fs::is_regular_file(m.config, ec)) {
      throw ConfigError(key + ".config", m.config, "a readable configuration file");
    }
  }
  if (n["set"]) m.sets = read_strings(n["set"], key + ".set");
  m.sets.insert(m.sets.end(), sets.begin(), sets.end());
  m.ensemble = read_ensemble(n["ensemble"], key + ".ensemble", suite_ensemble);
  return m;
}

/// Instance k of model m at N, its configuration loaded.
Instance make_instance(const SuiteModel& m, int N, int k) {
  const std::string where = "suite.models." + m.name;
  // The sizes are the comparison's own: a --set of N would be replaced unread (even `abc`).
  for (const std::string& set : m.sets) {
    if (set.rfind("problem.N=", 0) == 0) {
      throw ConfigError("--set problem.N", set.substr(10),
                        "no --set of N: the grid sizes come from --sizes or the suite's N");
    }
  }
  std::vector<std::string> sets = m.sets;
  sets.push_back("problem.N=" + std::to_string(N));
  Instance i{m.name, N, k, 0, {}};
  try {
    const std::optional<double> nominal =
        number_at(load_run_config(m.config, sets), m.ensemble.parameter);
    if (!nominal || *nominal == 0) {
      throw ConfigError(where + ".ensemble.parameter", m.ensemble.parameter,
                        std::string("a configuration key with one real, non-zero value (the "
                                    "model has ") +
                            (nominal ? "0" : "none") + "), e.g. problem.slope");
    }
    i.parameter_value = *nominal * (1 + k * m.ensemble.scale);
    if (k > 0) sets.push_back(m.ensemble.parameter + "=" + num(i.parameter_value, 17));
    i.config = load_run_config(m.config, sets);
  } catch (const ConfigError& e) {
    if (e.key().rfind("suite.", 0) == 0) throw;
    throw ConfigError(where + " (N = " + std::to_string(N) + "): " + e.key(), e.value(),
                      e.allowed());
  }
  return i;
}

/// A bad key, a bad value or an ensemble parameter a model has not (or has as 0) fails now,
/// naming the model.
void check_instances(const Suite& s) {
  const double solves = static_cast<double>(s.sizes.size() * s.starts.size() * s.solvers.size());
  double instances = 0;
  for (const SuiteModel& m : s.models) {
    check_ensemble(m.ensemble, "suite.models." + m.name + ".ensemble");
    instances += m.ensemble.instances;
  }
  if (static_cast<double>(s.models.size() * s.sizes.size()) > kMaxGrids) {
    throw ConfigError("suite",
                      num(static_cast<double>(s.models.size() * s.sizes.size())) + " grids",
                      "at most " + num(kMaxGrids) + " (models x N)");
  }
  if (instances * solves > kMaxSolves) {
    throw ConfigError(
        "suite", num(instances * solves) + " solves",
        "at most " + num(kMaxSolves) + " (models x instances x N x starts x solvers)");
  }
  // The first and the most perturbed instance of every model and size: the others differ from
  // them only in the ensemble parameter's value.
  for (const SuiteModel& m : s.models) {
    for (const int N : s.sizes) {
      (void)make_instance(m, N, 0);
      if (m.ensemble.instances > 1) (void)make_instance(m, N, m.ensemble.instances - 1);
    }
  }
}

}  // namespace

const std::vector<Entrant>& builtin_entrants() {
  using backends::OptionMap;
  static const std::vector<Entrant> all{
      {"ipopt", "ipopt", {}},
      {"ipopt-mumps", "ipopt", OptionMap{{"linear_solver", std::string("mumps")}}},
      {"ipopt-lbfgs", "ipopt", OptionMap{{"hessian_approximation", std::string("limited-memory")}}},
      {"slsqp", "slsqp", {}},
      {"ceres", "ceres", {}},
      // The adapters' settings before issue J. SLSQP's best point is stride's own rule now
      // (NLopt 2.7.1 returned the infeasible point of least objective).
      {"slsqp-plain", "slsqp",
       OptionMap{{"stop_rule", std::string("nlopt")},
                 {"scaling_max_gradient", 0.0},
                 {"variable_scaling", std::string("none")},
                 {"fixed_variables", std::string("keep")},
                 {"max_eval", std::int64_t{2000}}}},
      {"ceres-plain", "ceres",
       OptionMap{{"schedule", std::string("classic")},
                 {"scaling_max_gradient", 0.0},
                 {"bound_handling", std::string("ceres")},
                 {"max_outer", std::int64_t{30}},
                 {"max_inner_iterations", std::int64_t{500}}}},
  };
  return all;
}

const std::vector<std::string>& start_kinds() {
  static const std::vector<std::string> kinds{"naive",       "relaxed",       "near_kappa",
                                              "near_coarse", "near_distance", "near_T"};
  return kinds;
}

std::vector<Instance> suite_instances(const Suite& s) {
  std::vector<Instance> out;
  for (const SuiteModel& m : s.models) {
    for (const int N : s.sizes) {
      for (int k = 0; k < m.ensemble.instances; ++k) out.push_back(make_instance(m, N, k));
    }
  }
  return out;
}

Suite parse_suite(const std::string& text, const std::string& name, const std::string& dir,
                  const std::vector<std::string>& sets) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError("--suite", name + ":" + std::to_string(e.mark.line + 1),
                      "well-formed YAML (" + e.msg + ")");
  } catch (const YAML::Exception& e) {
    throw ConfigError("--suite", name, std::string("well-formed YAML (") + e.what() + ")");
  }
  try {
    if (!root.IsMap()) throw ConfigError("--suite", name, "a YAML map");
    check_keys(root, "suite.", {"models", "N", "starts", "ensemble", "solvers", "time_limit"});
    Suite s;
    s.source = name;
    const Ensemble ensemble = read_ensemble(root["ensemble"], "suite.ensemble");
    const YAML::Node models = root["models"];
    if (!models || !models.IsMap() || models.size() == 0) {
      throw ConfigError("suite.models", models ? scalar_text(models) : "(missing)",
                        "a map of models by name, e.g. {prr: {}}");
    }
    for (const auto& kv : models) {
      s.models.push_back(read_model(kv.first.as<std::string>(), kv.second, dir, ensemble, sets));
    }
    s.sizes = read_sizes(root["N"]);
    s.starts = read_strings(root["starts"], "suite.starts");
    for (const std::string& st : s.starts) {
      const auto& kinds = start_kinds();
      if (std::find(kinds.begin(), kinds.end(), st) == kinds.end()) {
        throw ConfigError("suite.starts", st,
                          "naive, relaxed, near_kappa, near_coarse, near_distance, near_T");
      }
      if (std::count(s.starts.begin(), s.starts.end(), st) > 1) {
        throw ConfigError("suite.starts", st, "each kind of start once");
      }
    }
    if (std::find(s.starts.begin(), s.starts.end(), "near_coarse") != s.starts.end()) {
      for (const int N : s.sizes) {
        if (N < 4)
          throw ConfigError("suite.N", std::to_string(N), "N >= 4 with near_coarse starts");
      }
    }
    const YAML::Node solvers = root["solvers"];
    if (!solvers || !solvers.IsSequence() || solvers.size() == 0) {
      throw ConfigError("suite.solvers", solvers ? scalar_text(solvers) : "(missing)",
                        "a non-empty list of solvers");
    }
    for (std::size_t i = 0; i < solvers.size(); ++i) {
      Entrant e = read_entrant(solvers[i], i);
      for (const Entrant& other : s.solvers) {
        if (other.name == e.name) {
          throw ConfigError("suite.solvers[" + std::to_string(i) + "]", e.name,
                            "each solver name once");
        }
      }
      s.solvers.push_back(std::move(e));
    }
    if (const YAML::Node t = root["time_limit"]) {
      try {
        s.time_limit = t.as<double>();
      } catch (const YAML::Exception&) {
        throw ConfigError("suite.time_limit", scalar_text(t), "seconds > 0");
      }
      if (!(s.time_limit > 0 && s.time_limit <= 1e6)) {
        throw ConfigError("suite.time_limit", num(s.time_limit), "seconds in (0, 1e6]");
      }
    }
    check_instances(s);
    return s;
  } catch (const YAML::Exception& e) {
    throw ConfigError("--suite", name, std::string("a suite of known shape (") + e.what() + ")");
  }
}

Suite load_suite(const std::string& path, const std::vector<std::string>& sets) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(path, ec)) throw ConfigError("--suite", path, "a readable YAML file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_suite(text, path, fs::path(path).parent_path().string(), sets);
}

}  // namespace stride::apps
