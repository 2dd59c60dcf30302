#include "stride/compare/suite.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "stride/config/file_keys.hpp"
#include "stride/config/key_yaml.hpp"
#include "stride/problem/near_miss.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::compare {

using config::Ensemble;
using config::load_run_config;
using config::num;
using config::number_at;
using config::parse_yaml_text;
using config::read_ensemble;
using config::read_yaml_file;
using config::RunConfig;
using config::yaml_text;
using problem::ConfigError;

namespace {

namespace fs = std::filesystem;

/// More solves than a day of this machine is a mistake in the file, said at once.
constexpr double kMaxSolves = 100000;
/// Each (model, N) is loaded to check it: a bound on the checking too.
constexpr double kMaxGrids = 1000;

std::string scalar_text(const YAML::Node& n) {
  return n.IsScalar() ? n.as<std::string>() : std::string(n.IsMap() ? "(a map)" : "(a list)");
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

/// A list of kinds of start: known, each once, N >= 4 where one is near_coarse.
std::vector<std::string> read_starts(const YAML::Node& n, const std::string& key) {
  std::vector<std::string> starts = read_strings(n, key);
  check_start_kinds(starts, key);
  return starts;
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
    throw ConfigError(key, name,
                      "a built-in solver (" + list + ") or {name, backend, options, strategy}");
  }
  if (!n.IsMap())
    throw ConfigError(key, scalar_text(n), "a solver name or {name, backend, options, strategy}");
  config::check_file_keys(n, key + ".", suite_solver_keys());
  Entrant e;
  if (!n["name"] || !n["name"].IsScalar()) {
    throw ConfigError(key + ".name", n["name"] ? scalar_text(n["name"]) : "(missing)", "a name");
  }
  e.name = n["name"].as<std::string>();
  check_safe_name(e.name, key + ".name");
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
  if (const YAML::Node st = n["strategy"]) {
    // Checked against each model where the instances are (entrant_config): a strategy's
    // section may depend on the problem it runs on.
    if (!(st.IsScalar() || st.IsMap()) || (st.IsScalar() && st.Scalar().empty())) {
      throw ConfigError(key + ".strategy", scalar_text(st),
                        "a strategy (" + strategies::strategy_names_text() +
                            ") or a strategy section, e.g. {type: two-stage, stage1: {N: 20}}");
    }
    e.strategy = yaml_text(st);
  }
  return e;
}

/// An ensemble made usable: checked ranges.
void check_ensemble(const Ensemble& e, const std::string& key) {
  config::check_ensemble(e, key + ".instances", key + ".scale");
}

std::string resolve(const std::string& path, const std::string& dir) {
  if (path.empty() || fs::path(path).is_absolute() || dir.empty()) return path;
  return (fs::path(dir) / path).lexically_normal().string();
}

SuiteModel read_model(const std::string& name, const YAML::Node& n, const std::string& dir,
                      const Ensemble& suite_ensemble, const std::vector<std::string>& sets) {
  const std::string key = "suite.models." + name;
  check_safe_name(name, "suite.models");
  SuiteModel m;
  m.name = name;
  m.ensemble = suite_ensemble;
  if (n.IsNull()) return m;
  if (!n.IsMap())
    throw ConfigError(key, scalar_text(n), "a map {config, set, ensemble, starts} or {}");
  config::check_file_keys(n, key + ".", suite_model_keys());
  if (n["starts"]) m.starts = read_starts(n["starts"], key + ".starts");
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
  Instance i{m.name, N, k, 0, {}, {}, m.config, m.starts};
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
    i.sets = sets;
  } catch (const ConfigError& e) {
    if (e.key().rfind("suite.", 0) == 0) throw;
    throw ConfigError(where + " (N = " + std::to_string(N) + "): " + e.key(), e.value(),
                      e.allowed());
  }
  return i;
}

/// Solves the suite asks for: per model, its instances x N x (its starts x the single-solve
/// entrants + the strategy entrants where it starts naive).
double count_solves(const Suite& s) {
  std::size_t single = 0, strategy = 0;
  for (const Entrant& e : s.solvers) (e.runs_strategy() ? strategy : single) += 1;
  double solves = 0;
  for (const SuiteModel& m : s.models) {
    const bool naive = std::find(m.starts.begin(), m.starts.end(), "naive") != m.starts.end();
    solves += static_cast<double>(m.ensemble.instances) * static_cast<double>(s.sizes.size()) *
              static_cast<double>(m.starts.size() * single + (naive ? strategy : 0));
  }
  return solves;
}

