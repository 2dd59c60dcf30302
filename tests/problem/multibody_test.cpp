// The multibody model: inverse dynamics against independent closed forms (the PRR of the spec,
// and a cart carrying a double pendulum), B(q) symmetric positive definite, the power balance
// d/dt (KE + PE) = qd . tau, energy conservation in a fine simulation of free motion.

#include "stride/problem/multibody.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "prr_closed_form.hpp"

namespace stride::problem {
namespace {

using V = std::vector<double>;

Vec2<double> slope_gravity(double slope) {
  return {-9.81 * std::sin(slope), -9.81 * std::cos(slope)};
}

V prr_closed_form(const V& q, const V& qd, const V& qdd, double slope) {
  const stride::testing::PrrClosedForm cf(q.data(), qd.data(), slope);
  V tau(3);
  for (int i = 0; i < 3; ++i) {
    tau[i] = cf.B[i][0] * qdd[0] + cf.B[i][1] * qdd[1] + cf.B[i][2] * qdd[2] + cf.Cqd[i] + cf.G[i];
  }
  return tau;
}

/// The cart + double pendulum of cart_double_pendulum(), from its centre-of-mass Jacobians:
/// B = sum m Jc^T Jc + I Jw^T Jw and G = -sum m Jc^T g, written out independently.
struct CartPendulumClosedForm {
  static Eigen::Matrix3d B(const V& q) {
    const double m1 = 1.0, m2 = 0.7, I1 = 0.36 / 12, I2 = 0.012;
    const double p1 = -M_PI / 2 + q[1], p2 = p1 + q[2];
    Eigen::Matrix<double, 2, 3> J1, J2;
    J1 << 1, -0.3 * std::sin(p1), 0, 0, 0.3 * std::cos(p1), 0;
    const double rx = 0.2, ry = 0.03;
    const double dx = -std::sin(p2) * rx - std::cos(p2) * ry,
                 dy = std::cos(p2) * rx - std::sin(p2) * ry;
    J2 << 1, -0.6 * std::sin(p1) + dx, dx, 0, 0.6 * std::cos(p1) + dy, dy;
    Eigen::RowVector3d w1(0, 1, 0), w2(0, 1, 1);
    Eigen::Matrix3d Bm = Eigen::Matrix3d::Zero();
    Bm(0, 0) += 2.0;  // the cart translates only
    Bm += m1 * J1.transpose() * J1 + I1 * w1.transpose() * w1;
    Bm += m2 * J2.transpose() * J2 + I2 * w2.transpose() * w2;
    return Bm;
  }
  static Eigen::Vector3d G(const V& q) {
    const double m1 = 1.0, m2 = 0.7, g = 9.81;
    const double p1 = -M_PI / 2 + q[1], p2 = p1 + q[2];
    // PE = g (m1 y1 + m2 y2); y1 = 1.2 + 0.3 sin p1; y2 = 1.2 + 0.6 sin p1 + sin p2 rx + cos p2 ry.
    const double rx = 0.2, ry = 0.03;
    const double dy2 = std::cos(p2) * rx - std::sin(p2) * ry;
    return {0.0, g * (m1 * 0.3 * std::cos(p1) + m2 * (0.6 * std::cos(p1) + dy2)), g * m2 * dy2};
  }
  /// C(q, qd) qd = Bdot qd - 1/2 d/dq (qd^T B qd), the derivatives of B by central differences.
  static Eigen::Vector3d Cqd(const V& q, const V& qd) {
    const double h = 1e-6;
    Eigen::Map<const Eigen::Vector3d> v(qd.data());
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      V qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const Eigen::Matrix3d dB = (B(qp) - B(qm)) / (2 * h);
      out += dB * v * qd[k];
      out[k] -= 0.5 * v.dot(dB * v);
    }
    return out;
  }
};

V random_vector(std::mt19937& rng, std::size_t n, double scale) {
  std::uniform_real_distribution<double> d(-scale, scale);
  V v(n);
  for (auto& x : v) x = d(rng);
  return v;
}

TEST(Multibody, PrrInverseDynamicsMatchesTheClosedForm) {
  const PlanarChain prr = prr_chain();
  std::mt19937 rng(1);
  for (int t = 0; t < 50; ++t) {
    const V q = random_vector(rng, 3, 2.0), qd = random_vector(rng, 3, 3.0),
            qdd = random_vector(rng, 3, 5.0);
    const double slope = std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
    const V tau = inverse_dynamics<double>(prr, q, qd, qdd, slope_gravity(slope));
    const V ref = prr_closed_form(q, qd, qdd, slope);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(tau[i], ref[i], 1e-11 * (1 + std::fabs(ref[i])));
  }
}

TEST(Multibody, SecondChainMatchesItsClosedForm) {
  const PlanarChain chain = cart_double_pendulum();
  std::mt19937 rng(2);
  const Vec2<double> g{0.0, -9.81};
  for (int t = 0; t < 30; ++t) {
    const V q = random_vector(rng, 3, 2.0), qd = random_vector(rng, 3, 2.0),
            qdd = random_vector(rng, 3, 3.0);
    const V tau = inverse_dynamics<double>(chain, q, qd, qdd, g);
    const V B = mass_matrix<double>(chain, q);
    const Eigen::Matrix3d Bref = CartPendulumClosedForm::B(q);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(B[i * 3 + j], Bref(i, j), 1e-12);
    }
    const Eigen::Vector3d ref = Bref * Eigen::Map<const Eigen::Vector3d>(qdd.data()) +
                                CartPendulumClosedForm::Cqd(q, qd) + CartPendulumClosedForm::G(q);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(tau[i], ref[i], 1e-7 * (1 + std::fabs(ref[i])));
  }
}

