#include "run_config.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>

#include "strategy_registry.hpp"

namespace stride::apps {
namespace {

using problem::ProblemConfig;

std::string dump(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

[[noreturn]] void bad(const std::string& key, const YAML::Node& n, const std::string& allowed) {
  throw ConfigError(key, n.IsDefined() ? dump(n) : "(missing)", allowed);
}

double as_double(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) bad(key, n, "a number");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    bad(key, n, "a number");
  }
}

int as_int(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) bad(key, n, "an integer");
  try {
    return n.as<int>();
  } catch (const YAML::Exception&) {
    bad(key, n, "an integer");
  }
}

std::string as_string(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) bad(key, n, "a string");
  return n.as<std::string>();
}

std::vector<double> as_doubles(const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence()) bad(key, n, "a list of numbers, e.g. [0, 0.785, -1.571]");
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    v.push_back(as_double(n[i], key + "[" + std::to_string(i) + "]"));
  }
  return v;
}

/// Fails on any key of `n` not in `known`.
void only(const YAML::Node& n, const std::string& where, std::set<std::string> known) {
  if (!n.IsMap()) bad(where, n, "a map");
  std::set<std::string> seen;
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    // YAML allows a repeated key to be read as either value; yaml-cpp keeps the first silently.
    if (!seen.insert(k).second) {
      throw ConfigError(where.empty() ? k : where + "." + k, dump(kv.second),
                        "each key once (it is given twice in this map)");
    }
    if (!known.count(k)) {
      std::string list;
      for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
      throw ConfigError(
          where.empty() ? k : where + "." + k, dump(kv.second),
          "a known key; " + (where.empty() ? std::string("top level") : where) + " has: " + list);
    }
  }
}

problem::PlanarChain read_model(const YAML::Node& n) {
  const std::string key = "problem.model";
  if (n.IsScalar()) {
    const std::string name = n.as<std::string>();
    if (name == "prr") return problem::prr_chain();
    if (name == "cart_double_pendulum") return problem::cart_double_pendulum();
    bad(key, n, "prr, cart_double_pendulum, or a map with base, joints, links, contacts");
  }
  only(n, key, {"base", "joints", "links", "contacts"});
  problem::PlanarChain c;
  if (n["base"]) {
    only(n["base"], key + ".base", {"x", "y", "angle"});
    if (n["base"]["x"]) c.base_x = as_double(n["base"]["x"], key + ".base.x");
    if (n["base"]["y"]) c.base_y = as_double(n["base"]["y"], key + ".base.y");
    if (n["base"]["angle"]) c.base_angle = as_double(n["base"]["angle"], key + ".base.angle");
  }
  if (!n["joints"] || !n["joints"].IsSequence()) bad(key + ".joints", n["joints"], "a list");
  if (!n["links"] || !n["links"].IsSequence()) bad(key + ".links", n["links"], "a list");
  for (std::size_t i = 0; i < n["joints"].size(); ++i) {
    const YAML::Node j = n["joints"][i];
    const std::string k = key + ".joints[" + std::to_string(i) + "]";
    only(j, k, {"coordinate", "type", "offset", "angle_offset", "axis", "actuated"});
    problem::Joint joint;
    joint.coordinate = j["coordinate"] ? as_string(j["coordinate"], k + ".coordinate")
                                       : "q" + std::to_string(i + 1);
    const std::string type = j["type"] ? as_string(j["type"], k + ".type") : "revolute";
    if (type == "revolute") {
      joint.type = problem::JointType::kRevolute;
    } else if (type == "prismatic") {
      joint.type = problem::JointType::kPrismatic;
    } else {
      bad(k + ".type", j["type"], "revolute or prismatic");
    }
    if (j["offset"]) {
      const auto o = as_doubles(j["offset"], k + ".offset");
      if (o.size() != 2) bad(k + ".offset", j["offset"], "[x, y] in the parent frame (m)");
      joint.offset_x = o[0];
      joint.offset_y = o[1];
    }
    if (j["angle_offset"]) joint.angle_offset = as_double(j["angle_offset"], k + ".angle_offset");
    if (j["axis"]) {
      const auto a = as_doubles(j["axis"], k + ".axis");
      if (a.size() != 2) bad(k + ".axis", j["axis"], "[x, y], a unit vector");
      joint.axis_x = a[0];
      joint.axis_y = a[1];
    }
    if (j["actuated"]) {
      try {
        joint.actuated = j["actuated"].as<bool>();
      } catch (const YAML::Exception&) {
        bad(k + ".actuated", j["actuated"], "true or false");
      }
    }
    c.joints.push_back(joint);
  }
  for (std::size_t i = 0; i < n["links"].size(); ++i) {
    const YAML::Node l = n["links"][i];
    const std::string k = key + ".links[" + std::to_string(i) + "]";
    only(l, k, {"name", "mass", "length", "com", "inertia"});
    problem::Link link;
    link.name = l["name"] ? as_string(l["name"], k + ".name") : "link" + std::to_string(i + 1);
    if (l["mass"]) link.mass = as_double(l["mass"], k + ".mass");
    if (l["length"]) link.length = as_double(l["length"], k + ".length");
    if (l["com"]) {
      const auto v = as_doubles(l["com"], k + ".com");
      if (v.size() != 2) bad(k + ".com", l["com"], "[x, y] in the link frame (m)");
      link.com_x = v[0];
      link.com_y = v[1];
    }
    if (l["inertia"]) link.inertia = as_double(l["inertia"], k + ".inertia");
    c.links.push_back(link);
  }
  if (n["contacts"]) {
    if (!n["contacts"].IsSequence()) bad(key + ".contacts", n["contacts"], "a list");
    for (std::size_t i = 0; i < n["contacts"].size(); ++i) {
      const YAML::Node p = n["contacts"][i];
      const std::string k = key + ".contacts[" + std::to_string(i) + "]";
      only(p, k, {"name", "link", "point"});
      problem::ContactPoint cp;
      cp.name = p["name"] ? as_string(p["name"], k + ".name") : "contact" + std::to_string(i);
      const int link = as_int(p["link"], k + ".link");
      // Checked here, while it is still signed: -1 would wrap to 1.8e19 as an index.
      if (link < 0 || static_cast<std::size_t>(link) >= n["links"].size()) {
        bad(k + ".link", p["link"],
            "the index of one of the " + std::to_string(n["links"].size()) + " links (0-based)");
      }
      cp.link = static_cast<std::size_t>(link);
      if (p["point"]) {
        const auto v = as_doubles(p["point"], k + ".point");
        if (v.size() != 2) bad(k + ".point", p["point"], "[x, y] in the link frame (m)");
        cp.x = v[0];
        cp.y = v[1];
      }
      c.contacts.push_back(cp);
    }
  }
  return c;
}

