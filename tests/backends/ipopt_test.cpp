// The Ipopt backend on the PRR problem and on small NLPs with known behaviour (and the Ceres
// adapter on the one whose objective is NaN in a region: how each reports a failed evaluation).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <thread>

#include "dense_nlp.hpp"
#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace stride::backends {
namespace {

problem::ProblemConfig small_prr() {
  problem::ProblemConfig c;
  c.N = 40;
  return c;
}

/// minimise (x0 - 3)^2 + (x1 + 1)^2 subject to x0 + x1 = 1; f is NaN where x0 > `nan_above`.
class TinyNlp final : public problem::Nlp {
 public:
  explicit TinyNlp(double nan_above = INFINITY) : nan_above_(nan_above) {
    jac_ = ad::SparsityPattern::from_entries(1, 2, {{0, 0}, {0, 1}});
    hess_ = ad::SparsityPattern::from_entries(2, 2, {{0, 0}, {1, 1}});
  }
  std::size_t num_variables() const override { return 2; }
  std::size_t num_constraints() const override { return 1; }
  std::span<const double> variable_lower() const override { return lo_; }
  std::span<const double> variable_upper() const override { return hi_; }
  std::span<const double> constraint_lower() const override { return g_; }
  std::span<const double> constraint_upper() const override { return g_; }
  std::span<const double> initial_point() const override { return x0_; }
  problem::EvalStatus objective(std::span<const double> x, double& f) override {
    f = x[0] > nan_above_ ? NAN : std::pow(x[0] - 3, 2) + std::pow(x[1] + 1, 2);
    problem::EvalStatus s;
    s.ok = std::isfinite(f);
    return s;
  }
  problem::EvalStatus gradient(std::span<const double> x, std::span<double> g) override {
    g[0] = 2 * (x[0] - 3);
    g[1] = 2 * (x[1] + 1);
    return {};
  }
  problem::EvalStatus constraints(std::span<const double> x, std::span<double> g) override {
    g[0] = x[0] + x[1];
    return {};
  }
  const ad::SparsityPattern& jacobian_pattern() const override { return jac_; }
  problem::EvalStatus jacobian(std::span<const double>, std::span<double> v) override {
    v[0] = v[1] = 1;
    return {};
  }
  const ad::SparsityPattern& hessian_pattern() const override { return hess_; }
  problem::EvalStatus hessian(std::span<const double>, double sigma, std::span<const double>,
                              std::span<double> v) override {
    v[0] = v[1] = 2 * sigma;
    return {};
  }
  std::string variable_name(std::size_t i) const override { return "x" + std::to_string(i); }
  std::string constraint_name(std::size_t) const override { return "sum"; }

