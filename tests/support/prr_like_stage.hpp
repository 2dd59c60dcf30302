#pragma once
// A stage function with the structure of the PRR midpoint-collocation defects of
// docs/problem.md (trigonometry of the mid-point configuration, the inertia
// matrix and Coriolis terms, softplus normal contact, tanh friction, the stage objective).
// Used by the ad/ tests and benchmarks as a realistic ~300-operation tape; the real model lives
// in problem/.
//
// Inputs (16): q[k](3), qd[k](3), u[k](2), fC[k] = (ft, fn), q[k+1](3), qd[k+1](3).
// Params (6): h, kappa, f0, mu, vhat, slope.
// Outputs (9): 3 kinematic defects, 3 dynamic defects, 2 contact constraints, 1 objective term.

#include <array>
#include <cmath>
#include <vector>

#include "stride/ad/scalar_math.hpp"

namespace stride::testing {

/// tanh of the friction law; a customisation point, so that a benchmark can give an AD tool
/// whose own tanh misbehaves a stable form of its own (found by argument-dependent lookup).
template <class T>
T friction_tanh(const T& v) {
  using std::tanh;
  return tanh(v);
}

inline constexpr std::size_t kStageInputs = 16, kStageParams = 6, kStageOutputs = 9;

template <class T>
std::vector<T> prr_like_stage(const std::vector<T>& z, const std::vector<T>& p) {
  using std::cos;
  using std::sin;
  using stride::ad::softplus2;
  const double m1 = 5, m2 = 3, m3 = 3, a = 0.5, b = 0.5, g = 9.81, H = 0.70710678118654752;
  const double I2 = m2 * a * a / 12, I3 = m3 * b * b / 12;
  const T &h = p[0], &kappa = p[1], &f0 = p[2], &mu = p[3], &vhat = p[4], &slope = p[5];
  std::array<T, 3> q, qd, dqd;
  for (int i = 0; i < 3; ++i) {
    q[i] = 0.5 * (z[i] + z[10 + i]);
    qd[i] = 0.5 * (z[3 + i] + z[13 + i]);
    dqd[i] = z[13 + i] - z[3 + i];
  }
  const T &u2 = z[6], &u3 = z[7], &ft = z[8], &fn = z[9];
  const T s2 = sin(q[1]), c2 = cos(q[1]), s3 = sin(q[2]), c3 = cos(q[2]);
  const T s23 = sin(q[1] + q[2]), c23 = cos(q[1] + q[2]);
  // Inertia matrix.
  const T B11 = T(m1 + m2 + m3);
  const T B12 = (m2 * a / 2 + m3 * a) * c2 + (m3 * b / 2) * c23;
  const T B13 = (m3 * b / 2) * c23;
  const T B22 = m2 * a * a / 4 + I2 + m3 * (a * a + b * b / 4) + I3 + (m3 * a * b) * c3;
  const T B23 = m3 * b * b / 4 + I3 + (m3 * a * b / 2) * c3;
  const T B33 = T(m3 * b * b / 4 + I3);
  // Coriolis and centrifugal terms C(q, qd) qd.
  const T w23 = qd[1] + qd[2];
  const T k2 = (m2 * a / 2 + m3 * a) * s2;
  const T k23 = (m3 * b / 2) * s23;
  const T c1v = -(k2 * qd[1] * qd[1]) - k23 * w23 * w23;
  const T ab = m3 * a * b;
  const T c2v = -(ab * s3) * (qd[1] * qd[2] + 0.5 * qd[2] * qd[2]);
  const T c3v = (0.5 * ab * s3) * qd[1] * qd[1];
  // Gravity, in the slope frame gvec = (-g sin(slope), -g cos(slope)).
  const T gs = g * sin(slope), gc = g * cos(slope);
  const T G1 = (m1 + m2 + m3) * gs;
  const T G2 = (m2 * a / 2 + m3 * a) * (gs * c2 + gc * s2) + (m3 * b / 2) * (gs * c23 + gc * s23);
  const T G3 = (m3 * b / 2) * (gs * c23 + gc * s23);
  // Contact at the foot.
  const T gn = H - a * c2 - b * c23;
  const T vt = qd[0] + (a * c2 + b * c23) * qd[1] + (b * c23) * qd[2];
  const T J12 = a * c2 + b * c23, J13 = b * c23, J22 = a * s2 + b * s23, J23 = b * s23;
  const T Q1 = ft, Q2 = J12 * ft + J22 * fn + u2, Q3 = J13 * ft + J23 * fn + u3;
  std::vector<T> out(kStageOutputs);
  for (int i = 0; i < 3; ++i) out[i] = z[10 + i] - z[i] - h * qd[i];
  out[3] = B11 * dqd[0] + B12 * dqd[1] + B13 * dqd[2] + h * (c1v + G1 - Q1);
  out[4] = B12 * dqd[0] + B22 * dqd[1] + B23 * dqd[2] + h * (c2v + G2 - Q2);
  out[5] = B13 * dqd[0] + B23 * dqd[1] + B33 * dqd[2] + h * (c3v + G3 - Q3);
  const T z_contact = -(kappa * gn) / f0;
  const T v_slip = vt / vhat;
  out[6] = fn - f0 * softplus2(z_contact);
  out[7] = ft + mu * fn * friction_tanh(v_slip);
  const T acc = (dqd[0] * dqd[0] + dqd[1] * dqd[1] + dqd[2] * dqd[2]) / (h * h);
  out[8] = h * ((u2 * u2 + u3 * u3) / 2500.0 + 1e-3 * acc - 1e-2 * (ft * vt));
  return out;
}

inline std::vector<double> prr_like_params() { return {0.03, 1e4, 20.0, 1.0, 5e-3, M_PI / 30}; }

}  // namespace stride::testing
