// What a continuation hands each stage: a start of the stage's own size whatever grid it came
// from (a user's warm start of another N, a stage of another N), and only the multipliers the
// last solver returned. No optimisation runs here.

#include <gtest/gtest.h>

#include <stdexcept>

#include "stride/problem/transcription.hpp"
#include "stride/strategies/continuation.hpp"

namespace stride::strategies {
namespace {

// Converges at its start and returns constraint multipliers but no bound multipliers — what
// the Ceres backend returns; records every start it was given.
class LambdaOnlySolver : public backends::Solver {
 public:
  std::string name() const override { return "lambda-only"; }
  backends::SolverCapabilities capabilities() const override {
    return {.multiplier_warm_start = true};
  }
  std::vector<backends::WarmStart> starts;
  std::vector<std::size_t> sizes;
  backends::SolveResult solve(problem::Nlp& nlp, const backends::SolveOptions& o) override {
    starts.push_back(o.warm_start ? *o.warm_start : backends::WarmStart{});
    sizes.push_back(nlp.num_variables());
    backends::SolveResult r;
    r.backend = name();
    r.status = backends::SolveStatus::kConverged;
    const auto x0 = nlp.initial_point();
    r.x = o.warm_start && !o.warm_start->x.empty() ? o.warm_start->x
                                                   : std::vector<double>(x0.begin(), x0.end());
    r.lambda.assign(nlp.num_constraints(), 0.5);
    return r;
  }
};

std::vector<Stage> coarse_to_fine() {
  problem::ProblemConfig c;
  c.N = 12;
  Stage a{"coarse", c, {}};
  c.N = 24;
  Stage b{"fine", c, {}};
  b.physical_transfer = true;
  return {a, b};
}

/// Regression: a continuation on Ceres in the default warm-start mode interpolated the empty
/// bound multipliers and stopped with an internal error.
TEST(Transfer, MultipliersMoveOnlyWhenTheSolverReturnedThem) {
  for (const WarmStartMode mode :
       {WarmStartMode::kPrimal, WarmStartMode::kPrimalDual, WarmStartMode::kIpopt}) {
    LambdaOnlySolver solver;
    const StrategyResult r = run_continuation(coarse_to_fine(), solver, mode);
    ASSERT_EQ(r.stages.size(), 2u) << mode_name(mode);
    EXPECT_TRUE(r.converged());
    const backends::WarmStart& second = solver.starts[1];
    EXPECT_EQ(second.x.size(), solver.sizes[1]);
    EXPECT_TRUE(second.z_lower.empty());
    EXPECT_TRUE(second.z_upper.empty());
    const problem::Layout fine(coarse_to_fine()[1].config);
    EXPECT_EQ(second.lambda.size(), mode == WarmStartMode::kPrimal ? 0u : fine.num_constraints());
  }
}

/// Regression: a warm start read onto the target grid was copied into a coarser first stage's
/// buffer ("double free or corruption").
TEST(Transfer, AStartOnAnotherGridIsMovedOntoTheFirstStagesGrid) {
  problem::ProblemConfig file_grid;
  file_grid.N = 30;
  const StartPoint start{problem::Layout(file_grid), problem::naive_guess(file_grid)};
  LambdaOnlySolver solver;
  const StrategyResult r =
      run_continuation(coarse_to_fine(), solver, WarmStartMode::kPrimal, &start);
  ASSERT_EQ(r.stages.size(), 2u);
  ASSERT_EQ(solver.starts.size(), 2u);
  EXPECT_EQ(solver.starts[0].x.size(), solver.sizes[0]);
  EXPECT_EQ(solver.starts[1].x.size(), solver.sizes[1]);
}

TEST(Transfer, AStartWhoseSizeDoesNotMatchItsLayoutOrTheModelIsRefused) {
  problem::ProblemConfig c;
  c.N = 30;
  StartPoint wrong_size{problem::Layout(c), std::vector<double>(10, 0.0)};
  LambdaOnlySolver solver;
  EXPECT_THROW(run_continuation(coarse_to_fine(), solver, WarmStartMode::kPrimal, &wrong_size),
               std::invalid_argument);
  problem::ProblemConfig other;
  other.model = problem::cart_double_pendulum();
  other.N = 30;
  StartPoint other_model{problem::Layout(other),
                         std::vector<double>(problem::Layout(other).num_variables(), 0.0)};
  EXPECT_THROW(run_continuation(coarse_to_fine(), solver, WarmStartMode::kPrimal, &other_model),
               std::invalid_argument);
  EXPECT_TRUE(solver.starts.empty());  // nothing was solved from them
}

}  // namespace
}  // namespace stride::strategies
