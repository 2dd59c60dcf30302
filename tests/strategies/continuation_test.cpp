// Strategies: two-stage and longer continuations on small instances, the warm start between
// stages, the warm-start modes.

#include "stride/strategies/continuation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "stride/problem/transcription.hpp"
#include "stride/strategies/auto_strategy.hpp"
#include "stride/strategies/grid_transfer.hpp"

namespace stride::strategies {
namespace {

problem::ProblemConfig target(int N) {
  problem::ProblemConfig c;
  c.N = N;
  return c;
}

TEST(Continuation, TwoStageOnASmallInstanceConvergesAndItsWarmStartRespectsTheBounds) {
  const problem::ProblemConfig t = target(40);
  const auto stages = two_stage(t, 20, t.contact.kappa / 2, 2 * t.contact.vhat);
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0].config.N, 20);
  EXPECT_DOUBLE_EQ(stages[0].config.contact.kappa, 5e3);
  EXPECT_DOUBLE_EQ(stages[0].config.contact.vhat, 1e-2);
  auto solver = backends::make_ipopt_solver();
  const StrategyResult r = run_continuation(stages, *solver, WarmStartMode::kPrimal);
  ASSERT_EQ(r.stages.size(), 2u);
  ASSERT_TRUE(r.stages[0].result.converged()) << r.stages[0].result.message;
  ASSERT_TRUE(r.converged()) << r.stages[1].result.message;
  EXPECT_LE(r.stages[1].result.constraint_violation, 1e-6);
  EXPECT_EQ(r.iterations(), r.stages[0].result.iterations + r.stages[1].result.iterations);

  // The warm start stage 2 received: stage 1's solution on the fine grid, inside the bounds.
  problem::CollocationNlp fine(t);
  problem::CollocationNlp coarse(stages[0].config);
  const auto x = strategies::interpolate(coarse.layout(), r.stages[0].result.x, fine.layout());
  EXPECT_LE(backends::bound_violation(x, fine.variable_lower(), fine.variable_upper()), 0.0);
  std::printf("two-stage N' = 20 -> N = 40: %d + %d iterations, objective %.5f\n",
              r.stages[0].result.iterations, r.stages[1].result.iterations,
              r.stages[1].result.objective);
}

// The physical transfer's multiplier scaling against the multipliers the finer grid really
// has: solve N = 80, refine to N = 160 and solve again (same smooth contact), then compare the
// sizes of the N = 160 multipliers with the N = 80 ones moved across. The comparison means
// something only if the fine solve stays on the coarse one's branch, so that is checked first:
// from N = 50 the fine solve can leave it (J 0.82 -> 0.64 once the N = 50 factorization took
// another tree), and its multipliers are then another solution's.
TEST(Continuation, RefinedMultipliersMatchTheFineGridsWhereTheTransferScalesThem) {
  problem::ProblemConfig coarse = target(80);
  coarse.contact.kappa /= 8;
  coarse.contact.vhat *= 8;
  problem::ProblemConfig fine = coarse;
  fine.N = 160;
  std::vector<Stage> stages{{"coarse", coarse, {}}, {"fine", fine, {}}};
  stages[1].physical_transfer = true;
  auto solver = backends::make_ipopt_solver();
  const StrategyResult r = run_continuation(stages, *solver, WarmStartMode::kPrimalDual);
  ASSERT_TRUE(r.stages[0].result.converged()) << r.stages[0].result.message;
  ASSERT_TRUE(r.converged()) << r.stages[1].result.message;
  ASSERT_NEAR(r.stages[1].result.objective, r.stages[0].result.objective,
              0.05 * r.stages[0].result.objective)
      << "the fine solve left the coarse one's branch";
  const problem::Layout from(coarse), to(fine);
  const std::vector<double> moved =
      strategies::interpolate_constraints(from, r.stages[0].result.lambda, to);
  const std::vector<double>& truth = r.stages[1].result.lambda;
  // Root mean square of one kind of row (defects or contact laws) of a multiplier vector.
  auto rms = [&](const std::vector<double>& lambda, bool defects) {
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t row = 0; row < lambda.size(); ++row) {
      if ((row % to.constraints_per_stage() < 2 * to.dof()) != defects) continue;
      sum += lambda[row] * lambda[row];
      ++count;
    }
    return std::sqrt(sum / static_cast<double>(count));
  };
  const double defect_ratio = rms(truth, true) / rms(moved, true);
  const double contact_ratio = rms(truth, false) / rms(moved, false);
  std::printf(
      "N = 80 -> 160 (h halved): defect multipliers x %.3f, contact-law ones x %.3f (J %.5f in "
      "%d iterations, then %.5f in %d)\n",
      defect_ratio, contact_ratio, r.stages[0].result.objective, r.stages[0].result.iterations,
      r.stages[1].result.objective, r.stages[1].result.iterations);
  // Costates keep their size; the h-weighted rows halve with h.
  EXPECT_NEAR(defect_ratio, 1.0, 0.3);
  EXPECT_NEAR(contact_ratio, 0.5, 0.15);
}

