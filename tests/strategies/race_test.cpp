// The portfolio race: decided by work, not by the clock (the winner the same whichever thread is
// quicker), losers stopped once they cannot win, the user's stop obeyed, errors carried back,
// and the real race's winner bit-identical to its entrant run alone.

#include "stride/strategies/race.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "stride/strategies/auto_strategy.hpp"

namespace stride::strategies {
namespace {

/// A solver for scripted entries, which never call it: only whether it may run beside itself.
class IdleSolver : public backends::Solver {
 public:
  explicit IdleSolver(bool concurrent) : concurrent_(concurrent) {}
  std::string name() const override { return "idle"; }
  backends::SolveResult solve(problem::Nlp&, const backends::SolveOptions&) override {
    throw std::logic_error("IdleSolver::solve");
  }
  bool concurrent_solves(const backends::SolveOptions&) const override { return concurrent_; }

 private:
  bool concurrent_;
};

std::function<std::unique_ptr<backends::Solver>()> idle(bool concurrent = true) {
  return [concurrent] { return std::make_unique<IdleSolver>(concurrent); };
}

/// An entry that announces one stage on `N` intervals, then runs `iterations` iterations (one
/// progress call each, `pause` apart), stopping when its stop flag says so, and converges if it
/// got to the end and `converges`; its one result's constraint violation is `violation`.
RaceEntry scripted(const std::string& name, int N, int iterations, bool converges,
                   std::chrono::microseconds pause = std::chrono::microseconds(0),
                   double violation = 0) {
  return {name, [=](backends::Solver&, const backends::SolveOptions& o,
                    const std::function<void(const Stage&)>& announce) {
            Stage st;
            st.label = name + "-stage";
            st.config.N = N;
            announce(st);
            StageResult r;
            r.label = st.label;
            r.config = st.config;
            r.result.status = converges ? backends::SolveStatus::kConverged
                                        : backends::SolveStatus::kMaxIterations;
            r.result.constraint_violation = violation;
            for (int k = 0; k < iterations; ++k) {
              std::this_thread::sleep_for(pause);
              o.on_iteration(backends::IterationInfo{.iteration = k});
              r.result.iterations = k + 1;
              if (o.stop && o.stop->load()) {
                r.result.status = backends::SolveStatus::kInterrupted;
                break;
              }
            }
            StrategyResult s;
            s.stages.push_back(r);
            return s;
          }};
}

TEST(Race, TheLeastWorkWinsEvenWhenItsThreadFinishesLast) {
  // "slow" needs 30 iterations at 2 ms each, "quick" 50 at none: quick ends first by the clock,
  // slow wins by work, on every run.
  for (int run = 0; run < 3; ++run) {
    const RaceResult r = race({scripted("quick", 200, 50, true),
                               scripted("slow", 200, 30, true, std::chrono::milliseconds(2))},
                              200, idle(), {});
    ASSERT_EQ(r.entrants.size(), 2u);
    EXPECT_EQ(r.won().name, "slow");
    EXPECT_EQ(r.winner, 1u);
    EXPECT_DOUBLE_EQ(r.entrants[1].work, 30);
    EXPECT_DOUBLE_EQ(r.entrants[0].work, 50);
    EXPECT_FALSE(r.entrants[1].stopped);
    EXPECT_TRUE(r.concurrent);
  }
}

TEST(Race, ALoserIsStoppedOnceItsWorkPassesTheWinners) {
  const RaceResult r = race({scripted("winner", 200, 10, true),
                             scripted("loser", 200, 100000, true, std::chrono::microseconds(50))},
                            200, idle(), {});
  EXPECT_EQ(r.won().name, "winner");
  const RaceEntrant& loser = r.entrants[1];
  EXPECT_TRUE(loser.stopped);
  EXPECT_GE(loser.work, 10);      // it ran until it could no longer win (a tie goes to the first)
  EXPECT_LT(loser.work, 100000);  // and not to its end
  EXPECT_EQ(loser.result.stages.back().result.status, backends::SolveStatus::kInterrupted);
  EXPECT_FALSE(r.entrants[0].stopped);
}

TEST(Race, ATieGoesToTheFirstEntrant) {
  for (int run = 0; run < 3; ++run) {
    const RaceResult r = race({scripted("first", 200, 20, true, std::chrono::microseconds(300)),
                               scripted("second", 200, 20, true)},
                              200, idle(), {});
    EXPECT_EQ(r.won().name, "first");
  }
}

TEST(Race, CoarseIterationsCountAsLessWork) {
  // 40 iterations on N = 50 weigh 40 (50 + 30) / (200 + 30) = 13.9 fine ones: they beat 20 fine.
  EXPECT_DOUBLE_EQ(race_iteration_work(200, 200), 1);
  EXPECT_NEAR(race_iteration_work(50, 200), 0.3478, 1e-4);
  const RaceResult r =
      race({scripted("fine", 200, 20, true), scripted("coarse", 50, 40, true)}, 200, idle(), {});
  EXPECT_EQ(r.won().name, "coarse");
  EXPECT_NEAR(r.entrants[1].work, 40 * 80.0 / 230.0, 1e-9);
}

TEST(Race, ASolverThatCannotRunBesideItselfRunsTheEntrantsInTurnToTheSameWinner) {
  const RaceResult r =
      race({scripted("winner", 200, 10, true), scripted("loser", 200, 100000, true)}, 200,
           idle(false), {});
  EXPECT_FALSE(r.concurrent);
  EXPECT_EQ(r.won().name, "winner");
  // In turn, the loser knows the winner's work from its first iteration: it stops exactly where
  // it could no longer win, at the winner's work (a tie goes to the first).
  EXPECT_TRUE(r.entrants[1].stopped);
  EXPECT_DOUBLE_EQ(r.entrants[1].work, 10);
  // And the least work still wins when it comes second.
  const RaceResult s = race({scripted("long", 200, 40, true), scripted("short", 200, 30, true)},
                            200, idle(false), {});
  EXPECT_EQ(s.won().name, "short");
}

TEST(Race, WhenNoneConvergesTheOneClosestToFeasibleStandsForIt) {
  const RaceResult r =
      race({scripted("far", 200, 5, false, {}, 1e-2), scripted("near", 200, 5, false, {}, 1e-6)},
           200, idle(), {});
  EXPECT_FALSE(r.won().result.converged());
  EXPECT_EQ(r.won().name, "near");
  EXPECT_FALSE(r.entrants[0].stopped);
  EXPECT_FALSE(r.entrants[1].stopped);
}

TEST(Race, TheUsersStopEndsEveryEntrant) {
  std::atomic<bool> stop{true};
  backends::SolveOptions o;
  o.stop = &stop;
  const RaceResult r =
      race({scripted("a", 200, 100000, true), scripted("b", 200, 100000, true)}, 200, idle(), o);
  for (const RaceEntrant& e : r.entrants) {
    EXPECT_EQ(e.result.stages.back().result.status, backends::SolveStatus::kInterrupted) << e.name;
    EXPECT_FALSE(e.stopped) << e.name;  // the user's stop, not the race's
    EXPECT_DOUBLE_EQ(e.work, 1) << e.name;
  }
}

TEST(Race, AnEntrantsErrorIsRethrownAndEndsTheOthers) {
  const RaceEntry throws{"throws",
                         [](backends::Solver&, const backends::SolveOptions&,
                            const std::function<void(const Stage&)>&) -> StrategyResult {
                           throw std::runtime_error("entrant failed");
                         }};
  EXPECT_THROW(race({scripted("long", 200, 100000000, true), throws}, 200, idle(), {}),
               std::runtime_error);
}

TEST(Race, ItsCallbacksHearEveryEntrantWithItsIndex) {
  std::vector<int> iterations(2, 0), stages(2, 0);
  RaceCallbacks cb;
  cb.on_stage_start = [&](std::size_t i, const Stage&) { ++stages.at(i); };
  cb.on_iteration = [&](std::size_t i, const backends::IterationInfo&) { ++iterations.at(i); };
  const RaceResult r =
      race({scripted("a", 200, 7, false), scripted("b", 200, 9, true)}, 200, idle(), {}, cb);
  EXPECT_EQ(stages, (std::vector<int>{1, 1}));
  EXPECT_EQ(iterations, (std::vector<int>{7, 9}));
  EXPECT_DOUBLE_EQ(r.cpu_s(), 0);  // scripted results carry no times
}

TEST(Race, TheRealRaceIsWonByAnEntrantWhoseResultIsBitIdenticalToItsOwnRun) {
  problem::ProblemConfig t;
  t.N = 40;
  const auto ipopt = [] { return backends::make_ipopt_solver(); };
  const RaceResult r = run_race(t, ipopt, WarmStartMode::kIpopt);
  ASSERT_EQ(r.entrants.size(), 2u);
  EXPECT_EQ(r.entrants[0].name, "auto");
  EXPECT_EQ(r.entrants[1].name, "kappa4");
  ASSERT_TRUE(r.won().result.converged());
  EXPECT_TRUE(r.concurrent);
  auto solver = backends::make_ipopt_solver();
  const StrategyResult alone = r.winner == 0 ? run_auto(t, *solver, WarmStartMode::kIpopt)
                                             : run_kappa4(t, *solver, WarmStartMode::kIpopt);
  const StrategyResult& won = r.won().result;
  ASSERT_EQ(won.stages.size(), alone.stages.size());
  for (std::size_t i = 0; i < won.stages.size(); ++i) {
    EXPECT_EQ(won.stages[i].label, alone.stages[i].label);
    EXPECT_EQ(won.stages[i].result.iterations, alone.stages[i].result.iterations);
  }
  EXPECT_EQ(won.stages.back().result.x, alone.stages.back().result.x);  // bit for bit
  EXPECT_GE(r.cpu_s(), won.cpu_s());
  // A loser that converged, or was stopped, got there with at least the winner's work.
  const RaceEntrant& loser = r.entrants[1 - r.winner];
  if (loser.stopped || loser.result.converged()) {
    EXPECT_GE(loser.work, r.won().work);
  }
  for (const StageResult& s : r.entrants[1].result.stages)
    EXPECT_EQ(s.label.rfind("kappa4-", 0), 0u) << s.label;
  // With MUMPS, which cannot run beside itself, in turn.
  backends::SolveOptions mumps;
  mumps.options["linear_solver"] = std::string("mumps");
  const RaceResult m = run_race(t, ipopt, WarmStartMode::kIpopt, mumps);
  EXPECT_FALSE(m.concurrent);
  EXPECT_TRUE(m.won().result.converged());
}

}  // namespace
}  // namespace stride::strategies
