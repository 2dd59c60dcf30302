// Every backend against the same problems: a new backend gets these tests by adding one line to
// the INSTANTIATE below.

#include <gtest/gtest.h>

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
  // x1 sits on its bound: SLSQP never goes below it; Ipopt returns the point it converged at on
  // its bounds relaxed by 1e-8, Ceres a point within its constraint tolerance of them.
  EXPECT_LE(r.bound_violation, GetParam() == "slsqp" ? 0.0 : 1e-7);
  // Each kind of evaluation is booked under its own name (not all under f).
  for (const EvalTiming* t : {&r.timings.f, &r.timings.grad, &r.timings.g, &r.timings.jac})
    EXPECT_GT(t->calls, 0);
  std::printf("%s HS71: %d iterations, f = %.8f\n", GetParam().c_str(), r.iterations, r.objective);
}

TEST_P(Backend, SolvesAnEqualityConstrainedQuadraticToTolerance) {
  const std::vector<double> kkt = testing::equality_qp_solution();
  auto nlp = testing::equality_qp();
  const SolveResult r = solver()->solve(nlp, {});
  ASSERT_TRUE(r.converged()) << status_name(r.status) << ": " << r.message;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], kkt[i], 1e-6) << i;
  EXPECT_LE(r.constraint_violation, 1e-7);
  // The known multipliers (L = f + lambda^T g). NLopt's API returns none for SLSQP.
  if (GetParam() == "slsqp") {
    EXPECT_TRUE(r.lambda.empty());
  } else {
    ASSERT_EQ(r.lambda.size(), 2u);
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(r.lambda[j], kkt[4 + j], 1e-5) << j;
  }
}

TEST_P(Backend, NeverCallsConvergedAPointThatViolatesTheConstraints) {
  // Each solver's own test made loose enough to pass at a point that is not feasible to
  // kConvergedViolation: the backend must then say kInaccurate, not converged.
  auto nlp = testing::hs71();
  SolveOptions o;
  if (GetParam() == "ipopt") {
    o.options = {
        {"tol", 1e-1}, {"constr_viol_tol", 1e-1}, {"dual_inf_tol", 1e3}, {"compl_inf_tol", 1e-1}};
  } else if (GetParam() == "slsqp") {
    o.options = {{"constraint_tol", 1e-2}, {"ftol_rel", 1e-2}, {"xtol_rel", 1e-2}};
  } else {
    o.options = {{"constraint_tol", 1e-2}, {"optimality_tol", 1e-1}};
  }
  const SolveResult r = solver()->solve(nlp, o);
  EXPECT_EQ(r.status, SolveStatus::kInaccurate) << status_name(r.status) << ": " << r.message;
  EXPECT_GT(std::max(r.constraint_violation, r.bound_violation), kConvergedViolation);
  EXPECT_NE(r.message.find("violates"), std::string::npos) << r.message;
  std::printf("%s loose: %s, violation %.3g\n", GetParam().c_str(),
              std::string(status_name(r.status)).c_str(), r.constraint_violation);
}

