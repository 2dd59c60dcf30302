// Planar trees (issue Q): a joint names the link it hangs from. The dynamics against closed
// forms: a chain whose parents are named is the chain; the root slides carry Newton's law for
// the whole tree (the total force is the total mass times the centre-of-mass acceleration); the
// power balance d/dt (KE + PE) = qd . tau; a branch locked in place is a rigid part of its
// parent, so the tree reduces to the chain with the branch merged into that link; contact
// points on every branch move with their ancestors' joints only; the taped NLP's derivatives.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "collocation_points.hpp"
#include "derivative_checks.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/config_error.hpp"
#include "stride/problem/multibody.hpp"

namespace stride::problem {
namespace {

using V = std::vector<double>;

constexpr double kHalfPi = 1.5707963267948966;
const Vec2<double> kGravity{-1.3, -9.7};  // a sloped world's gravity, both components

Joint joint(std::string coordinate, JointType type, double ox, double oy, double angle_offset,
            std::string parent = "", double ax = 1, double ay = 0, bool actuated = true) {
  Joint j;
  j.coordinate = std::move(coordinate);
  j.type = type;
  j.offset_x = ox;
  j.offset_y = oy;
  j.angle_offset = angle_offset;
  j.axis_x = ax;
  j.axis_y = ay;
  j.actuated = actuated;
  j.parent = std::move(parent);
  return j;
}

/// A body on two slides (x, then y) and a pitch hinge, with two branches from it: pendulum A
/// of two links (A2 names A1, the link before it being B1's) and pendulum B of one.
PlanarChain two_pendulums_on_a_free_body() {
  PlanarChain c;
  c.base_y = 1.0;
  c.joints = {joint("x", JointType::kPrismatic, 0, 0, 0, "", 1, 0, false),
              joint("y", JointType::kPrismatic, 0, 0, 0, "", 0, 1, false),
              joint("pitch", JointType::kRevolute, 0, 0, 0.2, "", 1, 0, false),
              joint("a1", JointType::kRevolute, 0.3, 0, -kHalfPi),
              joint("b1", JointType::kRevolute, -0.3, 0.1, -kHalfPi, "torso"),
              joint("a2", JointType::kRevolute, 0.5, 0, 0.1, "thigh_a")};
  c.links = {{"slider", 0.5, 0, 0, 0, 0},         {"hull", 0.8, 0, 0, 0, 0.01},
             {"torso", 4, 0.6, 0.1, 0.05, 0.2},   {"thigh_a", 1, 0.5, 0.25, 0.02, 0.02},
             {"thigh_b", 1.5, 0.6, 0.3, 0, 0.03}, {"shank_a", 0.7, 0.4, 0.2, -0.01, 0.01}};
  c.contacts = {{"foot_a", 5, 0.4, 0}, {"foot_b", 4, 0.6, 0}, {"nose", 2, 0.3, 0.05}};
  return c;
}

V random_vector(std::mt19937& rng, std::size_t n, double scale) {
  std::uniform_real_distribution<double> d(-scale, scale);
  V v(n);
  for (double& x : v) x = d(rng);
  return v;
}

V at_time(const V& q, const V& qd, const V& qdd, double t) {
  V out(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) out[i] = q[i] + qd[i] * t + 0.5 * qdd[i] * t * t;
  return out;
}

Vec2<double> centre_of_mass(const PlanarChain& c, const V& q, std::size_t link) {
  const auto pose = chain_pose<double>(c, q);
  return point_position(pose, link, c.links[link].com_x, c.links[link].com_y);
}

TEST(Tree, AChainWithItsParentsNamedIsTheChain) {
  const PlanarChain chain = prr_chain();
  PlanarChain named = chain;
  named.joints[0].parent = "base";
  named.joints[1].parent = "carriage";
  named.joints[2].parent = "thigh";
  named.validate();
  EXPECT_EQ(named.parent_links(), chain.parent_links());
  EXPECT_EQ(chain.parent_links(), (std::vector<int>{PlanarChain::kBase, 0, 1}));
  std::mt19937 rng(3);
  for (int t = 0; t < 10; ++t) {
    const V q = random_vector(rng, 3, 2), qd = random_vector(rng, 3, 2),
            qdd = random_vector(rng, 3, 2);
    EXPECT_EQ(inverse_dynamics<double>(chain, q, qd, qdd, kGravity),
              inverse_dynamics<double>(named, q, qd, qdd, kGravity));
  }
}

TEST(Tree, TheRootSlidesCarryNewtonsLawForTheWholeTree) {
  // x and y slide along the world's axes: their forces are sum m_i (a_ci - g) over the links
  // they carry, a_ci the centres of mass's accelerations, here by central differences along
  // q + qd t + qdd t^2 / 2.
  const PlanarChain c = two_pendulums_on_a_free_body();
  c.validate();
  std::mt19937 rng(11);
  const double h = 1e-4;
  for (int t = 0; t < 10; ++t) {
    const V q = random_vector(rng, 6, 1.5), qd = random_vector(rng, 6, 1.5),
            qdd = random_vector(rng, 6, 1.5);
    const V tau = inverse_dynamics<double>(c, q, qd, qdd, kGravity);
    double fx = 0, fy = 0;
    for (std::size_t i = 0; i < c.links.size(); ++i) {
      const Vec2<double> p = centre_of_mass(c, at_time(q, qd, qdd, h), i),
                         z = centre_of_mass(c, q, i),
                         m = centre_of_mass(c, at_time(q, qd, qdd, -h), i);
      fx += c.links[i].mass * ((p.x - 2 * z.x + m.x) / (h * h) - kGravity.x);
      // The y slide carries every link but the x slide's own.
      if (i > 0) fy += c.links[i].mass * ((p.y - 2 * z.y + m.y) / (h * h) - kGravity.y);
    }
    EXPECT_NEAR(tau[0], fx, 1e-4 * (1 + std::fabs(fx))) << t;
    EXPECT_NEAR(tau[1], fy, 1e-4 * (1 + std::fabs(fy))) << t;
  }
}

TEST(Tree, ThePowerIsTheRateOfTheEnergyAndTheMassMatrixIsPositiveDefinite) {
  const PlanarChain c = two_pendulums_on_a_free_body();
  std::mt19937 rng(17);
  const double h = 1e-5;
  for (int t = 0; t < 10; ++t) {
    const V q = random_vector(rng, 6, 1.5), qd = random_vector(rng, 6, 1.5),
            qdd = random_vector(rng, 6, 1.5);
    const auto energy = [&](double s) {
      const V qs = at_time(q, qd, qdd, s);
      V qds(6);
      for (std::size_t i = 0; i < 6; ++i) qds[i] = qd[i] + qdd[i] * s;
      return kinetic_energy<double>(c, qs, qds) + potential_energy<double>(c, qs, kGravity);
    };
    const V tau = inverse_dynamics<double>(c, q, qd, qdd, kGravity);
    double power = 0;
    for (std::size_t i = 0; i < 6; ++i) power += qd[i] * tau[i];
    const double rate = (energy(h) - energy(-h)) / (2 * h);
    EXPECT_NEAR(power, rate, 1e-5 * (1 + std::fabs(power))) << t;

    const V B = mass_matrix<double>(c, q);
    const Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>> Bm(B.data());
    EXPECT_LT((Bm - Bm.transpose()).norm(), 1e-12);
    using Matrix6 = Eigen::Matrix<double, 6, 6>;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6>(Bm).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(Tree, ABranchLockedInPlaceIsARigidPartOfItsParent) {
  // The tree x, pitch (torso), a1 (from the torso) and b1 (from the torso), with b1 held at qb:
  // the first three coordinates' forces are the chain's whose torso carries the branch's mass.
  PlanarChain tree;
  tree.joints = {joint("x", JointType::kPrismatic, 0, 0.9, 0, "", 1, 0, false),
                 joint("pitch", JointType::kRevolute, 0, 0, 0.3),
                 joint("a1", JointType::kRevolute, 0.3, 0, -kHalfPi),
                 joint("b1", JointType::kRevolute, -0.2, 0.1, -1.2, "torso")};
  tree.links = {{"cart", 2, 0, 0, 0, 0.01},
                {"torso", 4, 0.6, 0.1, 0.05, 0.2},
                {"leg_a", 1, 0.5, 0.25, 0.02, 0.02},
                {"leg_b", 1.5, 0.6, 0.3, -0.04, 0.03}};
  tree.validate();
  const double qb = 0.4;
  // The branch's centre of mass in the torso's frame, and the merged body about its own.
  const Joint& jb = tree.joints[3];
  const Link &torso = tree.links[1], &leg_b = tree.links[3];
  const double ab = jb.angle_offset + qb;
  const double bx = jb.offset_x + std::cos(ab) * leg_b.com_x - std::sin(ab) * leg_b.com_y,
               by = jb.offset_y + std::sin(ab) * leg_b.com_x + std::cos(ab) * leg_b.com_y;
  const double m = torso.mass + leg_b.mass;
  const double cx = (torso.mass * torso.com_x + leg_b.mass * bx) / m,
               cy = (torso.mass * torso.com_y + leg_b.mass * by) / m;
  const auto sq = [](double x, double y) { return x * x + y * y; };
  PlanarChain chain = tree;
  chain.joints.pop_back();
  chain.links.pop_back();
  chain.links[1] = {"torso",
                    m,
                    0.6,
                    cx,
                    cy,
                    torso.inertia + torso.mass * sq(torso.com_x - cx, torso.com_y - cy) +
                        leg_b.inertia + leg_b.mass * sq(bx - cx, by - cy)};
  std::mt19937 rng(23);
  for (int t = 0; t < 10; ++t) {
    V q = random_vector(rng, 3, 1.5), qd = random_vector(rng, 3, 1.5),
      qdd = random_vector(rng, 3, 1.5);
    const V tau_chain = inverse_dynamics<double>(chain, q, qd, qdd, kGravity);
    q.push_back(qb);
    qd.push_back(0);
    qdd.push_back(0);
    const V tau_tree = inverse_dynamics<double>(tree, q, qd, qdd, kGravity);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(tau_tree[i], tau_chain[i], 1e-10 * (1 + std::fabs(tau_chain[i])))
          << t << " " << i;
    }
  }
}

TEST(Tree, AContactPointMovesWithItsAncestorsJointsOnly) {
  const PlanarChain c = two_pendulums_on_a_free_body();
  std::mt19937 rng(29);
  const std::vector<std::vector<std::size_t>> ancestors = {
      {0, 1, 2, 3, 5}, {0, 1, 2, 4}, {0, 1, 2}};  // foot_a, foot_b, nose
  for (int t = 0; t < 10; ++t) {
    const V q = random_vector(rng, 6, 1.5);
    const auto pose = chain_pose<double>(c, q);
    for (std::size_t k = 0; k < c.contacts.size(); ++k) {
      const ContactPoint& cp = c.contacts[k];
      const PointOffsets<double> o = point_offsets(pose, cp.link, cp.x, cp.y);
      EXPECT_EQ(o.joints, ancestors[k]) << cp.name;
      for (std::size_t j = 0; j < 6; ++j) {
        V qp = q, qm = q;
        qp[j] += 1e-6;
        qm[j] -= 1e-6;
        const auto pp = point_position(chain_pose<double>(c, qp), cp.link, cp.x, cp.y);
        const auto pm = point_position(chain_pose<double>(c, qm), cp.link, cp.x, cp.y);
        const auto at = std::find(o.joints.begin(), o.joints.end(), j);
        const Vec2<double> col =
            at == o.joints.end() ? Vec2<double>{0.0, 0.0}
                                 : point_jacobian_column(c, pose, o.r[at - o.joints.begin()], j);
        EXPECT_NEAR(col.x, (pp.x - pm.x) / 2e-6, 1e-8) << cp.name << " " << j;
        EXPECT_NEAR(col.y, (pp.y - pm.y) / 2e-6, 1e-8) << cp.name << " " << j;
      }
    }
  }
}

TEST(Tree, AParentThatIsNotBeforeItsChildIsRefusedNamingIt) {
  PlanarChain c = two_pendulums_on_a_free_body();
  c.joints[4].parent = "shank_a";  // listed after b1's link
  try {
    c.validate();
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "problem.model.joints[4].parent");
    EXPECT_NE(std::string(e.what()).find("parents come before their children"), std::string::npos);
  }
  c = two_pendulums_on_a_free_body();
  c.links[1].name = "base";
  EXPECT_THROW(c.validate(), ConfigError);
  c = two_pendulums_on_a_free_body();
  c.joints[3].parent = "nowhere";
  EXPECT_THROW(c.validate(), ConfigError);
}

TEST(Tree, AFloatingBaseOnMasslessSlidesIsFreeAndABodyOfNoMassIsRefused) {
  // Two virtual links (mass 0) carry the slides: the free body's x and y forces are then its
  // whole weight and inertia, its B(q) positive definite.
  PlanarChain c = two_pendulums_on_a_free_body();
  c.links[0] = {"slide_x", 0, 0, 0, 0, 0};
  c.links[1] = {"slide_y", 0, 0, 0, 0, 0};
  c.validate();
  const V q{0.1, 0.2, 0.3, 0.4, -0.5, 0.6};
  EXPECT_NO_THROW(c.check_inertia(q));
  V zero(6, 0.0);
  const V tau = inverse_dynamics<double>(c, q, zero, zero, kGravity);
  double mass = 0;
  for (const Link& l : c.links) mass += l.mass;
  EXPECT_NEAR(tau[0], -mass * kGravity.x, 1e-12);
  EXPECT_NEAR(tau[1], -mass * kGravity.y, 1e-12);
  // With the pendulum B's thigh massless and nothing beyond it, b1 moves nothing.
  c.links[4] = {"thigh_b", 0, 0.6, 0.3, 0, 0};
  try {
    c.check_inertia(q);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "problem.model.joints[4]");
  }
}

TEST(Tree, TheTapedNlpOfATreeHasExactDerivatives) {
  ProblemConfig config = testing::short_cart(6);
  config.model = two_pendulums_on_a_free_body();
  config.q_initial = {0, 0, 0, 0.2, -0.2, 0.1};
  config.qd_initial = V(6, 0.0);
  config.qd_final = V(6, 0.0);
  config.qd_max = V(6, 20.0);
  config.q_lower = V(6, -ProblemConfig::kInf);
  config.q_upper = V(6, ProblemConfig::kInf);
  config.u_max = {50, 50, 50};
  config.slope = 0.1;
  config.validate();
  CollocationNlp nlp(config);
  testing::expect_exact_derivatives(nlp, testing::random_point(nlp, 31), 37);
}

}  // namespace
}  // namespace stride::problem
