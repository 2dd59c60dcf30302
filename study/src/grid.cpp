#include "stride/study/grid.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "stride/config/file_keys.hpp"
#include "stride/config/key_yaml.hpp"
#include "stride/problem/near_miss.hpp"
#include "stride/study/report.hpp"

namespace stride::study {

using config::Ensemble;
using config::EnsembleOverride;
using config::load_run_config;
using config::num;
using config::number_at;
using config::parse_yaml_text;
using config::read_ensemble;
using config::read_yaml_file;
using config::RunConfig;
using problem::ConfigError;

namespace {

using problem::ProblemConfig;

/// More cells than any study could solve in a day is a mistake in the file, said at once.
constexpr std::size_t kMaxCells = 10000;

/// Dotted --set overrides from a YAML map (e.g. the `base` of a grid file).
void flatten(const YAML::Node& n, const std::string& prefix, std::vector<std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) flatten(kv.second, prefix + "." + kv.first.as<std::string>(), out);
    return;
  }
  YAML::Emitter e;
  e << YAML::Flow << n;
  out.push_back(prefix + "=" + e.c_str());
}

std::vector<double> read_list(const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) {
    throw ConfigError(key, n.IsDefined() ? "(not a list)" : "(missing)", "a non-empty list");
  }
  std::vector<double> v;
  std::map<std::string, std::size_t> seen;  // a value as cells name it -> its index
  for (const auto& x : n) {
    try {
      v.push_back(x.as<double>());
    } catch (const YAML::Exception&) {
      throw ConfigError(key, x.as<std::string>(), "numbers");
    }
    // Cells are named by their values to 6 digits: a repeat would share a folder and a row.
    const auto [at, fresh] = seen.emplace(num(v.back()), v.size() - 1);
    if (!fresh) {
      throw ConfigError(key + "[" + std::to_string(v.size() - 1) + "]", num(v.back(), 17),
                        "values distinct to 6 digits (" + key + "[" + std::to_string(at->second) +
                            "] is " + num(v[at->second], 17) + ")");
    }
  }
  return v;
}

bool read_flag(const YAML::Node& root, const std::string& key, bool fallback) {
  const YAML::Node n = root[key];
  if (!n) return fallback;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    throw ConfigError("grid." + key, n.IsScalar() ? n.as<std::string>() : "(not a scalar)",
                      "true or false");
  }
}

/// Checks the ensemble (after the command line's say) and fills each cell's nominal value.
void set_ensemble(Grid& g, Ensemble e, const EnsembleOverride& o) {
  if (o.instances != 0) e.instances = o.instances;
  if (o.scale != 0) e.scale = o.scale;
  if (!o.parameter.empty()) e.parameter = o.parameter;
  config::check_ensemble(e, "ensemble (instances)", "ensemble scale");
  if (static_cast<double>(g.cells.size()) * e.instances > 10.0 * kMaxCells) {
    throw ConfigError("ensemble (instances)", std::to_string(e.instances),
                      "at most " + std::to_string(10 * kMaxCells) + " solves (cells x instances)");
  }
  g.ensemble = e;
  const RunConfig base = load_run_config("", g.base_sets);
  // One instance solves the cells as they are: checking the parameter on the first cell is
  // enough to refuse a bad key, and spares a large grid a second load of every cell.
  const std::size_t checked =
      e.instances > 1 ? g.cells.size() : std::min<std::size_t>(1, g.cells.size());
  for (std::size_t i = 0; i < checked; ++i) {
    Cell& c = g.cells[i];
    const std::optional<double> v =
        number_at(load_run_config("", cell_sets(c, g, base)), e.parameter);
    if (!v || *v == 0) {
      throw ConfigError("ensemble parameter", e.parameter,
                        "a configuration key with one real, non-zero value in every cell (cell " +
                            c.id + (v ? " has 0" : " has none") + "), e.g. problem.slope");
    }
    c.nominal_value = *v;
  }
}

/// Each slope gives a valid problem.
void check_slopes(const RunConfig& base, const std::vector<double>& slopes) {
  for (std::size_t s = 0; s < slopes.size(); ++s) {
    ProblemConfig c = base.problem;
    c.slope = slopes[s];
    try {
      c.validate();
    } catch (const ConfigError& e) {
      throw ConfigError("grid.slopes[" + std::to_string(s) + "]", e.value(), e.allowed());
    }
  }
}

/// The kinds of cell a grid file asks for at every slope.
struct CellKinds {
  bool reference = true, automatic = false, race = false;
  std::vector<double> N1, kappa_factor, vhat_factor;  // the two-stage axes (all or none)