 private:
  double nan_above_;
  std::vector<double> lo_{-10, -10}, hi_{10, 10}, g_{1.0}, x0_{0.0, 0.0};
  ad::SparsityPattern jac_, hess_;
};

TEST(Ipopt, SolvesASmallNlpExactly) {
  TinyNlp nlp;
  const SolveResult r = make_ipopt_solver()->solve(nlp, {});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_NEAR(r.x[0], 2.5, 1e-8);
  EXPECT_NEAR(r.x[1], -1.5, 1e-8);
  EXPECT_NEAR(r.lambda[0], 1.0, 1e-6);  // Ipopt's sign: grad f + lambda grad g = 0
  EXPECT_LE(r.iterations, 10);
}

TEST(Ipopt, FailedEvaluationsAreCountedAndReported) {
  TinyNlp nlp(1.0);  // the unconstrained Newton step lands in the NaN region
  SolveOptions o;
  o.options["max_iter"] = std::int64_t{30};
  const SolveResult r = make_ipopt_solver()->solve(nlp, o);
  EXPECT_GT(r.failed_evaluations, 0);
  EXPECT_FALSE(r.x.empty());
}

TEST(Ceres, FailedEvaluationsAreCountedAndNamedInTheMessage) {
  // Ceres retries a step whose evaluation failed and says only "evaluation failed"; the
  // message must still say where, even when the solve went on past it.
  TinyNlp nlp(1.0);  // the optimum (2.5, -1.5) lies in the NaN region
  const SolveResult r = make_ceres_solver()->solve(nlp, {});
  EXPECT_GT(r.failed_evaluations, 0);
  EXPECT_FALSE(r.last_failure.empty());
  EXPECT_NE(r.message.find("failed evaluation(s), the last: objective"), std::string::npos)
      << r.message;
  ASSERT_FALSE(r.x.empty());
  EXPECT_LE(r.x[0], 1.0 + 1e-9);  // the point returned is one that evaluated
}

TEST(Ipopt, RejectsAnUnknownOptionByName) {
  TinyNlp nlp;
  SolveOptions o;
  o.options["no_such_option"] = std::string("yes");
  const SolveResult r = make_ipopt_solver()->solve(nlp, o);
  EXPECT_EQ(r.status, SolveStatus::kInvalidOption);
  EXPECT_NE(r.message.find("no_such_option"), std::string::npos);
}

TEST(Ipopt, ReadsAnOptionFile) {
  const std::string path = ::testing::TempDir() + "stride_ipopt.opt";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("max_iter 2\n", f);
  std::fclose(f);
  problem::CollocationNlp nlp(small_prr());
  SolveOptions o;
  o.option_file = path;
  const SolveResult r = make_ipopt_solver()->solve(nlp, o);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations) << r.message;
  EXPECT_EQ(r.iterations, 2);
}

TEST(Ipopt, TheReferenceProblemConvergesFromTheNaiveGuessAtTheThreeSlopes) {
  // docs/problem.md: N = 200, the paper's slopes, the spec's solver settings.
  for (double slope : {M_PI / 30, M_PI / 60, M_PI / 15}) {
    problem::ProblemConfig c;
    c.slope = slope;
    problem::CollocationNlp nlp(c);
    const SolveResult r = make_ipopt_solver()->solve(nlp, {});
    EXPECT_TRUE(r.converged()) << "slope " << slope << ": " << r.message;
    EXPECT_LE(r.constraint_violation, 1e-6) << slope;
    std::printf("slope %.5f: %s, %d iterations, objective %.5f, %.1f s (evaluations %.2f s)\n",
                slope, r.message.c_str(), r.iterations, r.objective, r.timings.wall_s,
                r.timings.eval_wall_s());
  }
}

TEST(Ipopt, SmallPrrInstanceConvergesAndRespectsBounds) {
  problem::CollocationNlp nlp(small_prr());
  const SolveResult r = make_ipopt_solver()->solve(nlp, {});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_LE(r.constraint_violation, 1e-6);
  // The point Ipopt converged at, on its bounds relaxed by bound_relax_factor (1e-8).
  EXPECT_LE(r.bound_violation, 1e-7);
  EXPECT_GT(r.iterations, 5);
  EXPECT_GT(r.timings.hess.calls, 0);
  EXPECT_GT(r.timings.wall_s, r.timings.eval_wall_s());
  EXPECT_GT(r.objective, 0.0);
  std::printf("N = 40: %d iterations, objective %.6f, %.2f s wall (%.2f s evaluations)\n",
              r.iterations, r.objective, r.timings.wall_s, r.timings.eval_wall_s());
}

TEST(Ipopt, TheToleranceRequestIsItsTolAndTheOptionsWinOverIt) {
  // Hock-Schittkowski 71 from its standard start: a tol of 1e-1 ends it iterations earlier.
  testing::DenseNlp nlp = testing::hs71();
  const auto iterations = [&](std::optional<double> tolerance, OptionMap options) {
    SolveOptions o;
    o.tolerance = tolerance;
    o.options = std::move(options);
    const SolveResult r = make_ipopt_solver()->solve(nlp, o);
    EXPECT_TRUE(r.converged()) << status_name(r.status) << ": " << r.message;
    return r.iterations;
  };
  const int tight = iterations(std::nullopt, {});  // stride's own tol, 1e-8
  const int loose = iterations(1e-1, {});
  EXPECT_LT(loose, tight);
  EXPECT_EQ(iterations(1e-1, {{"tol", 1e-8}}), tight);  // the user's option wins
  EXPECT_TRUE(make_ipopt_solver()->capabilities().tolerance);
}

