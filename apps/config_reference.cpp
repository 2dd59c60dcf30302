#include "config_reference.hpp"

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <sstream>

#include "run_config.hpp"
#include "strategy_registry.hpp"

namespace stride::apps {
namespace {

std::vector<ConfigKey> make_keys() {
  const std::string number = "number", integer = "integer", numbers = "list of numbers";
  const std::string per_dof = "list of numbers, one per coordinate";
  return {
      {"problem.model", "prr, cart_double_pendulum, or a chain map (below)",
       "the robot: the spec's PRR, a cart with a double pendulum, or a planar chain as data", ""},
      {"problem.model.base.x", number, "world x of the chain's base frame (m)", ""},
      {"problem.model.base.y", number, "world y of the base frame (m)", ""},
      {"problem.model.base.angle", number, "angle of the base frame (rad)", ""},
      {"problem.model.joints[].coordinate", "string", "name of the joint's coordinate",
       "q1, q2, ..."},
      {"problem.model.joints[].type", "revolute or prismatic", "joint i moves link i", ""},
      {"problem.model.joints[].offset", "[x, y]", "joint position in the parent frame (m)", ""},
      {"problem.model.joints[].angle_offset", number, "added to the link angle (rad)", ""},
      {"problem.model.joints[].axis", "[x, y]", "prismatic: unit axis in the parent frame", ""},
      {"problem.model.joints[].actuated", "true or false", "whether a control drives it", ""},
      {"problem.model.links[].name", "string", "the link's name", "link1, link2, ..."},
      {"problem.model.links[].mass", number, "kg", ""},
      {"problem.model.links[].length", number, "m (drawing only)", ""},
      {"problem.model.links[].com", "[x, y]", "centre of mass in the link frame (m)", ""},
      {"problem.model.links[].inertia", number, "about the centre of mass (kg m^2)", ""},
      {"problem.model.contacts[].name", "string", "the contact point's name",
       "contact0, contact1, ..."},
      {"problem.model.contacts[].link", integer, "index of the link that carries it", ""},
      {"problem.model.contacts[].point", "[x, y]", "position in the link frame (m)", ""},
      {"problem.N", integer, "collocation intervals", ""},
      {"problem.T", number, "horizon (s)", ""},
      {"problem.slope", number, "ground slope (rad); the world frame is aligned with it", ""},
      {"problem.gravity", number, "m/s^2", ""},
      {"problem.distance", number, "how far travel_joint moves from start to end (m or rad)", ""},
      {"problem.travel_joint", integer, "index of the coordinate that travels `distance`", ""},
      {"problem.contact.f0", number, "normal force at zero gap (N)", ""},
      {"problem.contact.kappa", number, "contact stiffness as penetration grows (N/m)", ""},
      {"problem.contact.mu", number, "friction coefficient", ""},
      {"problem.contact.vhat", number,
       "sliding speed at which friction reaches 76 % of mu fn (m/s)", ""},
      {"problem.weights.control", number, "objective weight of |u/u_max|^2", ""},
      {"problem.weights.acceleration", number, "objective weight of the accelerations", ""},
      {"problem.weights.sliding", number, "objective weight of the power lost to sliding", ""},
      {"problem.weights.control_rate", number, "objective weight of the control rate", ""},
      {"problem.weights.force_rate", number, "objective weight of the contact-force rate", ""},
      {"problem.q_initial", per_dof, "configuration at t = 0", ""},
      {"problem.qd_initial", per_dof, "velocities at t = 0", ""},
      {"problem.q_final", per_dof, "configuration at t = T",
       "q_initial, travel_joint moved by distance"},
      {"problem.qd_final", per_dof, "velocities at t = T", ""},
      {"problem.q_lower", per_dof, "lower bounds of q (-.inf: none)", ""},
      {"problem.q_upper", per_dof, "upper bounds of q (.inf: none)", ""},
      {"problem.qd_max", per_dof, "|qd_i| <= qd_max_i", ""},
      {"problem.u_max", "list of numbers, one per actuated joint", "|u_j| <= u_max_j", ""},
      {"problem.fn_min", number, "lower bound of the normal-force variables (N)", ""},
      {"solver.backend", "ipopt, slsqp or ceres", "the NLP solver", ""},
      {"solver.log", "progress or solver", "stride's progress lines, or the solver's own log", ""},
      {"solver.option_file", "path",
       "an Ipopt option file (ipopt.opt format), read before "
       "solver.ipopt",
       "(none)"},
      {"solver.ipopt.<option>", "number or string",
       "any Ipopt option, e.g. max_iter, tol; linear_solver stride (ours) or mumps; "
       "stride_zero_pivot_tolerance in [0, 0.01] (stride's LDLT: a pivot at most this times its "
       "equilibrated column is zero)",
       "tol 1e-8, constr_viol_tol 1e-6, max_iter 5000, linear_solver stride, ma57_pivtol 1e-6, "
       "stride_zero_pivot_tolerance 1e-20"},
      {"solver.slsqp.<option>", "number or word",
       "NLopt SLSQP: constraint_tol, ftol_rel, xtol_rel, stop_rule (restart, no_tolerances, "
       "nlopt), max_restarts, restart_objective_factor, variable_scaling (hessian, none), "
       "scaling_max_gradient, "
       "obj_scaling_factor, fixed_variables (remove, keep), max_eval, max_time, memory_limit_mb",
       "constraint_tol 1e-8, stop_rule restart, variable_scaling hessian, max_eval 5000"},
      {"solver.ceres.<option>", "number or word",
       "Ceres augmented Lagrangian: constraint_tol, optimality_tol, schedule (lancelot, "
       "classic), rho_init, rho_factor, rho_max, max_outer, max_inner_iterations, "
       "scaling_max_gradient, trust_region (levenberg_marquardt, dogleg), linear_solver "
       "(sparse_normal_cholesky, dense_qr), objective_offset, max_time, threads",
       "constraint_tol 1e-8, schedule lancelot, rho_init 10, rho_factor 100, rho_max 1e12"},
      {"warm_start", "path", "start from an earlier trajectory.csv instead of the naive guess",
       "(none)"},
      {"strategy.type", strategy_names_text(), strategy_how_text(), ""},
      {"strategy.warm_start_mode", "primal, primal-dual or ipopt", "what a stage hands the next",
       ""},
      {"strategy.physical_transfer", "true or false",
       "continuation: recompute contact forces and scale multipliers when the grid changes", ""},
      {"strategy.predict", "true or false",
       "continuation: start a stage from the secant of the two before it", ""},
      {"strategy.stage1", "map of problem keys",
       "two-stage: the first stage, as overrides of the problem", "N/2, kappa/2, 2 vhat"},
      {"strategy.stages[]", "list of maps of problem keys",
       "continuation: the stages solved before the problem, as overrides of it", "(required)"},
  };
}

/// Text for a Markdown table cell: a `|` would end the cell.
std::string cell(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

std::string flow(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

/// The node at a dotted key of config_keys(), `[]` taking a list's first element; nothing when
/// the configuration has no such key.
std::optional<YAML::Node> find(const YAML::Node& root, const std::string& key) {
  std::stringstream ss(key);
  YAML::Node n = YAML::Clone(root);
  // reset(), not assignment: assigning a yaml-cpp Node writes into the node it refers to.
  for (std::string part; std::getline(ss, part, '.');) {
    const bool element = part.size() > 2 && part.compare(part.size() - 2, 2, "[]") == 0;
    if (element) part.resize(part.size() - 2);
    if (!n.IsMap() || !n[part]) return std::nullopt;
    n.reset(n[part]);
    if (element) {
      if (!n.IsSequence() || n.size() == 0) return std::nullopt;
      n.reset(n[0]);
    }
  }
  return n;
}

void collect(const YAML::Node& n, const std::string& prefix, std::set<std::string>& out) {
  // A stage's map holds problem keys, which are listed once, under problem.
  if (prefix == "strategy.stage1") {
    out.insert(prefix);
    return;
  }
  if (prefix == "strategy.stages") {
    out.insert(prefix + "[]");
    return;
  }
  if (n.IsMap()) {
    const bool options =
        prefix == "solver.ipopt" || prefix == "solver.slsqp" || prefix == "solver.ceres";
    for (const auto& kv : n) {
      const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
      if (options) {
        out.insert(prefix + ".<option>");
      } else {
        collect(kv.second, key, out);
      }
    }
  } else if (n.IsSequence() && n.size() > 0 && n[0].IsMap()) {
    for (const auto& element : n) collect(element, prefix + "[]", out);  // joints, links, ...
  } else {
    out.insert(prefix);  // a value, or a list of numbers
  }
}

}  // namespace

const std::vector<ConfigKey>& config_keys() {
  static const std::vector<ConfigKey> keys = make_keys();
  return keys;
}

std::vector<std::string> leaf_keys(const std::string& yaml_text) {
  std::set<std::string> out;
  collect(YAML::Load(yaml_text), "", out);
  return {out.begin(), out.end()};
}

std::string config_reference_markdown() {
  RunConfig defaults;
  // A chain with one default joint, link and contact: the defaults of the chain-map keys.
  RunConfig chain = defaults;
  chain.problem.model = {};
  chain.problem.model.joints.resize(1);
  chain.problem.model.links.resize(1);
  chain.problem.model.contacts.resize(1);
  chain.model_name = "custom";
  const YAML::Node d = YAML::Load(to_yaml(defaults)), c = YAML::Load(to_yaml(chain));

  std::ostringstream os;
  os << "# stride's configuration keys\n\n"
     << "Generated by `stride config-reference` from the code's own table (apps/"
        "config_reference.cpp);\na test fails when this file, that table and the reader "
        "disagree. A configuration is a YAML\nfile given to `stride solve`, and any key can be "
        "set on the command line:\n`--set problem.N=100`. `stride solve --print-config` prints "
        "the effective configuration, and\nevery output directory has the one its run used "
        "(`config.yaml`). Unknown keys, wrong types and\nvalues out of range are errors that "
        "name the key.\n\n"
     << "| key | type | default | meaning |\n|---|---|---|---|\n";
  for (const ConfigKey& k : config_keys()) {
    std::string value = k.default_text;
    if (value.empty()) {
      std::optional<YAML::Node> n = find(d, k.key);
      if (!n) n = find(c, k.key);
      value = n ? flow(*n) : "(none)";
    }
    os << "| `" << k.key << "` | " << cell(k.type) << " | `" << value << "` | " << cell(k.meaning)
       << " |\n";
  }
  return os.str();
}

}  // namespace stride::apps
