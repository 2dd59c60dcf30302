// The secant predictor of a continuation (Stage::predict), against a scripted solver: what each
// stage is started from and with which options, when a prediction is retried from the plain
// start and when it is not made at all. No optimisation runs here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <optional>

#include "stride/problem/transcription.hpp"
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
  };
  std::deque<Answer> script;

  struct Call {
    std::vector<double> start;
    backends::OptionMap options;
    std::optional<std::int64_t> iteration_cap;  // the leash, a solver-neutral request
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
  EXPECT_EQ(labels.back(), "try-stage11");
}

}  // namespace
}  // namespace stride::strategies