TEST(Continuation, AChainOfThreeStagesConverges) {
  const problem::ProblemConfig t = target(40);
  std::vector<Stage> stages(3, Stage{"", t, {}});
  stages[0].label = "coarse";
  stages[0].config.N = 20;
  stages[0].config.contact.kappa = t.contact.kappa / 4;
  stages[0].config.contact.vhat = 4 * t.contact.vhat;
  stages[1].label = "middle";
  stages[1].config.N = 30;
  stages[1].config.contact.kappa = t.contact.kappa / 2;
  stages[1].config.contact.vhat = 2 * t.contact.vhat;
  stages[2].label = "target";
  auto solver = backends::make_ipopt_solver();
  std::vector<std::string> seen;
  const StrategyResult r = run_continuation(stages, *solver, WarmStartMode::kPrimalDual, {},
                                            [&](const Stage& s) { seen.push_back(s.label); });
  EXPECT_EQ(seen, (std::vector<std::string>{"coarse", "middle", "target"}));
  ASSERT_EQ(r.stages.size(), 3u) << backends::status_name(r.stages.back().result.status) << ": "
                                 << r.stages.back().result.message;
  EXPECT_TRUE(r.converged()) << r.stages.back().result.message;
  EXPECT_EQ(r.stages.back().result.x.size(), problem::Layout(t).num_variables());
}

TEST(Continuation, StagesOnOneGridShareTheSymbolicPhaseUnlessTheCallerGaveACache) {
  // The chain's own cache: the second stage on the grid reuses the first one's analysis. A
  // cache the caller put in a stage's options is used instead, so a later chain can reuse it.
  const problem::ProblemConfig t = target(30);
  std::vector<Stage> stages(2, Stage{"", t, {}});
  stages[0].config.contact.kappa = t.contact.kappa / 2;
  stages[0].config.contact.vhat = 2 * t.contact.vhat;
  auto solver = backends::make_ipopt_solver();
  const StrategyResult r = run_continuation(stages, *solver, WarmStartMode::kIpopt);
  ASSERT_EQ(r.stages.size(), 2u);
  EXPECT_EQ(r.stages[0].result.linear_solver.analyses_reused, 0);
  EXPECT_GE(r.stages[1].result.linear_solver.analyses_reused, 1);
  const std::shared_ptr<backends::AnalysisCache> cache = backends::make_analysis_cache();
  std::vector<Stage> one{stages[1]};
  one[0].options.analysis_cache = cache;
  EXPECT_EQ(run_continuation(one, *solver, WarmStartMode::kPrimal)
                .stages[0]
                .result.linear_solver.analyses_reused,
            0);
  EXPECT_GE(run_continuation(one, *solver, WarmStartMode::kPrimal)
                .stages[0]
                .result.linear_solver.analyses_reused,
            1);
}

TEST(Continuation, EveryWarmStartModeRuns) {
  const problem::ProblemConfig t = target(30);
  const auto stages = two_stage(t, 15, t.contact.kappa / 2, 2 * t.contact.vhat);
  auto solver = backends::make_ipopt_solver();
  for (auto mode : {WarmStartMode::kPrimal, WarmStartMode::kPrimalDual, WarmStartMode::kIpopt}) {
    const StrategyResult r = run_continuation(stages, *solver, mode);
    EXPECT_TRUE(r.converged()) << mode_name(mode) << ": " << r.stages.back().result.message;
    std::printf("mode %-12s stage 2: %d iterations\n", std::string(mode_name(mode)).c_str(),
                r.stages.back().result.iterations);
  }
}

