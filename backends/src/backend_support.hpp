#pragma once
// What every backend adapter needs besides its solver: the thread's CPU clock, typed reading of
// the option map with a clear error for anything unknown, and the result's bookkeeping at the
// returned point (objective and violations recomputed there).

#include <chrono>
#include <set>
#include <string>

#include "stride/backends/solver.hpp"

namespace stride::backends {

/// An option's value as the user would write it (messages).
std::string option_text(const OptionValue& v);

/// Wall and CPU time since `wall0` and `cpu0`, and the evaluation timings of f, its gradient, g
/// and its Jacobian (backends without a Hessian).
void record_timings(SolveResult& r, std::chrono::steady_clock::time_point wall0, double cpu0,
                    const Timings& evaluations);

/// Reads a backend's options by name; `error()` lists what went wrong (unknown names, wrong
/// types), naming the backend, the key, the value and what is allowed.
class OptionReader {
 public:
  OptionReader(std::string backend, const OptionMap& options)
      : backend_(std::move(backend)), options_(options) {}

  double number(const std::string& key, double fallback);
  std::int64_t integer(const std::string& key, std::int64_t fallback);
  std::string text(const std::string& key, const std::string& fallback,
                   const std::set<std::string>& allowed);
  /// A range check: unless `ok`, error() names the key, the value given and `allowed`.
  void require(bool ok, const std::string& key, const std::string& allowed);
  /// Empty when every option was known, well-typed and in range, and no option file was given
  /// (only Ipopt reads one).
  std::string error(const std::string& option_file = "") const;

 private:
  std::string backend_;
  const OptionMap& options_;
  std::set<std::string> known_;
  std::string error_;
};

/// Throws std::invalid_argument naming `backend` and the vector when a warm start does not fit
/// `nlp` (x: num_variables, lambda: num_constraints, z_lower/z_upper: num_variables; an empty
/// vector means none). A start of another size is a caller's bug: it is never copied.
void check_warm_start(const problem::Nlp& nlp, const WarmStart* start, const std::string& backend);

/// Max violation of g_lower <= g(x) <= g_upper (INFINITY if g cannot be evaluated).
double constraint_violation(problem::Nlp& nlp, std::span<const double> x);

/// Fills objective, constraint_violation and bound_violation of `r` at r.x.
void finish_result(problem::Nlp& nlp, SolveResult& r);

/// The honest label, every backend's last word on a status: a converged or acceptable result
/// whose point violates the constraints or bounds by more than kConvergedViolation becomes
/// kInaccurate, its message saying by how much.
void label_by_violation(SolveResult& r);

}  // namespace stride::backends
