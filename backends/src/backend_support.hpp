#pragma once
// What every backend adapter needs besides its solver: the thread's CPU clock, reading the option
// map through the backend's option table with a clear error for anything unknown, and the result's
// bookkeeping at the returned point (objective and violations recomputed there).

#include <chrono>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "stride/backends/solver.hpp"

namespace stride::backends {

/// What every solve() opens with: the result named after its backend, the clocks started, the
/// warm start checked (std::invalid_argument when it does not fit the NLP), and the neutral
/// requests checked: `refusal` names the first one out of its range (a time limit or tolerance
/// that is not a positive finite number, a negative iteration limit or cap), empty if none. A
/// backend returns refuse_option(result, refusal) before it solves.
struct SolveStart {
  SolveResult result;
  std::chrono::steady_clock::time_point wall0;
  double cpu0 = 0;
  std::string refusal;
};
SolveStart start_solve(const problem::Nlp& nlp, const SolveOptions& options,
                       const std::string& backend);

/// `result` ended before solving because of an option: kInvalidOption, `message` saying which.
SolveResult refuse_option(SolveResult result, std::string message);

/// A max_time option (0: none) under SolveOptions::time_limit_s: the smaller of the two.
double capped_time_limit(double max_time, const std::optional<double>& time_limit_s);

/// An option's value as the user would write it (messages).
std::string option_text(const OptionValue& v);

/// Wall and CPU time since `wall0` and `cpu0`, and the evaluation timings of f, its gradient, g
/// and its Jacobian (backends without a Hessian).
void record_timings(SolveResult& r, std::chrono::steady_clock::time_point wall0, double cpu0,
                    const Timings& evaluations);

/// An option's value as a key of `k`'s kind takes it: an integer stands for a number; any
/// other mismatch is kept as it is, for k.accepts() to refuse.
problem::KeyValue option_key_value(const problem::KeySpec& k, const OptionValue& v);

/// The problem of an option no table entry names, listing the known ones.
OptionProblem unknown_option(const std::string& backend, const std::string& name,
                             const OptionValue& v, const std::vector<std::string>& known);

/// Only Ipopt reads an option file: another backend given one says so.
std::vector<OptionProblem> option_file_problem(const std::string& backend,
                                               const std::string& option_file);

/// Reads `options` through a backend's option table into `o`. An option the table does not
/// name, of another type or out of its range is a problem (named solver.<backend>.<option>);
/// the others are set, in the map's order.
template <class O>
std::vector<OptionProblem> read_option_table(const std::string& backend,
                                             const std::vector<problem::Key<O>>& table,
                                             const OptionMap& options, O& o) {
  std::vector<OptionProblem> problems;
  for (const auto& [name, value] : options) {
    const problem::Key<O>* k = nullptr;
    for (const auto& entry : table) {
      if (entry.name == name) k = &entry;
    }
    if (!k) {
      std::vector<std::string> known;
      for (const auto& entry : table) known.push_back(entry.name);
      problems.push_back(unknown_option(backend, name, value, known));
      continue;
    }
    const problem::KeyValue v = option_key_value(*k, value);
    if (!k->accepts(v)) {
      problems.push_back({"solver." + backend + "." + name, option_text(value), k->allowed()});
      continue;
    }
    k->set(o, v);
  }
  return problems;
}

/// A backend's table as Solver::options() reports it: each entry and its value in a
/// default-constructed O.
template <class O>
std::vector<BackendOption> describe_options(const std::vector<problem::Key<O>>& table) {
  const O defaults{};
  std::vector<BackendOption> out;
  for (const auto& k : table) out.push_back({k, k.get(defaults)});
  return out;
}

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
