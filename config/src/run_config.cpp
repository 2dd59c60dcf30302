#include "stride/config/run_config.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "run_keys.hpp"
#include "stride/config/key_yaml.hpp"
#include "stride/config/mjcf.hpp"
#include "stride/mpc/mpc_keys.hpp"
#include "stride/problem/config_keys.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::config {

using problem::ConfigError;

namespace {

using problem::ProblemConfig;

[[noreturn]] void bad(const std::string& key, const YAML::Node& n, const std::string& allowed) {
  throw ConfigError(key, n.IsDefined() ? yaml_text(n) : "(missing)", allowed);
}

template <class T>
std::vector<std::string> with(std::vector<std::string> names, const std::vector<T>& more) {
  names.insert(names.end(), more.begin(), more.end());
  return names;
}

/// The elements of a chain's list (joints, links, contacts): each a map of `keys`, starting from
/// fresh(i).
template <class T>
std::vector<T> read_elements(const YAML::Node& list, const std::string& where,
                             const std::vector<problem::Key<T>>& keys, T (*fresh)(std::size_t)) {
  if (!list || !list.IsSequence()) bad(where, list, "a list");
  std::vector<T> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string k = where + "[" + std::to_string(i) + "]";
    check_known(list[i], k, key_names(keys));
    T element = fresh(i);
    read_keys(list[i], k + ".", keys, element);
    out.push_back(element);
  }
  return out;
}

problem::PlanarChain read_model(const YAML::Node& n) {
  const std::string key = "problem.model";
  if (n.IsScalar()) {
    const std::string name = n.as<std::string>();
    if (name == "prr") return problem::prr_chain();
    if (name == "cart_double_pendulum") return problem::cart_double_pendulum();
    bad(key, n, "prr, cart_double_pendulum, or a map with base, joints, links, contacts");
  }
  check_known(n, key,
              with(key_names(problem::chain_keys()),
                   std::vector<std::string>{"joints", "links", "contacts"}));
  problem::PlanarChain c;
  read_keys(n, key + ".", problem::chain_keys(), c);
  c.joints =
      read_elements(n["joints"], key + ".joints", problem::joint_keys(), &problem::default_joint);
  c.links = read_elements(n["links"], key + ".links", problem::link_keys(), &problem::default_link);
  if (n["contacts"]) {
    c.contacts = read_elements(n["contacts"], key + ".contacts", problem::contact_point_keys(),
                               &problem::default_contact_point);
  }
  return c;
}

void read_problem(const YAML::Node& n, ProblemConfig& c) {
  check_known(n, "problem",
              with(std::vector<std::string>{"model"}, key_names(problem::problem_keys())));
  if (n["model"]) {
    const YAML::Node model = n["model"];
    std::optional<MjcfModel> mjcf;
    if (model.IsMap() && model["mjcf"]) {
      check_known(model, "problem.model", {"mjcf"});
      if (!model["mjcf"].IsScalar()) bad("problem.model.mjcf", model["mjcf"], "a file name");
      mjcf = read_mjcf(model["mjcf"].Scalar());
      c.model = mjcf->chain;
    } else {
      c.model = read_model(model);
    }
    // A new model: sizes of the per-coordinate defaults follow it unless given.
    const std::size_t dof = c.model.dof(), m = c.model.num_actuated();
    if (c.q_initial.size() != dof) c.q_initial.assign(dof, 0.0);
    if (c.qd_initial.size() != dof) c.qd_initial.assign(dof, 0.0);
    if (c.qd_final.size() != dof) c.qd_final.assign(dof, 0.0);
    if (c.q_lower.size() != dof) c.q_lower.assign(dof, -ProblemConfig::kInf);
    if (c.q_upper.size() != dof) c.q_upper.assign(dof, ProblemConfig::kInf);
    if (c.qd_max.size() != dof) c.qd_max.assign(dof, 20.0);
    if (c.u_max.size() != m) c.u_max.assign(m, 50.0);
    if (mjcf) {  // the file's ranges and motors, unless the keys below say otherwise
      c.q_lower = mjcf->q_lower;
      c.q_upper = mjcf->q_upper;
      c.u_max = mjcf->u_max;
    }
  }
  read_keys(n, "problem.", problem::problem_keys(), c);
}