TEST(Continuation, AFailedFirstStageEndsTheChain) {
  problem::ProblemConfig t = target(30);
  std::vector<Stage> stages = two_stage(t, 15, t.contact.kappa, t.contact.vhat);
  stages[0].options.options["max_iter"] = std::int64_t{2};
  auto solver = backends::make_ipopt_solver();
  const StrategyResult r = run_continuation(stages, *solver, WarmStartMode::kPrimal);
  EXPECT_EQ(r.stages.size(), 1u);
  EXPECT_TRUE(r.stopped_early);
  EXPECT_FALSE(r.converged());
}

TEST(Continuation, AStageThatMayFailHandsOverTheLastConvergedSolution) {
  const problem::ProblemConfig t = target(30);
  std::vector<Stage> stages(3, Stage{"", t, {}});
  stages[0].config.N = 15;
  stages[1].options.options["max_iter"] = std::int64_t{1};
  stages[1].may_fail = true;
  auto solver = backends::make_ipopt_solver();
  const StrategyResult r = run_continuation(stages, *solver, WarmStartMode::kIpopt);
  ASSERT_EQ(r.stages.size(), 3u);
  EXPECT_FALSE(r.stopped_early);
  EXPECT_FALSE(r.stages[1].result.converged());
  EXPECT_TRUE(r.converged()) << r.stages.back().result.message;
}

// Three stages on one grid tightening kappa by 2^(1/3) (vhat the other way); the third may
// start from the secant prediction of the first two.
std::vector<Stage> tightening_chain(const problem::ProblemConfig& t) {
  std::vector<Stage> stages;
  for (int k = 2; k >= 0; --k) {
    Stage s{"k" + std::to_string(k), t, {}};
    const double relax = std::pow(2.0, k / 3.0);
    s.config.contact.kappa = t.contact.kappa / relax;
    s.config.contact.vhat = t.contact.vhat * relax;
    stages.push_back(s);
  }
  stages.back().predict = true;
  return stages;
}

TEST(Continuation, APredictedStageConvergesToTheSameSolutionAsAPlainOne) {
  const problem::ProblemConfig t = target(30);
  std::vector<Stage> plain = tightening_chain(t);
  plain.back().predict = false;
  auto solver = backends::make_ipopt_solver();
  const StrategyResult a = run_continuation(plain, *solver, WarmStartMode::kIpopt);
  std::vector<Stage> predicted = tightening_chain(t);
  predicted.back().predict_max_iterations = 100;
  const StrategyResult b = run_continuation(predicted, *solver, WarmStartMode::kIpopt);
  ASSERT_TRUE(a.converged()) << a.stages.back().result.message;
  ASSERT_TRUE(b.converged()) << b.stages.back().result.message;
  ASSERT_EQ(b.stages.size(), 3u);  // the prediction was good enough: no second solve
  EXPECT_EQ(b.stages.back().label, "k0");
  EXPECT_NEAR(b.stages.back().result.objective, a.stages.back().result.objective, 1e-6);
  EXPECT_LE(b.stages.back().result.constraint_violation, 1e-6);
  std::printf("kappa step 2^(1/3) at N = 30: %d iterations plain, %d predicted\n",
              a.stages.back().result.iterations, b.stages.back().result.iterations);
}

TEST(Continuation, APredictionThatDoesNotConvergeInItsLeashIsRetriedFromThePlainStart) {
  const problem::ProblemConfig t = target(30);
  std::vector<Stage> stages = tightening_chain(t);
  stages.back().predict_max_iterations = 1;  // no stage converges in one iteration
  auto solver = backends::make_ipopt_solver();
  std::vector<std::string> seen;
  const StrategyResult r = run_continuation(stages, *solver, WarmStartMode::kIpopt, {},
                                            [&](const Stage& s) { seen.push_back(s.label); });
  ASSERT_EQ(r.stages.size(), 4u);
  EXPECT_EQ(r.stages[2].label, "k0-predicted");
  EXPECT_EQ(r.stages[2].result.iterations, 1);
  EXPECT_FALSE(r.stages[2].result.converged());
  EXPECT_EQ(r.stages[3].label, "k0");
  EXPECT_TRUE(r.converged()) << r.stages.back().result.message;
  EXPECT_FALSE(r.stopped_early);
  EXPECT_EQ(seen.size(), r.stages.size());  // both solves announced
  // Both attempts count.
  int total = 0;
  for (const auto& s : r.stages) total += s.result.iterations;
  EXPECT_EQ(r.iterations(), total);
}

