// `stride solve`: the configuration read, the strategy run, its outputs written and reported.
// What is written is solve_summary.hpp's, what is printed solve_progress.hpp's.

#include "solve_command.hpp"

#include <cstdio>
#include <optional>

#include "exit_codes.hpp"
#include "solve_progress.hpp"
#include "stride/config/run_config.hpp"
#include "stride/io/interrupt.hpp"
#include "stride/io/solve_run.hpp"
#include "stride/strategies/auto_strategy.hpp"
#include "stride/strategies/continuation.hpp"
#include "stride/strategies/race.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::apps {

using config::load_run_config;
using config::RunConfig;
using config::setup_notice;
using config::to_yaml;
using io::StopOnSigint;
using problem::ConfigError;

namespace {

/// Reads the input; nothing when the command ends here (--print-config, or bad input: its
/// message printed), with the exit code in `exit_code`.
std::optional<io::SolveJob> read_input(const SolveCommandOptions& o, int& exit_code) {
  try {
    std::vector<std::string> sets = o.sets;
    if (!o.strategy.empty()) sets.push_back("strategy.type=" + o.strategy);
    RunConfig rc = load_run_config(o.config, sets);
    if (o.print_config) {
      std::fputs(to_yaml(rc).c_str(), stdout);
      exit_code = exit_status(ExitCode::kDone);
      return std::nullopt;
    }
    return io::prepare_solve(std::move(rc), o.out);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride solve: %s\n", e.what());
    exit_code = exit_status(ExitCode::kBadInput);
    return std::nullopt;
  }
}

/// What the command shows while it solves: the iteration table (or, quiet, the long-run report)
/// and each stage announced. A race's two threads would interleave their iteration tables, so
/// each says only which stage it starts and, when one runs long, where it is.
io::SolveIntoOptions progress_of(const SolveCommandOptions& o, LongRunReport& long_run,
                                 std::vector<LongRunReport>& long_runs) {
  io::SolveIntoOptions p{.stop = &StopOnSigint::flag(), .pictures = o.pictures};
  if (o.quiet) {
    p.on_iteration = [&long_run](const backends::IterationInfo& i) { long_run(i); };
  } else {
    p.on_iteration = print_iteration;
  }
  strategies::StrategyCallbacks& cb = p.callbacks;
  cb.on_stage_start = [&](const strategies::Stage& st) {
    if (o.quiet) {
      long_run.start(st.label);
      return;
    }
    print_stage("", st);
  };
  cb.race.on_stage_start = [&](std::size_t entrant, const strategies::Stage& st) {
    LongRunReport& report = long_runs.at(entrant);
    report.start((entrant == 0 ? "auto/" : "") + st.label);
    if (!o.quiet) print_stage(entrant == 0 ? "auto/" : "", st);
  };
  cb.race.on_iteration = [&](std::size_t entrant, const backends::IterationInfo& i) {
    long_runs.at(entrant)(i);
  };
  return p;
}

/// The run's exit code, after its results were printed.
int exit_code_of(const strategies::StrategyRun& run) {
  if (run.result.answer().result.status == backends::SolveStatus::kInterrupted) {
    return exit_status(ExitCode::kInterrupted);
  }
  if (StopOnSigint::requested()) {  // after the solve: while its results were written
    std::printf("stride solve: interrupted while writing the pictures; the data files are whole\n");
    return exit_status(ExitCode::kInterrupted);
  }
  return exit_status(run.result.converged() ? ExitCode::kDone : ExitCode::kFailed);
}

}  // namespace

int run_solve(const SolveCommandOptions& o) {
  const StopOnSigint stop_on_sigint;
  int exit_code = 0;
  const std::optional<io::SolveJob> job = read_input(o, exit_code);
  if (!job) return exit_code;
  if (const std::string notice = setup_notice(job->rc.problem); !notice.empty()) {
    std::printf("stride solve: %s\n", notice.c_str());
    std::fflush(stdout);
  }
  LongRunReport long_run(o.report_every_s);
  std::vector<LongRunReport> long_runs(2, long_run);
  io::SolveInto done;
  try {
    done = io::solve_into(*job, progress_of(o, long_run, long_runs));
  } catch (const ConfigError& e) {  // the output directory, made after all
    std::fprintf(stderr, "stride solve: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }
  if (!done.written) {
    std::fprintf(stderr, "stride solve: %s\n", done.run.result.answer().result.message.c_str());
    return exit_status(ExitCode::kBadInput);
  }
  print_results(job->rc, done.run.result, done.run.race ? &*done.run.race : nullptr, o.out);
  return exit_code_of(done.run);
}

}  // namespace stride::apps
