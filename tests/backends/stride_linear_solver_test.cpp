// Ipopt with linear_solver = stride: stride's SparseLdlt reaches Ipopt through its MA57 hook.
// The same NLPs as with MUMPS converge to the same solutions, the hook-registered solver is what
// ran (it counts its factorizations), and the choice is reported and validated.

#include "ipopt/stride_linear_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dense_nlp.hpp"
#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace stride::backends {
namespace {

SolveResult solve_with(problem::Nlp& nlp, const std::string& linear_solver) {
  SolveOptions o;
  o.options["linear_solver"] = linear_solver;
  return make_ipopt_solver()->solve(nlp, o);
}

TEST(StrideLinearSolver, Hs71ConvergesToItsKnownSolutionAndTheFactorizationsAreOurs) {
  testing::DenseNlp nlp = testing::hs71();
  const SolveResult r = solve_with(nlp, "stride");
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_NEAR(r.objective, 17.0140173, 1e-6);
  EXPECT_EQ(r.linear_solver.name, "stride");
  EXPECT_GT(r.linear_solver.factorizations, 0);
  EXPECT_GE(r.linear_solver.solves, r.linear_solver.factorizations);
}

TEST(StrideLinearSolver, TheEqualityQpConvergesLikeWithMumps) {
  testing::DenseNlp a = testing::equality_qp();
  testing::DenseNlp b = testing::equality_qp();
  const SolveResult ours = solve_with(a, "stride");
  const SolveResult theirs = solve_with(b, "mumps");
  ASSERT_TRUE(ours.converged()) << ours.message;
  ASSERT_TRUE(theirs.converged()) << theirs.message;
  ASSERT_EQ(ours.x.size(), theirs.x.size());
  for (std::size_t i = 0; i < ours.x.size(); ++i) EXPECT_NEAR(ours.x[i], theirs.x[i], 1e-7) << i;
  EXPECT_GT(ours.linear_solver.factorizations, 0);
  EXPECT_EQ(theirs.linear_solver.name, "mumps");
  EXPECT_EQ(theirs.linear_solver.factorizations, -1);        // MUMPS is not counted by us
  EXPECT_EQ(theirs.linear_solver.factorization_wall_s, -1);  // nor timed by Ipopt
  EXPECT_GT(theirs.linear_solver.backsolve_wall_s, 0);
}

TEST(StrideLinearSolver, ThePrrAtN40ConvergesFromTheNaiveGuess) {
  problem::ProblemConfig c;
  c.N = 40;
  problem::CollocationNlp nlp(c);
  const SolveResult r = solve_with(nlp, "stride");
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_LE(r.constraint_violation, 1e-6);
  EXPECT_GT(r.linear_solver.factorizations, r.iterations);  // at least one per iteration
  EXPECT_GT(r.linear_solver.factorization_wall_s, 0);
}

TEST(StrideLinearSolver, SeveralSolvesInARowEachUseTheirOwnFactorizations) {
  // Each solve has its own session: a second solve must not find the first one's solvers.
  for (int rep = 0; rep < 3; ++rep) {
    testing::DenseNlp nlp = testing::hs71();
    const SolveResult r = solve_with(nlp, "stride");
    ASSERT_TRUE(r.converged()) << rep << ": " << r.message;
  }
}

TEST(StrideLinearSolver, SolvesSharingAnAnalysisCacheReuseTheSymbolicPhaseOfTheirPattern) {
  // The second solve of the same NLP finds the first one's solvers in the cache: every
  // analysis it asks for is served from there, and since the kept trees were chosen on the same
  // first matrices, its iterates are the first solve's, bit for bit. A solve on another grid
  // finds nothing to reuse; a solve without a cache keeps and finds nothing.
  problem::ProblemConfig c;
  c.N = 40;
  SolveOptions o;
  o.options["linear_solver"] = std::string("stride");
  o.options["max_iter"] = std::int64_t{60};
  o.analysis_cache = make_analysis_cache();
  const auto solve = [&](int N, const SolveOptions& options) {
    problem::ProblemConfig config = c;
    config.N = N;
    problem::CollocationNlp nlp(config);
    return make_ipopt_solver()->solve(nlp, options);
  };
  const SolveResult first = solve(40, o);
  const SolveResult second = solve(40, o);
  const SolveResult other_grid = solve(30, o);
  SolveOptions no_cache = o;
  no_cache.analysis_cache = nullptr;
  const SolveResult alone = solve(40, no_cache);
  ASSERT_GE(first.linear_solver.analyses, 1);
  EXPECT_EQ(first.linear_solver.analyses_reused, 0);
  EXPECT_EQ(second.linear_solver.analyses, first.linear_solver.analyses);
  EXPECT_EQ(second.linear_solver.analyses_reused, second.linear_solver.analyses);
  EXPECT_EQ(second.iterations, first.iterations);
  EXPECT_EQ(second.x, first.x);
  EXPECT_EQ(second.objective, first.objective);
  EXPECT_EQ(other_grid.linear_solver.analyses_reused, 0);
  EXPECT_EQ(alone.linear_solver.analyses_reused, 0);
  EXPECT_EQ(alone.x, first.x);  // a fresh solve: the same path as the first
}

TEST(StrideLinearSolver, MumpsIgnoresTheAnalysisCache) {
  testing::DenseNlp nlp = testing::hs71();
  SolveOptions o;
  o.options["linear_solver"] = std::string("mumps");
  o.analysis_cache = make_analysis_cache();
  const SolveResult r = make_ipopt_solver()->solve(nlp, o);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_EQ(r.linear_solver.analyses, -1);
  EXPECT_EQ(r.linear_solver.analyses_reused, -1);
}

TEST(StrideLinearSolver, Ma57ByNameAndUnknownSolversAreRefusedWithTheAllowedValues) {
  for (const std::string name : {"ma57", "pardiso_of_my_own"}) {
    testing::DenseNlp nlp = testing::hs71();
    const SolveResult r = solve_with(nlp, name);
    EXPECT_EQ(r.status, SolveStatus::kInvalidOption) << name;
    EXPECT_NE(r.message.find("linear_solver"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("stride"), std::string::npos) << r.message;
  }
}

TEST(StrideLinearSolver, TheKktMatricesCanBeWatched) {
  testing::DenseNlp nlp = testing::hs71();
  SolveOptions o;
  o.options["linear_solver"] = std::string("stride");
  int seen = 0, n = 0;
  o.on_kkt_matrix = [&](const KktMatrix& m) {
    ++seen;
    n = m.n;
    EXPECT_EQ(m.rows.size(), m.values.size());
  };
  const SolveResult r = make_ipopt_solver()->solve(nlp, o);
  ASSERT_TRUE(r.converged());
  EXPECT_EQ(seen, r.linear_solver.factorizations);
  EXPECT_GE(n, 4 + 2);  // 4 variables and 2 constraints, at least
}

TEST(StrideLinearSolver, ANestedSessionGivesTheThreadBackToTheOuterOne) {
  using ipopt_linear_solver::Session;
  Session outer({}, nullptr);
  EXPECT_TRUE(outer.serves_this_thread());
  {
    Session inner({}, nullptr);
    EXPECT_TRUE(inner.serves_this_thread());
    EXPECT_FALSE(outer.serves_this_thread());
  }
  ASSERT_TRUE(outer.serves_this_thread()) << "the inner session left the thread to nobody";
  std::vector<int> irn{1, 2, 2}, jcn{1, 1, 2}, keep(3), ifact(3);
  std::vector<double> a{2, 1, -2};
  ASSERT_EQ(ipopt_linear_solver::ma57_analyse_for_test(2, irn, jcn, keep), 0);
  EXPECT_EQ(ipopt_linear_solver::ma57_factorize_for_test(2, a, keep, ifact), 0);
}

TEST(StrideLinearSolver, AnalysingAPatternAgainReleasesTheSolversItReplaces) {
  // Ipopt analyses its restoration system anew at every entry into restoration, with a new
  // KEEP: the old solvers of that pattern can no longer be reached and must not pile up. The
  // first of a pattern stays (the analysis cache receives it at the end), and the newest.
  ipopt_linear_solver::Session session({}, nullptr);
  const std::vector<int> irn{1, 2, 2, 3, 3}, jcn{1, 1, 2, 2, 3};
  const std::vector<double> values{4, 1, 3, 1, -2};
  std::vector<std::vector<int>> keeps;
  for (int k = 0; k < 40; ++k) {
    std::vector<int> keep(3), ifact(3);
    std::vector<double> a = values;
    ASSERT_EQ(ipopt_linear_solver::ma57_analyse_for_test(3, irn, jcn, keep), 0);
    ASSERT_EQ(ipopt_linear_solver::ma57_factorize_for_test(3, a, keep, ifact), 0);
    keeps.push_back(keep);
  }
  EXPECT_EQ(session.live_solvers(), 2u);
  EXPECT_EQ(session.report().analyses, 40);
  // Another pattern is a solver of its own.
  const std::vector<int> irn2{1, 2}, jcn2{1, 2};
  std::vector<int> keep2(3), ifact(3);
  ASSERT_EQ(ipopt_linear_solver::ma57_analyse_for_test(2, irn2, jcn2, keep2), 0);
  EXPECT_EQ(session.live_solvers(), 3u);
  // A released handle is refused (MA57's error), the first and the newest still factorize.
  std::vector<double> a = values;
  EXPECT_EQ(ipopt_linear_solver::ma57_factorize_for_test(3, a, keeps[5], ifact), -1);
  EXPECT_EQ(ipopt_linear_solver::ma57_factorize_for_test(3, a, keeps.front(), ifact), 0);
  EXPECT_EQ(ipopt_linear_solver::ma57_factorize_for_test(3, a, keeps.back(), ifact), 0);
}

}  // namespace
}  // namespace stride::backends