class Chains : public ::testing::TestWithParam<int> {
 protected:
  PlanarChain chain() const { return GetParam() == 0 ? prr_chain() : cart_double_pendulum(); }
};

TEST_P(Chains, MassMatrixIsSymmetricPositiveDefinite) {
  const PlanarChain c = chain();
  std::mt19937 rng(3);
  for (int t = 0; t < 50; ++t) {
    const V q = random_vector(rng, c.dof(), 3.0);
    const V B = mass_matrix<double>(c, q);
    Eigen::Map<const Eigen::Matrix3d> Bm(B.data());
    EXPECT_LT((Bm - Bm.transpose()).norm(), 1e-12);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Bm);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-6);
  }
}

TEST_P(Chains, PowerBalanceHolds) {
  // With qdd = B^-1 (tau - C qd - G): d/dt (KE + PE) = qd . tau, i.e. Bdot - 2C is skew.
  const PlanarChain c = chain();
  const Vec2<double> g = slope_gravity(0.2);
  std::mt19937 rng(4);
  for (int t = 0; t < 20; ++t) {
    const V q = random_vector(rng, 3, 2.0), qd = random_vector(rng, 3, 2.0),
            tau = random_vector(rng, 3, 10.0);
    const V zero(3, 0.0);
    const V bias = inverse_dynamics<double>(c, q, qd, zero, g);
    const V B = mass_matrix<double>(c, q);
    Eigen::Map<const Eigen::Matrix3d> Bm(B.data());
    const Eigen::Vector3d qdd = Bm.ldlt().solve(Eigen::Map<const Eigen::Vector3d>(tau.data()) -
                                                Eigen::Map<const Eigen::Vector3d>(bias.data()));
    auto energy = [&](double s) {
      V qs(3), vs(3);
      for (int i = 0; i < 3; ++i) {
        qs[i] = q[i] + s * qd[i];
        vs[i] = qd[i] + s * qdd[i];
      }
      return kinetic_energy<double>(c, qs, vs) + potential_energy<double>(c, qs, g);
    };
    const double h = 1e-5;
    const double dEdt = (energy(h) - energy(-h)) / (2 * h);
    double power = 0;
    for (int i = 0; i < 3; ++i) power += qd[i] * tau[i];
    EXPECT_NEAR(dEdt, power, 1e-6 * (1 + std::fabs(power)));
  }
}