  double per_slope() const {
    return (reference ? 1.0 : 0.0) + (automatic ? 1.0 : 0.0) + (race ? 1.0 : 0.0) +
           static_cast<double>(N1.size() * kappa_factor.size() * vhat_factor.size());
  }
};

// By value, as grid_from_yaml: a missing key then reads as an undefined node, which read_list
// names; through a const node yaml-cpp throws an invalid-node error instead.
CellKinds read_kinds(YAML::Node root, const std::string& name) {
  CellKinds k;
  k.reference = read_flag(root, "reference", true);
  k.automatic = read_flag(root, "auto", false);
  k.race = read_flag(root, "race", false);
  // The two-stage axes come together or not at all (a sweep of single and auto solves).
  const bool two_stage = root["N1"] || root["kappa_factor"] || root["vhat_factor"];
  if (two_stage) {
    k.N1 = read_list(root["N1"], "grid.N1");
    k.kappa_factor = read_list(root["kappa_factor"], "grid.kappa_factor");
    k.vhat_factor = read_list(root["vhat_factor"], "grid.vhat_factor");
  }
  if (!k.reference && !k.automatic && !k.race && !two_stage) {
    throw ConfigError("--grid", name,
                      "at least one kind of cell: reference: true, auto: true, race: true, or the "
                      "two-stage axes N1, kappa_factor, vhat_factor");
  }
  return k;
}

/// The cells of one slope (the s-th, from 0), in the report's order.
void add_slope_cells(Grid& g, std::size_t s, double slope, const CellKinds& kinds) {
  const std::string table = "slope" + std::to_string(s + 1);
  if (kinds.reference) g.cells.push_back({table + "_single", table, slope, false});
  if (kinds.automatic) {
    g.cells.push_back({table + "_auto", table, slope, false, 0, 1, 1, true, table + "_single"});
  }
  if (kinds.race) {
    g.cells.push_back(
        {table + "_race", table, slope, false, 0, 1, 1, true, table + "_single", true});
  }
  for (double n1 : kinds.N1) {
    if (!(n1 >= 2 && n1 <= ProblemConfig::kMaxIntervals) || n1 != std::floor(n1)) {
      throw ConfigError("grid.N1", num(n1),
                        "integers in [2, " + std::to_string(ProblemConfig::kMaxIntervals) + "]");
    }
    for (double k : kinds.kappa_factor) {
      if (!(k > 0 && std::isfinite(k)))
        throw ConfigError("grid.kappa_factor", num(k), "finite numbers > 0");
      for (double v : kinds.vhat_factor) {
        if (!(v > 0 && std::isfinite(v)))
          throw ConfigError("grid.vhat_factor", num(v), "finite numbers > 0");
        g.cells.push_back({table + "_N" + num(n1) + "_k" + num(k) + "_v" + num(v), table, slope,
                           true, static_cast<int>(n1), k, v});
      }
    }
  }
}

/// The grid file's backend axis (none: empty).
std::vector<std::string> read_backends(YAML::Node root) {
  std::vector<std::string> names;
  if (const YAML::Node b = root["backends"]) {
    if (!b.IsSequence() || b.size() == 0) {
      throw ConfigError("grid.backends", b.IsScalar() ? b.as<std::string>() : "(not a list)",
                        "a non-empty list of backends, e.g. [ipopt, ceres]");
    }
    for (const auto& x : b) {
      if (!x.IsScalar()) throw ConfigError("grid.backends", "(not a name)", "backend names");
      names.push_back(x.as<std::string>());
    }
  }
  return names;
}

/// A grid file's cells.
Grid grid_from_yaml(YAML::Node root, const std::string& name,
                    const std::vector<std::string>& sets) {
  Grid g;
  g.base_sets = sets;
  if (!root.IsMap()) throw ConfigError("--grid", name, "a YAML map");
  config::check_file_keys(root, "grid.", grid_keys());
  if (root["base"]) {
    if (!root["base"].IsMap()) throw ConfigError("grid.base", "(not a map)", "problem overrides");
    std::vector<std::string> base_sets;
    flatten(root["base"], "problem", base_sets);
    g.base_sets.insert(g.base_sets.begin(), base_sets.begin(), base_sets.end());
  }
  const RunConfig base = load_run_config("", g.base_sets);  // validates the base
  const std::vector<double> slopes = root["slopes"] ? read_list(root["slopes"], "grid.slopes")
                                                    : std::vector<double>{base.problem.slope};
  const CellKinds kinds = read_kinds(root, name);
  check_slopes(base, slopes);
  const double cells = kinds.per_slope() * static_cast<double>(slopes.size());
  if (cells > kMaxCells) {
    throw ConfigError("--grid", name + " (" + num(cells) + " cells)",
                      "at most " + std::to_string(kMaxCells) + " cells (slopes x kinds of cell)");
  }
  for (std::size_t s = 0; s < slopes.size(); ++s) add_slope_cells(g, s, slopes[s], kinds);
  g.ensemble = read_ensemble(root["ensemble"], "grid.ensemble");
  g.backends = read_backends(root);
  return g;
}