namespace stride::backends {
namespace {

TEST(StrideLinearSolver, TheZeroPivotToleranceIsAnOptionAndReachesTheFactorization) {
  // stride_zero_pivot_tolerance is stride's, not Ipopt's: read by the adapter, checked against
  // its range, and used by every factorization of the solve. At 1e-2 pivots that are merely
  // small count as zero, and Ipopt is told the matrix is singular.
  problem::ProblemConfig c;
  c.N = 12;
  problem::CollocationNlp nlp(c);
  SolveOptions o;
  o.options["max_iter"] = std::int64_t{40};
  const SolveResult plain = make_ipopt_solver()->solve(nlp, o);
  o.options["stride_zero_pivot_tolerance"] = 1e-2;
  const SolveResult coarse = make_ipopt_solver()->solve(nlp, o);
  EXPECT_GT(coarse.linear_solver.singular, plain.linear_solver.singular);
  for (const OptionValue& bad :
       {OptionValue{0.5}, OptionValue{-1.0}, OptionValue{std::string("x")}}) {
    o.options["stride_zero_pivot_tolerance"] = bad;
    const SolveResult r = make_ipopt_solver()->solve(nlp, o);
    EXPECT_EQ(r.status, SolveStatus::kInvalidOption);
    EXPECT_NE(r.message.find("[0, 0.01]"), std::string::npos) << r.message;
  }
}

}  // namespace
}  // namespace stride::backends
