#pragma once
// What `stride compare` writes from its rows: compare.csv (a row per solve), compare.json (the
// same with the suite), compare.md (the tables), profile.csv (the performance profiles).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compare_suite.hpp"

namespace stride::apps {

/// A solve counts as solved when its solver says converged and the point it returned satisfies
/// the constraints and the bounds to this (recomputed, in the problem's units).
inline constexpr double kSolvedViolation = 1e-6;
/// The feasibility the targets ask of SLSQP and Ceres (also reported).
inline constexpr double kStrictViolation = 1e-8;

struct CompareRow {
  std::string model;
  int N = 0, instance = 0;
  double parameter_value = 0;
  std::string start, start_status;
  double start_violation = 0;  // NaN: the naive guess
  std::string solver, backend;
  std::size_t n_variables = 0, n_constraints = 0;
  std::string status;
  bool converged = false;
  int iterations = 0, outer_iterations = 0;
  double wall_s = 0, cpu_s = 0, eval_wall_s = 0;
  bool has_point = false;
  double objective = 0, constraint_violation = 0, bound_violation = 0;
  std::string message;

  bool solved() const {
    return converged && has_point && constraint_violation <= kSolvedViolation &&
           bound_violation <= kSolvedViolation;
  }
};

nlohmann::json row_json(const CompareRow& r, double time_limit);

/// `v` with `digits` decimals; `v` as 1.2e-03.
std::string fixed_text(double v, int digits);
std::string sci_text(double v);

/// compare.csv, compare.json, compare.md and profile.csv into `dir`.
void write_compare_report(const std::filesystem::path& dir, const Suite& suite,
                          const std::vector<CompareRow>& rows);

}  // namespace stride::apps