/// Each entrant's options as its backend reads them, over each model's own solver options.
void check_entrant_options(const Suite& s, const Instance& first_of_model) {
  for (std::size_t i = 0; i < s.solvers.size(); ++i) {
    const Entrant& e = s.solvers[i];
    backends::OptionMap options = first_of_model.config.backend_options(e.backend);
    for (const auto& [key, value] : e.options) options[key] = value;
    const std::vector<backends::OptionProblem> problems =
        backends::make_solver(e.backend)->check_options(options);
    if (!problems.empty()) {
      throw ConfigError("suite.solvers[" + std::to_string(i) + "] (" + e.name + "), model " +
                            first_of_model.model + ": " + problems[0].key,
                        problems[0].value, problems[0].allowed);
    }
  }
}

}  // namespace

void check_start_kinds(const std::vector<std::string>& starts, const std::string& key) {
  const auto& kinds = start_kinds();
  for (const std::string& st : starts) {
    if (std::find(kinds.begin(), kinds.end(), st) == kinds.end()) {
      std::string list;
      for (const auto& k : kinds) list += (list.empty() ? "" : ", ") + k;
      throw ConfigError(key, st, list);
    }
    if (std::count(starts.begin(), starts.end(), st) > 1) {
      throw ConfigError(key, st, "each kind of start once");
    }
  }
}

namespace {

/// The characters a name of a file under --out may hold.
bool safe_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '+' || c == '-';
}
bool safe_name_start(char c) {
  return safe_name_char(c) && c != '.' && c != '_' && c != '+' && c != '-';
}
constexpr std::size_t kMaxName = 64;

}  // namespace

void check_safe_name(const std::string& name, const std::string& key) {
  const bool ok = !name.empty() && name.size() <= kMaxName &&
                  std::all_of(name.begin(), name.end(), safe_name_char) &&
                  safe_name_start(name.front());
  if (!ok) {
    throw ConfigError(key, name.empty() ? std::string("\"\" (empty)") : name,
                      "a name of 1-64 letters, digits, '.', '_', '+' or '-', starting with a "
                      "letter or digit (it names files under --out)");
  }
}

std::string safe_name_from(std::string text) {
  for (char& c : text) {
    if (!safe_name_char(c)) c = '_';
  }
  if (text.size() > kMaxName) text.resize(kMaxName);
  if (text.empty() || !safe_name_start(text.front())) text = "m" + text.substr(0, kMaxName - 1);
  return text;
}

void check_suite(const Suite& s) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < s.solvers.size(); ++i) {
    const std::string key = "suite.solvers[" + std::to_string(i) + "]";
    check_safe_name(s.solvers[i].name, key);
    if (!names.insert(s.solvers[i].name).second) {
      throw ConfigError(key, s.solvers[i].name, "each solver name once");
    }
  }
  std::set<std::string> model_names;
  bool any_naive = false;
  for (const SuiteModel& m : s.models) {
    check_safe_name(m.name, "suite.models");
    if (!model_names.insert(m.name).second) {
      throw ConfigError("suite.models", m.name, "each model name once");
    }
    check_ensemble(m.ensemble, "suite.models." + m.name + ".ensemble");
    any_naive = any_naive || std::find(m.starts.begin(), m.starts.end(), "naive") != m.starts.end();
  }
  for (std::size_t i = 0; i < s.solvers.size(); ++i) {
    if (s.solvers[i].runs_strategy() && !any_naive) {
      throw ConfigError("suite.solvers[" + std::to_string(i) + "].strategy", s.solvers[i].strategy,
                        "a strategy entrant starts from the naive guess: a suite whose starts "
                        "include naive");
    }
  }
  if (static_cast<double>(s.models.size() * s.sizes.size()) > kMaxGrids) {
    throw ConfigError("suite",
                      num(static_cast<double>(s.models.size() * s.sizes.size())) + " grids",
                      "at most " + num(kMaxGrids) + " (models x N)");
  }
  if (const double solves = count_solves(s); solves > kMaxSolves) {
    throw ConfigError(
        "suite", num(solves) + " solves",
        "at most " + num(kMaxSolves) + " (models x instances x N x starts x solvers)");
  }
  // The first and the most perturbed instance of every model and size: the others differ from
  // them only in the ensemble parameter's value. Each strategy entrant on the first.
  for (const SuiteModel& m : s.models) {
    for (const int N : s.sizes) {
      const Instance first = make_instance(m, N, 0);
      if (N == s.sizes.front()) check_entrant_options(s, first);
      if (m.ensemble.instances > 1) (void)make_instance(m, N, m.ensemble.instances - 1);
      for (std::size_t i = 0; i < s.solvers.size(); ++i) {
        if (s.solvers[i].runs_strategy()) (void)entrant_config(first, s.solvers[i]);
      }
    }
  }
}