TEST_P(Chains, EnergyIsConservedInAFineSimulationOfFreeMotion) {
  const PlanarChain c = chain();
  const Vec2<double> g = slope_gravity(0.3);
  auto accel = [&](const V& q, const V& qd) {
    const V zero(3, 0.0);
    const V bias = inverse_dynamics<double>(c, q, qd, zero, g);
    const V B = mass_matrix<double>(c, q);
    Eigen::Map<const Eigen::Matrix3d> Bm(B.data());
    const Eigen::Vector3d a = Bm.ldlt().solve(-Eigen::Map<const Eigen::Vector3d>(bias.data()));
    return V{a[0], a[1], a[2]};
  };
  V q{0.1, 0.8, -1.0}, qd{0.3, -1.0, 2.0};
  auto energy = [&] {
    return kinetic_energy<double>(c, q, qd) + potential_energy<double>(c, q, g);
  };
  const double e0 = energy();
  const double dt = 1e-3;
  for (int step = 0; step < 2000; ++step) {  // 2 s, classical Runge-Kutta
    auto add = [](const V& a, const V& b, double s) {
      V r(3);
      for (int i = 0; i < 3; ++i) r[i] = a[i] + s * b[i];
      return r;
    };
    const V k1q = qd, k1v = accel(q, qd);
    const V k2q = add(qd, k1v, dt / 2), k2v = accel(add(q, k1q, dt / 2), k2q);
    const V k3q = add(qd, k2v, dt / 2), k3v = accel(add(q, k2q, dt / 2), k3q);
    const V k4q = add(qd, k3v, dt), k4v = accel(add(q, k3q, dt), k4q);
    for (int i = 0; i < 3; ++i) {
      q[i] += dt / 6 * (k1q[i] + 2 * k2q[i] + 2 * k3q[i] + k4q[i]);
      qd[i] += dt / 6 * (k1v[i] + 2 * k2v[i] + 2 * k3v[i] + k4v[i]);
    }
  }
  EXPECT_NEAR(energy(), e0, 1e-8 * (1 + std::fabs(e0)));
}

TEST_P(Chains, ContactPointJacobianMatchesFiniteDifferences) {
  const PlanarChain c = chain();
  std::mt19937 rng(5);
  const ContactPoint& cp = c.contacts[0];
  for (int t = 0; t < 20; ++t) {
    const V q = random_vector(rng, 3, 2.0);
    const auto pose = chain_pose<double>(c, q);
    const auto offsets = point_offsets(pose, cp.link, cp.x, cp.y);
    for (std::size_t j = 0; j < 3; ++j) {
      V qp = q, qm = q;
      qp[j] += 1e-6;
      qm[j] -= 1e-6;
      const auto pp = point_position(chain_pose<double>(c, qp), cp.link, cp.x, cp.y);
      const auto pm = point_position(chain_pose<double>(c, qm), cp.link, cp.x, cp.y);
      const auto at = std::find(offsets.joints.begin(), offsets.joints.end(), j);
      const Vec2<double> col =
          at == offsets.joints.end()
              ? Vec2<double>{0.0, 0.0}
              : point_jacobian_column(c, pose, offsets.r[at - offsets.joints.begin()], j);
      EXPECT_NEAR(col.x, (pp.x - pm.x) / 2e-6, 1e-8);
      EXPECT_NEAR(col.y, (pp.y - pm.y) / 2e-6, 1e-8);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PrrAndCartPendulum, Chains, ::testing::Values(0, 1), [](const auto& info) {
  return info.param == 0 ? "prr" : "cart_pendulum";
});

TEST(Multibody, PrrFootMatchesTheSpec) {
  const PlanarChain prr = prr_chain();
  const V q{0.7, 0.4, -1.1};
  const auto pose = chain_pose<double>(prr, q);
  const auto foot = point_position(pose, 2, 0.5, 0.0);
  const double H = std::sqrt(2.0) / 2;
  EXPECT_NEAR(foot.x, 0.7 + 0.5 * std::sin(0.4) + 0.5 * std::sin(0.4 - 1.1), 1e-15);
  EXPECT_NEAR(foot.y, H - 0.5 * std::cos(0.4) - 0.5 * std::cos(0.4 - 1.1), 1e-15);
  // The spec's initial pose puts the foot on the ground.
  const V q0{0.0, M_PI / 4, -M_PI / 2};
  EXPECT_NEAR(point_position(chain_pose<double>(prr, q0), 2, 0.5, 0.0).y, 0.0, 1e-15);
}

}  // namespace
}  // namespace stride::problem