backends::OptionValue option_value(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) bad(key, n, "a number or a string");
  return backends::parse_option_value(n.Scalar());
}

/// solver.<backend>: the options of every backend given, each checked by its backend whichever
/// one runs.
void read_backend_options(const YAML::Node& n, RunConfig& r) {
  for (const std::string& name : backends::backend_names()) {
    const std::string key = "solver." + name;
    if (!n[name]) continue;
    if (!n[name].IsMap()) bad(key, n[name], "a map of " + name + " options");
    backends::OptionMap& map = r.solver_options[name];
    for (const auto& kv : n[name]) {
      const std::string k = kv.first.as<std::string>();
      map[k] = option_value(kv.second, key + "." + k);
    }
    const std::vector<backends::OptionProblem> problems =
        backends::make_solver(name)->check_options(map);
    if (!problems.empty()) {
      throw ConfigError(problems[0].key, problems[0].value, problems[0].allowed);
    }
  }
}

/// A stage's problem: the target problem with `overrides` (the same keys as `problem`) applied.
problem::ProblemConfig stage_problem(const problem::ProblemConfig& base,
                                     const YAML::Node& overrides, const std::string& where) {
  problem::ProblemConfig c = base;
  if (overrides.IsDefined() && !overrides.IsNull()) {
    try {
      read_problem(overrides, c);
      c.validate();
    } catch (const ConfigError& e) {
      std::string key = e.key();
      if (key.rfind("problem", 0) == 0) key = where + key.substr(7);
      throw ConfigError(key, e.value(), e.allowed());
    }
  }
  return c;
}

/// The stages before the problem: two-stage's first (the paper's best cell unless
/// strategy.stage1 overrides it), continuation's list.
void read_stages(const YAML::Node& n, RunConfig& r) {
  const strategies::Preliminary kind =
      strategies::strategy_info(strategies::strategy_kind(r.strategy.type)).preliminary;
  if (kind == strategies::Preliminary::kDefault) {
    const problem::ProblemConfig first = strategies::two_stage_first(r.problem);
    r.preliminary = {n["stage1"] ? stage_problem(first, n["stage1"], "strategy.stage1") : first};
  } else if (kind == strategies::Preliminary::kListed) {
    if (!n["stages"] || !n["stages"].IsSequence() || n["stages"].size() == 0) {
      bad("strategy.stages", n["stages"], "a non-empty list of problem overrides");
    }
    for (std::size_t i = 0; i < n["stages"].size(); ++i) {
      r.preliminary.push_back(
          stage_problem(r.problem, n["stages"][i], "strategy.stages[" + std::to_string(i) + "]"));
    }
  }
}

/// The mpc section's pushes, then check_mpc.
void read_mpc(const YAML::Node& n, RunConfig& r) {
  r.mpc_given = true;
  if (n["pushes"]) {
    r.mpc.pushes = read_elements(n["pushes"], "mpc.pushes", mpc::push_keys(), &mpc::default_push);
  }
  check_mpc(r);
}

/// Sets a dotted key in a YAML tree to the parsed value text.
void set_path(YAML::Node root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set", assignment, "key=value, e.g. problem.N=100");
  }
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(key, text, std::string("a YAML value (") + e.what() + ")");
  }
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  if (parts.empty()) throw ConfigError("--set", assignment, "key=value");
  // solver.ipopt.<option>: the option name itself may contain no dots; everything else nests.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (next.IsDefined() && !next.IsMap()) {
      throw ConfigError(key, text, "a key under a map; " + parts[i] + " is a value");
    }
    if (!next.IsDefined()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    }
    chain.push_back(next);
  }
  chain.back()[parts.back()] = value;
}

/// What a solve of `c` needs in memory per interval, with a margin: an interval's Hessian and
/// Jacobian blocks grow as the square of the model's coordinates (docs/experiments.md, set-up and
/// memory of large models).
constexpr double kBytesPerIntervalAndCoordinateSquared = 5e3;

double bytes_per_interval(const ProblemConfig& c) {
  const double dof = static_cast<double>(std::max<std::size_t>(c.model.dof(), 3));
  return kBytesPerIntervalAndCoordinateSquared * dof * dof;
}