TEST(Continuation, NoPredictionAcrossGrids) {
  // The stage before the predicted one is on another grid: it starts from the interpolation.
  const problem::ProblemConfig t = target(30);
  std::vector<Stage> stages = tightening_chain(t);
  stages[1].config.N = 20;
  stages.back().predict_max_iterations = 1;  // a prediction would fail and show up as a stage
  auto solver = backends::make_ipopt_solver();
  const StrategyResult r = run_continuation(stages, *solver, WarmStartMode::kIpopt);
  ASSERT_EQ(r.stages.size(), 3u);
  EXPECT_TRUE(r.converged()) << r.stages.back().result.message;
}

TEST(Continuation, TheAutoScheduleGoesFromCoarseAndSmoothToTheTarget) {
  const problem::ProblemConfig t = target(40);
  const std::vector<Stage> stages = auto_schedule(t);
  ASSERT_EQ(stages.size(), 11u);
  EXPECT_EQ(stages[0].config.N, 10);
  EXPECT_DOUBLE_EQ(stages[0].config.contact.kappa, t.contact.kappa / 8);
  EXPECT_DOUBLE_EQ(stages[0].config.contact.vhat, t.contact.vhat * 8);
  for (std::size_t i = 1; i < stages.size(); ++i) {
    EXPECT_EQ(stages[i].config.N, 40) << i;
    // From kappa/8 to kappa by factors of 2^(1/3), vhat the other way.
    const double relax = std::pow(2.0, 3.0 - static_cast<double>(i - 1) / 3.0);
    EXPECT_NEAR(stages[i].config.contact.kappa, t.contact.kappa / relax, 1e-9) << i;
    EXPECT_NEAR(stages[i].config.contact.vhat, t.contact.vhat * relax, 1e-15) << i;
  }
  EXPECT_DOUBLE_EQ(stages.back().config.contact.kappa, t.contact.kappa);
  for (std::size_t i = 0; i < stages.size(); ++i) {
    EXPECT_TRUE(stages[i].physical_transfer);
    EXPECT_EQ(stages[i].may_fail, i + 1 < stages.size());
    EXPECT_EQ(stages[i].warm.iteration_limit.has_value(), i + 1 < stages.size());
    // Predicted: the tightening steps from the second on (the first one's two predecessors,
    // the coarse stage and the regrid, are on different grids).
    EXPECT_EQ(stages[i].predict, i >= 3) << i;
  }
  auto solver = backends::make_ipopt_solver();
  const StrategyResult r = run_continuation(stages, *solver, WarmStartMode::kIpopt);
  // Every stage once, plus the predicted attempts that were abandoned for a plain start.
  std::vector<std::string> solved;
  for (const auto& s : r.stages) {
    if (!s.label.ends_with("-predicted")) solved.push_back(s.label);
  }
  ASSERT_EQ(solved.size(), 11u);
  EXPECT_EQ(solved.back(), stages.back().label);
  EXPECT_TRUE(r.converged()) << r.stages.back().result.message;
  EXPECT_LE(r.stages.back().result.constraint_violation, 1e-6);
  std::printf("auto N = 40: %d iterations in %zu solves, objective %.5f\n", r.iterations(),
              r.stages.size(), r.stages.back().result.objective);
  // A tiny target grid has no coarser one to start from.
  EXPECT_EQ(auto_schedule(target(8)).size(), 10u);
}

