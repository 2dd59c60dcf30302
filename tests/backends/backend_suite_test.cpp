// Every backend against the same problems: a new backend gets these tests by adding one line to
// the INSTANTIATE below.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <stdexcept>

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
  // Each kind of evaluation is booked under its own name (not all under f).
  for (const EvalTiming* t : {&r.timings.f, &r.timings.grad, &r.timings.g, &r.timings.jac})
    EXPECT_GT(t->calls, 0);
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

/// A start that does not fit the NLP is a caller's bug: refused before anything is copied.
TEST_P(Backend, AWarmStartOfAnotherSizeIsRefusedNeverCopied) {
  auto nlp = testing::hs71();
  for (const auto& [x, lambda] : {std::pair{std::vector<double>(3, 1.0), std::vector<double>{}},
                                  std::pair{std::vector<double>(9, 1.0), std::vector<double>{}},
                                  std::pair{std::vector<double>(4, 1.0), std::vector<double>(5)}}) {
    WarmStart w;
    w.x = x;
    w.lambda = lambda;
    SolveOptions o;
    o.warm_start = &w;
    EXPECT_THROW(solver()->solve(nlp, o), std::invalid_argument) << x.size();
  }
}

TEST_P(Backend, AnOptionFileIsReadOnlyByIpopt) {
  auto nlp = testing::hs71();
  SolveOptions o;
  o.option_file = "/no/such/ipopt.opt";
  const SolveResult r = solver()->solve(nlp, o);
  EXPECT_EQ(r.status, SolveStatus::kInvalidOption);
  EXPECT_NE(r.message.find("solver.option_file"), std::string::npos) << r.message;
}

INSTANTIATE_TEST_SUITE_P(AllBackends, Backend, ::testing::Values("ipopt", "slsqp", "ceres"),
                         [](const auto& info) { return info.param; });

// The PRR at N = 40 through each backend, asserting what each really does there, so that a
// change of behaviour shows: Ipopt solves it from the naive guess; SLSQP cannot leave the naive
// guess (its linearised constraints are rank-deficient there and it has no restoration phase);
// Ceres's augmented Lagrangian stalls from the naive guess and converges to Ipopt's objective
// from Ipopt's solution.
class PrrN40 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config_.N = 40;
    problem::CollocationNlp nlp(config_);
    reference_ = make_ipopt_solver()->solve(nlp, {});
  }
  static problem::ProblemConfig config_;
  static SolveResult reference_;
};
problem::ProblemConfig PrrN40::config_;
SolveResult PrrN40::reference_;

TEST_F(PrrN40, IpoptConvergesFromTheNaiveGuess) {
  ASSERT_TRUE(reference_.converged()) << reference_.message;
  EXPECT_LE(reference_.constraint_violation, 1e-6);
  EXPECT_LE(reference_.bound_violation, 1e-8);
  EXPECT_GT(reference_.objective, 0.0);
}

TEST_F(PrrN40, SlsqpCannotLeaveTheNaiveGuess) {
  problem::CollocationNlp nlp(config_);
  SolveOptions o;
  o.options["max_eval"] = std::int64_t{40};
  const SolveResult r = make_slsqp_solver()->solve(nlp, o);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations) << r.message;
  ASSERT_EQ(r.x.size(), nlp.num_variables());
  EXPECT_GT(r.constraint_violation, 1.0);  // still at the guess: 3 m away from the goal
  EXPECT_LE(r.bound_violation, 1e-8);
}

TEST_F(PrrN40, CeresStallsFromTheNaiveGuessAndConvergesToIpoptsObjectiveFromItsSolution) {
  ASSERT_TRUE(reference_.converged());
  problem::CollocationNlp nlp(config_);
  const SolveResult naive = make_ceres_solver()->solve(nlp, {});
  EXPECT_EQ(naive.status, SolveStatus::kStalled) << naive.message;
  EXPECT_GT(naive.constraint_violation, 1e-4);
  // Ipopt's multipliers and a stiff first penalty keep the augmented Lagrangian in the basin of
  // Ipopt's minimum (with lambda = 0 and rho = 10 it wanders to another local minimum).
  WarmStart w;
  w.x = reference_.x;
  w.lambda = reference_.lambda;
  SolveOptions o;
  o.warm_start = &w;
  o.options["rho_init"] = 1e4;
  const SolveResult warm = make_ceres_solver()->solve(nlp, o);
  ASSERT_TRUE(warm.converged()) << status_name(warm.status) << ": " << warm.message;
  EXPECT_LE(warm.constraint_violation, 1e-8);
  EXPECT_NEAR(warm.objective, reference_.objective, 1e-4 * reference_.objective);
  std::printf("ceres from Ipopt's solution: %d iterations (%d outer), J %.8f (Ipopt %.8f)\n",
              warm.iterations, warm.outer_iterations, warm.objective, reference_.objective);
}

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