std::string byte_text(double bytes) {
  std::ostringstream os;
  os << std::setprecision(3);
  if (bytes >= 1e9) {
    os << bytes / 1e9 << " GB";
  } else if (bytes >= 1e6) {
    os << bytes / 1e6 << " MB";
  } else {
    os << bytes / 1e3 << " KB";
  }
  return os.str();
}

/// Throws ConfigError naming `key` = `value` when `intervals` intervals of c's model (`what`)
/// need more memory than this machine has.
/// This machine's memory (bytes); 0 when unknown.
double machine_memory() {
  const double pages = static_cast<double>(sysconf(_SC_PHYS_PAGES));
  const double page = static_cast<double>(sysconf(_SC_PAGE_SIZE));
  return pages > 0 && page > 0 ? pages * page : 0;
}

void check_fits(const ProblemConfig& c, double intervals, const std::string& key,
                const std::string& value, const std::string& what, const std::string& advice) {
  const double memory = machine_memory();
  if (!(memory > 0)) return;  // unknown: nothing to judge by
  const double need = intervals * bytes_per_interval(c);
  if (need > memory) {
    std::ostringstream os;
    os << "what fits in memory: " << what << " need about " << byte_text(need) << ", "
       << byte_text(memory) << " here; " << advice;
    throw ConfigError(key, value, os.str());
  }
}

void check_memory(const ProblemConfig& c, const std::string& key) {
  const double memory = machine_memory();
  if (!(memory > 0)) return;  // unknown: nothing to judge by
  const double per = bytes_per_interval(c);
  const double fits = std::floor(memory / per);
  if (static_cast<double>(c.N) > fits) {
    std::ostringstream os;
    os << "at most " << static_cast<long long>(fits) << " intervals on this machine (a solve "
       << "of this model, " << c.model.dof() << " coordinates, needs about " << byte_text(per)
       << " per interval; " << byte_text(memory) << " of memory here)";
    throw ConfigError(key, std::to_string(c.N), os.str());
  }
}

/// Set-up seconds per interval and cubed coordinate on this kind of machine (docs/experiments.md,
/// as above); only for the announcement below.
constexpr double kSetupSecondsPerIntervalAndCoordinateCubed = 6e-7;
/// A set-up expected to take longer is announced.
constexpr double kAnnouncedSetupSeconds = 10;

/// A relative path written in a configuration file means "beside this file", wherever stride
/// is run from (and the config.yaml a run saves keeps working from anywhere): made absolute
/// here, before --set (whose paths are the shell's, relative to the current directory).
void resolve_file_paths(YAML::Node& root, const std::string& config_path) {
  if (config_path.empty() || !root.IsMap()) return;
  const std::filesystem::path dir = std::filesystem::absolute(config_path).parent_path();
  const auto resolve = [&](YAML::Node node) {
    if (!node || !node.IsScalar() || node.Scalar().empty()) return;
    const std::filesystem::path p(node.Scalar());
    if (p.is_relative()) node = (dir / p).lexically_normal().string();
  };
  resolve(root["warm_start"]);
  const YAML::Node problem = root["problem"];
  if (problem && problem.IsMap() && problem["model"] && problem["model"].IsMap()) {
    resolve(problem["model"]["mjcf"]);
  }
  if (root["solver"] && root["solver"].IsMap()) resolve(root["solver"]["option_file"]);
}

