#pragma once
// The objective of the transcription as a sum of squares, J = 1/2 |r|^2, for least-squares
// solvers (the Ceres backend). Every term of docs/problem.md is non-negative and
// becomes one residual, its square root times sqrt(2):
//
//   stage k:  sqrt(2 h w_u) u_j / umax_j,   sqrt(2 w_a / h) (qd_i[k+1] - qd_i[k]),
//             the sliding power (below);
//   pair k:   sqrt(2 w_du / h) (u_j[k+1] - u_j[k]) / umax_j,  sqrt(2 w_df / h) dfC / f0.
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

/// Stage k: inputs as stage_function; outputs the m control, n acceleration and c sliding
/// residuals.
template <class T>
std::vector<T> stage_residuals(const PlanarChain& chain, std::span<const T> z,
                               std::span<const T> P) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  using std::tanh;
  using stride::ad::greater;
  using stride::ad::if_else;
  const std::size_t n = chain.dof(), c = chain.contacts.size();
  const std::size_t m = chain.actuated_joints().size();
  const Layout L(n, m, c, 1);  // the window z, as stage_function's
  const T& h = P[kStep];
  std::vector<T> out;
  out.reserve(m + n + c);
  const T control_scale = sqrt(2.0 * h * P[kWeightControl]);
  for (std::size_t j = 0; j < m; ++j)
    out.push_back(control_scale * z[L.u(0, j)] / P[u_max_parameter(j)]);
  const T accel_scale = sqrt(2.0 * P[kWeightAcceleration] / h);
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
    const T fn = normal_force(cs.gap, P[kF0], P[kKappa]);
    const T x = vt / P[kVhat];
    // sqrt(tanh(x)/x): the quotient away from 0, its Taylor series (error < 1e-17) near it; the
    // guarded denominator keeps the branch not taken finite, derivatives included.
    const T x2 = x * x;
    const T safe = if_else(greater(x2, T(1e-8)), x, T(1.0));
    const T g = if_else(greater(x2, T(1e-8)), sqrt(tanh(safe) / safe), 1.0 - x2 / 6.0);
    out.push_back(sqrt(2.0 * h * P[kWeightSliding] * P[kMu] * fn / P[kVhat]) * vt * g);
  }
  return out;
}

/// Pair k, k+1: inputs (u[k], fC[k], u[k+1], fC[k+1]); outputs the m control-rate and 2c
/// force-rate residuals.
template <class T>
std::vector<T> coupling_residuals(std::size_t actuated, std::size_t contacts, std::span<const T> z,
                                  std::span<const T> P) {
  using std::sqrt;
  const std::size_t w = actuated + 2 * contacts;
  const T& h = P[kStep];
  std::vector<T> out;
  out.reserve(w);
  const T du_scale = sqrt(2.0 * P[kWeightControlRate] / h);
  for (std::size_t j = 0; j < actuated; ++j) {
    out.push_back(du_scale * (z[w + j] - z[j]) / P[u_max_parameter(j)]);
  }
  const T df_scale = sqrt(2.0 * P[kWeightForceRate] / h) / P[kF0];
  for (std::size_t j = actuated; j < w; ++j) out.push_back(df_scale * (z[w + j] - z[j]));
  return out;
}

}  // namespace stride::problem
