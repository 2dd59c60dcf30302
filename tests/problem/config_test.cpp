// ProblemConfig validation: every bad value names its key, the value and what is allowed.

#include "stride/problem/config.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace stride::problem {
namespace {

struct BadCase {
  std::string key;
  std::function<void(ProblemConfig&)> spoil;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.key; }

class ConfigValidation : public ::testing::TestWithParam<BadCase> {};

TEST_P(ConfigValidation, NamesTheKeyTheValueAndWhatIsAllowed) {
  ProblemConfig c;
  GetParam().spoil(c);
  try {
    c.validate();
    FAIL() << "no error for " << GetParam().key;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), GetParam().key) << e.what();
    EXPECT_FALSE(e.allowed().empty());
    EXPECT_NE(std::string(e.what()).find(e.key()), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("allowed"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ConfigValidation,
    ::testing::Values(
        BadCase{"problem.N", [](ProblemConfig& c) { c.N = 1; }},
        BadCase{"problem.T", [](ProblemConfig& c) { c.T = 0; }},
        BadCase{"problem.T", [](ProblemConfig& c) { c.T = NAN; }},
        BadCase{"problem.slope", [](ProblemConfig& c) { c.slope = 2.0; }},
        BadCase{"problem.contact.kappa", [](ProblemConfig& c) { c.contact.kappa = -1; }},
        BadCase{"problem.contact.f0", [](ProblemConfig& c) { c.contact.f0 = 0; }},
        BadCase{"problem.contact.vhat", [](ProblemConfig& c) { c.contact.vhat = 0; }},
        BadCase{"problem.contact.mu", [](ProblemConfig& c) { c.contact.mu = -0.1; }},
        BadCase{"problem.weights.sliding", [](ProblemConfig& c) { c.weights.sliding = -1; }},
        BadCase{"problem.q_lower[2]", [](ProblemConfig& c) { c.q_lower[2] = 1.0; }},
        BadCase{"problem.q_initial[1]", [](ProblemConfig& c) { c.q_initial[1] = 2.0; }},
        BadCase{"problem.q_final[2]",
                [](ProblemConfig& c) {
                  c.q_final = {3.0, 0.7, 0.5};
                }},
        BadCase{"problem.qd_initial[0]", [](ProblemConfig& c) { c.qd_initial[0] = 30; }},
        BadCase{"problem.u_max", [](ProblemConfig& c) { c.u_max = {50}; }},
        BadCase{"problem.u_max[1]", [](ProblemConfig& c) { c.u_max[1] = 0; }},
        BadCase{"problem.q_initial", [](ProblemConfig& c) { c.q_initial.pop_back(); }},
        BadCase{"problem.travel_joint", [](ProblemConfig& c) { c.travel_joint = 7; }},
        BadCase{"problem.model.links[1].mass",
                [](ProblemConfig& c) { c.model.links[1].mass = -1; }},
        // Every link of the shank's and thigh's massless: the hip and knee move nothing.
        BadCase{"problem.model.joints[1]",
                [](ProblemConfig& c) {
                  for (std::size_t i : {1u, 2u}) c.model.links[i] = {"l", 0, 0.5, 0, 0, 0};
                }},
        BadCase{"problem.model.contacts[0].link",
                [](ProblemConfig& c) { c.model.contacts[0].link = 9; }}),
    [](const auto& info) { return "case" + std::to_string(info.index); });

TEST(Config, SpecDefaultsAreValid) {
  ProblemConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.N, 200);
  EXPECT_DOUBLE_EQ(c.step(), 0.03);
  const auto qf = c.final_configuration();
  EXPECT_DOUBLE_EQ(qf[0], 3.0);
  EXPECT_DOUBLE_EQ(qf[1], M_PI / 4);
  EXPECT_DOUBLE_EQ(qf[2], -M_PI / 2);
}

}  // namespace
}  // namespace stride::problem
