#include "stride/config/config_reference.hpp"

#include <yaml-cpp/yaml.h>

#include <memory>
#include <set>
#include <sstream>

#include "run_keys.hpp"
#include "stride/config/key_yaml.hpp"
#include "stride/config/run_config.hpp"
#include "stride/mpc/mpc_keys.hpp"
#include "stride/problem/config_keys.hpp"

namespace stride::config {
namespace {

std::string default_text(const KeySpec& k, const KeyValue& v) {
  return k.default_note.empty() ? problem::value_text(v) : k.default_note;
}

/// The rows of a key table below `prefix`, each key's default its value in `defaults`.
template <class Owner>
void add_rows(std::vector<ConfigKey>& rows, const std::string& prefix,
              const std::vector<problem::Key<Owner>>& keys, const Owner& defaults,
              const std::string& group = "") {
  for (const auto& k : keys) {
    if (k.name.compare(0, group.size(), group) != 0) continue;
    rows.push_back({prefix + k.name, k.allowed(), k.meaning, default_text(k, k.get(defaults))});
  }
}

/// solver.<backend>.*: the options the backend defines; for Ipopt first a row for all of its
/// own, with stride's defaults for them.
void add_backend_rows(std::vector<ConfigKey>& rows, const std::string& backend) {
  const std::unique_ptr<backends::Solver> solver = backends::make_solver(backend);
  const std::string prefix = "solver." + backend + ".";
  if (const backends::OptionMap own = solver->default_options(); !own.empty()) {
    std::string defaults;
    for (const auto& [name, value] : own) {
      const problem::KeyValue v =
          std::visit([](const auto& x) { return problem::KeyValue{x}; }, value);
      defaults += (defaults.empty() ? "" : ", ") + name + " " + problem::value_text(v);
    }
    rows.push_back({prefix + "<option>", "number or text, as Ipopt defines the option",
                    "any Ipopt option (Ipopt's documentation), e.g. max_iter, tol, mu_strategy",
                    defaults});
  }
  for (const backends::BackendOption& o : solver->options()) {
    rows.push_back({prefix + o.spec.name, o.spec.allowed(), o.spec.meaning,
                    default_text(o.spec, o.default_value)});
  }
}

std::vector<ConfigKey> make_keys() {
  std::vector<ConfigKey> rows{
      {"problem.model", "prr, cart_double_pendulum, {mjcf: FILE}, or a tree map (below)",
       "the robot: the spec's PRR, a cart with a double pendulum, a MuJoCo model, or a planar "
       "tree as data",
       "prr"},
      {"problem.model.mjcf", "an MJCF file, the planar subset (docs/models.md)",
       "the model read from MuJoCo's format: its bodies, joints, geoms' masses and contacts; its "
       "joint ranges become q_lower and q_upper, its motors u_max (unless those keys are given)",
       "(none)"}};
  const problem::PlanarChain chain{};
  add_rows(rows, "problem.model.", problem::chain_keys(), chain);
  add_rows(rows, "problem.model.joints[].", problem::joint_keys(), problem::Joint{});
  add_rows(rows, "problem.model.links[].", problem::link_keys(), problem::Link{});
  add_rows(rows, "problem.model.contacts[].", problem::contact_point_keys(),
           problem::ContactPoint{});
  add_rows(rows, "problem.", problem::problem_keys(), problem::ProblemConfig{});
  const RunConfig defaults;
  add_rows(rows, "", run_keys(), defaults, "solver.");
  for (const std::string& backend : backends::backend_names()) add_backend_rows(rows, backend);
  add_rows(rows, "", run_keys(), defaults, "warm_start");
  add_rows(rows, "", run_keys(), defaults, "strategy.");
  rows.push_back({"strategy.stage1", "a map of problem keys",
                  "two-stage: the first stage, as overrides of the problem",
                  "N/2, kappa/2, 2 vhat"});
  rows.push_back({"strategy.stages[]", "a list of maps of problem keys",
                  "continuation: the stages solved before the problem, as overrides of it",
                  "(required)"});
  add_rows(rows, "", run_keys(), defaults, "mpc.");
  add_rows(rows, "mpc.pushes[].", mpc::push_keys(), mpc::Push{});
  return rows;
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

/// Whether docs/config.md has a row of its own for `option` of `backend`.
bool is_listed_option(const std::string& backend, const std::string& option) {
  for (const backends::BackendOption& o : backends::make_solver(backend)->options()) {
    if (o.spec.name == option) return true;
  }
  return false;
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
    const bool options = prefix.rfind("solver.", 0) == 0;
    for (const auto& kv : n) {
      const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
      if (options) {
        out.insert(is_listed_option(prefix.substr(7), kv.first.Scalar()) ? key
                                                                         : prefix + ".<option>");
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
  std::ostringstream os;
  os << "# stride's configuration keys\n\n"
     << "Generated by `stride config-reference` from the code's own key tables\n"
        "(problem/src/config_keys.cpp, config/src/run_keys.cpp and each backend's option table), "
        "from which the\nreader, its range checks and the writer are derived too; a test fails "
        "when "
        "this file is stale.\nA configuration is a YAML file given to `stride solve`, and any "
        "key can be set on the command\nline: `--set problem.N=100`. `stride solve "
        "--print-config` prints the effective configuration,\nand every output directory has "
        "the one its run used (`config.yaml`). Unknown keys, wrong types\nand values out of "
        "range are errors that name the key, whichever backend runs.\n\n"
     << key_table_markdown(config_keys());
  return os.str();
}

std::string key_table_markdown(const std::vector<ConfigKey>& keys) {
  std::ostringstream os;
  os << "| key | allowed | default | meaning |\n|---|---|---|---|\n";
  for (const ConfigKey& k : keys) {
    os << "| `" << k.key << "` | " << cell(k.type) << " | `" << k.default_text << "` | "
       << cell(k.meaning) << " |\n";
  }
  return os.str();
}

}  // namespace stride::config
