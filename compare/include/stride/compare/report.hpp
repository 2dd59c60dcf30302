#pragma once
// What `stride compare` writes from its rows: compare.csv (a row per solve), compare.json (the
// same with the suite), compare.md (the tables), profile.csv (the performance profiles).

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stride/backends/kkt_check.hpp"
#include "stride/compare/suite.hpp"

namespace stride::compare {

/// A stricter feasibility, counted beside: the one SLSQP's and Ceres's own tolerances aim at.
inline constexpr double kStrictViolation = 1e-8;
/// A solved row whose J is within this factor of the best J any entrant reached on the same
/// problem counts as reaching the best optimum (the second profile); above it, a worse one.
inline constexpr double kBestObjectiveRatio = 1.01;

/// One solve of the comparison: an entrant on an instance from a start. What the entrant's
/// backend said is kept beside stride's own judgement of the point it returned.
struct CompareRow {
  std::string model;
  int N = 0, instance = 0;
  double parameter_value = 0;
  std::string start, start_status;
  double start_violation = 0;     // NaN: the naive guess
  double start_kkt_residual = 0;  // NaN: the naive guess
  /// The start already passed the common test: the row is listed but counted nowhere.
  bool start_solved = false;
  std::string solver, backend;
  std::string strategy;  // the entrant's strategy section; empty: one solve
  int stages = 1;        // solves the entrant ran (a strategy's every stage)
  /// The backends those solves ran on (a strategy entrant's must be its own alone).
  std::vector<std::string> stage_backends;
  std::size_t n_variables = 0, n_constraints = 0;
  std::string status;
  /// The backend's own test passed (converged, acceptable, or inaccurate: its test passed but the
  /// point violates the constraints).
  bool converged_own_test = false;
  int iterations = 0, outer_iterations = 0;
  double wall_s = 0, cpu_s = 0, eval_wall_s = 0;
  bool has_point = false;
  double objective = 0, constraint_violation = 0, bound_violation = 0;
  /// The common first-order test at the returned point (backends::kkt_check).
  bool kkt_evaluated = false, kkt_passed = false;
  double stationarity = NAN, complementarity = NAN, kkt_residual = NAN;
  /// J over the least J of any solved row on the same problem (model, N, instance), for a
  /// solved row (NaN otherwise, and where that best J is not positive). Set by the report.
  double objective_ratio = NAN;
  std::string message;

  /// Feasible to kKktViolation and first-order optimal to kKktTolerance at the returned point,
  /// whatever the backend said.
  bool solved() const { return has_point && kkt_passed; }
  /// solved; "own test only" (the backend said converged, the common test failed: never
  /// solved); "not converged".
  std::string verdict() const;
  /// Counted in the tallies: its start was not already a solution.
  bool counted() const { return !start_solved; }
};

nlohmann::json row_json(const CompareRow& r, double time_limit);

/// `v` with `digits` decimals; `v` as 1.2e-03.
std::string fixed_text(double v, int digits);
std::string sci_text(double v);

/// Sets each row's objective_ratio: J over the best J of the solved rows of its problem.
void set_objective_ratios(std::vector<CompareRow>& rows);

/// compare.csv, compare.json, compare.md and profile.csv into `dir` (objective ratios set).
void write_compare_report(const std::filesystem::path& dir, const Suite& suite,
                          std::vector<CompareRow> rows);

}  // namespace stride::compare
