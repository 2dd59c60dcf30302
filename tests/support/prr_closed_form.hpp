#pragma once
// The PRR's equations of motion derived by hand (Euler-Lagrange) from docs/problem.md,
// independent of stride's recursive Newton-Euler: the reference the problem/ tests compare with.

#include <cmath>

namespace stride::testing {

struct PrrClosedForm {
  double B[3][3];  // inertia matrix
  double Cqd[3];   // Coriolis and centrifugal terms C(q, qd) qd
  double G[3];     // gravity terms, slope frame

  PrrClosedForm(const double* q, const double* qd, double slope, double g = 9.81) {
    const double m1 = 5, m2 = 3, m3 = 3, a = 0.5, b = 0.5;
    const double I2 = m2 * a * a / 12, I3 = m3 * b * b / 12;
    const double s2 = std::sin(q[1]), c2 = std::cos(q[1]), s3 = std::sin(q[2]), c3 = std::cos(q[2]);
    const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
    B[0][0] = m1 + m2 + m3;
    B[0][1] = B[1][0] = (m2 * a / 2 + m3 * a) * c2 + m3 * b / 2 * c23;
    B[0][2] = B[2][0] = m3 * b / 2 * c23;
    B[1][1] = m2 * a * a / 4 + I2 + m3 * (a * a + b * b / 4 + a * b * c3) + I3;
    B[1][2] = B[2][1] = m3 * (b * b / 4 + a * b / 2 * c3) + I3;
    B[2][2] = m3 * b * b / 4 + I3;
    const double w = qd[1] + qd[2];
    Cqd[0] = -(m2 * a / 2 + m3 * a) * s2 * qd[1] * qd[1] - m3 * b / 2 * s23 * w * w;
    Cqd[1] = -m3 * a * b * s3 * (qd[1] * qd[2] + 0.5 * qd[2] * qd[2]);
    Cqd[2] = 0.5 * m3 * a * b * s3 * qd[1] * qd[1];
    const double gs = g * std::sin(slope), gc = g * std::cos(slope);
    G[0] = (m1 + m2 + m3) * gs;
    G[1] = (m2 * a / 2 + m3 * a) * (gs * c2 + gc * s2) + m3 * b / 2 * (gs * c23 + gc * s23);
    G[2] = m3 * b / 2 * (gs * c23 + gc * s23);
  }
};

}  // namespace stride::testing