RunConfig entrant_config(const Instance& instance, const Entrant& entrant) {
  std::vector<std::string> sets = instance.sets;
  sets.push_back("solver.backend=" + entrant.backend);
  // The section replaces the model's own: a word is its type, a map the whole section.
  const bool word = entrant.strategy.find_first_of("{:") == std::string::npos;
  sets.push_back(word ? "strategy={type: " + entrant.strategy + "}"
                      : "strategy=" + entrant.strategy);
  try {
    return load_run_config(instance.config_file, sets);
  } catch (const ConfigError& e) {
    throw ConfigError("solver " + entrant.name + " on " + instance.model +
                          " (N = " + std::to_string(instance.N) + "): " + e.key(),
                      e.value(), e.allowed());
  }
}

const std::vector<Entrant>& builtin_entrants() {
  using backends::OptionMap;

  static const std::vector<Entrant> all{
      {"ipopt", "ipopt", {}},
      {"ipopt-mumps", "ipopt", OptionMap{{"linear_solver", std::string("mumps")}}},
      {"ipopt-lbfgs", "ipopt", OptionMap{{"hessian_approximation", std::string("limited-memory")}}},
      {"slsqp", "slsqp", {}},
      {"ceres", "ceres", {}},
      // The adapters' settings before they were tuned (docs/experiments.md, solver comparison at
      // its best). SLSQP's best point is stride's own rule now (NLopt 2.7.1 returned the infeasible
      // point of least objective).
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
  static const std::vector<std::string> kinds{
      "naive", "relaxed", "near_kappa", "near_coarse", "near_distance", "near_T", "near_gravity"};
  return kinds;
}

namespace {

/// "a, b, c".
std::string words(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::vector<std::string> entrant_names(const std::vector<Entrant>& entrants) {
  std::vector<std::string> names;
  for (const Entrant& e : entrants) names.push_back(e.name);
  return names;
}

}  // namespace

const std::vector<config::ConfigKey>& suite_keys() {
  static const std::vector<config::ConfigKey> keys{
      config::file_key(
          "models", "a map of models by name, each a map (below) or {}", "none (required)",
          "the models: `prr: {}` is the spec's problem; a name is 1-64 letters, digits, `.`, `_`, "
          "`+` or `-`"),
      config::file_key("N", "a non-empty list of integers in [2, 100000], each once",
                       "none (required)", "the grid sizes every model is solved at"),
      config::file_key(
          "starts", "a non-empty list of kinds of start, each once", "none",
          "every model's that names none of its own: " + words(start_kinds()) + " (docs/usage.md)"),
      config::file_key(
          "ensemble", config::ensemble_allowed(), "1",
          "every model at every size solved on this many instances, as a study's cells are (a "
          "model's own ensemble wins key by key)"),
      config::file_key(
          "solvers", "a non-empty list of solver names or solver maps (below)", "none (required)",
          "the entrants: " + words(entrant_names(builtin_entrants())) + ", or one's own"),
      config::file_key(
          "time_limit", "seconds in (0, 1e6]", "120",
          "per solve (each solve of a strategy's); --time-limit wins, an entrant's own option may "
          "only lower it"),
  };
  return keys;
}

const std::vector<config::ConfigKey>& suite_model_keys() {
  static const std::vector<config::ConfigKey> keys{
      config::file_key("config", "a configuration file, relative to the suite file",
                       "the spec's problem", "the model's configuration"),
      config::file_key("set", "a non-empty list of KEY=VALUE", "none",
                       "overrides of the model's configuration (the command's --set wins)"),
      config::file_key("ensemble", "{instances, scale, parameter}, or an integer", "the suite's",
                       "the model's ensemble, over the suite's key by key"),
      config::file_key("starts", "a non-empty list of kinds of start, each once", "the suite's",
                       "the model's own kinds of start"),
  };
  return keys;
}

const std::vector<config::ConfigKey>& suite_solver_keys() {
  static const std::vector<config::ConfigKey> keys{
      config::file_key("name", "a name (as a model's)", "none (required)",
                       "the entrant's name in the tables"),
      config::file_key("backend", "ipopt, slsqp or ceres", "none (required)",
                       "the backend it runs on"),
      config::file_key("options", "a map of the backend's options", "{}",
                       "over the configuration's solver.<backend> options"),
      config::file_key(
          "strategy", "a strategy, as a configuration's `strategy` section", "none",
          "the strategy it runs on its own backend from the naive guess (rows for the naive start "
          "only)"),
  };
  return keys;
}

std::string suite_reference_markdown() {
  return "\n## Comparison suite files (`stride compare --suite FILE`)\n\nA suite file names the "
         "instances (models x sizes x ensemble instances), the kinds of start and the solvers "
         "of a comparison. Every key is checked before anything is solved (an unknown key, a "
         "key given twice, a wrong type: exit 2 naming it).\n\n" +
         config::key_table_markdown(suite_keys()) + "\nEach of `models`:\n\n" +
         config::key_table_markdown(suite_model_keys()) +
         "\nEach of `solvers` that is a map (a name alone is a ready entrant):\n\n" +
         config::key_table_markdown(suite_solver_keys());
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
  const YAML::Node root = parse_yaml_text(text, name, "--suite");
  try {
    if (!root.IsMap()) throw ConfigError("--suite", name, "a YAML map");
    config::check_file_keys(root, "suite.", suite_keys());
    Suite s;
    s.source = name;
    const Ensemble ensemble = read_ensemble(root["ensemble"], "suite.ensemble");
    const YAML::Node models = root["models"];
    if (!models || !models.IsMap() || models.size() == 0) {
      throw ConfigError("suite.models", models ? scalar_text(models) : "(missing)",
                        "a map of models by name, e.g. {prr: {}}");
    }
    std::set<std::string> model_names;
    for (const auto& kv : models) {
      const std::string model = kv.first.as<std::string>();
      if (!model_names.insert(model).second) {
        throw ConfigError("suite.models." + model, "(given twice)", "each model once");
      }
      s.models.push_back(read_model(model, kv.second, dir, ensemble, sets));
    }
    s.sizes = read_sizes(root["N"]);
    // The suite's starts are every model's that names none of its own; the report lists the
    // suite's kinds first, then any a model adds.
    const bool every_model_has_its_own = std::all_of(
        s.models.begin(), s.models.end(), [](const SuiteModel& m) { return !m.starts.empty(); });
    if (root["starts"] || !every_model_has_its_own) {
      s.starts = read_starts(root["starts"], "suite.starts");
    }
    for (SuiteModel& m : s.models) {
      if (m.starts.empty()) m.starts = s.starts;
      for (const std::string& st : m.starts) {
        if (std::find(s.starts.begin(), s.starts.end(), st) == s.starts.end())
          s.starts.push_back(st);
      }
      if (std::find(m.starts.begin(), m.starts.end(), "near_coarse") != m.starts.end()) {
        for (const int N : s.sizes) {
          if (N < 4)
            throw ConfigError("suite.N", std::to_string(N), "N >= 4 with near_coarse starts");
        }
      }
    }
    const YAML::Node solvers = root["solvers"];
    if (!solvers || !solvers.IsSequence() || solvers.size() == 0) {
      throw ConfigError("suite.solvers", solvers ? scalar_text(solvers) : "(missing)",
                        "a non-empty list of solvers");
    }
    for (std::size_t i = 0; i < solvers.size(); ++i)
      s.solvers.push_back(read_entrant(solvers[i], i));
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
    check_suite(s);
    return s;
  } catch (const YAML::Exception& e) {
    throw ConfigError("--suite", name, std::string("a suite of known shape (") + e.what() + ")");
  }
}

Suite load_suite(const std::string& path, const std::vector<std::string>& sets) {
  return parse_suite(read_yaml_file(path, "--suite", "a readable YAML file"), path,
                     fs::path(path).parent_path().string(), sets);
}

}  // namespace stride::compare
