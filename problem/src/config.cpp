#include "stride/problem/config.hpp"

#include <cmath>
#include <sstream>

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
  require(N >= 2 && N <= kMaxIntervals, "problem.N", N,
          "an integer in [2, " + std::to_string(kMaxIntervals) + "]");
  // Upper (and lower) limits far beyond any robot's: values past them are finite but overflow
  // the transcription's arithmetic (Ipopt then stops on Invalid_Number_Detected).
  require(T > 0 && T <= 1e6, "problem.T", T, "a number in (0, 1e6] (s)");
  require(std::isfinite(slope) && std::fabs(slope) < std::numbers::pi / 2, "problem.slope", slope,
          "a number in (-pi/2, pi/2) (rad)");
  require(gravity >= 0 && gravity <= 1e6, "problem.gravity", gravity,
          "a number in [0, 1e6] (m/s^2)");
  require(contact.f0 > 0 && contact.f0 <= 1e12, "problem.contact.f0", contact.f0,
          "a number in (0, 1e12] (N)");
  require(contact.kappa > 0 && contact.kappa <= 1e12, "problem.contact.kappa", contact.kappa,
          "a number in (0, 1e12] (N/m)");
  require(std::isfinite(contact.mu) && contact.mu >= 0, "problem.contact.mu", contact.mu,
          "a finite number >= 0");
  require(contact.vhat >= 1e-12 && contact.vhat <= 1e6, "problem.contact.vhat", contact.vhat,
          "a number in [1e-12, 1e6] (m/s)");
  const std::pair<const char*, double> w[] = {{"control", weights.control},
                                              {"acceleration", weights.acceleration},
                                              {"sliding", weights.sliding},
                                              {"control_rate", weights.control_rate},
                                              {"force_rate", weights.force_rate}};
  for (const auto& [name, v] : w) {
    require(std::isfinite(v) && v >= 0, std::string("problem.weights.") + name, v,
            "a finite number >= 0");
  }
  require(travel_joint < n, "problem.travel_joint", static_cast<double>(travel_joint),
          "the index of one of the " + std::to_string(n) + " coordinates (0-based)");
  require(std::isfinite(distance), "problem.distance", distance, "a finite number");
  require_size("problem.q_initial", q_initial.size(), n, "coordinate");
  require_size("problem.qd_initial", qd_initial.size(), n, "coordinate");
  require_size("problem.qd_final", qd_final.size(), n, "coordinate");
  require_size("problem.q_lower", q_lower.size(), n, "coordinate");
  require_size("problem.q_upper", q_upper.size(), n, "coordinate");
  require_size("problem.qd_max", qd_max.size(), n, "coordinate");
  require_size("problem.u_max", u_max.size(), m, "actuated joint");
  if (q_final) require_size("problem.q_final", q_final->size(), n, "coordinate");
  require(std::isfinite(fn_min) && fn_min >= 0, "problem.fn_min", fn_min, "a finite number >= 0");
  const std::vector<double> qf = final_configuration();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    require(!std::isnan(q_lower[i]) && !std::isnan(q_upper[i]) && q_lower[i] <= q_upper[i],
            "problem.q_lower" + idx, q_lower[i],
            "a bound <= problem.q_upper" + idx + " = " + str(q_upper[i]));
    require(std::isfinite(qd_max[i]) && qd_max[i] > 0, "problem.qd_max" + idx, qd_max[i],
            "a finite number > 0");
    require(q_initial[i] >= q_lower[i] && q_initial[i] <= q_upper[i], "problem.q_initial" + idx,
            q_initial[i], "a value inside [" + str(q_lower[i]) + ", " + str(q_upper[i]) + "]");
    require(qf[i] >= q_lower[i] && qf[i] <= q_upper[i], "problem.q_final" + idx, qf[i],
            "a value inside [" + str(q_lower[i]) + ", " + str(q_upper[i]) + "]");
    require(std::fabs(qd_initial[i]) <= qd_max[i], "problem.qd_initial" + idx, qd_initial[i],
            "|value| <= problem.qd_max" + idx + " = " + str(qd_max[i]));
    require(std::fabs(qd_final[i]) <= qd_max[i], "problem.qd_final" + idx, qd_final[i],
            "|value| <= problem.qd_max" + idx + " = " + str(qd_max[i]));
  }
  for (std::size_t j = 0; j < m; ++j) {
    require(u_max[j] >= 1e-9 && u_max[j] <= 1e12, "problem.u_max[" + std::to_string(j) + "]",
            u_max[j], "a number in [1e-9, 1e12]");
  }
}

}  // namespace stride::problem
