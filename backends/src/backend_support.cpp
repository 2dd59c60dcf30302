#include "backend_support.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace stride::backends {
namespace {

std::string show(const OptionValue& v) {
  std::ostringstream os;
  std::visit([&](const auto& x) { os << x; }, v);
  return os.str();
}

}  // namespace

double OptionReader::number(const std::string& key, double fallback) {
  known_.insert(key);
  const auto it = options_.find(key);
  if (it == options_.end()) return fallback;
  if (const auto* d = std::get_if<double>(&it->second)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&it->second)) return static_cast<double>(*i);
  error_ += "solver." + backend_ + "." + key + " = " + show(it->second) + ": expected a number. ";
  return fallback;
}

std::int64_t OptionReader::integer(const std::string& key, std::int64_t fallback) {
  known_.insert(key);
  const auto it = options_.find(key);
  if (it == options_.end()) return fallback;
  if (const auto* i = std::get_if<std::int64_t>(&it->second)) return *i;
  error_ += "solver." + backend_ + "." + key + " = " + show(it->second) + ": expected an integer. ";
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
  error_ +=
      "solver." + backend_ + "." + key + " = " + show(it->second) + ": allowed: " + list + ". ";
  return fallback;
}

std::string OptionReader::error() const {
  std::string e = error_;
  for (const auto& [key, value] : options_) {
    if (!known_.count(key)) {
      std::string list;
      for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
      e += "solver." + backend_ + "." + key + " = " + show(value) +
           ": unknown option (known: " + list + "). ";
    }
  }
  if (!e.empty()) e.pop_back();
  return e;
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

}  // namespace stride::backends
