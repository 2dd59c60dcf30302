#pragma once
// What `stride solve` prints: the iteration table, where a long quiet solve is, each stage as it
// starts, and every solve's result at the end.

#include <chrono>
#include <string>

#include "stride/backends/solver.hpp"
#include "stride/config/run_config.hpp"
#include "stride/strategies/continuation.hpp"
#include "stride/strategies/race.hpp"

namespace stride::apps {

/// One line of the iteration table (a header every 20 lines).
void print_iteration(const backends::IterationInfo& i);

/// With --quiet, says where a long solve is, every `every_s` seconds of a stage: which stage,
/// which iteration, and whether the solver is in its restoration phase (and how many of the
/// stage's iterations were spent there). Why: a solve can take 10x its median on a nearby
/// instance, and a silent one looks hung.
class LongRunReport {
 public:
  explicit LongRunReport(double every_s) : every_s_(every_s) {}
  void start(const std::string& label);
  void operator()(const backends::IterationInfo& i);

 private:
  double every_s_;
  std::string label_ = "solve";
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  double next_s_ = 0;
  int restoration_ = 0;
};

/// A stage as it starts: its grid, contact and NLP sizes (`prefix`: the race entrant's).
void print_stage(const std::string& prefix, const strategies::Stage& st);

/// Every solve's result, the strategy's or the race's totals, the answer's note and where the
/// results are.
void print_results(const config::RunConfig& rc, const strategies::StrategyResult& sr,
                   const strategies::RaceResult* race, const std::string& out);

}  // namespace stride::apps
