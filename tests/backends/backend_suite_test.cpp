// Every backend against the same problems: a new backend gets these tests by adding one line to
// the INSTANTIATE below.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>

#include "dense_nlp.hpp"
#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace stride::backends {
namespace {

class Backend : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Solver> solver() const { return make_solver(GetParam()); }
};

TEST_P(Backend, SolvesHockSchittkowski71AndRespectsItsBounds) {
  auto nlp = testing::hs71();
  const SolveResult r = solver()->solve(nlp, {});
  ASSERT_TRUE(r.converged()) << status_name(r.status) << ": " << r.message;
  EXPECT_EQ(r.backend, GetParam());
  // HS71's objective is no sum of squares: Ceres sees it as one residual sqrt(2 (f + c)), whose
  // Gauss-Newton model is rank one, so it converges linearly; its tolerance is looser.
  const bool gauss_newton = GetParam() == "ceres";
  EXPECT_NEAR(r.objective, 17.0140173, gauss_newton ? 1e-3 : 1e-5);
  const double expected[] = {1.0, 4.7429994, 3.8211503, 1.3794082};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], expected[i], gauss_newton ? 2e-2 : 1e-4) << i;
  EXPECT_LE(r.constraint_violation, 1e-6);
  EXPECT_LE(r.bound_violation, 0.0);  // x1 sits on its bound, never below it
  std::printf("%s HS71: %d iterations, f = %.8f\n", GetParam().c_str(), r.iterations, r.objective);
}

TEST_P(Backend, SolvesAnEqualityConstrainedQuadraticToTolerance) {
  // The KKT system [D A^T; A 0] [x; lambda] = [1; b].
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6, 6);
  Eigen::VectorXd rhs(6);
  for (int i = 0; i < 4; ++i) K(i, i) = i + 1, rhs(i) = 1;
  const double A[2][4] = {{1, 1, 1, 1}, {1, 0, -1, 0}};
  for (int r = 0; r < 2; ++r) {
    for (int j = 0; j < 4; ++j) K(4 + r, j) = K(j, 4 + r) = A[r][j];
  }
  rhs(4) = 1, rhs(5) = 0.5;
  const Eigen::VectorXd kkt = K.fullPivLu().solve(rhs);
  auto nlp = testing::equality_qp();
  const SolveResult r = solver()->solve(nlp, {});
  ASSERT_TRUE(r.converged()) << status_name(r.status) << ": " << r.message;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], kkt(i), 1e-6) << i;
  EXPECT_LE(r.constraint_violation, 1e-7);
}

TEST_P(Backend, ReportsAnInfeasibleProblemAsAStatus) {
  auto nlp = testing::infeasible();
  SolveOptions o;
  if (GetParam() == "ipopt") o.options["max_iter"] = std::int64_t{200};
  const SolveResult r = solver()->solve(nlp, o);
  EXPECT_FALSE(r.converged()) << r.message;
  EXPECT_NE(r.status, SolveStatus::kInvalidOption);
  ASSERT_EQ(r.x.size(), 2u);  // the last iterate comes back
  EXPECT_GE(r.constraint_violation, 0.5);
  EXPECT_LE(r.bound_violation, 1e-8);
  std::printf("%s infeasible: %s (%s)\n", GetParam().c_str(),
              std::string(status_name(r.status)).c_str(), r.message.c_str());
}

TEST_P(Backend, RejectsAnUnknownOptionByName) {
  auto nlp = testing::hs71();
  SolveOptions o;
  o.options["no_such_option"] = 1.0;
  const SolveResult r = solver()->solve(nlp, o);
  EXPECT_EQ(r.status, SolveStatus::kInvalidOption);
  EXPECT_NE(r.message.find("no_such_option"), std::string::npos) << r.message;
}

TEST_P(Backend, ASmallPrrInstanceEndsNearIpoptsObjectiveOrSaysWhyNot) {
  problem::ProblemConfig c;
  c.N = 40;
  problem::CollocationNlp reference_nlp(c);
  const SolveResult ipopt = make_ipopt_solver()->solve(reference_nlp, {});
  ASSERT_TRUE(ipopt.converged());
  problem::CollocationNlp nlp(c);
  SolveOptions o;
  if (GetParam() != "ipopt")
    o.options["max_time"] = 10.0;  // SLSQP: dense, ~0.1 s per iteration here
  const SolveResult r = solver()->solve(nlp, o);
  std::printf(
      "%s PRR N = 40: %s, %d iterations (%d outer), J %.5f (Ipopt %.5f), violation %.2e, "
      "%.2f s\n",
      GetParam().c_str(), std::string(status_name(r.status)).c_str(), r.iterations,
      r.outer_iterations, r.objective, ipopt.objective, r.constraint_violation, r.timings.wall_s);
  ASSERT_EQ(r.x.size(), nlp.num_variables());
  EXPECT_LE(r.bound_violation, 1e-8);
  if (r.converged()) {
    EXPECT_LE(r.constraint_violation, 1e-6);
    // Another local minimum is allowed; a wildly different value is not.
    EXPECT_LT(r.objective, 3 * ipopt.objective + 0.5);
  } else {
    EXPECT_FALSE(r.message.empty());  // it says why
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, Backend, ::testing::Values("ipopt", "slsqp", "ceres"),
                         [](const auto& info) { return info.param; });

TEST(Slsqp, RefusesAProblemWhoseDenseWorkspaceWouldNotFit) {
  problem::ProblemConfig c;  // N = 200: 2006 variables, 1600 constraints
  problem::CollocationNlp nlp(c);
  SolveOptions o;
  o.options["memory_limit_mb"] = 64.0;
  const SolveResult r = make_slsqp_solver()->solve(nlp, o);
  EXPECT_EQ(r.status, SolveStatus::kRefused);
  EXPECT_NE(r.message.find("MB"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("memory_limit_mb"), std::string::npos) << r.message;
  std::printf("%s\n", r.message.c_str());
}

TEST(LeastSquares, HalfTheSquaredResidualsIsTheObjectiveOnTheContactModel) {
  problem::ProblemConfig c;
  c.N = 40;
  problem::CollocationNlp nlp(c);
  const SolveResult r = make_ipopt_solver()->solve(nlp, {});
  ASSERT_TRUE(r.converged());
  problem::LeastSquaresObjective* ls = nlp.least_squares();
  ASSERT_NE(ls, nullptr);
  std::vector<double> res(ls->num_residuals());
  ASSERT_TRUE(ls->residuals(r.x, res).ok);
  double half = 0;
  for (double v : res) half += 0.5 * v * v;
  double f = 0;
  ASSERT_TRUE(nlp.objective(r.x, f).ok);
  EXPECT_NEAR(half, f, 1e-6 * std::max(1.0, f));  // the contact rows hold to ~1e-9 there
}

}  // namespace
}  // namespace stride::backends