/// Every cell once per backend of the axis, checked: known backends, each once.
void apply_backends(Grid& g, const std::vector<std::string>& given, const std::string& key) {
  if (!given.empty()) g.backends = given;
  const std::vector<std::string> known = backends::backend_names();
  for (std::size_t i = 0; i < g.backends.size(); ++i) {
    const std::string& b = g.backends[i];
    if (std::find(known.begin(), known.end(), b) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw ConfigError(key, b, list);
    }
    if (std::find(g.backends.begin(), g.backends.begin() + static_cast<std::ptrdiff_t>(i), b) !=
        g.backends.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw ConfigError(key, b, "each backend once");
    }
  }
  if (g.backends.empty()) return;
  if (g.cells.size() * g.backends.size() > kMaxCells) {
    throw ConfigError(key, std::to_string(g.backends.size()) + " backends",
                      "at most " + std::to_string(kMaxCells) + " cells (cells x backends)");
  }
  std::vector<Cell> cells;
  for (const std::string& b : g.backends) {
    for (Cell c : g.cells) {
      c.backend = b;
      c.id = backend_cell_prefix(b) + c.id;
      if (!c.against.empty()) c.against = backend_cell_prefix(b) + c.against;
      cells.push_back(std::move(c));
    }
  }
  g.cells = std::move(cells);
}

/// Every cell's own solve, checked now rather than failing in its process hours later: the
/// cell itself and its most perturbed instance.
void check_cells(const Grid& g) {
  const RunConfig base = load_run_config("", g.base_sets);
  for (const Cell& c : g.cells) {
    try {
      (void)load_run_config("", cell_sets(c, g, base));
      const int last = g.ensemble.instances - 1;
      if (last > 0) (void)load_run_config("", instance_sets(c, g, base, last));
    } catch (const ConfigError& e) {
      throw ConfigError("grid cell " + c.id + ": " + e.key(), e.value(), e.allowed());
    }
  }
}

Grid paper_grid(const std::vector<std::string>& sets) {
  Grid g;
  g.base_sets = sets;
  const double pi = std::numbers::pi;
  g.paper = true;
  g.cells.push_back({"reference", "reference", pi / 30, false});
  const char* tables[] = {"T2", "T3", "T4"};
  const double kf[] = {1.0, 0.5, 0.25};
  for (int t = 0; t < 3; ++t) {
    for (int n1 : {75, 100, 125}) {
      for (double vf : {1.0, 2.0, 4.0}) {
        g.cells.push_back({std::string(tables[t]) + "_N" + std::to_string(n1) + "_k" + num(kf[t]) +
                               "_v" + num(vf),
                           tables[t], pi / 30, true, n1, kf[t], vf});
      }
    }
  }
  for (const auto& [table, slope] : {std::pair{"T5", pi / 60}, std::pair{"T6", pi / 15}}) {
    g.cells.push_back({std::string(table) + "_single", table, slope, false});
    g.cells.push_back({std::string(table) + "_two_stage", table, slope, true, 100, 0.5, 2.0});
  }
  for (const auto& [id, slope, against] : {std::tuple{"auto_pi30", pi / 30, "reference"},
                                           std::tuple{"auto_pi60", pi / 60, "T5_single"},
                                           std::tuple{"auto_pi15", pi / 15, "T6_single"}}) {
    g.cells.push_back({id, "auto", slope, false, 0, 1, 1, true, against});
  }
  return g;
}

}  // namespace

std::vector<std::string> cell_sets(const Cell& c, const Grid& g, const RunConfig& base) {
  std::vector<std::string> a = g.base_sets;
  a.push_back("problem.slope=" + num(c.slope, 17));
  if (!c.backend.empty()) a.push_back("solver.backend=" + c.backend);
  if (c.two_stage) {
    a.insert(
        a.end(),
        {"strategy.type=two-stage", "strategy.stage1.N=" + std::to_string(c.N1),
         "strategy.stage1.contact.kappa=" + num(base.problem.contact.kappa * c.kappa_factor, 17),
         "strategy.stage1.contact.vhat=" + num(base.problem.contact.vhat * c.vhat_factor, 17)});
  } else {
    a.push_back("strategy.type=" + std::string(strategies::strategy_info(c.strategy()).name));
  }
  return a;
}

double instance_value(const Cell& c, const Ensemble& e, int k) {
  return c.nominal_value * (1 + k * e.scale);
}