TEST(Ipopt, WarmStartFromItsOwnSolutionTakesAtMostThreeIterations) {
  problem::CollocationNlp nlp(small_prr());
  auto solver = make_ipopt_solver();
  const SolveResult first = solver->solve(nlp, {});
  ASSERT_TRUE(first.converged()) << first.message;
  WarmStart w{first.x, first.lambda, first.z_lower, first.z_upper};
  SolveOptions o;
  o.warm_start = &w;
  o.options["warm_start_bound_push"] = 1e-9;
  o.options["warm_start_slack_bound_push"] = 1e-9;
  o.options["warm_start_mult_bound_push"] = 1e-9;
  o.options["mu_init"] = 1e-9;
  const SolveResult again = solver->solve(nlp, o);
  ASSERT_TRUE(again.converged()) << again.message;
  EXPECT_LE(again.iterations, 3);
  EXPECT_NEAR(again.objective, first.objective, 1e-6 * std::fabs(first.objective));
}

TEST(Ipopt, TwoSolvesGiveIdenticalIterates) {
  auto solver = make_ipopt_solver();
  problem::CollocationNlp a(small_prr()), b(small_prr());
  std::vector<double> trace_a, trace_b;
  SolveOptions oa, ob;
  oa.on_iteration = [&](const IterationInfo& i) { trace_a.push_back(i.objective); };
  ob.on_iteration = [&](const IterationInfo& i) { trace_b.push_back(i.objective); };
  const SolveResult ra = solver->solve(a, oa);
  const SolveResult rb = solver->solve(b, ob);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(trace_a, trace_b);
  ASSERT_EQ(ra.x.size(), rb.x.size());
  EXPECT_EQ(0, std::memcmp(ra.x.data(), rb.x.data(), ra.x.size() * sizeof(double)));
}

TEST(Ipopt, AStopRequestEndsTheSolveWithTheLastIterate) {
  problem::CollocationNlp nlp(small_prr());
  std::atomic<bool> stop{false};
  SolveOptions o;
  o.stop = &stop;
  o.on_iteration = [&](const IterationInfo& i) {
    if (i.iteration >= 3) stop = true;
  };
  const SolveResult r = make_ipopt_solver()->solve(nlp, o);
  EXPECT_EQ(r.status, SolveStatus::kInterrupted);
  EXPECT_EQ(r.x.size(), nlp.num_variables());
  EXPECT_LE(r.iterations, 4);
}

}  // namespace
}  // namespace stride::backends

