// The MPC plant against closed forms: a free pendulum keeps its energy and swings with its
// period, a falling body falls as g t^2 / 2 and rests where the contact carries its weight, a
// push changes a body's momentum by the impulse; and the robot's steps converge.

#include "stride/mpc/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace stride::mpc {
namespace {

constexpr double kPi = std::numbers::pi;

/// A configuration for a one-joint chain with no controls (the problem's other keys sized to it).
problem::ProblemConfig one_joint(problem::Joint joint, problem::Link link,
                                 std::vector<problem::ContactPoint> contacts) {
  problem::ProblemConfig c;
  joint.actuated = false;
  c.model = {};
  c.model.joints = {joint};
  c.model.links = {link};
  c.model.contacts = std::move(contacts);
  c.slope = 0;
  c.q_initial = {0};
  c.qd_initial = {0};
  c.qd_final = {0};
  c.q_lower = {-problem::ProblemConfig::kInf};
  c.q_upper = {problem::ProblemConfig::kInf};
  c.qd_max = {100};
  c.u_max = {};
  c.distance = 0;
  return c;
}

problem::ProblemConfig pendulum() {
  problem::Joint j;
  j.coordinate = "theta";
  problem::Link l{"rod", 1.0, 1.0, 0.5, 0.0, 1.0 / 12};
  problem::ProblemConfig c = one_joint(j, l, {});
  c.model.base_y = 2;
  return c;
}

problem::ProblemConfig falling_body() {
  problem::Joint j;
  j.coordinate = "y";
  j.type = problem::JointType::kPrismatic;
  j.axis_x = 0;
  j.axis_y = 1;
  problem::Link l{"body", 2.0, 0.1, 0.0, 0.0, 0.01};
  return one_joint(j, l, {{"bottom", 0, 0.0, 0.0}});
}

TEST(Plant, AFreePendulumKeepsItsEnergyAndSwingsWithItsPeriod) {
  Plant plant(pendulum(), 1e-3);
  PlantState s = plant.at_rest(std::vector<double>{1.0});
  const double e0 = plant.energy(s);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {  // 10 s
    ASSERT_TRUE(plant.advance(s, {}, 0.01).ok);
    worst = std::max(worst, std::fabs(plant.energy(s) - e0));
  }
  EXPECT_LT(worst, 1e-5 * std::fabs(e0)) << e0;

  // Small swings about the bottom: T = 2 pi sqrt(I_o / (m g l_c)), I_o = I + m l_c^2.
  const double expected = 2 * kPi * std::sqrt((1.0 / 12 + 0.25) / (9.81 * 0.5));
  PlantState small = plant.at_rest(std::vector<double>{-kPi / 2 + 0.01});
  std::vector<double> upward;  // times the swing crosses the bottom moving up
  double t = 0, last = small.q[0] + kPi / 2;
  while (upward.size() < 4) {
    ASSERT_TRUE(plant.advance(small, {}, 1e-3).ok);
    t += 1e-3;
    const double now = small.q[0] + kPi / 2;
    if (last < 0 && now >= 0) upward.push_back(t - 1e-3 * now / (now - last));
    last = now;
  }
  const double period = (upward[3] - upward[0]) / 3;
  EXPECT_NEAR(period, expected, 1e-4 * expected);
}

TEST(Plant, AFallingBodyFallsAsGT2Over2AndRestsWhereTheContactCarriesItsWeight) {
  const problem::ProblemConfig c = falling_body();
  Plant plant(c, 1e-3);
  PlantState s = plant.at_rest(std::vector<double>{0.5});
  ASSERT_TRUE(plant.advance(s, {}, 0.2).ok);
  // The midpoint rule is exact for a constant acceleration; the contact's force at a 0.3 m gap is
  // f0 log2(1 + 2^(-kappa 0.3 / f0)), below 1e-40 N.
  EXPECT_NEAR(s.q[0], 0.5 - 0.5 * 9.81 * 0.04, 1e-12);
  EXPECT_NEAR(s.qd[0], -9.81 * 0.2, 1e-12);

  // At rest: f0 log2(1 + 2^z) = m g with z = -kappa gap / f0.
  const double f0 = c.contact.f0, kappa = c.contact.kappa, weight = 2.0 * 9.81;
  const double z = std::log2(std::exp2(weight / f0) - 1);
  const double gap = -z * f0 / kappa;
  PlantState rest = plant.at_rest(std::vector<double>{gap});
  ASSERT_TRUE(plant.advance(rest, {}, 1.0).ok);
  EXPECT_NEAR(rest.q[0], gap, 1e-12);
  EXPECT_NEAR(rest.qd[0], 0, 1e-10);
  EXPECT_NEAR(rest.forces[1], weight, 1e-8);  // fn
}

TEST(Plant, APushChangesMomentumByTheImpulse) {
  problem::Joint j;
  j.coordinate = "x";
  j.type = problem::JointType::kPrismatic;
  problem::Link l{"cart", 4.0, 0.1, 0.0, 0.0, 0.0};
  Plant plant(one_joint(j, l, {}), 1e-3);
  PlantState s = plant.at_rest(std::vector<double>{0.0});
  plant.push(s, {.time = 0, .link = 0, .impulse_x = 2.0, .impulse_y = 5.0});
  EXPECT_NEAR(s.qd[0], 0.5, 1e-14);  // 2 N s on 4 kg; the vertical part meets the track

  // On the robot: the momentum along the track grows by the impulse's track component.
  problem::ProblemConfig prr;
  Plant robot(prr, 1e-3);
  PlantState r = robot.at_rest(prr.q_initial);
  const std::vector<double> M = robot.mass_matrix(r.q);
  robot.push(r, {.time = 0, .link = 0, .impulse_x = 15.0, .impulse_y = 0.0});
  double momentum = 0;  // the track row of M qd: the generalised momentum of q1
  for (std::size_t k = 0; k < 3; ++k) momentum += M[k] * r.qd[k];
  EXPECT_NEAR(momentum, 15.0, 1e-12);
}

TEST(Plant, AMismatchScalesWhatItNamesAndNothingElse) {
  const problem::ProblemConfig model;
  const problem::ProblemConfig c = plant_config(model, {.mass_scale = 1.5,
                                                        .slope_offset = 0.02,
                                                        .mu_scale = 0.5,
                                                        .kappa_scale = 2,
                                                        .vhat_scale = 4});
  for (std::size_t i = 0; i < c.model.links.size(); ++i) {
    EXPECT_DOUBLE_EQ(c.model.links[i].mass, 1.5 * model.model.links[i].mass);
    EXPECT_DOUBLE_EQ(c.model.links[i].inertia, 1.5 * model.model.links[i].inertia);
    EXPECT_EQ(c.model.links[i].length, model.model.links[i].length);
  }
  EXPECT_DOUBLE_EQ(c.slope, model.slope + 0.02);
  EXPECT_DOUBLE_EQ(c.contact.mu, 0.5 * model.contact.mu);
  EXPECT_DOUBLE_EQ(c.contact.kappa, 2 * model.contact.kappa);
  EXPECT_DOUBLE_EQ(c.contact.vhat, 4 * model.contact.vhat);
  EXPECT_EQ(c.contact.f0, model.contact.f0);
  EXPECT_EQ(plant_config(model, {}), model);
}

TEST(Plant, TheRobotsStepsConvergeInAFewNewtonIterationsAndRepeatExactly) {
  const problem::ProblemConfig c = plant_config(problem::ProblemConfig{}, {.mass_scale = 1.2});
  EXPECT_DOUBLE_EQ(c.model.links[0].mass, 6.0);
  Plant plant(c, 1e-3);
  PlantState a = plant.at_rest(c.q_initial);
  PlantState b = a;
  const std::vector<double> u{5.0, -3.0};
  const AdvanceReport ra = plant.advance(a, u, 0.5);
  ASSERT_TRUE(ra.ok) << ra.failure;
  EXPECT_EQ(ra.steps, 500);
  EXPECT_LE(ra.newton_iterations, 6 * ra.steps);
  EXPECT_GT(a.forces[1], 0);  // the foot is on the ground
  plant.advance(b, u, 0.5);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.qd, b.qd);
}

TEST(Plant, BadInputIsRefusedByName) {
  EXPECT_THROW(Plant(problem::ProblemConfig{}, 0.0), std::invalid_argument);
  Plant plant(problem::ProblemConfig{}, 1e-3);
  PlantState s = plant.at_rest(problem::ProblemConfig{}.q_initial);
  EXPECT_THROW(plant.advance(s, std::vector<double>{1.0}, 0.1), std::invalid_argument);
  EXPECT_THROW(plant.push(s, {.time = 0, .link = 7}), std::invalid_argument);
  EXPECT_THROW(plant.at_rest(std::vector<double>{0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace stride::mpc
