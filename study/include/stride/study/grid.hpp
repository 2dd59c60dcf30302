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

#include "stride/config/config_reference.hpp"
#include "stride/config/ensemble.hpp"
#include "stride/config/run_config.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::study {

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

struct Grid {
  bool paper = false;
  std::vector<std::string> base_sets;  // --set overrides of every cell's problem
  std::vector<Cell> cells;
  config::Ensemble ensemble{};
  /// The backend axis: every cell once per backend (empty: once, on the configuration's).
  std::vector<std::string> backends{};
};

/// The paper's grid when `grid` is "paper", else the grid file `grid` read. `sets`: overrides of
/// the base problem given on the command line (the file's base comes first, so they win).
/// `ensemble`: the command line's instances, scale and parameter, over the file's. `backends`:
/// the command line's backend axis, over the file's (empty: the file's, or none). Throws
/// ConfigError, and nothing else, for any file.
Grid make_grid(const std::string& grid, const std::vector<std::string>& sets,
               const config::EnsembleOverride& ensemble = {},
               const std::vector<std::string>& backends = {});
/// The same from the YAML text of a grid file; `name` stands for it in messages.
Grid parse_grid(const std::string& text, const std::string& name,
                const std::vector<std::string>& sets, const config::EnsembleOverride& ensemble = {},
                const std::vector<std::string>& backends = {});

/// The cells of shard i of n ("i/n", 1-based), by index modulo n: deterministic, balanced. Empty
/// `shard`: all. Throws ConfigError for anything but i/n with 1 <= i <= n.
std::vector<Cell> shard_cells(const std::vector<Cell>& all, const std::string& shard);

/// The `--set` overrides that make a cell's `stride solve`, strategy.type among them; `base` is
/// the grid's base problem (load_run_config of g.base_sets).
std::vector<std::string> cell_sets(const Cell& c, const Grid& g, const config::RunConfig& base);
/// The overrides of instance k of a cell's ensemble: cell_sets, then (k > 0) the perturbed
/// parameter.
std::vector<std::string> instance_sets(const Cell& c, const Grid& g, const config::RunConfig& base,
                                       int k);
/// The value instance k of a cell solves with.
double instance_value(const Cell& c, const config::Ensemble& e, int k);

/// The keys of a grid file, checked by its reader and listed in docs/config.md.
const std::vector<config::ConfigKey>& grid_keys();
/// docs/config.md's section on grid files: grid_keys() as a table.
std::string grid_reference_markdown();

}  // namespace stride::study
