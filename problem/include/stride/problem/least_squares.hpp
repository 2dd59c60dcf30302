#pragma once
// The objective of the transcription as a sum of squares, J = 1/2 |r|^2, for least-squares
// solvers (the Ceres backend). Every term of docs/problem.md is non-negative and
// becomes one residual, its square root times sqrt(2):
//
//   stage k:  sqrt(2 h w_u) u_j / umax_j,   sqrt(2 w_a / h) (qd_i[k+1] - qd_i[k]),
//             the sliding power (below);
//   pair k:   sqrt(2 w_du / h) (u_j[k+1] - u_j[k]) / umax_j,  sqrt(2 w_df / h) dfC / f0;
//   the final node (ProblemConfig::has_final_cost): sqrt(2 w_i) (x_i[N] - target_i).
//
// The sliding power P = -ft Vt is non-negative only on the contact model, so its residual is
// written on the model: with ft = -mu fn tanh(Vt / vhat) and fn = fn(gn),
//   h w_s P = h w_s mu fn(gn) Vt tanh(x),  x = Vt / vhat,
// and its square root sqrt(2 h w_s mu fn(gn) / vhat) Vt sqrt(tanh(x) / x) is smooth everywhere
// (tanh(x)/x is even, positive, 1 at 0; near 0 its square root is 1 - x^2/6). So 1/2 |r|^2
// equals the NLP's objective exactly wherever the contact constraints hold, which is where a
// least-squares solver reports its answer.

#include <cmath>
#include <span>
#include <vector>

#include "stride/ad/scalar_math.hpp"
#include "stride/problem/transcription.hpp"

namespace stride::problem {

/// sqrt(a) for a >= 0, with 0 (and derivatives 0) below 1e-150. The square root's derivative is
/// infinite at 0, and a is 0 where a weight is 0 or where a contact point is far above the ground
/// (fn(gn) ~ 2^(-kappa gn / f0) underflows: gn > 2.2 m at the spec's kappa and f0): the chain
/// rule would give inf * 0 = NaN in the Jacobian. The residual is off by less than 1e-75.
template <class T>
T root_or_zero(const T& a) {
  using std::sqrt;
  using stride::ad::greater;
  using stride::ad::if_else;
  constexpr double kTiny = 1e-150;
  const T safe = if_else(greater(a, T(kTiny)), a, T(1.0));  // finite in the branch not taken
  return if_else(greater(a, T(kTiny)), sqrt(safe), T(0.0));
}

/// Stage k: inputs as stage_function; outputs the m control, n acceleration and c sliding
/// residuals.
template <class T>
std::vector<T> stage_residuals(const PlanarChain& chain, std::span<const T> z,
                               std::span<const T> parameters) {
  const Parameters<T> P(parameters);
  using std::cos;
  using std::sin;
  using std::sqrt;
  using std::tanh;
  using stride::ad::greater;
  using stride::ad::if_else;
  const std::size_t n = chain.dof(), c = chain.contacts.size();
  const std::size_t m = chain.actuated_joints().size();
  const Layout L(n, m, c, 1);  // the window z, as stage_function's
  const T& h = P[Param::kStep];
  std::vector<T> out;
  out.reserve(m + n + c);
  const T control_scale = root_or_zero<T>(2.0 * h * P[Param::kWeightControl]);
  for (std::size_t j = 0; j < m; ++j) out.push_back(control_scale * z[L.u(0, j)] / P.u_max(j));
  const T accel_scale = root_or_zero<T>(2.0 * P[Param::kWeightAcceleration] / h);
  for (std::size_t i = 0; i < n; ++i) out.push_back(accel_scale * (z[L.qd(1, i)] - z[L.qd(0, i)]));
  std::vector<T> qbar(n), qdbar(n);
  for (std::size_t i = 0; i < n; ++i) {
    qbar[i] = 0.5 * (z[L.q(0, i)] + z[L.q(1, i)]);
    qdbar[i] = 0.5 * (z[L.qd(0, i)] + z[L.qd(1, i)]);
  }
  const ChainPose<T> pose = chain_pose<T>(chain, qbar);
  for (std::size_t k = 0; k < c; ++k) {
    const ContactPoint& cp = chain.contacts[k];
    const ContactState<T> cs = contact_state(chain, pose, cp, qdbar);
    const T& vt = cs.slip_velocity;
    const T fn = normal_force(cs.gap, P[Param::kF0], P[Param::kKappa]);
    const T x = vt / P[Param::kVhat];
    // sqrt(tanh(x)/x): the quotient away from 0, its Taylor series (error < 1e-17) near it; the
    // guarded denominator keeps the branch not taken finite, derivatives included.
    const T x2 = x * x;
    const T safe = if_else(greater(x2, T(1e-8)), x, T(1.0));
    const T g = if_else(greater(x2, T(1e-8)), sqrt(tanh(safe) / safe), 1.0 - x2 / 6.0);
    out.push_back(
        root_or_zero<T>(2.0 * h * P[Param::kWeightSliding] * P[Param::kMu] * fn / P[Param::kVhat]) *
        vt * g);
  }
  return out;
}

/// Pair k, k+1: inputs (u[k], fC[k], u[k+1], fC[k+1]); outputs the m control-rate and 2c
/// force-rate residuals.
template <class T>
std::vector<T> coupling_residuals(std::size_t actuated, std::size_t contacts, std::span<const T> z,
                                  std::span<const T> parameters) {
  using std::sqrt;
  const Parameters<T> P(parameters);
  const CouplingWindow W(actuated, contacts);
  const T& h = P[Param::kStep];
  std::vector<T> out;
  out.reserve(W.side_size());
  const T du_scale = root_or_zero<T>(2.0 * P[Param::kWeightControlRate] / h);
  for (std::size_t j = 0; j < actuated; ++j) {
    out.push_back(du_scale * (z[W.u(1, j)] - z[W.u(0, j)]) / P.u_max(j));
  }
  const T df_scale = root_or_zero<T>(2.0 * P[Param::kWeightForceRate] / h) / P[Param::kF0];
  for (std::size_t c = 0; c < contacts; ++c) {
    out.push_back(df_scale * (z[W.ft(1, c)] - z[W.ft(0, c)]));
    out.push_back(df_scale * (z[W.fn(1, c)] - z[W.fn(0, c)]));
  }
  return out;
}

/// The final node (inputs and parameters as final_cost_function's): the 2n residuals
/// sqrt(2 w_i) (z_i - target_i).
template <class T>
std::vector<T> final_cost_residuals(std::size_t dof, std::span<const T> z,
                                    std::span<const T> parameters) {
  std::vector<T> out;
  out.reserve(2 * dof);
  for (std::size_t i = 0; i < 2 * dof; ++i) {
    out.push_back(root_or_zero<T>(2.0 * parameters[2 * dof + i]) * (z[i] - parameters[i]));
  }
  return out;
}

}  // namespace stride::problem
