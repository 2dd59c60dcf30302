#include "stride/backends/solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stride::backends {

std::string_view status_name(SolveStatus s) {
  switch (s) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kAcceptable:
      return "acceptable";
    case SolveStatus::kMaxIterations:
      return "max_iterations";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kStalled:
      return "stalled";
    case SolveStatus::kInterrupted:
      return "interrupted";
    case SolveStatus::kEvaluationError:
      return "evaluation_error";
    case SolveStatus::kInvalidOption:
      return "invalid_option";
    case SolveStatus::kTimeLimit:
      return "time_limit";
    case SolveStatus::kRefused:
      return "refused";
    case SolveStatus::kInaccurate:
      return "inaccurate";
    case SolveStatus::kFailed:
      return "failed";
  }
  return "failed";
}

std::string option_problems_text(const std::vector<OptionProblem>& problems) {
  std::string text;
  for (const OptionProblem& p : problems) {
    text += (text.empty() ? "" : ". ") + p.key + " = " + p.value + ": allowed: " + p.allowed;
  }
  return text;
}

OptionValue parse_option_value(const std::string& s) {
  try {
    std::size_t used = 0;
    const long long i = std::stoll(s, &used);
    if (used == s.size()) return static_cast<std::int64_t>(i);
  } catch (const std::exception&) {
  }
  try {
    std::size_t used = 0;
    const double d = std::stod(s, &used);
    if (used == s.size()) return d;
  } catch (const std::exception&) {
  }
  return s;
}

const std::vector<BackendInfo>& backend_table() {
  static const std::vector<BackendInfo> table{
      {"ipopt", "Ipopt", make_ipopt_solver, "max_cpu_time"},
      {"slsqp", "SLSQP", make_slsqp_solver, "max_time"},
      {"ceres", "Ceres", make_ceres_solver, "max_time"},
  };
  return table;
}

const BackendInfo& backend_info(const std::string& backend) {
  for (const BackendInfo& b : backend_table()) {
    if (b.name == backend) return b;
  }
  std::string known;
  for (const BackendInfo& b : backend_table()) known += (known.empty() ? "" : ", ") + b.name;
  throw std::invalid_argument("backend '" + backend + "': allowed: " + known);
}

std::vector<std::string> backend_names() {
  std::vector<std::string> names;
  for (const BackendInfo& b : backend_table()) names.push_back(b.name);
  return names;
}

std::string time_limit_option(const std::string& backend) {
  return backend_info(backend).time_limit_option;
}

std::unique_ptr<Solver> make_solver(const std::string& backend) {
  return backend_info(backend).make();
}

double bound_violation(std::span<const double> v, std::span<const double> lower,
                       std::span<const double> upper) {
  double worst = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isnan(v[i])) return INFINITY;
    worst = std::max({worst, lower[i] - v[i], v[i] - upper[i]});
  }
  return worst;
}

}  // namespace stride::backends
