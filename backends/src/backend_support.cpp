#include "backend_support.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace stride::backends {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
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

double OptionReader::number(const std::string& key, double fallback) {
  known_.insert(key);
  const auto it = options_.find(key);
  if (it == options_.end()) return fallback;
  if (const auto* d = std::get_if<double>(&it->second)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&it->second)) return static_cast<double>(*i);
  error_ +=
      "solver." + backend_ + "." + key + " = " + option_text(it->second) + ": expected a number. ";
  return fallback;
}

std::int64_t OptionReader::integer(const std::string& key, std::int64_t fallback) {
  known_.insert(key);
  const auto it = options_.find(key);
  if (it == options_.end()) return fallback;
  // Every integer option is stored in an int: a larger one would wrap (2^32 + 1 to 1).
  const auto* i = std::get_if<std::int64_t>(&it->second);
  if (i && *i >= std::numeric_limits<int>::min() && *i <= std::numeric_limits<int>::max()) {
    return *i;
  }
  error_ += "solver." + backend_ + "." + key + " = " + option_text(it->second) +
            (i ? ": out of range; allowed: an integer of at most 2147483647. "
               : ": expected an integer. ");
  return fallback;
}

std::string OptionReader::text(const std::string& key, const std::string& fallback,
                               const std::set<std::string>& allowed) {
  known_.insert(key);
  const auto it = options_.find(key);
  if (it == options_.end()) return fallback;
  const auto* s = std::get_if<std::string>(&it->second);
  if (s && allowed.count(*s)) return *s;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  error_ += "solver." + backend_ + "." + key + " = " + option_text(it->second) +
            ": allowed: " + list + ". ";
  return fallback;
}

void OptionReader::require(bool ok, const std::string& key, const std::string& allowed) {
  if (ok) return;
  const auto it = options_.find(key);
  error_ += "solver." + backend_ + "." + key + " = " +
            (it == options_.end() ? std::string("(default)") : option_text(it->second)) +
            ": allowed: " + allowed + ". ";
}

std::string OptionReader::error(const std::string& option_file) const {
  std::string e = error_;
  if (!option_file.empty()) {
    e += "solver.option_file = " + option_file + ": only the ipopt backend reads an option file (" +
         backend_ + " takes its options from solver." + backend_ + "). ";
  }
  for (const auto& [key, value] : options_) {
    if (!known_.count(key)) {
      std::string list;
      for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
      e += "solver." + backend_ + "." + key + " = " + option_text(value) +
           ": unknown option (known: " + list + "). ";
    }
  }
  if (!e.empty()) e.pop_back();
  return e;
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