void read_problem(const YAML::Node& n, ProblemConfig& c) {
  const std::string w = "problem";
  only(n, w,
       {"model", "N", "T", "slope", "gravity", "distance", "travel_joint", "contact", "weights",
        "q_initial", "qd_initial", "q_final", "qd_final", "q_lower", "q_upper", "qd_max", "u_max",
        "fn_min"});
  if (n["model"]) {
    c.model = read_model(n["model"]);
    // A new model: sizes of the per-coordinate defaults follow it unless given.
    const std::size_t dof = c.model.dof(), m = c.model.num_actuated();
    if (c.q_initial.size() != dof) c.q_initial.assign(dof, 0.0);
    if (c.qd_initial.size() != dof) c.qd_initial.assign(dof, 0.0);
    if (c.qd_final.size() != dof) c.qd_final.assign(dof, 0.0);
    if (c.q_lower.size() != dof) c.q_lower.assign(dof, -ProblemConfig::kInf);
    if (c.q_upper.size() != dof) c.q_upper.assign(dof, ProblemConfig::kInf);
    if (c.qd_max.size() != dof) c.qd_max.assign(dof, 20.0);
    if (c.u_max.size() != m) c.u_max.assign(m, 50.0);
  }
  if (n["N"]) c.N = as_int(n["N"], w + ".N");
  if (n["T"]) c.T = as_double(n["T"], w + ".T");
  if (n["slope"]) c.slope = as_double(n["slope"], w + ".slope");
  if (n["gravity"]) c.gravity = as_double(n["gravity"], w + ".gravity");
  if (n["distance"]) c.distance = as_double(n["distance"], w + ".distance");
  if (n["travel_joint"]) {
    const int j = as_int(n["travel_joint"], w + ".travel_joint");
    if (j < 0) bad(w + ".travel_joint", n["travel_joint"], "an index >= 0");
    c.travel_joint = static_cast<std::size_t>(j);
  }
  if (n["contact"]) {
    const YAML::Node k = n["contact"];
    only(k, w + ".contact", {"f0", "kappa", "mu", "vhat"});
    if (k["f0"]) c.contact.f0 = as_double(k["f0"], w + ".contact.f0");
    if (k["kappa"]) c.contact.kappa = as_double(k["kappa"], w + ".contact.kappa");
    if (k["mu"]) c.contact.mu = as_double(k["mu"], w + ".contact.mu");
    if (k["vhat"]) c.contact.vhat = as_double(k["vhat"], w + ".contact.vhat");
  }
  if (n["weights"]) {
    const YAML::Node k = n["weights"];
    only(k, w + ".weights", {"control", "acceleration", "sliding", "control_rate", "force_rate"});
    auto& ws = c.weights;
    if (k["control"]) ws.control = as_double(k["control"], w + ".weights.control");
    if (k["acceleration"])
      ws.acceleration = as_double(k["acceleration"], w + ".weights.acceleration");
    if (k["sliding"]) ws.sliding = as_double(k["sliding"], w + ".weights.sliding");
    if (k["control_rate"])
      ws.control_rate = as_double(k["control_rate"], w + ".weights.control_rate");
    if (k["force_rate"]) ws.force_rate = as_double(k["force_rate"], w + ".weights.force_rate");
  }
  if (n["q_initial"]) c.q_initial = as_doubles(n["q_initial"], w + ".q_initial");
  if (n["qd_initial"]) c.qd_initial = as_doubles(n["qd_initial"], w + ".qd_initial");
  if (n["q_final"]) c.q_final = as_doubles(n["q_final"], w + ".q_final");
  if (n["qd_final"]) c.qd_final = as_doubles(n["qd_final"], w + ".qd_final");
  if (n["q_lower"]) c.q_lower = as_doubles(n["q_lower"], w + ".q_lower");
  if (n["q_upper"]) c.q_upper = as_doubles(n["q_upper"], w + ".q_upper");
  if (n["qd_max"]) c.qd_max = as_doubles(n["qd_max"], w + ".qd_max");
  if (n["u_max"]) c.u_max = as_doubles(n["u_max"], w + ".u_max");
  if (n["fn_min"]) c.fn_min = as_double(n["fn_min"], w + ".fn_min");
}

