#pragma once
// The implicit-midpoint transcription of docs/problem.md, eqs. (5)-(6) plus the two
// contact-model constraints, for any planar chain.
//
// Decision vector, stage by stage (k = 0..N-1), then the final node:
//   (q[k] (n), qd[k] (n), u[k] (m), fC[k] = (ft, fn) per contact (2c)), ..., q[N], qd[N]
// so nu = 2n(N+1) + (m+2c)N. Constraints, stage by stage: n kinematic defects (5), n dynamic
// defects (6), then for each contact the normal and the tangential contact law; a periodic
// problem adds its 2n boundary rows after the stages' (q(T) - q(0), then qd(T) - qd(0)).
//
// Speed by structure: the stage function (defects, contact laws, and the stage's objective terms)
// is recorded once and replayed over the N stages; the variation terms that couple neighbouring
// stages are a second, small stage function over N-1 pairs.

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "stride/problem/config.hpp"
#include "stride/problem/contact.hpp"
#include "stride/problem/multibody.hpp"

namespace stride::problem {

/// Where every variable and constraint sits.
class Layout {
 public:
  Layout(std::size_t dof, std::size_t actuated, std::size_t contacts, std::size_t intervals,
         bool periodic = false)
      : n_(dof), m_(actuated), c_(contacts), N_(intervals), periodic_(periodic) {}
  explicit Layout(const ProblemConfig& c)
      : Layout(c.model.dof(), c.model.num_actuated(), c.model.contacts.size(),
               static_cast<std::size_t>(c.N), c.periodic) {}

  std::size_t dof() const { return n_; }
  std::size_t actuated() const { return m_; }
  std::size_t contacts() const { return c_; }
  std::size_t intervals() const { return N_; }
  std::size_t stage_stride() const { return 2 * n_ + m_ + 2 * c_; }
  /// The inputs of a stage function: stage k's variables and the node (q, qd) after them,
  /// contiguous from q(k, 0); the window is a one-interval layout's variables.
  std::size_t stage_window() const { return stage_stride() + 2 * n_; }
  /// The variable of entry i of stage k's window.
  std::size_t stage_input(std::size_t k, std::size_t i) const { return q(k, 0) + i; }
  std::size_t num_variables() const { return stage_stride() * N_ + 2 * n_; }
  std::size_t constraints_per_stage() const { return 2 * n_ + 2 * c_; }
  /// The rows of the stages (the boundary rows follow them).
  std::size_t stage_constraints() const { return constraints_per_stage() * N_; }
  bool periodic() const { return periodic_; }
  std::size_t boundary_rows() const { return periodic_ ? 2 * n_ : 0; }
  std::size_t num_constraints() const { return stage_constraints() + boundary_rows(); }

  std::size_t q(std::size_t k, std::size_t i) const { return k * stage_stride() + i; }
  std::size_t qd(std::size_t k, std::size_t i) const { return k * stage_stride() + n_ + i; }
  std::size_t u(std::size_t k, std::size_t j) const { return k * stage_stride() + 2 * n_ + j; }
  std::size_t ft(std::size_t k, std::size_t c) const {
    return k * stage_stride() + 2 * n_ + m_ + 2 * c;
  }
  std::size_t fn(std::size_t k, std::size_t c) const { return ft(k, c) + 1; }

  std::size_t kinematic_row(std::size_t k, std::size_t i) const {
    return k * constraints_per_stage() + i;
  }
  std::size_t dynamic_row(std::size_t k, std::size_t i) const {
    return k * constraints_per_stage() + n_ + i;
  }
  std::size_t normal_contact_row(std::size_t k, std::size_t c) const {
    return k * constraints_per_stage() + 2 * n_ + 2 * c;
  }
  std::size_t tangential_contact_row(std::size_t k, std::size_t c) const {
    return normal_contact_row(k, c) + 1;
  }
  /// A periodic problem's rows: q_i(T) - q_i(0) and qd_i(T) - qd_i(0).
  std::size_t periodic_q_row(std::size_t i) const { return stage_constraints() + i; }
  std::size_t periodic_qd_row(std::size_t i) const { return stage_constraints() + n_ + i; }

 private:
  std::size_t n_, m_, c_, N_;
  bool periodic_ = false;
};

/// The inputs of a coupling function: the controls and contact forces of interval k (side 0),
/// then of interval k+1 (side 1); on each side the m controls, then ft and fn of each contact.
class CouplingWindow {
 public:
  CouplingWindow(std::size_t actuated, std::size_t contacts) : m_(actuated), c_(contacts) {}
  std::size_t side_size() const { return m_ + 2 * c_; }
  std::size_t size() const { return 2 * side_size(); }
  std::size_t u(std::size_t side, std::size_t j) const { return side * side_size() + j; }
  std::size_t ft(std::size_t side, std::size_t c) const { return side * side_size() + m_ + 2 * c; }
  std::size_t fn(std::size_t side, std::size_t c) const { return ft(side, c) + 1; }

