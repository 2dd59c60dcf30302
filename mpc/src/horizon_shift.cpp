#include "stride/mpc/horizon_shift.hpp"

#include <algorithm>
#include <cmath>

#include "stride/strategies/grid_transfer.hpp"

namespace stride::mpc {
namespace {

/// The interval of `from` holding absolute time t, clamped to its horizon.
std::size_t interval_at(const Trajectory& from, double t) {
  const double s = (t - from.horizon.start) / from.horizon.step(from.layout);
  if (!(s > 0)) return 0;
  return std::min(static_cast<std::size_t>(s), from.layout.intervals() - 1);
}

/// Where absolute time t falls between the nodes of `from`: node a and the weight of a + 1.
std::pair<std::size_t, double> node_at(const Trajectory& from, double t) {
  const std::size_t N = from.layout.intervals();
  const double s = std::clamp((t - from.horizon.start) / from.horizon.step(from.layout), 0.0,
                              static_cast<double>(N));
  const std::size_t a = std::min(static_cast<std::size_t>(s), N - 1);
  return {a, s - static_cast<double>(a)};
}

/// The trajectory that covers absolute time t: `from`, or past its end `beyond` when given.
const Trajectory& source(const Trajectory& from, const Trajectory* beyond, double t) {
  const double end = from.horizon.start + from.horizon.length;
  return beyond && t > end + 1e-9 * std::max(1.0, end) ? *beyond : from;
}

}  // namespace

std::vector<double> shift_variables(const Trajectory& from, const problem::Layout& to,
                                    const Horizon& horizon, const Trajectory* beyond) {
  const std::size_t N = to.intervals(), n = to.dof(), m = to.actuated(), c = to.contacts();
  std::vector<double> y(to.num_variables());
  const double h = horizon.step(to);
  for (std::size_t k = 0; k <= N; ++k) {
    const double t = horizon.start + static_cast<double>(k) * h;
    const Trajectory& s = source(from, beyond, t);
    const problem::Layout& l = s.layout;
    const auto [a, w] = node_at(s, t);
    for (std::size_t i = 0; i < n; ++i) {
      y[to.q(k, i)] = (1 - w) * s.x[l.q(a, i)] + w * s.x[l.q(a + 1, i)];
      y[to.qd(k, i)] = (1 - w) * s.x[l.qd(a, i)] + w * s.x[l.qd(a + 1, i)];
    }
    if (k == N) break;
    const double mid = horizon.start + (static_cast<double>(k) + 0.5) * h;
    const Trajectory& si = source(from, beyond, mid);
    const std::size_t j = interval_at(si, mid);
    for (std::size_t u = 0; u < m; ++u) y[to.u(k, u)] = si.x[si.layout.u(j, u)];
    for (std::size_t p = 0; p < c; ++p) {
      y[to.ft(k, p)] = si.x[si.layout.ft(j, p)];
      y[to.fn(k, p)] = si.x[si.layout.fn(j, p)];
    }
  }
  return y;
}

std::vector<double> shift_constraints(const Trajectory& from, const problem::Layout& to,
                                      const Horizon& horizon, const Trajectory* beyond) {
  const std::size_t N = to.intervals(), rows = to.constraints_per_stage();
  std::vector<double> y(to.num_constraints());
  const double h = horizon.step(to);
  for (std::size_t k = 0; k < N; ++k) {
    const double mid = horizon.start + (static_cast<double>(k) + 0.5) * h;
    const Trajectory& s = source(from, beyond, mid);
    const std::size_t j = interval_at(s, mid);
    // Each interval's rows, rescaled by its own source's step.
    const double ratio = h / s.horizon.step(s.layout);
    std::vector<double> one(s.x.begin() + static_cast<std::ptrdiff_t>(j * rows),
                            s.x.begin() + static_cast<std::ptrdiff_t>((j + 1) * rows));
    strategies::rescale_multipliers(problem::Layout(to.dof(), to.actuated(), to.contacts(), 1),
                                    ratio, one);
    std::copy(one.begin(), one.end(), y.begin() + static_cast<std::ptrdiff_t>(k * rows));
  }
  return y;
}

void state_at(const Trajectory& from, double t, std::vector<double>& q, std::vector<double>& qd) {
  const problem::Layout& l = from.layout;
  const auto [a, w] = node_at(from, t);
  q.resize(l.dof());
  qd.resize(l.dof());
  for (std::size_t i = 0; i < l.dof(); ++i) {
    q[i] = (1 - w) * from.x[l.q(a, i)] + w * from.x[l.q(a + 1, i)];
    qd[i] = (1 - w) * from.x[l.qd(a, i)] + w * from.x[l.qd(a + 1, i)];
  }
}

std::vector<double> control_at(const Trajectory& plan, double t) {
  const std::size_t j = interval_at(plan, t);
  std::vector<double> u(plan.layout.actuated());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = plan.x[plan.layout.u(j, i)];
  return u;
}

}  // namespace stride::mpc
