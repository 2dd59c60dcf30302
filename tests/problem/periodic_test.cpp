// The periodic task (ProblemConfig::periodic): its boundary rows, its bounds and its refusals.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "collocation_points.hpp"
#include "derivative_checks.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/config_error.hpp"
#include "stride/problem/config_keys.hpp"
#include "stride/problem/names.hpp"
#include "stride/problem/transcription.hpp"

namespace stride::problem {
namespace {

ProblemConfig periodic_cart(int N) {
  ProblemConfig c = testing::short_cart(N);
  c.periodic = true;
  c.distance = 0.4;
  c.slope = 0.05;
  return c;
}

TEST(Periodic, TheBoundaryRowsFollowTheStagesAndAreTheLastNodeLessTheFirst) {
  const ProblemConfig config = periodic_cart(5);
  CollocationNlp nlp(config);
  const Layout& L = nlp.layout();
  const std::size_t n = L.dof();
  ASSERT_EQ(L.boundary_rows(), 2 * n);
  EXPECT_EQ(L.num_constraints(), L.constraints_per_stage() * 5 + 2 * n);
  EXPECT_EQ(Layout(testing::short_cart(5)).num_constraints(), L.constraints_per_stage() * 5);
  const std::vector<double> x = testing::random_point(nlp, 7);
  std::vector<double> g(nlp.num_constraints());
  ASSERT_TRUE(nlp.constraints(x, g).ok);
  for (std::size_t i = 0; i < 2 * n; ++i) {
    EXPECT_EQ(g[L.periodic_q_row(i)], x[L.q(5, i)] - x[L.q(0, i)]) << i;
  }
  const auto& joints = config.model.joints;
  EXPECT_EQ(nlp.constraint_name(L.periodic_q_row(0)), "periodic_" + joints[0].coordinate);
  EXPECT_EQ(nlp.constraint_name(L.periodic_qd_row(1)),
            "periodic_" + rate_name(joints[1].coordinate));
  // The travelling coordinate moves by `distance` over the cycle; every other entry returns.
  for (std::size_t r = 0; r < 2 * n; ++r) {
    const double want = r == config.travel_joint ? config.distance : 0.0;
    EXPECT_EQ(nlp.constraint_lower()[L.periodic_q_row(r)], want) << r;
    EXPECT_EQ(nlp.constraint_upper()[L.periodic_q_row(r)], want) << r;
  }
}

TEST(Periodic, OnlyTheTravellingCoordinateIsHeldAtTheStartAndTheEndIsFreeWithinTheBounds) {
  ProblemConfig config = periodic_cart(4);
  config.q_lower = {-10, -2, -3};
  config.q_upper = {10, 2, 3};
  config.qd_max = {5, 6, 7};
  CollocationNlp nlp(config);
  const Layout& L = nlp.layout();
  EXPECT_EQ(nlp.variable_lower()[L.q(0, 0)], config.q_initial[0]);
  EXPECT_EQ(nlp.variable_upper()[L.q(0, 0)], config.q_initial[0]);
  for (const std::size_t k : {std::size_t{0}, std::size_t{4}}) {
    for (std::size_t i = 0; i < 3; ++i) {
      if (k == 0 && i == 0) continue;
      EXPECT_EQ(nlp.variable_lower()[L.q(k, i)], config.q_lower[i]) << k << " " << i;
      EXPECT_EQ(nlp.variable_upper()[L.q(k, i)], config.q_upper[i]) << k << " " << i;
    }
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(nlp.variable_lower()[L.qd(k, i)], -config.qd_max[i]) << k << " " << i;
      EXPECT_EQ(nlp.variable_upper()[L.qd(k, i)], config.qd_max[i]) << k << " " << i;
    }
  }
}

TEST(Periodic, ThePeriodicNlpHasExactDerivativesAndPatterns) {
  CollocationNlp nlp(periodic_cart(6));
  testing::expect_exact_derivatives(nlp, testing::random_point(nlp, 41), 43);
}

TEST(Periodic, AnEndOfItsOwnIsRefusedNamingTheKey) {
  const auto refused_key = [](ProblemConfig c) -> std::string {
    try {
      c.validate();
    } catch (const ConfigError& e) {
      return e.key();
    }
    return "accepted";
  };
  ProblemConfig c = periodic_cart(4);
  EXPECT_EQ(refused_key(c), "accepted");
  c.q_final = std::vector<double>{0.4, 0.3, -0.2};
  EXPECT_EQ(refused_key(c), "problem.q_final");
  c = periodic_cart(4);
  c.q_final_tolerance = std::vector<double>{0, 0, 0};
  EXPECT_EQ(refused_key(c), "problem.q_final_tolerance");
  c = periodic_cart(4);
  c.qd_final_weight = std::vector<double>{1, 1, 1};
  EXPECT_EQ(refused_key(c), "problem.qd_final_weight");
  c = periodic_cart(4);
  c.qd_final = {0, 0.5, 0};
  EXPECT_EQ(refused_key(c), "problem.qd_final[1]");
  c = periodic_cart(4);
  c.qd_initial = {0.1, 0, 0};
  EXPECT_EQ(refused_key(c), "problem.qd_initial[0]");
}

TEST(Periodic, TheKeyIsAFlagLeftOutOfAWrittenConfigurationWhenFalse) {
  const auto& keys = problem_keys();
  const auto it =
      std::find_if(keys.begin(), keys.end(), [](const auto& k) { return k.name == "periodic"; });
  ASSERT_NE(it, keys.end());
  ProblemConfig c;
  EXPECT_EQ(it->get(c).index(), 0u);  // absent: hidden from a written configuration
  it->set(c, KeyValue{true});
  EXPECT_TRUE(c.periodic);
  EXPECT_EQ(std::get<bool>(it->get(c)), true);
  it->set(c, KeyValue{false});
  EXPECT_FALSE(c.periodic);
  EXPECT_FALSE(CollocationNlp::same_recording(periodic_cart(4), testing::short_cart(4)));
}

}  // namespace
}  // namespace stride::problem