 private:
  std::size_t m_, c_;
};

/// Where the entries of the coupling window of intervals k, k+1 sit in `layout`'s decision
/// vector, in the window's order.
std::vector<std::uint32_t> coupling_inputs(const Layout& layout, std::size_t k);

/// The scalars of the parameter vector shared by every stage tape, in its order; the u_max of
/// each actuated joint follow them (u_max_parameter), then the generalized force on each
/// coordinate (generalized_force_parameter). A new parameter is an entry here and its value in
/// parameter_vector().
enum class Param : std::size_t {
  kStep,     // h = T / N (s)
  kGravity,  // g (m/s^2)
  kSlope,    // rad
  kF0,       // N
  kKappa,    // N/m
  kMu,
  kVhat,  // m/s
  kWeightControl,
  kWeightAcceleration,
  kWeightSliding,
  kWeightControlRate,
  kWeightForceRate,
  kCount,  // not a parameter: how many there are
};

constexpr std::size_t parameter_index(Param p) { return static_cast<std::size_t>(p); }
/// The position of actuated joint j's u_max in the parameter vector.
constexpr std::size_t u_max_parameter(std::size_t j) { return parameter_index(Param::kCount) + j; }
/// The position of coordinate i's generalized force, in a model of `actuated` actuated joints.
constexpr std::size_t generalized_force_parameter(std::size_t actuated, std::size_t i) {
  return u_max_parameter(actuated) + i;
}

/// A parameter vector read by name: P[Param::kKappa], P.u_max(j).
template <class T>
class Parameters {
 public:
  explicit Parameters(std::span<const T> values) : values_(values) {}
  const T& operator[](Param p) const { return values_[parameter_index(p)]; }
  const T& u_max(std::size_t j) const { return values_[u_max_parameter(j)]; }
  const T& generalized_force(std::size_t actuated, std::size_t i) const {
    return values_[generalized_force_parameter(actuated, i)];
  }

