// `stride mpc`: the configuration read, io::run_mpc_experiment run with a progress line a second
// of simulated time, its files written (io::write_mpc_run), each loop's verdict printed.

#include "mpc_command.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "exit_codes.hpp"
#include "stride/config/run_config.hpp"
#include "stride/io/interrupt.hpp"
#include "stride/io/mpc_run.hpp"
#include "stride/io/output_dir.hpp"

namespace stride::apps {

using config::check_mpc;
using config::load_run_config;
using config::RunConfig;
using config::to_yaml;
using io::MpcRun;
using io::open_output_dir;
using io::OutputDir;
using io::StopOnSigint;
using problem::ConfigError;

namespace {

/// The configuration read and checked; nothing when the command ends here (--print-config, or
/// bad input: its message printed), with the exit code in `exit_code`.
std::optional<RunConfig> read_input(const MpcCommandOptions& o, int& exit_code) {
  try {
    RunConfig rc = load_run_config(o.config, o.sets);
    rc.mpc_given = true;
    if (o.print_config) {
      std::fputs(to_yaml(rc).c_str(), stdout);
      exit_code = exit_status(ExitCode::kDone);
      return std::nullopt;
    }
    check_mpc(rc);  // the section's defaults against the problem, also when it was not given
    OutputDir::check(o.out);
    return rc;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride mpc: %s\n", e.what());
    exit_code = exit_status(ExitCode::kBadInput);
    return std::nullopt;
  }
}

/// The experiment's progress on stdout (quiet: none) and its warnings on stderr.
io::MpcRunObserver progress_lines(const MpcCommandOptions& o) {
  io::MpcRunObserver observer;
  observer.on_warning = [](const std::string& w) {
    std::fprintf(stderr, "stride mpc: warning: %s\n", w.c_str());
  };
  if (o.quiet) return observer;
  observer.on_plan = [](const std::string& plan) { std::printf("stride mpc: %s\n", plan.c_str()); };
  observer.on_step = [next_report = 1.0](const mpc::StepLog& s) mutable {
    if (s.time < next_report) return;
    next_report += 1;
    std::printf("stride mpc: t = %.2f s: %d iterations, %s, %.2f ms%s\n", s.time, s.iterations,
                std::string(backends::status_name(s.status)).c_str(), 1e3 * s.wall_s,
                s.overrun ? " (overrun)" : "");
    std::fflush(stdout);
  };
  return observer;
}

/// What each loop did, a line each.
void print_verdicts(const MpcRun& run, const nlohmann::json& s, const std::string& out) {
  const auto verdict = [&](const char* name, const nlohmann::json& t) {
    std::printf(
        "stride mpc: %s: task %s (worst %s at %.2fx its tolerance), travel error %.4f, "
        "speed %.4f at T%s\n",
        name, t["met"].get<bool>() ? "met" : "not met", t["worst"].get<std::string>().c_str(),
        t["worst_ratio"].get<double>(), t["position_error"].get<double>(), t["speed"].get<double>(),
        t["plant_ok"].get<bool>() ? "" : " (the plant failed)");
  };
  if (run.closed_ran) {
    if (run.closed.interrupted) {
      std::printf(
          "stride mpc: closed loop interrupted at t = %.3f s (of %g): task not carried "
          "out\n",
          run.closed.time_reached, run.task.T);
    } else {
      verdict("closed loop", s["closed_loop"]);
    }
    std::printf(
        "stride mpc: %zu steps: wall median %.2f ms, p99 %.2f ms, max %.2f ms; %d overruns; "
        "real-time factor %.2f\n",
        run.closed.steps.size(), s["steps"]["wall_ms"]["median"].get<double>(),
        s["steps"]["wall_ms"]["p99"].get<double>(), s["steps"]["wall_ms"]["max"].get<double>(),
        s["steps"]["overruns"].get<int>(), s["steps"]["real_time_factor"].get<double>());
  } else {
    std::printf("stride mpc: %s: no closed loop\n",
                s["closed_loop"]["reason"].get<std::string>().c_str());
  }
  for (const char* name : {"open_loop", "open_loop_task_grid"}) {
    if (!s.contains(name)) continue;
    const std::string label =
        "open loop (the plan of N = " + std::to_string(s[name]["plan_N"].get<int>()) + ")";
    verdict(label.c_str(), s[name]);
  }
  std::printf("  results in %s\n", out.c_str());
}

}  // namespace

int run_mpc_command(const MpcCommandOptions& o) {
  const StopOnSigint stop_on_sigint;
  int exit_code = 0;
  std::optional<RunConfig> input = read_input(o, exit_code);
  if (!input) return exit_code;
  const MpcRun run = io::run_mpc_experiment(*input, {&StopOnSigint::flag(), progress_lines(o)});
  if (run.plan.status == backends::SolveStatus::kInvalidOption) {
    std::fprintf(stderr, "stride mpc: %s\n", run.plan.message.c_str());
    return exit_status(ExitCode::kBadInput);
  }
  const std::unique_ptr<OutputDir> made = open_output_dir(o.out, "mpc");
  if (!made) return exit_status(ExitCode::kBadInput);
  const io::MpcWritten written = io::write_mpc_run(made->file(""), run, o.pictures);
  if (o.pictures && !written.skipped_pictures.empty()) {
    std::fprintf(stderr, "stride mpc: skipped mpc.png: %s\n", written.skipped_pictures.c_str());
  }
  made->commit();

  print_verdicts(run, written.summary, o.out);
  if (StopOnSigint::requested()) return exit_status(ExitCode::kInterrupted);
  const bool ran = run.plan.converged() && run.closed.plant_ok;
  return exit_status(ran ? ExitCode::kDone : ExitCode::kFailed);
}

}  // namespace stride::apps
