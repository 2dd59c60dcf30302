#include "stride/problem/config.hpp"

#include <cmath>
#include <sstream>

#include "stride/problem/config_keys.hpp"

namespace stride::problem {
namespace {

std::string str(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

void require(bool ok, const std::string& key, double value, const std::string& allowed) {
  if (!ok) throw ConfigError(key, str(value), allowed);
}

void require_size(const std::string& key, std::size_t got, std::size_t want, const char* what) {
  if (got != want) {
    throw ConfigError(key, std::to_string(got) + " entries",
                      std::to_string(want) + " entries (one per " + what + ")");
  }
}

/// A periodic problem's end is its beginning: the keys that set an end of their own are
/// refused rather than dropped.
void check_periodic(const ProblemConfig& c) {
  const char* why = "absent (problem.periodic ties the final state to the initial one)";
  const auto refuse_given = [&](const auto& value, const char* key) {
    if (value) throw ConfigError(std::string("problem.") + key, "given", why);
  };
  refuse_given(c.q_final, "q_final");
  refuse_given(c.q_final_tolerance, "q_final_tolerance");
  refuse_given(c.qd_final_tolerance, "qd_final_tolerance");
  refuse_given(c.q_final_weight, "q_final_weight");
  refuse_given(c.qd_final_weight, "qd_final_weight");
  for (std::size_t i = 0; i < c.qd_final.size(); ++i) {
    require(c.qd_final[i] == 0.0, "problem.qd_final[" + std::to_string(i) + "]", c.qd_final[i],
            "0 (problem.periodic: qd(T) = qd(0), both free)");
    require(c.qd_initial[i] == 0.0, "problem.qd_initial[" + std::to_string(i) + "]",
            c.qd_initial[i], "0 (problem.periodic: qd(0) is free, the guess starts at rest)");
  }
}

}  // namespace

ConfigError::ConfigError(std::string key, std::string value, std::string allowed)
    : std::invalid_argument(key + " = " + value + ": allowed: " + allowed),
      key_(std::move(key)),
      value_(std::move(value)),
      allowed_(std::move(allowed)) {}

std::vector<double> ProblemConfig::final_configuration() const {
  if (q_final) return *q_final;
  std::vector<double> q = q_initial;
  if (travel_joint < q.size()) q[travel_joint] += distance;
  return q;
}

void ProblemConfig::validate() const {
  model.validate();
  const std::size_t n = model.dof(), m = model.num_actuated();
  check_ranges(problem_keys(), *this, "problem.");
  for (const Key<ProblemConfig>& k : problem_keys()) {
    const KeyValue value = k.get(*this);
    const auto* list = std::get_if<std::vector<double>>(&value);
    if (!list) continue;
    if (k.sizing == Sizing::kPerCoordinate) {
      require_size("problem." + k.name, list->size(), n, "coordinate");
    } else if (k.sizing == Sizing::kPerActuated) {
      require_size("problem." + k.name, list->size(), m, "actuated joint");
    }
  }
  require(travel_joint < n, "problem.travel_joint", static_cast<double>(travel_joint),
          "the index of one of the " + std::to_string(n) + " coordinates (0-based)");
  require(u_fixed.size() % std::max<std::size_t>(m, 1) == 0 &&
              u_fixed.size() <= m * static_cast<std::size_t>(std::max(N, 0)),
          "problem.u_fixed", static_cast<double>(u_fixed.size()),
          "a list of whole intervals' controls (a multiple of the " + std::to_string(m) +
              " actuated joints), at most problem.N = " + std::to_string(N) + " of them");
  for (std::size_t e = 0; e < u_fixed.size(); ++e) {
    const std::size_t j = e % m;
    require(std::fabs(u_fixed[e]) <= u_max[j], "problem.u_fixed[" + std::to_string(e) + "]",
            u_fixed[e], "|value| <= problem.u_max[" + std::to_string(j) + "] = " + str(u_max[j]));
  }
  if (periodic) check_periodic(*this);
  model.check_inertia(q_initial);  // sized above
  const std::vector<double> qf = final_configuration();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    require(!std::isnan(q_lower[i]) && !std::isnan(q_upper[i]) && q_lower[i] <= q_upper[i],
            "problem.q_lower" + idx, q_lower[i],
            "a bound <= problem.q_upper" + idx + " = " + str(q_upper[i]));
    require(q_initial[i] >= q_lower[i] && q_initial[i] <= q_upper[i], "problem.q_initial" + idx,
            q_initial[i], "a value inside [" + str(q_lower[i]) + ", " + str(q_upper[i]) + "]");
    require(qf[i] >= q_lower[i] && qf[i] <= q_upper[i], "problem.q_final" + idx, qf[i],
            "a value inside [" + str(q_lower[i]) + ", " + str(q_upper[i]) + "]");
    require(std::fabs(qd_initial[i]) <= qd_max[i], "problem.qd_initial" + idx, qd_initial[i],
            "|value| <= problem.qd_max" + idx + " = " + str(qd_max[i]));
    require(std::fabs(qd_final[i]) <= qd_max[i], "problem.qd_final" + idx, qd_final[i],
            "|value| <= problem.qd_max" + idx + " = " + str(qd_max[i]));
  }
}

}  // namespace stride::problem
