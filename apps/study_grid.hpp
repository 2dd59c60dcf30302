#pragma once
// The cells of a `stride study`: the paper's grid (Tables 2-6 and the auto cells) or one read
// from a YAML grid file, checked strictly (unknown keys, wrong types, empty axes are errors
// naming the key), and their deterministic shards.
//
// A grid file: base (problem overrides for every cell), slopes (a list; default the base's),
// reference (a single-stage cell per slope, default true), auto (an `--strategy auto` cell per
// slope, default false), race (an `--strategy race` cell per slope, default false), and the
// two-stage axes N1, kappa_factor, vhat_factor (all three or
// none): a two-stage cell for every combination, ensemble: K instances of every cell
// (`ensemble: K`, or a map {instances, scale, parameter}), and backends: every cell on each
// backend of the list (ipopt, ceres, slsqp; each cell's every stage on it alone).

#include <optional>
#include <string>
#include <vector>

#include "run_config.hpp"
#include "stride/strategies/registry.hpp"

namespace YAML {
class Node;
}

namespace stride::apps {

struct Cell {
  std::string id, table;
  double slope = 0;
  bool two_stage = false;
  int N1 = 0;
  double kappa_factor = 1, vhat_factor = 1;
  /// `--strategy auto` instead of single/two-stage; `against`: the id of the single-stage cell
  /// of the same slope it is measured against.
  bool automatic = false;
  std::string against{};
  /// With `automatic`: `--strategy race` (auto against the kappa/4 schedule) instead.
  bool race = false;
  /// The ensemble's parameter as this cell solves it (instance 0's value).
  double nominal_value = 0;
  /// The backend of the grid's backend axis this cell runs on (every stage on it alone; the
  /// id then starts "<backend>-"); empty: the configuration's solver.backend.
  std::string backend{};

  /// The strategy the flags above stand for.
  strategies::StrategyKind strategy() const {
    return race        ? strategies::StrategyKind::kRace
           : automatic ? strategies::StrategyKind::kAuto
           : two_stage ? strategies::StrategyKind::kTwoStage
                       : strategies::StrategyKind::kSingle;
  }
};

/// K deterministic instances of every cell: instance k (0-based) solves the cell with
/// `parameter` set to its value there times (1 + k scale). Instance 0 is the cell itself. Why:
/// a solve of this problem is one draw from a heavy tail (a slope moved by 1e-12 can take 10x
/// the iterations), so a strategy is judged over instances that are physically the same.
struct Ensemble {
  int instances = 1;
  double scale = 1e-12;
  std::string parameter = "problem.slope";
  static constexpr int kMaxInstances = 1000;
};

/// The command line's say on the ensemble; 0 or empty: the grid file's (or the default).
struct EnsembleOverride {
  int instances = 0;
  double scale = 0;
  std::string parameter{};
};

struct Grid {
  bool paper = false;
  std::vector<std::string> base_sets;  // --set overrides of every cell's problem
  std::vector<Cell> cells;
  Ensemble ensemble{};
  /// The backend axis: every cell once per backend (empty: once, on the configuration's).
  std::vector<std::string> backends{};
};

/// The paper's grid when `grid` is "paper", else the grid file `grid` read. `sets`: overrides of
/// the base problem given on the command line (the file's base comes first, so they win).
/// `ensemble`: the command line's instances, scale and parameter, over the file's. `backends`:
/// the command line's backend axis, over the file's (empty: the file's, or none). Throws
/// ConfigError, and nothing else, for any file.
Grid make_grid(const std::string& grid, const std::vector<std::string>& sets,
               const EnsembleOverride& ensemble = {},
               const std::vector<std::string>& backends = {});
/// The same from the YAML text of a grid file; `name` stands for it in messages.
Grid parse_grid(const std::string& text, const std::string& name,
                const std::vector<std::string>& sets, const EnsembleOverride& ensemble = {},
                const std::vector<std::string>& backends = {});

/// The cells of shard i of n ("i/n", 1-based), by index modulo n: deterministic, balanced. Empty
/// `shard`: all. Throws ConfigError for anything but i/n with 1 <= i <= n.
std::vector<Cell> shard_cells(const std::vector<Cell>& all, const std::string& shard);

/// The `--set` overrides that make a cell's `stride solve`, strategy.type among them; `base` is
/// the grid's base problem (load_run_config of g.base_sets).
std::vector<std::string> cell_sets(const Cell& c, const Grid& g, const RunConfig& base);
/// The overrides of instance k of a cell's ensemble: cell_sets, then (k > 0) the perturbed
/// parameter.
std::vector<std::string> instance_sets(const Cell& c, const Grid& g, const RunConfig& base, int k);
/// The value instance k of a cell solves with.
double instance_value(const Cell& c, const Ensemble& e, int k);

/// The ensemble a YAML node gives (`K`, or a map {instances, scale, parameter}) over `defaults`,
/// key by key; an absent node gives `defaults`. `key` names the node in messages (e.g.
/// "grid.ensemble"). The values are checked where the ensemble is used.
Ensemble read_ensemble(const YAML::Node& node, const std::string& key, Ensemble defaults = {});

/// The single real number at dotted `key` of a configuration, if there is one.
std::optional<double> number_at(const RunConfig& config, const std::string& key);

/// `v` with up to `precision` significant digits.
std::string num(double v, int precision = 6);

}  // namespace stride::apps
