// MJCF's planar subset (config/mjcf.hpp): the example hopper read into the tree its numbers
// give (a floating base of two massless slides and a pitch hinge, capsule masses at density
// 1000, the foot's two end spheres as contacts, the motors' bounds); each supported element in a
// file of its own; the refusals, each naming the element and its line; a configuration that
// names the file beside it; the hopper's NLP derivatives against finite differences.

#include "stride/config/mjcf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "collocation_points.hpp"
#include "derivative_checks.hpp"
#include "stride/config/run_config.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/config_error.hpp"
#include "temp_dir.hpp"

namespace stride::config {
namespace {

using problem::ConfigError;
constexpr double kPi = std::numbers::pi;

std::string hopper_path() { return std::string(STRIDE_SOURCE_DIR) + "/examples/hopper.xml"; }

/// A capsule's mass at density 1000.
double capsule_mass(double r, double L) {
  return 1000 * (kPi * r * r * L + 4.0 / 3.0 * kPi * r * r * r);
}

std::string wrap(const std::string& body, const std::string& extra = "") {
  return "<mujoco>\n" + extra + "<worldbody>\n" + body + "</worldbody>\n</mujoco>\n";
}

std::string refusal(const std::string& text) {
  try {
    (void)parse_mjcf(text, "t.xml");
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "problem.model.mjcf");
    return e.what();
  }
  return "";
}

TEST(Mjcf, TheHopperIsAFloatingBaseWithOneLegAndItsPublishedNumbers) {
  const MjcfModel m = read_mjcf(hopper_path());
  const problem::PlanarChain& c = m.chain;
  ASSERT_EQ(c.dof(), 6u);
  std::vector<std::string> coordinates;
  for (const auto& j : c.joints) coordinates.push_back(j.coordinate);
  EXPECT_EQ(coordinates, (std::vector<std::string>{"rootx", "rootz", "rooty", "thigh_joint",
                                                   "leg_joint", "foot_joint"}));
  EXPECT_EQ(c.parent_links(), (std::vector<int>{problem::PlanarChain::kBase, 0, 1, 2, 3, 4}));
  EXPECT_EQ(c.links[0].mass, 0.0);  // the slides' virtual links
  EXPECT_EQ(c.links[1].mass, 0.0);
  EXPECT_NEAR(c.links[2].mass, capsule_mass(0.05, 0.4), 1e-9);
  EXPECT_NEAR(c.links[3].mass, capsule_mass(0.05, 0.45), 1e-9);
  EXPECT_NEAR(c.links[4].mass, capsule_mass(0.04, 0.5), 1e-9);
  EXPECT_NEAR(c.links[5].mass, capsule_mass(0.06, 0.39), 1e-9);
  // The thigh's centre of mass halfway down it, below its hip.
  EXPECT_NEAR(c.links[3].com_x, 0.0, 1e-12);
  EXPECT_NEAR(c.links[3].com_y, -0.225, 1e-12);
  EXPECT_EQ(m.u_max, (std::vector<double>{200, 200, 200}));
  EXPECT_NEAR(m.q_lower[3], -150 * kPi / 180, 1e-12);
  EXPECT_EQ(m.q_upper[3], 0.0);
  EXPECT_TRUE(std::isinf(m.q_lower[0]));
  ASSERT_EQ(c.contacts.size(), 2u);
  // The foot's ends at q = 0: 0.1 m above the ground (1.25 - 0.2 - 0.45 - 0.5), radius 0.06.
  const std::vector<double> q(6, 0.0);
  const auto pose = problem::chain_pose<double>(c, q);
  const auto heel = problem::point_position(pose, 5, c.contacts[0].x, c.contacts[0].y);
  const auto toe = problem::point_position(pose, 5, c.contacts[1].x, c.contacts[1].y);
  EXPECT_NEAR(heel.x, -0.13, 1e-12);
  EXPECT_NEAR(heel.y, 0.1, 1e-12);
  EXPECT_NEAR(toe.x, 0.26, 1e-12);
  EXPECT_EQ(c.contacts[0].radius, 0.06);
  c.validate();
  c.check_inertia(q);
}

TEST(Mjcf, TheWalkerIsATreeOfTwoLegsFromItsTorso) {
  const MjcfModel m = read_mjcf(std::string(STRIDE_SOURCE_DIR) + "/examples/walker2d.xml");
  const problem::PlanarChain& c = m.chain;
  ASSERT_EQ(c.dof(), 9u);
  EXPECT_EQ(c.parent_links(),
            (std::vector<int>{problem::PlanarChain::kBase, 0, 1, 2, 3, 4, 2, 6, 7}));
  EXPECT_EQ(c.joints[6].coordinate, "thigh_left_joint");
  EXPECT_EQ(m.u_max, std::vector<double>(6, 100.0));
  ASSERT_EQ(c.contacts.size(), 4u);  // each foot's two end spheres
  EXPECT_EQ(c.contacts[2].link, 8u);
  c.validate();
  c.check_inertia(std::vector<double>(9, 0.0));
}

TEST(Mjcf, AHingeAboutPlusYTurnsTheOtherWayAndItsRangeIsMirrored) {
  const std::string text = wrap(
      "<body pos=\"0 0 1\"><joint name=\"a\" axis=\"0 1 0\" range=\"-30 60\"/>"
      "<geom type=\"sphere\" size=\"0.1\" pos=\"1 0 0\"/></body>\n");
  const MjcfModel m = parse_mjcf(text, "t.xml");
  EXPECT_NEAR(m.q_lower[0], -60 * kPi / 180, 1e-12);
  EXPECT_NEAR(m.q_upper[0], 30 * kPi / 180, 1e-12);
  // MuJoCo turns (1, 0) about +y by 30 degrees to (cos 30, -sin 30): stride's q = -30 degrees.
  const std::vector<double> q{-30 * kPi / 180};
  const auto p = problem::point_position(problem::chain_pose<double>(m.chain, q), 0,
                                         m.chain.links[0].com_x, m.chain.links[0].com_y);
  EXPECT_NEAR(p.x, std::cos(kPi / 6), 1e-12);
  EXPECT_NEAR(p.y, 1 - std::sin(kPi / 6), 1e-12);
}

TEST(Mjcf, ASphereABoxAnInertialAndAWeldedBodyGiveTheirMasses) {
  const std::string text = wrap(
      "<body pos=\"0 0 1\"><joint type=\"slide\" axis=\"1 0 0\"/>\n"
      "<geom type=\"box\" size=\"0.1 0.2 0.3\" mass=\"2\"/>\n"
      "<body pos=\"0 0 -1\"><geom type=\"sphere\" size=\"0.1\" pos=\"0.5 0 0\"/></body>\n"
      "<body pos=\"1 0 0\"><joint type=\"hinge\" axis=\"0 -1 0\"/>"
      "<inertial pos=\"0.2 0 0\" mass=\"3\" diaginertia=\"1 0.5 1\"/>"
      "<geom type=\"sphere\" size=\"1\" contype=\"0\" conaffinity=\"0\"/></body>\n"
      "</body>\n",
      "<compiler angle=\"radian\"/>\n");
  const MjcfModel m = parse_mjcf(text, "t.xml");
  const problem::PlanarChain& c = m.chain;
  ASSERT_EQ(c.dof(), 2u);
  const double sphere = 1000 * 4.0 / 3.0 * kPi * 1e-3;
  // The welded sphere's mass is the box's link's, at its place below.
  EXPECT_NEAR(c.links[0].mass, 2 + sphere, 1e-9);
  EXPECT_NEAR(c.links[0].com_y, -sphere / (2 + sphere), 1e-12);
  EXPECT_NEAR(c.links[0].com_x, 0.5 * sphere / (2 + sphere), 1e-12);
  const auto sq = [](double x) { return x * x; };
  const double cx = c.links[0].com_x, cy = c.links[0].com_y;
  const double box = 2 * (0.01 + 0.09) / 3, ball = 0.4 * sphere * 0.01;
  EXPECT_NEAR(c.links[0].inertia,
              box + 2 * (sq(cx) + sq(cy)) + ball + sphere * (sq(0.5 - cx) + sq(-1 - cy)), 1e-12);
  // The inertial wins over the geoms (inertiafromgeom auto): mass 3, I 0.5, at 0.2.
  EXPECT_EQ(c.links[1].mass, 3.0);
  EXPECT_NEAR(c.links[1].inertia, 0.5, 1e-12);
  EXPECT_NEAR(c.links[1].com_x, 0.2, 1e-12);
  // The box's four corners and the sphere's centre touch; the inertial's sphere does not.
  ASSERT_EQ(c.contacts.size(), 5u);
  EXPECT_EQ(c.contacts[4].radius, 0.1);
  EXPECT_NEAR(c.contacts[4].y, -1, 1e-12);
}

TEST(Mjcf, WhatIsOutsideTheSubsetIsRefusedNamingTheElementAndLine) {
  const std::string body = "<body>\n<joint axis=\"0 1 0\"/>\n<geom size=\"0.1\"/>\n";
  const auto expect = [](const std::string& message, const std::string& part) {
    EXPECT_NE(message.find(part), std::string::npos) << message;
  };
  // A 3-D joint axis (MuJoCo's default axis is z).
  expect(refusal(wrap("<body>\n<joint/>\n<geom size=\"0.1\"/></body>\n")),
         "t.xml:4: <joint type=\"hinge\" axis=\"0 0 1\">");
  expect(refusal(wrap("<body>\n<joint type=\"ball\"/>\n<geom size=\"0.1\"/></body>\n")),
         "t.xml:4: <joint type=\"ball\">");
  expect(refusal(wrap("<body>\n<joint axis=\"0 1 0\" damping=\"1\"/>\n</body>\n")),
         "t.xml:4: <joint damping=\"1\">");
  expect(refusal(wrap(body + "</body>\n<body name=\"ghost\">\n<joint axis=\"0 1 0\"/></body>\n")),
         "t.xml:7: <body name=\"ghost\"> of no mass");
  expect(refusal(wrap(body + "<site/>\n</body>\n")), "t.xml:6: <body><site>");
  expect(refusal("<mujoco>\n<option timestep=\"0.01\"/>\n</mujoco>\n"), "t.xml:2: <option>");
  expect(refusal(wrap("<body pos=\"0 1 0\">\n<joint axis=\"0 1 0\"/>\n</body>\n")),
         "a point in the x-z plane");
  expect(refusal("<mujoco>\n<worldbody>\n" + body +
                 "</body>\n</worldbody>\n<actuator>\n<motor joint=\"x\" ctrlrange=\"-1 1\"/>\n"
                 "</actuator>\n</mujoco>\n"),
         "t.xml:9: <motor joint=\"x\">");
  expect(refusal("<mujoco><worldbody>"), "well-formed XML");
}

TEST(Mjcf, AConfigurationNamesTheFileBesideItAndTakesItsBoundsAndMotors) {
  const testing::TempDir dir("mjcf_config");
  std::ifstream in(hopper_path());
  std::ofstream(dir.str("hopper.xml")) << in.rdbuf();
  std::ofstream(dir.str("run.yaml"))
      << "problem:\n  model: {mjcf: hopper.xml}\n  N: 20\n"
         "  q_final_tolerance: [0.01, .inf, .inf, .inf, .inf, .inf]\n";
  const RunConfig rc = load_run_config(dir.str("run.yaml"), {});
  EXPECT_EQ(rc.problem.model.dof(), 6u);
  EXPECT_EQ(rc.problem.u_max, (std::vector<double>{200, 200, 200}));
  EXPECT_NEAR(rc.problem.q_lower[5], -kPi / 4, 1e-12);
  // Written out, the model is the tree itself: the saved config.yaml needs no MJCF file.
  const RunConfig back = parse_run_config_text(to_yaml(rc), "written", {});
  EXPECT_EQ(back.problem.model, rc.problem.model);
}

TEST(Mjcf, TheHoppersNlpHasExactDerivatives) {
  problem::ProblemConfig c = testing::short_cart(6);
  const MjcfModel m = read_mjcf(hopper_path());
  c.model = m.chain;
  c.q_initial = std::vector<double>(6, 0.0);
  c.q_initial[1] = -0.04;  // the foot on the ground
  c.qd_initial = c.qd_final = std::vector<double>(6, 0.0);
  c.qd_max = std::vector<double>(6, 20.0);
  c.q_lower = m.q_lower;
  c.q_upper = m.q_upper;
  c.u_max = m.u_max;
  c.validate();
  problem::CollocationNlp nlp(c);
  testing::expect_exact_derivatives(nlp, testing::random_point(nlp, 41), 43);
}

TEST(Mjcf, EveryGaitExamplesNlpHasExactDerivatives) {
  // The examples as they ship (gait cycles: their boundary rows included), on a short grid, on
  // the spec's ground (the biped's own, four times stiffer, puts the central differences' error
  // above the check's tolerance at a random point: the exact values do not change with it).
  for (const char* name : {"hopper", "walker2d", "five-link-biped"}) {
    SCOPED_TRACE(name);
    const RunConfig rc =
        load_run_config(std::string(STRIDE_SOURCE_DIR) + "/examples/" + name + ".yaml",
                        {"problem.N=4", "problem.contact.kappa=10000"});
    ASSERT_TRUE(rc.problem.periodic);
    problem::CollocationNlp nlp(rc.problem);
    testing::expect_exact_derivatives(nlp, testing::random_point(nlp, 47), 53);
  }
}

}  // namespace
}  // namespace stride::config