TEST(Continuation, RunAutoTriesTheSmoothStartFirstAndAlwaysEndsOnTheTarget) {
  const problem::ProblemConfig t = target(40);
  auto solver = backends::make_ipopt_solver();
  std::vector<std::string> seen;
  const StrategyResult r = run_auto(t, *solver, WarmStartMode::kIpopt, {},
                                    [&](const Stage& s) { seen.push_back(s.label); });
  ASSERT_GE(r.stages.size(), 15u);
  EXPECT_EQ(seen.front(), "smooth1");
  EXPECT_EQ(r.stages.front().config.N, 10);
  EXPECT_DOUBLE_EQ(r.stages.front().config.contact.kappa, t.contact.kappa / 32);
  const StageResult& last = r.answer();
  EXPECT_EQ(last.config.N, 40);
  EXPECT_DOUBLE_EQ(last.config.contact.kappa, t.contact.kappa);
  EXPECT_DOUBLE_EQ(last.config.contact.vhat, t.contact.vhat);
  EXPECT_TRUE(r.converged()) << last.result.message;
  EXPECT_EQ(r.stages.size(), seen.size());  // every stage run is reported
  // One analysis cache for the whole run: every stage after the first on its grid, in any of
  // the chains, takes its linear solver's symbolic phase from an earlier stage; a direct solve
  // is the single stage's, with its own.
  std::set<int> grids;
  for (const StageResult& s : r.stages) {
    const backends::LinearSolverReport& ls = s.result.linear_solver;
    EXPECT_EQ(ls.name, "stride") << s.label;
    if (s.label == "direct") {
      EXPECT_EQ(ls.analyses_reused, 0);
      continue;
    }
    if (grids.count(s.config.N)) {
      EXPECT_GE(ls.analyses_reused, 1) << s.label;
    } else {
      EXPECT_EQ(ls.analyses_reused, 0) << s.label;
    }
    grids.insert(s.config.N);
  }
  std::printf("run_auto N = 40: %zu stages, %d iterations, objective %.5f\n", r.stages.size(),
              r.iterations(), last.result.objective);
}

/// A solver that converges from any warm start, and from the naive guess only at the smoothest
/// contact given (kappa <= `cold_kappa`): a backend for which the kappa/8 start is too stiff.
class SmoothStartOnlySolver final : public backends::Solver {
 public:
  explicit SmoothStartOnlySolver(double cold_kappa) : cold_kappa_(cold_kappa) {}
  std::string name() const override { return "ceres"; }
  backends::SolveResult solve(problem::Nlp& nlp, const backends::SolveOptions& o) override {
    const auto& c = dynamic_cast<problem::CollocationNlp&>(nlp).config();
    backends::SolveResult r;
    r.backend = name();
    const bool cold = !o.warm_start;
    r.status = cold && c.contact.kappa > cold_kappa_ ? backends::SolveStatus::kStalled
                                                     : backends::SolveStatus::kConverged;
    r.x.assign(nlp.initial_point().begin(), nlp.initial_point().end());
    r.objective = 1;
    return r;
  }

 private:
  double cold_kappa_;
};

TEST(Continuation, OnTheCoarsestGridAutoTriesTheSmoothStartThereWhenThePlainScheduleFails) {
  // N = 10 is the coarsest grid: no coarse stage to put the smooth start on.
  const problem::ProblemConfig t = target(10);
  SmoothStartOnlySolver solver(t.contact.kappa / 32);
  std::vector<std::string> seen;
  const StrategyResult r = run_auto(t, solver, WarmStartMode::kPrimalDual, {},
                                    [&](const Stage& s) { seen.push_back(s.label); });
  // The plain schedule first (stage1, kappa/8 from the naive guess, fails and so does every
  // later stage, cold), then the smooth chain on the target grid, whose kappa/8 end replaces
  // the plain schedule's first stage, tightened to the target.
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), "stage1");
  const auto smooth = std::find(seen.begin(), seen.end(), "smooth1");
  ASSERT_NE(smooth, seen.end());
  EXPECT_EQ(std::find(seen.begin(), seen.end(), "try-stage1"), seen.end());
  for (const StageResult& st : r.stages) EXPECT_EQ(st.config.N, 10) << st.label;
  ASSERT_TRUE(r.converged());
  EXPECT_DOUBLE_EQ(r.answer().config.contact.kappa, t.contact.kappa);
  EXPECT_EQ(r.answer().label.rfind("try-", 0), 0u) << r.answer().label;
  // A backend whose plain schedule reaches the target does only that (and the direct solve).
  SmoothStartOnlySolver easy(INFINITY);
  seen.clear();
  const StrategyResult plain = run_auto(t, easy, WarmStartMode::kPrimalDual, {},
                                        [&](const Stage& s) { seen.push_back(s.label); });
  EXPECT_TRUE(plain.converged());
  EXPECT_EQ(std::find(seen.begin(), seen.end(), "smooth1"), seen.end());
}