 private:
  std::span<const T> values_;
};

std::vector<double> parameter_vector(const ProblemConfig& config);

/// A contact point at a pose: its gap to the ground (y), its slip velocity along the ground
/// (x-velocity at the joint rates qd), and the offsets its Jacobian columns are built from.
template <class T>
struct ContactState {
  T gap, slip_velocity;
  PointOffsets<T> offsets;
};

template <class T>
ContactState<T> contact_state(const PlanarChain& chain, const ChainPose<T>& pose,
                              const ContactPoint& cp, const std::vector<T>& qd) {
  ContactState<T> s{point_position(pose, cp.link, cp.x, cp.y).y, T(0.0),
                    point_offsets(pose, cp.link, cp.x, cp.y)};
  if (cp.radius != 0) s.gap = s.gap - cp.radius;  // a point contact records no subtraction
  for (std::size_t k = 0; k < s.offsets.joints.size(); ++k) {
    const std::size_t j = s.offsets.joints[k];
    s.slip_velocity =
        s.slip_velocity + point_jacobian_column(chain, pose, s.offsets.r[k], j).x * qd[j];
  }
  return s;
}

/// Stage k: inputs z = (q[k], qd[k], u[k], fC[k], q[k+1], qd[k+1]) (contiguous in the decision
/// vector), parameters P; outputs the n kinematic and n dynamic defects, the 2 contact laws per
/// contact and the stage's objective terms (last output).
template <class T>
std::vector<T> stage_function(const PlanarChain& chain, std::span<const T> z,
                              std::span<const T> parameters) {
  const Parameters<T> P(parameters);
  using std::cos;
  using std::sin;
  using std::sqrt;
  const std::size_t n = chain.dof(), c = chain.contacts.size();
  const std::vector<std::size_t> act = chain.actuated_joints();
  const std::size_t m = act.size();
  // The window z: stage 0 of a one-interval layout and the first node of its stage 1; the
  // outputs: that layout's constraint rows, then the objective.
  const Layout L(n, m, c, 1);
  const T& h = P[Param::kStep];
  std::vector<T> qbar(n), qdbar(n), dqd(n), qd_scaled(n);
  for (std::size_t i = 0; i < n; ++i) {
    qbar[i] = 0.5 * (z[L.q(0, i)] + z[L.q(1, i)]);
    qdbar[i] = 0.5 * (z[L.qd(0, i)] + z[L.qd(1, i)]);
    dqd[i] = z[L.qd(1, i)] - z[L.qd(0, i)];
  }
  // B dqd + h (C qdbar + G) = RNEA(qbar, sqrt(h) qdbar, dqd, h gravity): C qd is quadratic in qd.
  const T sqrt_h = sqrt(h);
  for (std::size_t i = 0; i < n; ++i) qd_scaled[i] = sqrt_h * qdbar[i];
  const T gs = P[Param::kGravity] * sin(P[Param::kSlope]),
          gc = P[Param::kGravity] * cos(P[Param::kSlope]);
  const Vec2<T> hg{-(h * gs), -(h * gc)};
  std::vector<T> out(L.constraints_per_stage() + 1);
  const std::vector<T> tau = inverse_dynamics<T>(chain, qbar, qd_scaled, dqd, hg);

  const ChainPose<T> pose = chain_pose<T>(chain, qbar);
  std::vector<T> Q(n, T(0.0));
  T sliding_power = T(0.0);
  for (std::size_t k = 0; k < c; ++k) {
    const ContactPoint& cp = chain.contacts[k];
    const T& ft = z[L.ft(0, k)];
    const T& fn = z[L.fn(0, k)];
    const ContactState<T> cs = contact_state(chain, pose, cp, qdbar);
    const T& vt = cs.slip_velocity;
    add_point_force<T>(chain, pose, cs.offsets, {ft, fn}, Q);
    out[L.normal_contact_row(0, k)] = fn - normal_force(cs.gap, P[Param::kF0], P[Param::kKappa]);
    out[L.tangential_contact_row(0, k)] =
        ft - friction_force(fn, vt, P[Param::kMu], P[Param::kVhat]);
    sliding_power = sliding_power - ft * vt;
  }
  T control = T(0.0);
  for (std::size_t j = 0; j < m; ++j) {
    Q[act[j]] = Q[act[j]] + z[L.u(0, j)];
    const T r = z[L.u(0, j)] / P.u_max(j);
    control = control + r * r;
  }
  for (std::size_t i = 0; i < n; ++i) Q[i] = Q[i] + P.generalized_force(m, i);
  T accel = T(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    out[L.kinematic_row(0, i)] = z[L.q(1, i)] - z[L.q(0, i)] - h * qdbar[i];
    out[L.dynamic_row(0, i)] = tau[i] - h * Q[i];
    accel = accel + dqd[i] * dqd[i];
  }
  out[L.constraints_per_stage()] =
      h * (P[Param::kWeightControl] * control + P[Param::kWeightSliding] * sliding_power) +
      P[Param::kWeightAcceleration] * accel / h;
  return out;
}

/// Neighbouring stages k, k+1: inputs the CouplingWindow (u[k], fC[k], u[k+1], fC[k+1]); output the
/// variation terms h [w_du |du/h/umax|^2 + w_df |dfC/h|^2 / f0^2].
template <class T>
T coupling_function(std::size_t actuated, std::size_t contacts, std::span<const T> z,
                    std::span<const T> parameters) {
  const Parameters<T> P(parameters);
  const CouplingWindow W(actuated, contacts);
  const T& h = P[Param::kStep];
  T du = T(0.0), df = T(0.0);
  for (std::size_t j = 0; j < actuated; ++j) {
    const T d = (z[W.u(1, j)] - z[W.u(0, j)]) / P.u_max(j);
    du = du + d * d;
  }
  const auto add_force_rate = [&](std::size_t now, std::size_t next) {
    const T d = z[next] - z[now];
    df = df + d * d;
  };
  for (std::size_t c = 0; c < contacts; ++c) {
    add_force_rate(W.ft(0, c), W.ft(1, c));
    add_force_rate(W.fn(0, c), W.fn(1, c));
  }
  return (P[Param::kWeightControlRate] * du +
          P[Param::kWeightForceRate] * df / (P[Param::kF0] * P[Param::kF0])) /
         h;
}

/// The final-state cost's parameters, which follow parameter_vector's in a transcription that
/// has the cost (ProblemConfig::has_final_cost): q_final (n), qd_final (n), then the weights of q
/// (n) and of qd (n), an absent list's zero.
std::vector<double> final_cost_parameters(const ProblemConfig& config);

/// The final node: inputs z = (q[N], qd[N]) (contiguous in the decision vector), parameters
/// final_cost_parameters'; output sum_i wq_i (q_i - qf_i)^2 + wqd_i (qd_i - qdf_i)^2.
template <class T>
T final_cost_function(std::size_t dof, std::span<const T> z, std::span<const T> parameters) {
  T cost = T(0.0);
  for (std::size_t i = 0; i < 2 * dof; ++i) {
    const T e = z[i] - parameters[i];
    cost = cost + parameters[2 * dof + i] * (e * e);
  }
  return cost;
}

/// The paper's naive guess (sec. 5.1): every variable zero except q, which moves from its
/// initial to its final value along the cubic 3 s^2 - 2 s^3, s = t / T (constant where the two
/// are equal).
std::vector<double> naive_guess(const ProblemConfig& config);

}  // namespace stride::problem