TEST_P(Backend, ReportsAnInfeasibleProblemAsAStatus) {
  auto nlp = testing::infeasible();
  SolveOptions o;
  if (GetParam() == "ipopt") o.options["max_iter"] = std::int64_t{200};
  const SolveResult r = solver()->solve(nlp, o);
  EXPECT_FALSE(r.converged()) << r.message;
  EXPECT_NE(r.status, SolveStatus::kInvalidOption);
  ASSERT_EQ(r.x.size(), 2u);  // the last iterate comes back
  if (GetParam() == "ceres") {
    // Its bounds are augmented-Lagrangian terms like the constraint: the point it stalls at
    // shares the infeasibility between them (1/3 each), the least-squares compromise.
    EXPECT_GE(std::max(r.constraint_violation, r.bound_violation), 0.3);
  } else {
    EXPECT_GE(r.constraint_violation, 0.5);
    EXPECT_LE(r.bound_violation, 1e-8);
  }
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

TEST_P(Backend, ATimeLimitRequestHoldsAndAnOptionCannotLiftIt) {
  // The paper's problem at N = 200 takes far longer than a millisecond on every backend.
  problem::ProblemConfig config;
  config.N = 200;
  problem::CollocationNlp nlp(config);
  SolveOptions o;
  o.time_limit_s = 1e-3;
  o.options[backend_info(GetParam()).time_limit_option] = 100.0;  // larger: does not lift it
  const SolveResult r = solver()->solve(nlp, o);
  EXPECT_EQ(r.status, SolveStatus::kTimeLimit) << r.message;
  EXPECT_LT(r.timings.wall_s, 5.0);
}

/// A neutral request out of its range is refused alike by every backend, before it solves: a
/// time limit of 0 would otherwise mean "none" to SLSQP and Ceres.
TEST_P(Backend, ANeutralRequestOutOfItsRangeIsRefusedNamingIt) {
  auto nlp = testing::hs71();
  const auto with = [](auto set) {
    SolveOptions o;
    set(o);
    return o;
  };
  const std::vector<std::pair<std::string, SolveOptions>> cases = {
      {"time_limit_s", with([](SolveOptions& o) { o.time_limit_s = 0.0; })},
      {"time_limit_s", with([](SolveOptions& o) { o.time_limit_s = -1.0; })},
      {"time_limit_s", with([](SolveOptions& o) { o.time_limit_s = std::nan(""); })},
      {"tolerance", with([](SolveOptions& o) { o.tolerance = 0.0; })},
      {"iteration_cap", with([](SolveOptions& o) { o.iteration_cap = -1; })},
      {"iteration_limit", with([](SolveOptions& o) { o.iteration_limit = -3; })},
  };
  for (const auto& [field, o] : cases) {
    const SolveResult r = solver()->solve(nlp, o);
    EXPECT_EQ(r.status, SolveStatus::kInvalidOption) << field;
    EXPECT_NE(r.message.find("SolveOptions::" + field), std::string::npos) << r.message;
    EXPECT_EQ(r.iterations, 0) << field;
  }
  SolveOptions fine;
  fine.time_limit_s = 60.0;
  fine.iteration_cap = 0;
  EXPECT_NE(solver()->solve(nlp, fine).status, SolveStatus::kInvalidOption);
}

TEST(BackendTable, NamesEveryBackendOnceWithItsMakerAndTimeLimitOption) {
  std::vector<std::string> names;
  for (const BackendInfo& b : backend_table()) {
    names.push_back(b.name);
    EXPECT_EQ(b.make()->name(), b.name);
    EXPECT_FALSE(b.display_name.empty());
    EXPECT_EQ(time_limit_option(b.name), b.time_limit_option);
  }
  EXPECT_EQ(names, backend_names());
  EXPECT_EQ(names, (std::vector<std::string>{"ipopt", "slsqp", "ceres"}));
  EXPECT_THROW((void)make_solver("snopt"), std::invalid_argument);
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

TEST(Ceres, TheLineSearchMinimiserSolvesAnEqualityQpAndTakesNoCeresBounds) {
  // solver.ceres.minimizer = line_search: L-BFGS on each subproblem's squared sum, the same
  // outer loop. Ceres's line search takes no parameter bounds: with bound_handling = ceres the
  // option is refused naming both keys.
  auto qp = testing::equality_qp();
  SolveOptions o;
  o.options["minimizer"] = std::string("line_search");
  const SolveResult r = make_ceres_solver()->solve(qp, o);
  ASSERT_TRUE(r.converged()) << status_name(r.status) << ": " << r.message;
  const std::vector<double> kkt = testing::equality_qp_solution();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], kkt[i], 1e-6) << i;
  o.options["bound_handling"] = std::string("ceres");
  const SolveResult refused = make_ceres_solver()->solve(qp, o);
  EXPECT_EQ(refused.status, SolveStatus::kInvalidOption);
  EXPECT_NE(refused.message.find("solver.ceres.minimizer"), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("bound_handling"), std::string::npos) << refused.message;
}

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