RunConfig parse_run_config(YAML::Node root, const std::vector<std::string>& overrides,
                           const std::string& config_path) {
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) bad("config", root, "a map with problem, solver, warm_start, strategy");
  resolve_file_paths(root, config_path);
  for (const auto& o : overrides) set_path(root, o);
  check_known(root, "", with(key_names(run_keys()), run_map_keys()));
  RunConfig r;
  if (root["problem"]) {
    if (!root["problem"].IsMap()) bad("problem", root["problem"], "a map of problem keys");
    if (root["problem"]["model"] && root["problem"]["model"].IsScalar()) {
      r.model_name = root["problem"]["model"].Scalar();
    } else if (root["problem"]["model"]) {
      r.model_name = "custom";
    }
    read_problem(root["problem"], r.problem);
  }
  read_keys(root, "", run_keys(), r);
  if (root["solver"]) read_backend_options(root["solver"], r);
  r.problem.validate();
  if (root["strategy"]) read_stages(root["strategy"], r);
  if (root["mpc"]) read_mpc(root["mpc"], r);
  if (!r.option_file.empty()) {
    std::error_code ec;
    std::ifstream probe(r.option_file);
    if (std::filesystem::is_directory(r.option_file, ec) || !probe) {
      throw ConfigError("solver.option_file", r.option_file, "a readable Ipopt option file");
    }
    if (r.backend != "ipopt") {
      throw ConfigError("solver.option_file", r.option_file,
                        "only with solver.backend = ipopt (" + r.backend +
                            " takes its options from solver." + r.backend + ")");
    }
  }
  check_memory(r.problem, "problem.N");
  for (std::size_t i = 0; i < r.preliminary.size(); ++i) {
    check_memory(r.preliminary[i],
                 strategies::strategy_kind(r.strategy.type) == strategies::StrategyKind::kTwoStage
                     ? "strategy.stage1.N"
                     : "strategy.stages[" + std::to_string(i) + "].N");
  }
  return r;
}

}  // namespace

void check_mpc(const RunConfig& r) {
  const mpc::MpcOptions& m = r.mpc;
  const problem::ProblemConfig& p = r.problem;
  mpc::check_options(p, m);  // the controller's own checks; its warnings are the command's
  // The horizons' grids are recorded before the loop: they must fit in memory together.
  const std::vector<int> grids = mpc::grid_intervals(p, m);
  double intervals = 0;
  for (const int n : grids) intervals += n;
  check_fits(p, intervals, "mpc.intervals", std::to_string(m.intervals),
             "the horizons' " + std::to_string(grids.size()) + " grids (" +
                 std::to_string(static_cast<long long>(intervals)) +
                 " intervals in all, recorded before the loop)",
             "fewer intervals, a shorter horizon or mpc.shrinking: shorter_intervals need less");
}

std::string setup_notice(const ProblemConfig& c) {
  const double dof = static_cast<double>(c.model.dof());
  const double seconds =
      kSetupSecondsPerIntervalAndCoordinateCubed * static_cast<double>(c.N) * dof * dof * dof;
  if (!(seconds > kAnnouncedSetupSeconds)) return {};
  std::ostringstream os;
  os << std::setprecision(2) << "setting up the NLP of " << c.N << " intervals of a model of "
     << c.model.dof() << " coordinates: expected to take about ";
  if (seconds < 120) {
    os << std::lround(seconds) << " s";
  } else if (seconds < 7200) {
    os << std::lround(seconds / 60) << " min";
  } else {
    os << seconds / 3600 << " h";
  }
  os << " before the first iteration (it grows as N times the cube of the coordinates; Ctrl-C "
        "takes effect when it is done)";
  return os.str();
}

RunConfig load_run_config(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text =
      path.empty() ? "" : read_yaml_file(path, "config", "a readable YAML file");
  return parse_run_config_text(text, path.empty() ? "config" : path, overrides, path);
}

RunConfig parse_run_config_text(const std::string& text, const std::string& name,
                                const std::vector<std::string>& overrides,
                                const std::string& config_path) {
  YAML::Node root(YAML::NodeType::Map);
  if (!text.empty()) root = parse_yaml_text(text, name, "config");
  try {
    return parse_run_config(root, overrides, config_path);
  } catch (const YAML::Exception& e) {
    // A shape the readers above did not expect (e.g. a key that is itself a map).
    throw ConfigError("config", name,
                      std::string("a configuration of known shape (") + e.what() + ")");
  }
}

strategies::StrategyRequest strategy_request(const RunConfig& rc,
                                             const backends::SolveOptions& solve,
                                             const strategies::StartPoint* start,
                                             problem::RecordingPool* recordings) {
  return {.problem = rc.problem,
          .preliminary = rc.preliminary,
          .options = rc.strategy,
          .backend = rc.backend,
          .solve = solve,
          .start = start,
          .recordings = recordings};
}

const backends::OptionMap& RunConfig::backend_options(const std::string& name) const {
  static const backends::OptionMap none;
  const auto it = solver_options.find(name.empty() ? backend : name);
  return it == solver_options.end() ? none : it->second;
}

}  // namespace stride::config