std::vector<std::string> instance_sets(const Cell& c, const Grid& g, const RunConfig& base, int k) {
  std::vector<std::string> a = cell_sets(c, g, base);
  if (k > 0) a.push_back(g.ensemble.parameter + "=" + num(instance_value(c, g.ensemble, k), 17));
  return a;
}

Grid parse_grid(const std::string& text, const std::string& name,
                const std::vector<std::string>& sets, const EnsembleOverride& ensemble,
                const std::vector<std::string>& backends) {
  const YAML::Node root = parse_yaml_text(text, name, "--grid");
  try {
    Grid g = grid_from_yaml(root, name, sets);
    apply_backends(g, backends, backends.empty() ? "grid.backends" : "--backends");
    set_ensemble(g, g.ensemble, ensemble);
    check_cells(g);
    return g;
  } catch (const YAML::Exception& e) {
    throw ConfigError("--grid", name, std::string("a grid of known shape (") + e.what() + ")");
  }
}

Grid make_grid(const std::string& grid, const std::vector<std::string>& sets,
               const EnsembleOverride& ensemble, const std::vector<std::string>& backends) {
  if (grid == "paper") {
    Grid g = paper_grid(sets);
    apply_backends(g, backends, "--backends");
    set_ensemble(g, Ensemble{}, ensemble);
    check_cells(g);
    return g;
  }
  const std::string text = read_yaml_file(grid, "--grid", "paper, or a readable YAML grid file");
  return parse_grid(text, grid, sets, ensemble, backends);
}

const std::vector<config::ConfigKey>& grid_keys() {
  const std::string intervals = std::to_string(ProblemConfig::kMaxIntervals);
  static const std::vector<config::ConfigKey> keys{
      config::file_key(
          "base", "a map of problem keys", "{}",
          "the base problem's overrides: `base: {N: 100}` is `--set problem.N=100` (the "
          "command's --set wins)"),
      config::file_key("reference", "true or false", "true", "a single-stage cell at every slope"),
      config::file_key("slopes", "a non-empty list of numbers, distinct to 6 digits",
                       "[the base's problem.slope]",
                       "the slopes; every kind of cell below is made at each"),
      config::file_key(
          "N1", "a non-empty list of integers in [2, " + intervals + "]", "none",
          "two-stage cells: stage 1's intervals; with kappa_factor and vhat_factor (the three or "
          "none), a cell for each combination"),
      config::file_key("kappa_factor", "a non-empty list of finite numbers > 0", "none",
                       "two-stage cells: stage 1's kappa' / kappa"),
      config::file_key("vhat_factor", "a non-empty list of finite numbers > 0", "none",
                       "two-stage cells: stage 1's vhat' / vhat"),
      config::file_key(
          "auto", "true or false", "false",
          "a `--strategy auto` cell at every slope, measured against its single stage"),
      config::file_key(
          "race", "true or false", "false",
          "a `--strategy race` cell at every slope (auto against the kappa/4 schedule on two "
          "threads)"),
      config::file_key(
          "ensemble", config::ensemble_allowed(), "1",
          "each cell solved on this many instances, the parameter moved by k times the scale "
          "(docs/usage.md, ensembles); --ensemble wins"),
      config::file_key(
          "backends", "a non-empty list of backend names, each once", "none",
          "every cell on each backend (ipopt, slsqp, ceres), each of its stages on it alone; "
          "--backends wins; none: the configuration's solver.backend"),
  };
  return keys;
}

std::string grid_reference_markdown() {
  return "\n## Study grid files (`stride study --grid FILE`)\n\nA grid file makes the cells of "
         "a study of one's own: at every slope, the kinds of cell its keys ask for. Every key "
         "is checked before anything is solved (an unknown key, a key given twice, a wrong "
         "type: exit 2 naming `grid.<key>`).\n\n" +
         config::key_table_markdown(grid_keys());
}

std::vector<Cell> shard_cells(const std::vector<Cell>& all, const std::string& shard) {
  if (shard.empty()) return all;
  int i = 0, n = 0;
  char slash = 0;
  std::istringstream is(shard);
  if (!(is >> i >> slash >> n) || slash != '/' || n < 1 || i < 1 || i > n || !is.eof()) {
    throw ConfigError("--shard", shard, "i/n with 1 <= i <= n, e.g. 2/4");
  }
  // A shard with no cell would end "done" having solved nothing.
  if (static_cast<std::size_t>(n) > all.size()) {
    throw ConfigError("--shard", shard,
                      "i/n with n at most the grid's " + std::to_string(all.size()) + " cells");
  }
  std::vector<Cell> out;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(n)) == i - 1) out.push_back(all[k]);
  }
  return out;
}

}  // namespace stride::study