backends::OptionValue option_value(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) bad(key, n, "a number or a string");
  return backends::parse_option_value(n.Scalar());
}

void read_solver(const YAML::Node& n, RunConfig& r) {
  only(n, "solver", {"backend", "log", "option_file", "ipopt", "slsqp", "ceres"});
  if (n["backend"]) {
    r.backend = as_string(n["backend"], "solver.backend");
    if (r.backend != "ipopt" && r.backend != "slsqp" && r.backend != "ceres") {
      bad("solver.backend", n["backend"], "ipopt, slsqp or ceres");
    }
  }
  if (n["log"]) {
    const std::string log = as_string(n["log"], "solver.log");
    if (log != "progress" && log != "solver") bad("solver.log", n["log"], "progress or solver");
    r.solver_log = log == "solver";
  }
  if (n["option_file"]) r.option_file = as_string(n["option_file"], "solver.option_file");
  for (const auto& [name, map] :
       {std::pair{"ipopt", &r.ipopt}, std::pair{"slsqp", &r.slsqp}, std::pair{"ceres", &r.ceres}}) {
    const std::string key = std::string("solver.") + name;
    if (!n[name]) continue;
    if (!n[name].IsMap()) bad(key, n[name], std::string("a map of ") + name + " options");
    for (const auto& kv : n[name]) {
      const std::string k = kv.first.as<std::string>();
      (*map)[k] = option_value(kv.second, key + "." + k);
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

void read_strategy(const YAML::Node& n, RunConfig& r) {
  only(n, "strategy",
       {"type", "warm_start_mode", "stage1", "stages", "physical_transfer", "predict"});
  const auto flag = [&](const char* name, bool& into) {
    if (!n[name]) return;
    const std::string key = std::string("strategy.") + name;
    const std::string v = as_string(n[name], key);
    if (v != "true" && v != "false") bad(key, n[name], "true or false");
    into = v == "true";
  };
  flag("physical_transfer", r.physical_transfer);
  flag("predict", r.predict);
  if (n["type"]) {
    r.strategy = as_string(n["type"], "strategy.type");
    if (!find_strategy(r.strategy)) bad("strategy.type", n["type"], strategy_names_text());
  }
  if (n["warm_start_mode"]) {
    r.warm_start_mode = as_string(n["warm_start_mode"], "strategy.warm_start_mode");
    if (r.warm_start_mode != "primal" && r.warm_start_mode != "primal-dual" &&
        r.warm_start_mode != "ipopt") {
      bad("strategy.warm_start_mode", n["warm_start_mode"], "primal, primal-dual or ipopt");
    }
  }
  const StrategyKind kind = strategy_kind(r.strategy);
  if (kind == StrategyKind::kTwoStage) {
    problem::ProblemConfig first = r.problem;  // the paper's best cell by default
    first.N = std::max(2, r.problem.N / 2);
    first.contact.kappa = r.problem.contact.kappa / 2;
    first.contact.vhat = 2 * r.problem.contact.vhat;
    r.preliminary = {n["stage1"] ? stage_problem(first, n["stage1"], "strategy.stage1") : first};
  } else if (kind == StrategyKind::kContinuation) {
    if (!n["stages"] || !n["stages"].IsSequence() || n["stages"].size() == 0) {
      bad("strategy.stages", n["stages"], "a non-empty list of problem overrides");
    }
    for (std::size_t i = 0; i < n["stages"].size(); ++i) {
      r.preliminary.push_back(
          stage_problem(r.problem, n["stages"][i], "strategy.stages[" + std::to_string(i) + "]"));
    }
  }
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

void check_memory(const ProblemConfig& c, const std::string& key) {
  const double pages = static_cast<double>(sysconf(_SC_PHYS_PAGES));
  const double page = static_cast<double>(sysconf(_SC_PAGE_SIZE));
  if (!(pages > 0 && page > 0)) return;  // unknown: nothing to judge by
  const double per = bytes_per_interval(c);
  const double fits = std::floor(pages * page / per);
  if (static_cast<double>(c.N) > fits) {
    std::ostringstream os;
    os << "at most " << static_cast<long long>(fits) << " intervals on this machine (a solve "
       << "of this model, " << c.model.dof() << " coordinates, needs about " << byte_text(per)
       << " per interval; " << byte_text(pages * page) << " of memory here)";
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
  if (root["solver"] && root["solver"].IsMap()) resolve(root["solver"]["option_file"]);
}

RunConfig parse_run_config(YAML::Node root, const std::vector<std::string>& overrides,
                           const std::string& config_path) {
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) bad("config", root, "a map with problem, solver, warm_start, strategy");
  resolve_file_paths(root, config_path);
  for (const auto& o : overrides) set_path(root, o);
  only(root, "", {"problem", "solver", "warm_start", "strategy"});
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
  if (root["solver"]) read_solver(root["solver"], r);
  if (root["warm_start"]) r.warm_start = as_string(root["warm_start"], "warm_start");
  r.problem.validate();
  if (root["strategy"]) read_strategy(root["strategy"], r);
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
    check_memory(r.preliminary[i], strategy_kind(r.strategy) == StrategyKind::kTwoStage
                                       ? "strategy.stage1.N"
                                       : "strategy.stages[" + std::to_string(i) + "].N");
  }
  return r;
}

}  // namespace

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
  std::string text;
  if (!path.empty()) {
    std::error_code ec;
    std::ifstream in(path, std::ios::binary);
    if (std::filesystem::is_directory(path, ec) || !in) {
      throw ConfigError("config", path, "a readable YAML file");
    }
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return parse_run_config_text(text, path.empty() ? "config" : path, overrides, path);
}

RunConfig parse_run_config_text(const std::string& text, const std::string& name,
                                const std::vector<std::string>& overrides,
                                const std::string& config_path) {
  YAML::Node root(YAML::NodeType::Map);
  try {
    if (!text.empty()) root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError("config", name + ":" + std::to_string(e.mark.line + 1),
                      "well-formed YAML (" + e.msg + ")");
  } catch (const YAML::Exception& e) {
    throw ConfigError("config", name, std::string("well-formed YAML (") + e.what() + ")");
  }
  try {
    return parse_run_config(root, overrides, config_path);
  } catch (const YAML::Exception& e) {
    // A shape the readers above did not expect (e.g. a key that is itself a map).
    throw ConfigError("config", name,
                      std::string("a configuration of known shape (") + e.what() + ")");
  }
}

}  // namespace stride::apps