/// A solver that converges cold only up to a slope of `cold_slope`, and warm only up to
/// `max_raise` above the slope of its last converged solve: a backend that stalls on a steep
/// slope from the naive guess and follows a slope that is raised gently.
class GentleSlopeSolver final : public backends::Solver {
 public:
  GentleSlopeSolver(double cold_slope, double max_raise)
      : cold_slope_(cold_slope), max_raise_(max_raise) {}
  std::string name() const override { return "ceres"; }
  backends::SolveResult solve(problem::Nlp& nlp, const backends::SolveOptions& o) override {
    const double slope = dynamic_cast<problem::CollocationNlp&>(nlp).config().slope;
    const bool ok = o.warm_start ? slope <= last_ + max_raise_ + 1e-12 : slope <= cold_slope_;
    if (ok) last_ = slope;
    backends::SolveResult r;
    r.backend = name();
    r.status = ok ? backends::SolveStatus::kConverged : backends::SolveStatus::kStalled;
    r.x.assign(nlp.initial_point().begin(), nlp.initial_point().end());
    r.objective = 1;
    return r;
  }

 private:
  double cold_slope_, max_raise_, last_ = -INFINITY;
};

TEST(Continuation, WhereEveryChainFailsOnASlopeAutoComesFromGentlerGround) {
  problem::ProblemConfig t = target(12);
  t.slope = std::numbers::pi / 15;
  GentleSlopeSolver solver(0.5 * t.slope, 0.2 * t.slope);
  std::vector<std::string> seen;
  const StrategyResult r = run_auto(t, solver, WarmStartMode::kPrimalDual, {},
                                    [&](const Stage& s) { seen.push_back(s.label); });
  ASSERT_TRUE(r.converged());
  EXPECT_EQ(r.answer().label, "slope100");
  EXPECT_DOUBLE_EQ(r.answer().config.slope, t.slope);
  EXPECT_DOUBLE_EQ(r.answer().config.contact.kappa, t.contact.kappa);
  EXPECT_NE(r.answer_note.find("gentler ground"), std::string::npos) << r.answer_note;
  // Half the slope through auto's own chains, then +25 % (too much: halved), 62.5, 75, ...
  const auto at = [&](const std::string& label) {
    return std::find(seen.begin(), seen.end(), label);
  };
  ASSERT_NE(at("slope50-smooth1"), seen.end()) << ::testing::PrintToString(seen);
  ASSERT_NE(at("direct"), seen.end());
  EXPECT_LT(at("direct"), at("slope50-smooth1"));  // the last resort comes last
  std::vector<std::string> steps;
  for (const std::string& l : seen) {
    if (l.rfind("slope", 0) == 0 && l.find("-stage") == std::string::npos &&
        l.find("-smooth") == std::string::npos && l.find("-try") == std::string::npos &&
        l.find("-rescue") == std::string::npos && l.find("-direct") == std::string::npos) {
      steps.push_back(l);
    }
  }
  EXPECT_EQ(steps,
            (std::vector<std::string>{"slope75", "slope63", "slope75-2", "slope88", "slope100"}));
  EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()).size(), seen.size())
      << "every stage has a label of its own";

  // A backend that solves the target directly never leaves it; on flat ground there is no
  // gentler ground to go to.
  GentleSlopeSolver strong(INFINITY, INFINITY);
  seen.clear();
  EXPECT_TRUE(run_auto(t, strong, WarmStartMode::kPrimalDual, {}, [&](const Stage& s) {
                seen.push_back(s.label);
              }).converged());
  for (const std::string& l : seen) EXPECT_NE(l.rfind("slope", 0), 0u) << l;
  problem::ProblemConfig flat = target(12);
  flat.slope = 0;
  GentleSlopeSolver never(-1, 0);
  seen.clear();
  EXPECT_FALSE(run_auto(flat, never, WarmStartMode::kPrimalDual, {}, [&](const Stage& s) {
                 seen.push_back(s.label);
               }).converged());
  for (const std::string& l : seen) EXPECT_NE(l.rfind("slope", 0), 0u) << l;
}

