#include "stride/io/solve_run.hpp"

#include <fstream>

#include "stride/io/output_dir.hpp"
#include "stride/io/solve_summary.hpp"
#include "stride/io/trajectory_io.hpp"

namespace stride::io {

using config::RunConfig;

std::optional<strategies::StartPoint> read_warm_start(const RunConfig& rc) {
  if (rc.warm_start.empty()) return std::nullopt;
  return read_trajectory(rc.warm_start, rc.problem.model, rc.problem.T);
}

backends::SolveOptions solve_options_of(const RunConfig& rc, const std::atomic<bool>* stop) {
  backends::SolveOptions so;
  so.options = rc.backend_options();
  so.option_file = rc.option_file;
  so.solver_log = rc.solver_log;
  so.stop = stop;
  return so;
}

void write_run(const std::filesystem::path& root, const RunConfig& rc,
               const strategies::StrategyRun& run, problem::RecordingPool& recordings,
               bool pictures) {
  std::ofstream((root / "config.yaml").string()) << config::to_yaml(rc);
  const strategies::StrategyResult& sr = run.result;
  const bool one_solve =
      !run.race && strategies::strategy_kind(rc.strategy.type) != strategies::StrategyKind::kAuto &&
      rc.preliminary.empty() && sr.stages.size() == 1;
  if (one_solve) {
    const strategies::StageResult& only = sr.stages.back();
    write_solve(root, recordings.get(only.config), rc, only, rc.warm_start, pictures);
  } else {
    write_strategy(root, rc, sr, run.race ? &*run.race : nullptr, recordings, pictures);
  }
}

bool refused(const strategies::StrategyRun& run) {
  const backends::SolveStatus s = run.result.answer().result.status;
  return s == backends::SolveStatus::kInvalidOption || s == backends::SolveStatus::kRefused;
}

SolveInto solve_into(const RunConfig& rc, const std::filesystem::path& out,
                     const SolveIntoOptions& options) {
  OutputDir::check(out);  // before any solving: a refusal comes at once
  const std::optional<strategies::StartPoint> warm = read_warm_start(rc);
  problem::RecordingPool recordings;
  SolveInto done;
  done.run = strategies::run_strategy(strategy_request(rc, solve_options_of(rc, options.stop),
                                                       warm ? &*warm : nullptr, &recordings));
  if (refused(done.run)) return done;
  OutputDir dir(out);
  write_run(dir.file(""), rc, done.run, recordings, options.pictures);
  dir.commit();
  done.written = true;
  return done;
}

}  // namespace stride::io
