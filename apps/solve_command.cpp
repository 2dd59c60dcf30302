// `stride solve`: the configuration read, the strategy run, its outputs written and reported.
// What is written is solve_summary.hpp's, what is printed solve_progress.hpp's.

#include "solve_command.hpp"

#include <cstdio>
#include <fstream>
#include <optional>

#include "exit_codes.hpp"
#include "solve_progress.hpp"
#include "stride/config/run_config.hpp"
#include "stride/io/interrupt.hpp"
#include "stride/io/output_dir.hpp"
#include "stride/io/solve_run.hpp"
#include "stride/strategies/auto_strategy.hpp"
#include "stride/strategies/continuation.hpp"
#include "stride/strategies/race.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::apps {

using config::load_run_config;
using config::RunConfig;
using config::setup_notice;
using config::strategy_request;
using config::to_yaml;
using io::open_output_dir;
using io::OutputDir;
using io::StopOnSigint;
using problem::ConfigError;

namespace {

/// What a solve runs on: the configuration (--strategy and --set applied) and its warm start.
struct SolveInput {
  RunConfig rc;
  std::optional<strategies::StartPoint> warm;
};

/// Reads the input; nothing when the command ends here (--print-config, or bad input: its
/// message printed), with the exit code in `exit_code`.
std::optional<SolveInput> read_input(const SolveCommandOptions& o, int& exit_code) {
  SolveInput in;
  try {
    std::vector<std::string> sets = o.sets;
    if (!o.strategy.empty()) sets.push_back("strategy.type=" + o.strategy);
    in.rc = load_run_config(o.config, sets);
    if (o.print_config) {
      std::fputs(to_yaml(in.rc).c_str(), stdout);
      exit_code = exit_status(ExitCode::kDone);
      return std::nullopt;
    }
    OutputDir::check(o.out);  // before any solving: a refusal comes at once
    in.warm = io::read_warm_start(in.rc);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride solve: %s\n", e.what());
    exit_code = exit_status(ExitCode::kBadInput);
    return std::nullopt;
  }
  return in;
}

/// The solves' options: the backend's from the configuration, Ctrl-C, and the iteration table
/// (or, quiet, the long-run report).
backends::SolveOptions solve_options(const RunConfig& rc, const SolveCommandOptions& o,
                                     LongRunReport& long_run) {
  backends::SolveOptions so = io::solve_options_of(rc, &StopOnSigint::flag());
  if (o.quiet) {
    so.on_iteration = [&long_run](const backends::IterationInfo& i) { long_run(i); };
  } else {
    so.on_iteration = print_iteration;
  }
  return so;
}

/// Each stage announced (quiet: to the long-run report). A race's two threads would interleave
/// their iteration tables, so each says only which stage it starts and, when one runs long,
/// where it is.
strategies::StrategyCallbacks callbacks_of(const SolveCommandOptions& o, LongRunReport& long_run,
                                           std::vector<LongRunReport>& long_runs) {
  strategies::StrategyCallbacks cb;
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
  return cb;
}

}  // namespace

int run_solve(const SolveCommandOptions& o) {
  const StopOnSigint stop_on_sigint;
  int exit_code = 0;
  std::optional<SolveInput> input = read_input(o, exit_code);
  if (!input) return exit_code;
  const RunConfig& rc = input->rc;
  if (const std::string notice = setup_notice(rc.problem); !notice.empty()) {
    std::printf("stride solve: %s\n", notice.c_str());
    std::fflush(stdout);
  }

  LongRunReport long_run(o.report_every_s);
  const backends::SolveOptions so = solve_options(rc, o, long_run);
  std::vector<LongRunReport> long_runs(2, long_run);
  const strategies::StartPoint* start = input->warm ? &*input->warm : nullptr;
  // Every grid recorded once: by the strategy, and reconfigured for writing its stages' outputs.
  problem::RecordingPool recordings;
  strategies::StrategyRun run = strategies::run_strategy(
      strategy_request(rc, so, start, &recordings), callbacks_of(o, long_run, long_runs));
  const std::optional<strategies::RaceResult>& race = run.race;
  const strategies::StrategyResult& sr = run.result;

  const backends::SolveResult& r = sr.answer().result;
  if (io::refused(run)) {
    std::fprintf(stderr, "stride solve: %s\n", r.message.c_str());
    return exit_status(ExitCode::kBadInput);
  }

  const std::unique_ptr<OutputDir> made = open_output_dir(o.out, "solve");
  if (!made) return exit_status(ExitCode::kBadInput);
  OutputDir& out = *made;
  io::write_run(out.file(""), rc, run, recordings, o.pictures);
  out.commit();

  print_results(rc, sr, race ? &*race : nullptr, o.out);
  if (r.status == backends::SolveStatus::kInterrupted) return exit_status(ExitCode::kInterrupted);
  if (StopOnSigint::requested()) {  // after the solve: while its results were written
    std::printf("stride solve: interrupted while writing the pictures; the data files are whole\n");
    return exit_status(ExitCode::kInterrupted);
  }
  return exit_status(sr.converged() ? ExitCode::kDone : ExitCode::kFailed);
}

}  // namespace stride::apps