/// A solver that spends `burn_s` of CPU per solve, whatever it is asked, and remembers the time
/// limit each solve was given; it answers with the NLP's own start, converged.
class BurningSolver final : public backends::Solver {
 public:
  explicit BurningSolver(double burn_s) : burn_s_(burn_s) {}
  std::string name() const override { return "ipopt"; }  // its time limit: max_cpu_time
  backends::SolveResult solve(problem::Nlp& nlp, const backends::SolveOptions& o) override {
    // What Ipopt would hold: the smaller of the request and the options' own limit.
    const auto it = o.options.find("max_cpu_time");
    const double own = it == o.options.end() ? INFINITY : std::get<double>(it->second);
    const double limit = std::min(own, o.time_limit_s.value_or(INFINITY));
    limits.push_back(std::isinf(limit) ? -1 : limit);
    const double t0 = backends::thread_cpu_seconds();
    while (backends::thread_cpu_seconds() - t0 < burn_s_) {
    }
    backends::SolveResult r;
    r.backend = name();
    r.status = backends::SolveStatus::kConverged;
    r.x.assign(nlp.initial_point().begin(), nlp.initial_point().end());
    return r;
  }
  std::vector<double> limits;

 private:
  double burn_s_;
};

TEST(Continuation, AStrategysTimeBudgetIsSharedByItsStagesAndEndsTheChainWhenSpent) {
  std::vector<Stage> stages;
  for (int i = 0; i < 6; ++i) {
    Stage st{"s" + std::to_string(i), target(6), {}};
    st.options.options["max_cpu_time"] = 0.5;  // the options' own limit, above the budget
    st.options.cpu_deadline_s = backends::thread_cpu_seconds() + 0.1;
    stages.push_back(st);
  }
  BurningSolver solver(0.03);
  const StrategyResult r = run_continuation(stages, solver, WarmStartMode::kPrimal);
  // 0.1 s of budget, 0.03 s a solve (plus the set-up, slower under a sanitizer): at most four
  // solves start, each with what is left, then the stage with nothing left is not started and
  // the chain ends there.
  ASSERT_GE(solver.limits.size(), 1u);
  ASSERT_LE(solver.limits.size(), 4u);
  for (std::size_t i = 0; i < solver.limits.size(); ++i) {
    EXPECT_LE(solver.limits[i], 0.1 - 0.03 * static_cast<double>(i) + 1e-9) << i;
    if (i > 0) {
      EXPECT_LT(solver.limits[i], solver.limits[i - 1]);
    }
  }
  ASSERT_EQ(r.stages.size(), solver.limits.size() + 1);
  EXPECT_EQ(r.stages.back().result.status, backends::SolveStatus::kTimeLimit);
  EXPECT_EQ(r.stages.back().result.iterations, 0);
  EXPECT_FALSE(r.converged());
  // Without a budget, every stage runs with the options' own limit.
  BurningSolver free_solver(0.0);
  for (Stage& st : stages) st.options.cpu_deadline_s.reset();
  const StrategyResult all = run_continuation(stages, free_solver, WarmStartMode::kPrimal);
  EXPECT_TRUE(all.converged());
  EXPECT_EQ(free_solver.limits, std::vector<double>(6, 0.5));
}

TEST(Continuation, ModesParseByName) {
  EXPECT_EQ(parse_mode("primal"), WarmStartMode::kPrimal);
  EXPECT_EQ(parse_mode("primal-dual"), WarmStartMode::kPrimalDual);
  EXPECT_EQ(parse_mode("ipopt"), WarmStartMode::kIpopt);
  EXPECT_THROW(parse_mode("dual"), std::invalid_argument);
}

TEST(Interpolation, ConstraintMultipliersMoveLikeControls) {
  const problem::Layout coarse(3, 2, 1, 5), fine(3, 2, 1, 10);
  std::vector<double> lambda(coarse.num_constraints());
  for (std::size_t i = 0; i < lambda.size(); ++i) lambda[i] = static_cast<double>(i);
  const auto out = strategies::interpolate_constraints(coarse, lambda, fine);
  ASSERT_EQ(out.size(), fine.num_constraints());
  for (std::size_t k = 0; k < 10; ++k) {
    for (std::size_t r = 0; r < 8; ++r) EXPECT_EQ(out[k * 8 + r], lambda[(k / 2) * 8 + r]);
  }
  EXPECT_EQ(strategies::interpolate_constraints(coarse, lambda, coarse), lambda);
}

}  // namespace
}  // namespace stride::strategies
