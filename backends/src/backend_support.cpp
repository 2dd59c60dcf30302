#include "backend_support.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "stride/problem/near_miss.hpp"

namespace stride::backends {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

namespace {

/// The first neutral request out of its range, as "SolveOptions::<field> = <value>: allowed:
/// ...", or empty. A non-positive time limit would mean "no limit" to SLSQP and Ceres (their 0)
/// and an error to Ipopt: a caller with no time left must not start the solve (strategies
/// don't), so the backends refuse it alike.
std::string neutral_request_problem(const SolveOptions& o) {
  std::ostringstream os;
  os.precision(17);
  const auto positive = [&](const char* field, const std::optional<double>& v) {
    if (!v || (std::isfinite(*v) && *v > 0)) return false;
    os << "SolveOptions::" << field << " = " << *v << ": allowed: a positive finite number";
    return true;
  };
  const auto counted = [&](const char* field, const std::optional<std::int64_t>& v) {
    if (!v || *v >= 0) return false;
    os << "SolveOptions::" << field << " = " << *v << ": allowed: 0 or more iterations";
    return true;
  };
  if (positive("time_limit_s", o.time_limit_s) || positive("tolerance", o.tolerance) ||
      counted("iteration_limit", o.iteration_limit) || counted("iteration_cap", o.iteration_cap)) {
    return os.str();
  }
  return {};
}

}  // namespace

SolveStart start_solve(const problem::Nlp& nlp, const SolveOptions& options,
                       const std::string& backend) {
  SolveStart start{{}, std::chrono::steady_clock::now(), thread_cpu_seconds(), {}};
  start.result.backend = backend;
  check_warm_start(nlp, options.warm_start, backend);
  start.refusal = neutral_request_problem(options);
  return start;
}

double capped_time_limit(double max_time, const std::optional<double>& time_limit_s) {
  if (!time_limit_s) return max_time;
  return max_time > 0 ? std::min(max_time, *time_limit_s) : *time_limit_s;
}

SolveResult refuse_option(SolveResult result, std::string message) {
  result.status = SolveStatus::kInvalidOption;
  result.message = std::move(message);
  return result;
}

std::string option_text(const OptionValue& v) {
  std::ostringstream os;
  std::visit([&](const auto& x) { os << x; }, v);
  return os.str();
}

void record_timings(SolveResult& r, std::chrono::steady_clock::time_point wall0, double cpu0,
                    const Timings& evaluations) {
  r.timings.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.timings.cpu_s = thread_cpu_seconds() - cpu0;
  r.timings.f = evaluations.f;
  r.timings.grad = evaluations.grad;
  r.timings.g = evaluations.g;
  r.timings.jac = evaluations.jac;
}

problem::KeyValue option_key_value(const problem::KeySpec& k, const OptionValue& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) {
    if (k.kind == problem::ValueKind::kNumber) return static_cast<double>(*i);
    return *i;
  }
  if (const auto* d = std::get_if<double>(&v)) return *d;
  return std::get<std::string>(v);
}

OptionProblem unknown_option(const std::string& backend, const std::string& name,
                             const OptionValue& v, const std::vector<std::string>& known) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  return {
      "solver." + backend + "." + name, option_text(v),
      "a known option; solver." + backend + " has: " + list + problem::did_you_mean(name, known)};
}

std::vector<OptionProblem> option_file_problem(const std::string& backend,
                                               const std::string& option_file) {
  if (option_file.empty()) return {};
  return {{"solver.option_file", option_file,
           "only with the ipopt backend (" + backend + " takes its options from solver." + backend +
               ")"}};
}

void check_warm_start(const problem::Nlp& nlp, const WarmStart* w, const std::string& backend) {
  if (!w) return;
  const std::size_t n = nlp.num_variables(), m = nlp.num_constraints();
  const std::pair<const char*, std::pair<const std::vector<double>*, std::size_t>> parts[] = {
      {"x", {&w->x, n}},
      {"lambda", {&w->lambda, m}},
      {"z_lower", {&w->z_lower, n}},
      {"z_upper", {&w->z_upper, n}}};
  for (const auto& [name, v] : parts) {
    if (!v.first->empty() && v.first->size() != v.second) {
      throw std::invalid_argument(backend + " solve: warm_start." + name + " holds " +
                                  std::to_string(v.first->size()) + " values, the NLP needs " +
                                  std::to_string(v.second));
    }
  }
}

double constraint_violation(problem::Nlp& nlp, std::span<const double> x) {
  std::vector<double> g(nlp.num_constraints());
  if (!nlp.constraints(x, g).ok) return INFINITY;
  return bound_violation(g, nlp.constraint_lower(), nlp.constraint_upper());
}

void finish_result(problem::Nlp& nlp, SolveResult& r) {
  if (r.x.size() != nlp.num_variables()) return;
  double f = NAN;
  if (nlp.objective(r.x, f).ok) r.objective = f;
  r.constraint_violation = std::max(0.0, constraint_violation(nlp, r.x));
  r.bound_violation =
      std::max(0.0, bound_violation(r.x, nlp.variable_lower(), nlp.variable_upper()));
}

void label_by_violation(SolveResult& r) {
  if (!r.converged()) return;
  const double worst = std::max(r.constraint_violation, r.bound_violation);
  if (r.x.empty() || !(worst > kConvergedViolation)) return;
  std::ostringstream os;
  os << r.message << " (" << status_name(r.status)
     << " by the solver's own test, but the returned point violates the "
     << (r.constraint_violation >= r.bound_violation ? "constraints" : "bounds") << " by " << worst
     << " > " << kConvergedViolation << ")";
  r.message = os.str();
  r.status = SolveStatus::kInaccurate;
}

}  // namespace stride::backends