namespace stride::backends {
namespace {

// The solver-neutral requests strategies make (SolveOptions::iteration_limit, iteration_cap),
// as Ipopt applies them: the limit is a default the user's options override; the cap is the
// smaller of itself and any other limit.
TEST(Ipopt, IterationLimitIsADefaultAndTheCapTheSmallerOfAll) {
  const auto iterations = [](const SolveOptions& o) {
    problem::CollocationNlp nlp(small_prr());
    return make_ipopt_solver()->solve(nlp, o).iterations;
  };
  SolveOptions limit;
  limit.iteration_limit = 4;
  EXPECT_EQ(iterations(limit), 4);
  limit.options["max_iter"] = std::int64_t{6};  // the user's option wins over the guard
  EXPECT_EQ(iterations(limit), 6);
  SolveOptions cap;
  cap.iteration_cap = 3;
  cap.options["max_iter"] = std::int64_t{100};  // the cap wins over a larger explicit limit
  EXPECT_EQ(iterations(cap), 3);
  cap.options["max_iter"] = std::int64_t{2};  // and gives way to a smaller one
  EXPECT_EQ(iterations(cap), 2);
  const SolverCapabilities c = make_ipopt_solver()->capabilities();
  EXPECT_TRUE(c.multiplier_warm_start && c.barrier && c.iteration_limits);
}

// SolveOptions::progress_guard: a solve whose primal infeasibility has not once been at most the
// threshold by the guard's iteration ends there, as a spent budget (not as the user's stop); a
// guard the solve satisfies changes nothing.
TEST(Ipopt, AProgressGuardEndsASolveThatIsNotGettingFeasible) {
  problem::CollocationNlp nlp(small_prr());
  std::vector<double> infeasibility;
  SolveOptions plain;
  plain.on_iteration = [&](const IterationInfo& i) {
    infeasibility.push_back(i.primal_infeasibility);
  };
  const SolveResult free_run = make_ipopt_solver()->solve(nlp, plain);
  ASSERT_TRUE(free_run.converged()) << free_run.message;
  ASSERT_GT(infeasibility.size(), 6u);
  // At iteration 5, just below the least infeasibility of iterations 0..5: the guard trips.
  const double least = *std::min_element(infeasibility.begin(), infeasibility.begin() + 6);
  SolveOptions tight;
  tight.progress_guard = ProgressGuard{5, 0.5 * least};
  const SolveResult stopped = make_ipopt_solver()->solve(nlp, tight);
  EXPECT_EQ(stopped.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(stopped.iterations, 5);
  EXPECT_NE(stopped.message.find("progress guard"), std::string::npos) << stopped.message;
  EXPECT_EQ(stopped.x.size(), nlp.num_variables());
  // At the least infeasibility itself it does not.
  SolveOptions met;
  met.progress_guard = ProgressGuard{5, least};
  const SolveResult same = make_ipopt_solver()->solve(nlp, met);
  EXPECT_TRUE(same.converged()) << same.message;
  EXPECT_EQ(same.iterations, free_run.iterations);
  EXPECT_EQ(same.x, free_run.x);
}

// SolveOptions::deadline_s: the solve stops at the first iteration boundary from which one more
// iteration, as long as the longest so far, would end past the deadline (each iteration made
// 10 ms long here); a deadline it never nears changes nothing.
TEST(Ipopt, ADeadlineStopsBeforeAnIterationThatWouldNotFit) {
  problem::CollocationNlp nlp(small_prr());
  SolveOptions slow;
  slow.on_iteration = [](const IterationInfo&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  };
  slow.deadline_s = 0.035;
  const SolveResult r = make_ipopt_solver()->solve(nlp, slow);
  EXPECT_EQ(r.status, SolveStatus::kTimeLimit) << r.message;
  EXPECT_NE(r.message.find("deadline"), std::string::npos) << r.message;
  EXPECT_LE(r.iterations, 3);  // 0 where Ipopt's set-up alone nears the deadline (sanitizers)
  EXPECT_EQ(r.x.size(), nlp.num_variables());
  SolveOptions plain;
  const SolveResult free_run = make_ipopt_solver()->solve(nlp, plain);
  SolveOptions far;
  far.deadline_s = 1e6;
  const SolveResult same = make_ipopt_solver()->solve(nlp, far);
  ASSERT_TRUE(free_run.converged()) << free_run.message;
  EXPECT_EQ(same.status, free_run.status);
  EXPECT_EQ(same.iterations, free_run.iterations);
  EXPECT_EQ(same.x, free_run.x);
  EXPECT_TRUE(make_ipopt_solver()->capabilities().deadline);
}

TEST(Capabilities, OnlyWhatEachBackendDoes) {
  const SolverCapabilities slsqp = make_slsqp_solver()->capabilities();
  EXPECT_FALSE(slsqp.multiplier_warm_start || slsqp.barrier || slsqp.iteration_limits ||
               slsqp.deadline);
  const SolverCapabilities ceres = make_ceres_solver()->capabilities();
  EXPECT_TRUE(ceres.multiplier_warm_start);
  EXPECT_FALSE(ceres.barrier || ceres.iteration_limits || ceres.deadline);
}

}  // namespace
}  // namespace stride::backends
