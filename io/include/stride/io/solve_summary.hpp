#pragma once
// What `stride solve` writes: each solve's summary.json, trajectory.csv, skeleton.csv,
// animation.html and pictures; for a strategy of several solves, a directory per solve, the
// run's own summary.json, and the answer's files at the top.

#include <filesystem>
#include <string>

#include "stride/config/run_config.hpp"
#include "stride/io/summary.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/strategies/continuation.hpp"
#include "stride/strategies/race.hpp"

namespace stride::io {

/// One solve's summary.json as write_solve writes it, before its pictures are drawn (`outputs`
/// names every file a written solve holds): the NLP it ran on gives the sizes and the common
/// first-order test. Nothing is written.
SolveSummary solve_summary(problem::CollocationNlp& nlp, const config::RunConfig& rc,
                           const strategies::StageResult& stage, const std::string& warm_start);

/// A stage as a strategy's top summary.json lists it.
StageSummary stage_summary(const strategies::StageResult& stage);

/// One solve's files in `dir` (created), the NLP it ran on giving the sizes and judging the
/// point by the common first-order test (backends::kkt_check: summary.json's `kkt`); its
/// summary.json as written. `pictures` off: no plotting (--no-pictures).
SolveSummary write_solve(const std::filesystem::path& dir, problem::CollocationNlp& nlp,
                         const config::RunConfig& rc, const strategies::StageResult& stage,
                         const std::string& warm_start, bool pictures);

/// A run of several solves in `root`: each solve's files in the directory its label names, the
/// run's summary.json (the strategy, the race when `race`, every stage, the answer), and the
/// answer's trajectory files copied to the top. Each stage's NLP is its grid's in `recordings`.
void write_strategy(const std::filesystem::path& root, const config::RunConfig& rc,
                    const strategies::StrategyResult& sr, const strategies::RaceResult* race,
                    problem::RecordingPool& recordings, bool pictures);

}  // namespace stride::io
