#pragma once
// A study cell's result as a type: what the cell is, how its solve ended, and, for an ensemble,
// every instance's outcome with the spreads over them. study.json's "cells" are these, written
// and read by one to_json/from_json pair (the keys listed once, io/json_fields.hpp); a row from
// an earlier stride (keys missing) reads with the defaults.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "stride/io/summary.hpp"

namespace stride::study {

/// The median, 90th percentile and worst of a figure over an ensemble's instances; absent
/// (null in JSON) when no instance has the figure.
struct Spread {
  std::optional<double> median, p90, worst;
};

/// One instance of an ensemble: its parameter value and its run's outcome.
struct EnsembleRun {
  int instance = 0;
  double value = 0;  // the perturbed parameter's value
  std::string status;
  bool converged = false;
  std::optional<double> cpu_s, wall_s, objective;  // absent: the run left no result
  std::optional<std::int64_t> iterations;
  std::optional<bool> runs_differ;  // repeated runs differed in more than their times
};

/// A cell's ensemble: how many instances converged and the spreads of its figures.
struct EnsembleResult {
  int instances = 0;
  double scale = 0;
  std::string parameter;
  int converged = 0, missing = 0;  // missing: instances without a result
  Spread cpu_s, wall_s, iterations, objective;
  std::vector<EnsembleRun> runs;
};

struct CellResult {
  // What the cell is (grid.hpp's Cell), the same in every row, readable or not.
  std::string id, table;
  double slope = 0;
  bool two_stage = false;
  int N1 = 0;
  double kappa_factor = 1, vhat_factor = 1;
  bool automatic = false;
  std::string strategy;  // empty in rows written before it: strategy_name() from the flags
  std::string against;   // an auto cell: the single-stage cell it is measured against
  std::string backend;   // empty: the configuration's own

  /// "converged", "acceptable", a failure's word, or "missing" / "unreadable" (no summary).
  std::string status;
  std::optional<bool> converged, kkt_passed;
  std::optional<bool> stage1_failed;               // two-stage cells (and missing ones)
  std::optional<double> cpu_s, wall_s, objective;  // absent: no result
  std::optional<std::int64_t> iterations;          // all stages
  std::optional<std::size_t> stages;               // auto cells: how many stages ran
  /// A race cell's race and a two-stage cell's stages as the cell's summary wrote them: a
  /// summary of an earlier stride has fewer keys, and its rows are carried without defaults
  /// added. first_stage() and second_stage() read them as StageSummary.
  std::optional<nlohmann::json> race, stage1, stage2;
  std::optional<std::vector<double>> cpu_s_runs;  // repeated: every run's CPU time
  std::optional<std::size_t> runs_missing;        // repeated: runs that left no result
  std::optional<bool> runs_differ;                // repeated runs differed beyond times
  std::optional<EnsembleResult> ensemble;         // more than one instance

  bool is_converged() const { return converged.value_or(false); }
  io::StageSummary first_stage() const;   // stage1 read (the defaults when there is none)
  io::StageSummary second_stage() const;  // stage2 read (the defaults when there is none)
  /// "single", "two-stage", "auto" or "race" (from the flags for rows without `strategy`).
  std::string strategy_name() const;
};

void to_json(nlohmann::json& j, const Spread& s);
void from_json(const nlohmann::json& j, Spread& s);
void to_json(nlohmann::json& j, const EnsembleRun& s);
void from_json(const nlohmann::json& j, EnsembleRun& s);
void to_json(nlohmann::json& j, const EnsembleResult& s);
void from_json(const nlohmann::json& j, EnsembleResult& s);
void to_json(nlohmann::json& j, const CellResult& s);
void from_json(const nlohmann::json& j, CellResult& s);

}  // namespace stride::study
