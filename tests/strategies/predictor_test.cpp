// The secant predictor of a continuation (Stage::predict), against a scripted solver: what each
// stage is started from and with which options, when a prediction is retried from the plain
// start and when it is not made at all; and which NLP each solve runs on (one recording per
// grid). No optimisation runs here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <optional>
#include <set>

#include "stride/problem/transcription.hpp"
#include "stride/strategies/auto_strategy.hpp"
#include "stride/strategies/continuation.hpp"
#include "stride/strategies/grid_transfer.hpp"

namespace stride::strategies {
namespace {

// Solves nothing: records each call's start and options and answers with the next scripted
// outcome (default: converged at the point it was started from).
class ScriptedSolver : public backends::Solver {
 public:
  explicit ScriptedSolver(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  backends::SolverCapabilities capabilities() const override {
    return {.multiplier_warm_start = true, .barrier = true, .iteration_limits = true};
  }

  struct Answer {
    backends::SolveStatus status = backends::SolveStatus::kConverged;
    std::vector<double> x;  // empty: the start
    double objective = 1;
  };
  std::deque<Answer> script;

  struct Call {
    std::vector<double> start;
    backends::OptionMap options;
    std::optional<std::int64_t> iteration_cap;  // the leash, a solver-neutral request
    std::optional<std::int64_t> iteration_limit;
    std::optional<backends::ProgressGuard> progress_guard;
    double kappa = 0;
    int N = 0;
    const problem::Nlp* nlp = nullptr;
  };
  std::vector<Call> calls;

  backends::SolveResult solve(problem::Nlp& nlp, const backends::SolveOptions& o) override {
    Call call;
    const auto initial = nlp.initial_point();
    call.start =
        o.warm_start ? o.warm_start->x : std::vector<double>(initial.begin(), initial.end());
    call.options = o.defaults;  // what the backend applies: the defaults, then the options
    for (const auto& [key, value] : o.options) call.options[key] = value;
    call.iteration_cap = o.iteration_cap;
    call.iteration_limit = o.iteration_limit;
    call.progress_guard = o.progress_guard;
    call.nlp = &nlp;
    if (const auto* c = dynamic_cast<const problem::CollocationNlp*>(&nlp)) {
      call.kappa = c->config().contact.kappa;
      call.N = c->config().N;
    }
    calls.push_back(call);
    Answer a;
    if (!script.empty()) {
      a = script.front();
      script.pop_front();
    }
    backends::SolveResult r;
    r.backend = name_;
    r.status = a.status;
    r.x = a.x.empty() ? call.start : a.x;
    r.objective = a.objective;
    r.iterations = 1;
    return r;
  }

 private:
  std::string name_;
};

problem::ProblemConfig small() {
  problem::ProblemConfig c;
  c.N = 12;
  return c;
}

// Stages on one grid with kappa / 2^(k/3), k = from .. 0 (vhat the other way), all predicted.
std::vector<Stage> tightening(const problem::ProblemConfig& t, int from) {
  std::vector<Stage> stages;
  for (int k = from; k >= 0; --k) {
    Stage s{"k" + std::to_string(k), t, {}};
    const double relax = std::pow(2.0, k / 3.0);
    s.config.contact.kappa = t.contact.kappa / relax;
    s.config.contact.vhat = t.contact.vhat * relax;
    s.predict = true;
    stages.push_back(s);
  }
  return stages;
}

double q_of(const problem::Layout& lay, const std::vector<double>& x, std::size_t k,
            std::size_t i) {
  return x[lay.q(k, i)];
}

TEST(Predictor, StartsFromTheSecantClippedToTheBoundsWithTheForcesFromTheModel) {
  const problem::ProblemConfig t = small();
  const std::vector<Stage> stages = tightening(t, 2);
  const problem::Layout lay(t);
  // Two solutions differing in the hip angle: the third stage extrapolates one step further
  // (equal steps in log(kappa / vhat): theta = 1); near its bound the result is clipped.
  std::vector<double> x1 = problem::naive_guess(stages[0].config), x2 = x1;
  const double top = std::numbers::pi / 2;
  for (std::size_t k = 1; k < lay.intervals(); ++k) {
    x1[lay.q(k, 1)] = 0.5;
    x2[lay.q(k, 1)] = 0.6;
  }
  x1[lay.q(3, 1)] = top - 0.03;
  x2[lay.q(3, 1)] = top - 0.01;
  ScriptedSolver solver("fake");
  solver.script = {{backends::SolveStatus::kConverged, x1},
                   {backends::SolveStatus::kConverged, x2}};
  const StrategyResult r = run_continuation(stages, solver, WarmStartMode::kPrimal);
  ASSERT_EQ(solver.calls.size(), 3u);
  ASSERT_EQ(r.stages.size(), 3u);
  EXPECT_FALSE(r.stages[1].predicted);  // one solution on the grid: nothing to extrapolate
  EXPECT_TRUE(r.stages[2].predicted);
  const std::vector<double>& start = solver.calls[2].start;
  for (std::size_t k = 1; k < lay.intervals(); ++k) {
    if (k == 3) continue;
    EXPECT_NEAR(q_of(lay, start, k, 1), 0.7, 1e-12) << k;
  }
  EXPECT_DOUBLE_EQ(q_of(lay, start, 3, 1), top);  // top + 0.01 clipped
  // The contact laws hold exactly at the predicted point.
  std::vector<double> projected = start;
  strategies::project_contact_forces(stages[2].config, projected);
  EXPECT_EQ(projected, start);
  EXPECT_NE(start[lay.fn(0, 0)], x2[lay.fn(0, 0)]);
  // The leash is a solver-neutral request: the strategy names no backend option.
  EXPECT_EQ(solver.calls[2].iteration_cap, 8);
  EXPECT_EQ(solver.calls[2].options.count("max_iter"), 0u);
}

// The backend applies the smaller of the leash and a stage's own limit (tested on Ipopt in
// tests/backends/ipopt_test.cpp); here: the strategy passes both on.
TEST(Predictor, ThePredictedSolveIsOnALeashBesideTheStagesOwnLimit) {
  const problem::ProblemConfig t = small();
  std::vector<Stage> stages = tightening(t, 3);
  stages[3].options.options["max_iter"] = std::int64_t{3};
  ScriptedSolver solver("ipopt");
  run_continuation(stages, solver, WarmStartMode::kPrimal);
  ASSERT_EQ(solver.calls.size(), 4u);
  EXPECT_FALSE(solver.calls[1].iteration_cap);  // not predicted
  EXPECT_EQ(solver.calls[2].iteration_cap, 8);
  EXPECT_EQ(solver.calls[3].iteration_cap, 8);
  EXPECT_EQ(std::get<std::int64_t>(solver.calls[3].options.at("max_iter")), 3);
}

TEST(Predictor, AFailedPredictionIsRetriedPlainAndEndsPredictingForTheChain) {
  const problem::ProblemConfig t = small();
  const std::vector<Stage> stages = tightening(t, 3);
  ScriptedSolver solver("ipopt");
  solver.script = {{}, {}, {backends::SolveStatus::kMaxIterations, {}}};
  std::vector<std::string> announced;
  const StrategyResult r = run_continuation(stages, solver, WarmStartMode::kPrimal, {},
                                            [&](const Stage& s) { announced.push_back(s.label); });
  ASSERT_EQ(r.stages.size(), 5u);
  EXPECT_EQ(r.stages[2].label, "k1-predicted");
  EXPECT_TRUE(r.stages[2].predicted);
  EXPECT_EQ(r.stages[3].label, "k1");
  EXPECT_FALSE(r.stages[3].predicted);
  EXPECT_FALSE(r.stages[4].predicted);          // k0 would have a secant, but the path bent at k1
  EXPECT_FALSE(solver.calls[3].iteration_cap);  // the retry runs unleashed
  EXPECT_EQ(announced, (std::vector<std::string>{"k3", "k2", "k1-predicted", "k1", "k0"}));
  EXPECT_TRUE(r.converged());
}

TEST(Predictor, AStopOrATimeLimitIsNotRetried) {
  for (const auto status :
       {backends::SolveStatus::kTimeLimit, backends::SolveStatus::kInterrupted}) {
    const problem::ProblemConfig t = small();
    const std::vector<Stage> stages = tightening(t, 2);
    ScriptedSolver solver("ipopt");
    solver.script = {{}, {}, {status, {}}};
    const StrategyResult r = run_continuation(stages, solver, WarmStartMode::kPrimal);
    ASSERT_EQ(r.stages.size(), 3u) << backends::status_name(status);
    EXPECT_EQ(r.stages[2].label, "k0-predicted");
    EXPECT_EQ(r.stages[2].result.status, status);
    EXPECT_FALSE(r.converged());
  }
}

TEST(Predictor, NoPredictionWhenTheStagesDifferInMoreThanTheRelaxation) {
  const problem::ProblemConfig t = small();
  std::vector<Stage> stages = tightening(t, 2);
  stages[2].config.weights.control = 2.0;
  ScriptedSolver solver("ipopt");
  const StrategyResult r = run_continuation(stages, solver, WarmStartMode::kPrimal);
  ASSERT_EQ(r.stages.size(), 3u);
  EXPECT_FALSE(r.stages[2].predicted);
  EXPECT_FALSE(solver.calls[2].iteration_cap);
  // Nor when the relaxation does not change.
  stages = tightening(t, 2);
  stages[2].config.contact = stages[1].config.contact;
  ScriptedSolver again("ipopt");
  EXPECT_FALSE(run_continuation(stages, again, WarmStartMode::kPrimal).stages[2].predicted);
}

TEST(Predictor, AnAbandonedPredictionInRunAutosGuardedChainIsNoReasonToFallBack) {
  ScriptedSolver solver("ipopt");
  // smooth1..5, the regrid, the first tightening step, then the first predicted one fails.
  solver.script.resize(7);
  solver.script.push_back({backends::SolveStatus::kMaxIterations, {}});
  const StrategyResult r = run_auto(small(), solver, WarmStartMode::kPrimal);
  ASSERT_TRUE(r.converged());
  std::vector<std::string> labels;
  for (const auto& s : r.stages) labels.push_back(s.label);
  EXPECT_NE(std::find(labels.begin(), labels.end(), "try-stage4-predicted"), labels.end());
  EXPECT_EQ(std::find(labels.begin(), labels.end(), "stage1"), labels.end());  // no fallback
  EXPECT_EQ(r.answer().label, "try-stage11");
}

TEST(Predictor, AFallbackThatGoesAstrayIsRescuedFromKappaOver4) {
  const problem::ProblemConfig t = small();
  ScriptedSolver solver("ipopt");
  const backends::SolveStatus max_it = backends::SolveStatus::kMaxIterations;
  // smooth1 fails: the fallback from kappa/8. Its coarse solve, the regrid and the first step
  // converge; the second step fails from its prediction and again from the plain start.
  solver.script = {{max_it, {}}, {}, {}, {}, {max_it, {}}, {max_it, {}}};
  std::vector<std::string> announced;
  const StrategyResult r = run_auto(t, solver, WarmStartMode::kPrimal, {},
                                    [&](const Stage& s) { announced.push_back(s.label); });
  std::vector<std::string> labels;
  for (const auto& s : r.stages) labels.push_back(s.label);
  ASSERT_GE(labels.size(), 7u);
  EXPECT_EQ(std::vector<std::string>(labels.begin(), labels.begin() + 6),
            (std::vector<std::string>{"smooth1", "stage1", "stage2", "stage3", "stage4-predicted",
                                      "stage4"}));
  EXPECT_EQ(solver.calls[3].iteration_limit, 500);  // the first step: the schedule's own guard
  EXPECT_EQ(solver.calls[5].iteration_limit, 60);   // later steps: gone astray past 60
  // The rescue: the whole schedule again from a cold kappa/4 start on the coarse grid.
  EXPECT_EQ(labels[6], "rescue-stage1");
  EXPECT_EQ(solver.calls[6].N, 10);
  EXPECT_DOUBLE_EQ(solver.calls[6].kappa, t.contact.kappa / 4);
  EXPECT_FALSE(solver.calls[6].iteration_limit);    // a cold start keeps the spec's limit
  EXPECT_EQ(solver.calls[7].iteration_limit, 500);  // unguarded beyond the schedule's own
  EXPECT_EQ(r.answer().label, "rescue-stage8");
  EXPECT_DOUBLE_EQ(r.answer().config.contact.kappa, t.contact.kappa);
  EXPECT_EQ(r.answer().config.N, t.N);
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(announced.size(), labels.size());  // every solve is announced and reported
}

TEST(Predictor, OnlyTheSmoothStartIsWatchedForProgress) {
  ScriptedSolver solver("ipopt");
  solver.script = {{backends::SolveStatus::kMaxIterations, {}}};  // smooth1 is abandoned
  const StrategyResult r = run_auto(small(), solver, WarmStartMode::kPrimal);
  ASSERT_TRUE(r.converged());
  ASSERT_GE(solver.calls.size(), 2u);
  EXPECT_EQ(solver.calls[0].iteration_limit, 140);
  ASSERT_TRUE(solver.calls[0].progress_guard);
  EXPECT_EQ(solver.calls[0].progress_guard->iterations, 70);
  EXPECT_DOUBLE_EQ(solver.calls[0].progress_guard->primal_infeasibility, 1.0);
  for (std::size_t i = 1; i < solver.calls.size(); ++i)
    EXPECT_FALSE(solver.calls[i].progress_guard) << r.stages[i].label;
  EXPECT_EQ(r.stages[1].label, "stage1");  // then the fallback, as after any failed smooth start
}

TEST(Predictor, AFallbackWhoseStepsStayShortIsNotRescued) {
  ScriptedSolver solver("ipopt");
  solver.script = {{backends::SolveStatus::kMaxIterations, {}}};  // only smooth1 fails
  const StrategyResult r = run_auto(small(), solver, WarmStartMode::kPrimal);
  ASSERT_TRUE(r.converged());
  for (const auto& s : r.stages) EXPECT_FALSE(s.label.starts_with("rescue-")) << s.label;
  EXPECT_EQ(r.answer().label, "stage11");
}

TEST(Predictor, AutoOnASmallGridAlsoSolvesDirectlyAndKeepsTheLowerObjective) {
  // At or below kAutoAlwaysDirectN intervals the chain (smooth1..5, the regrid, ten tightening
  // steps) is followed by the target from the naive guess; the lower converged objective wins.
  const problem::ProblemConfig t = small();
  ASSERT_LE(t.N, kAutoAlwaysDirectN);
  for (const double direct_objective : {0.5, 2.0}) {
    ScriptedSolver solver("ipopt");
    solver.script.resize(15);  // the chain's solves converge with objective 1
    solver.script.push_back({backends::SolveStatus::kConverged, {}, direct_objective});
    const StrategyResult r = run_auto(t, solver, WarmStartMode::kPrimal);
    ASSERT_EQ(r.stages.size(), 16u);
    EXPECT_EQ(r.stages.back().label, "direct");
    EXPECT_EQ(solver.calls.back().start, problem::naive_guess(t));  // a cold start
    EXPECT_FALSE(solver.calls.back().iteration_limit);              // under the spec's limit,
    // capped at a budget: kAutoDirectIterationBudget times the chain's 15 iterations
    EXPECT_EQ(solver.calls.back().iteration_cap, kAutoDirectIterationBudget * 15);
    EXPECT_TRUE(r.converged());
    if (direct_objective < 1) {
      EXPECT_EQ(r.answer().label, "direct");
      EXPECT_FALSE(r.answer_index);
    } else {
      EXPECT_EQ(r.answer().label, "try-stage11");
      EXPECT_EQ(r.answer_index, 14u);
    }
    EXPECT_NE(r.answer_note.find("at most"), std::string::npos) << r.answer_note;
  }
}

TEST(Predictor, AutoSolvesDirectlyWhereItsChainsObjectiveGrewOrItFailed) {
  problem::ProblemConfig t;
  t.N = kAutoAlwaysDirectN + 20;  // no direct solve unless the chain calls for one
  ASSERT_GT(t.N, kAutoAlwaysDirectN);
  const backends::SolveStatus ok = backends::SolveStatus::kConverged;
  {  // J at most 3x that of the coarse end (smooth5): no direct solve
    ScriptedSolver solver("ipopt");
    solver.script.resize(15);
    solver.script[14].objective = kAutoAstrayObjectiveGrowth;  // the target, 3x smooth5's
    const StrategyResult r = run_auto(t, solver, WarmStartMode::kPrimal);
    EXPECT_EQ(r.stages.size(), 15u);
    EXPECT_EQ(r.answer().label, "try-stage11");
    EXPECT_TRUE(r.answer_note.empty());
  }
  {  // grown past it: the direct solve, lower, is the answer
    ScriptedSolver solver("ipopt");
    solver.script.resize(15);
    solver.script[14].objective = 3.5;
    solver.script.push_back({ok, {}, 0.9});
    const StrategyResult r = run_auto(t, solver, WarmStartMode::kPrimal);
    ASSERT_EQ(r.stages.size(), 16u);
    EXPECT_EQ(r.answer().label, "direct");
    EXPECT_NE(r.answer_note.find("rose 3.5x"), std::string::npos) << r.answer_note;
    EXPECT_FALSE(solver.calls.back().iteration_cap);  // a chain gone astray: no budget
  }
  {  // past it at the regrid only, back down at the target: the branch was left all the same
    ScriptedSolver solver("ipopt");
    solver.script.resize(15);
    solver.script[5].objective = 3.5;  // try-stage2, the first on the target grid
    solver.script.push_back({ok, {}, 2.0});
    const StrategyResult r = run_auto(t, solver, WarmStartMode::kPrimal);
    ASSERT_EQ(r.stages.size(), 16u);
    EXPECT_EQ(r.stages[5].label, "try-stage2");
    EXPECT_EQ(r.answer().label, "try-stage11");  // 1 against the direct solve's 2
    EXPECT_EQ(r.answer_index, 14u);
  }
  {  // grown past it, the direct solve fails: the chain's target stays the answer
    ScriptedSolver solver("ipopt");
    solver.script.resize(15);
    solver.script[14].objective = 3.5;
    solver.script.push_back({backends::SolveStatus::kMaxIterations, {}, 0.1});
    const StrategyResult r = run_auto(t, solver, WarmStartMode::kPrimal);
    ASSERT_EQ(r.stages.size(), 16u);
    EXPECT_EQ(r.answer().label, "try-stage11");
    EXPECT_TRUE(r.converged());
  }
  {  // no chain reaches the target: smooth1 fails, then the fallback's target, from its
     // prediction and from the plain start; the direct solve converges and is the answer
    ScriptedSolver solver("ipopt");
    const backends::SolveStatus max_it = backends::SolveStatus::kMaxIterations;
    solver.script = {{max_it, {}}};         // smooth1
    solver.script.resize(11);               // the fallback's stage1..10
    solver.script.push_back({max_it, {}});  // stage11-predicted
    solver.script.push_back({max_it, {}});  // stage11
    solver.script.push_back({ok, {}, 0.7});
    const StrategyResult r = run_auto(t, solver, WarmStartMode::kPrimal);
    ASSERT_EQ(r.stages.size(), 14u);
    EXPECT_EQ(r.stages[12].label, "stage11");
    EXPECT_EQ(r.answer().label, "direct");
    EXPECT_TRUE(r.converged());
    EXPECT_NE(r.answer_note.find("did not reach the target"), std::string::npos) << r.answer_note;
  }
}

TEST(Predictor, AutoOnALargeGridSolvesTheTargetDirectly) {
  // Above kAutoLargestContinuationN intervals continuation costs more than it saves: one solve,
  // the target itself from the naive guess, under the spec's own limits.
  problem::ProblemConfig large;
  large.N = strategies::kAutoLargestContinuationN + 1;
  ScriptedSolver solver("ipopt");
  std::vector<std::string> announced;
  const StrategyResult r = run_auto(large, solver, WarmStartMode::kPrimal, {},
                                    [&](const Stage& s) { announced.push_back(s.label); });
  ASSERT_EQ(solver.calls.size(), 1u);
  EXPECT_EQ(solver.calls[0].N, large.N);
  EXPECT_DOUBLE_EQ(solver.calls[0].kappa, large.contact.kappa);
  EXPECT_FALSE(solver.calls[0].iteration_limit);
  ASSERT_EQ(r.stages.size(), 1u);
  EXPECT_EQ(r.stages[0].label, "single");
  EXPECT_EQ(announced, std::vector<std::string>{"single"});
  EXPECT_TRUE(r.converged());
  // At the bound itself the schedule runs, from its smooth coarse start on N / 4.
  problem::ProblemConfig bound = large;
  bound.N = strategies::kAutoLargestContinuationN;
  ScriptedSolver scheduled("ipopt");
  run_auto(bound, scheduled, WarmStartMode::kPrimal);
  ASSERT_GT(scheduled.calls.size(), 1u);
  EXPECT_EQ(scheduled.calls[0].N, bound.N / 4);
}

/// Record once: all of auto's chains (the smooth try, the fallback, the rescue) and its direct
/// solve run on one recording per grid, and the caller's pool holds them afterwards (the app
/// writes the stages' outputs from it).
TEST(Predictor, AutoRecordsEachGridOnceAcrossItsChainsAndItsDirectSolve) {
  const problem::ProblemConfig t = small();  // N = 12 <= kAutoAlwaysDirectN: a direct solve too
  ScriptedSolver solver("ipopt");
  const backends::SolveStatus max_it = backends::SolveStatus::kMaxIterations;
  // As in the rescue test: smooth1 fails, the fallback goes astray, the rescue converges.
  solver.script = {{max_it, {}}, {}, {}, {}, {max_it, {}}, {max_it, {}}};
  problem::RecordingPool pool;
  const StrategyResult r = run_auto(t, solver, WarmStartMode::kPrimal, {}, {}, nullptr, &pool);
  ASSERT_TRUE(r.converged());
  ASSERT_EQ(r.stages.back().label, "direct");
  EXPECT_EQ(pool.size(), 2u);  // N = 10 and N = 12
  std::set<const problem::Nlp*> nlps;
  for (const auto& call : solver.calls) nlps.insert(call.nlp);
  EXPECT_EQ(nlps.size(), 2u);
  EXPECT_EQ(solver.calls.back().nlp, &pool.get(t));  // the direct solve: the chain's recording
  EXPECT_EQ(&pool.get(t), &pool.get(t));
}

TEST(Predictor, StagesOnOneGridRunOnOneRecordingAndItsSetUpIsCounted) {
  const problem::ProblemConfig t = small();
  std::vector<Stage> stages = tightening(t, 2);  // three stages on N = 12
  Stage finer{"finer", t, {}};
  finer.config.N = 24;
  Stage steeper = finer;
  steeper.label = "steeper";
  steeper.config.slope = 0.2;
  stages.push_back(finer);
  stages.push_back(steeper);
  ScriptedSolver solver("scripted");
  const StrategyResult r = run_continuation(stages, solver, WarmStartMode::kIpopt);
  ASSERT_EQ(solver.calls.size(), 5u);
  EXPECT_EQ(solver.calls[1].nlp, solver.calls[0].nlp);
  EXPECT_EQ(solver.calls[2].nlp, solver.calls[0].nlp);
  EXPECT_NE(solver.calls[3].nlp, solver.calls[0].nlp);  // another grid: recorded anew
  EXPECT_EQ(solver.calls[4].nlp, solver.calls[3].nlp);  // another slope: a parameter
  for (std::size_t i = 0; i < stages.size(); ++i) {
    EXPECT_EQ(solver.calls[i].kappa, stages[i].config.contact.kappa) << i;  // reconfigured
    EXPECT_EQ(solver.calls[i].N, stages[i].config.N) << i;
  }
  // The scripted solves take no time: what the result counts is the set-up.
  double setup = 0;
  for (const StageResult& s : r.stages) {
    EXPECT_GE(s.setup_cpu_s, 0) << s.label;
    setup += s.setup_cpu_s;
  }
  EXPECT_GT(r.stages[0].setup_cpu_s, 0);
  EXPECT_GT(r.stages[0].setup_s, 0);
  EXPECT_DOUBLE_EQ(r.cpu_s(), setup);
}

TEST(Predictor, TheAutoScheduleFromKappaOver4TightensIn2ToThe1Over3Steps) {
  const problem::ProblemConfig t = small();
  const std::vector<Stage> s = auto_schedule(t, {}, 4);
  ASSERT_EQ(s.size(), 8u);  // coarse, regrid at kappa/4, kappa/3.17 .. kappa/1.26, the target
  EXPECT_EQ(s[0].config.N, 10);
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double relax = i + 1 < s.size() ? 4 / std::pow(2.0, (i - 1) / 3.0) : 1.0;
    EXPECT_NEAR(s[i].config.contact.kappa, t.contact.kappa / relax, 1e-9) << i;
    EXPECT_EQ(s[i].config.N, t.N);
  }
  EXPECT_EQ(auto_schedule(t, {}, 8).size(), 11u);
  EXPECT_EQ(auto_schedule(t, {}, 1).size(), 2u);  // the coarse start and the target
  EXPECT_THROW(auto_schedule(t, {}, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace stride::strategies