TEST(Slsqp, RestartsWhereNlopt271StopsOnFtolWithTheConstraintsViolated) {
  SolveOptions o;
  o.options["stop_rule"] = std::string("nlopt");
  auto nlp = testing::flat_circle();
  const SolveResult plain = make_slsqp_solver()->solve(nlp, o);
  EXPECT_EQ(plain.status, SolveStatus::kStalled) << plain.message;
  EXPECT_NE(plain.message.find("FTOL_REACHED"), std::string::npos) << plain.message;
  EXPECT_GT(plain.constraint_violation, 1e-3);
  EXPECT_EQ(plain.outer_iterations, 1);  // one run

  o.options["stop_rule"] = std::string("restart");
  const SolveResult restarted = make_slsqp_solver()->solve(nlp, o);
  ASSERT_EQ(restarted.status, SolveStatus::kConverged) << restarted.message;
  EXPECT_LE(restarted.constraint_violation, 1e-8);
  EXPECT_GT(restarted.outer_iterations, 1);
  EXPECT_NE(restarted.message.find("restarts"), std::string::npos) << restarted.message;

  // Without ftol and xtol only the line search ends it: at a feasible point, by round-off, which
  // is acceptable but not SLSQP's own optimality test.
  o.options["stop_rule"] = std::string("no_tolerances");
  const SolveResult untested = make_slsqp_solver()->solve(nlp, o);
  EXPECT_LE(untested.constraint_violation, 1e-8) << untested.message;
  EXPECT_NE(untested.status, SolveStatus::kConverged) << untested.message;
  std::printf("flat circle: nlopt %s, restart %s (%d runs), no_tolerances %s\n",
              std::string(status_name(plain.status)).c_str(),
              std::string(status_name(restarted.status)).c_str(), restarted.outer_iterations,
              std::string(status_name(untested.status)).c_str());
}

TEST(Slsqp, TakesFixedVariablesOutAndScalesThemBack) {
  // x2 fixed at 0.5 by its bounds: SLSQP must return it untouched, and the free ones optimal.
  using Vec = testing::DenseNlp::Vec;
  testing::DenseNlp::Functions fn;
  fn.f = [](const Vec& x) { return (x[0] - 1) * (x[0] - 1) + 100 * (x[1] - x[2]) * (x[1] - x[2]); };
  fn.grad = [](const Vec& x) {
    return Vec{2 * (x[0] - 1), 200 * (x[1] - x[2]), -200 * (x[1] - x[2])};
  };
  fn.g = [](const Vec& x) { return Vec{x[0] + x[1]}; };
  fn.jac = [](const Vec&) { return Vec{1, 1, 0}; };
  fn.hess = [](const Vec&, double s, const Vec&) {
    return Vec{2 * s, 0, 200 * s, 0, -200 * s, 200 * s};
  };
  testing::DenseNlp nlp(3, 1, fn, {0, 0, 0.5}, {-10, -10, 0.5}, {10, 10, 0.5}, {2}, {2});
  for (const char* fixed : {"remove", "keep"}) {
    SolveOptions o;
    o.options["fixed_variables"] = std::string(fixed);
    const SolveResult r = make_slsqp_solver()->solve(nlp, o);
    ASSERT_TRUE(r.converged()) << fixed << ": " << r.message;
    EXPECT_EQ(r.x[2], 0.5) << fixed;
    // min (x0 - 1)^2 + 100 (x1 - 0.5)^2 on x0 + x1 = 2: x0 = 1 + 100 (1.5 - x0) ...
    const double x0 = (1 + 100 * 1.5) / 101;
    EXPECT_NEAR(r.x[0], x0, 1e-6) << fixed;
    EXPECT_NEAR(r.x[1], 2 - x0, 1e-6) << fixed;
  }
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
