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

SolveJob prepare_solve(RunConfig rc, const std::filesystem::path& out) {
  OutputDir::check(out);  // before any solving: a refusal comes at once
  SolveJob job{std::move(rc), std::nullopt, out};
  job.warm = read_warm_start(job.rc);
  return job;
}

SolveInto solve_into(const SolveJob& job, const SolveIntoOptions& options) {
  backends::SolveOptions so = solve_options_of(job.rc, options.stop);
  so.on_iteration = options.on_iteration;
  // Every grid recorded once: by the strategy, and reconfigured for writing its stages' outputs.
  problem::RecordingPool recordings;
  SolveInto done;
  done.run = strategies::run_strategy(
      strategy_request(job.rc, so, job.warm ? &*job.warm : nullptr, &recordings),
      options.callbacks);
  if (refused(done.run)) return done;
  OutputDir dir(job.out);
  write_run(dir.file(""), job.rc, done.run, recordings, options.pictures);
  dir.commit();
  done.written = true;
  return done;
}

SolveInto solve_into(const RunConfig& rc, const std::filesystem::path& out,
                     const SolveIntoOptions& options) {
  return solve_into(prepare_solve(rc, out), options);
}

}  // namespace stride::io
