#include "mpc_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "exit_codes.hpp"
#include "stride/config/run_config.hpp"
#include "stride/io/interrupt.hpp"
#include "stride/io/output_dir.hpp"
#include "stride/io/plot_runner.hpp"
#include "stride/io/solve_run.hpp"
#include "stride/io/summary.hpp"
#include "stride/io/trajectory_io.hpp"
#include "stride/mpc/closed_loop.hpp"
#include "stride/mpc/task_criterion.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/names.hpp"

namespace stride::apps {

using config::check_mpc;
using config::load_run_config;
using config::RunConfig;
using config::to_yaml;
using io::open_output_dir;
using io::OutputDir;
using io::plot_mpc;
using io::StopOnSigint;
using io::trajectory_columns;
using io::write_animation;
using io::write_trajectory;
using problem::ConfigError;

namespace {

namespace fs = std::filesystem;

/// The plant's samples as CSV: t, the coordinates, their rates, the controls, the forces.
void write_samples(const fs::path& path, const problem::PlanarChain& model,
                   const std::vector<mpc::Sample>& samples) {
  std::ofstream out(path);
  const std::vector<std::string> columns = trajectory_columns(model);
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << "\n";
  char buf[32];
  const auto put = [&](double x) {
    std::snprintf(buf, sizeof buf, ",%.17g", x);
    out << buf;
  };
  for (const mpc::Sample& s : samples) {
    std::snprintf(buf, sizeof buf, "%.17g", s.time);
    out << buf;
    for (const double x : s.q) put(x);
    for (const double x : s.qd) put(x);
    for (const double x : s.u) put(x);
    for (const double x : s.forces) put(x);
    out << "\n";
  }
}

void write_steps(const fs::path& path, const std::vector<mpc::StepLog>& steps) {
  std::ofstream out(path);
  out << "t,horizon,intervals,iterations,status,used,wall_ms,solve_ms,eval_ms,linear_solver_ms,"
         "factorizations,inertia_corrections,applied_at,overrun,objective,violation,"
         "start_violation,fixed_intervals,rollout_intervals,rollout_ms,observer_ms";
  // The observer's estimate, one column per coordinate, where it ran.
  std::size_t forces = 0;
  for (const mpc::StepLog& s : steps) forces = std::max(forces, s.disturbance.size());
  for (std::size_t i = 0; i < forces; ++i) out << ",disturbance_" << i;
  out << "\n";
  char buf[256];
  for (const mpc::StepLog& s : steps) {
    std::snprintf(
        buf, sizeof buf,
        "%.6f,%.6f,%d,%d,%s,%d,%.4f,%.4f,%.4f,%.4f,%lld,%d,%.6f,%d,%.10g,%.3g,%.3g,%d,%d,%.4f,%.4f",
        s.time, s.horizon, s.intervals, s.iterations,
        std::string(backends::status_name(s.status)).c_str(), s.used ? 1 : 0, 1e3 * s.wall_s,
        1e3 * s.solve_s, 1e3 * s.eval_s, 1e3 * s.linear_solver_s,
        static_cast<long long>(s.factorizations), s.inertia_corrections, s.applied_at,
        s.overrun ? 1 : 0, s.objective, s.violation, s.start_violation, s.fixed_intervals,
        s.rollout_intervals, 1e3 * s.rollout_s, 1e3 * s.observer_s);
    out << buf;
    for (std::size_t i = 0; i < forces; ++i) {
      std::snprintf(buf, sizeof buf, ",%.6g", i < s.disturbance.size() ? s.disturbance[i] : 0.0);
      out << buf;
    }
    out << "\n";
  }
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(
      v.size() - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())) - 1));
  return v[q <= 0 ? 0 : i];
}

/// What a run achieved at T, in summary.json: the task's whole criterion (task_criterion.hpp),
/// each coordinate's error, and the travelling coordinate's alone (the criterion before O).
nlohmann::json task_json(const problem::ProblemConfig& task, const mpc::ClosedLoopResult& r) {
  const mpc::Sample& end = r.trajectory.back();
  const mpc::TaskOutcome outcome = mpc::judge_task(task, end.q, end.qd);
  const std::size_t j = task.travel_joint;
  const double speed = std::fabs(outcome.qd_error[j]);
  const bool travel_met = r.plant_ok && std::fabs(outcome.q_error[j]) <= mpc::kTravelTolerance &&
                          speed <= mpc::kTravelSpeedTolerance;
  return {{"met", r.plant_ok && !r.interrupted && outcome.met},
          {"worst", outcome.worst},
          {"worst_ratio", outcome.worst_ratio},
          {"travel_met", travel_met && !r.interrupted},
          {"position_error", outcome.q_error[j]},
          {"speed", speed},
          {"final_error", outcome.q_error},
          {"final_velocity_error", outcome.qd_error},
          {"max_bound_violation", r.max_bound_violation},
          {"plant_ok", r.plant_ok},
          {"plant_failure", r.failure},
          {"criterion", mpc::criterion_text(task)}};
}

nlohmann::json median_max(const std::vector<double>& v) {
  return {{"median", quantile(v, 0.5)}, {"max", quantile(v, 1.0)}};
}

nlohmann::json steps_json(const RunConfig& rc, const mpc::ClosedLoopResult& r) {
  std::vector<double> wall, iterations;
  int overruns = 0, unused = 0;
  for (const mpc::StepLog& s : r.steps) {
    wall.push_back(1e3 * s.wall_s);
    iterations.push_back(s.iterations);
    overruns += s.overrun;
    unused += !s.used;
  }
  const double covered = static_cast<double>(r.steps.size()) * rc.mpc.control_period;
  return {{"count", r.steps.size()},
          {"wall_ms",
           {{"median", quantile(wall, 0.5)},
            {"p99", quantile(wall, 0.99)},
            {"max", quantile(wall, 1.0)}}},
          {"iterations", median_max(iterations)},
          {"overruns", overruns},
          {"plans_not_used", unused},
          {"compute_wall_s", r.compute_wall_s},
          {"preparation_wall_s", r.preparation_wall_s},
          // Simulated time the steps served per second of their compute: >= 1 keeps up.
          {"real_time_factor", r.compute_wall_s > 0 ? covered / r.compute_wall_s : 0.0}};
}

nlohmann::json replans_json(const RunConfig& rc, const mpc::ClosedLoopResult& r) {
  std::vector<double> wall, iterations;
  int used = 0, late = 0;
  for (const mpc::ReplanLog& p : r.replans) {
    wall.push_back(1e3 * p.wall_s);
    iterations.push_back(p.iterations);
    used += p.used;
    late += p.wall_s > p.taken_at - p.measured_at;  // a robot would have waited for it
  }
  return {{"period", rc.mpc.replan_period},
          {"count", r.replans.size()},
          {"used", used},
          {"longer_than_period", late},
          {"wall_ms", median_max(wall)},
          {"iterations", median_max(iterations)}};
}

/// An open-loop baseline: a plan on a grid of N intervals, replayed on the plant.
struct Baseline {
  int N = 0;
  backends::SolveResult plan;
  mpc::ClosedLoopResult replay;
};

std::string baseline_file(const Baseline& b, int controller_N) {
  return b.N == controller_N ? "open_loop.csv" : "open_loop_task_grid.csv";
}

/// What the command ran: the configuration, its tasks and every loop's result.
struct MpcRun {
  RunConfig rc;
  problem::ProblemConfig task;
  /// The task whose plan the controller tracks (mpc.reference), and the two open-loop
  /// baselines' grids: the controller's own (the fair one), and problem.N.
  problem::ProblemConfig tracked, fine;
  backends::SolveResult plan;
  bool plan_fits = false;   // the plan came back on its grid
  bool closed_ran = false;  // the plan converged and no stop came during it
  mpc::ClosedLoopResult closed;
  std::vector<Baseline> baselines;
};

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

/// The closed loop from the plan, with a progress line a second (none when quiet).
void run_closed_loop(MpcRun& run, const MpcCommandOptions& o, backends::Solver& solver,
                     const backends::SolveOptions& base) {
  backends::SolveOptions step = base;
  step.tolerance = run.rc.mpc.tolerance;
  double next_report = 1;
  run.closed =
      mpc::run_mpc(run.tracked, run.rc.mpc, solver, step, run.plan, [&](const mpc::StepLog& s) {
        if (o.quiet || s.time < next_report) return;
        next_report += 1;
        std::printf("stride mpc: t = %.2f s: %d iterations, %s, %.2f ms%s\n", s.time, s.iterations,
                    std::string(backends::status_name(s.status)).c_str(), 1e3 * s.wall_s,
                    s.overrun ? " (overrun)" : "");
        std::fflush(stdout);
      });
}

/// The baselines, each plan's last iterate replayed even when it did not converge (labelled
/// so); a plan not on its grid (none came back) has nothing to replay.
void run_baselines(MpcRun& run, const MpcCommandOptions& o, backends::Solver& solver,
                   const backends::SolveOptions& base) {
  for (const problem::ProblemConfig* grid : {&run.fine, &run.task}) {
    if (StopOnSigint::requested()) break;
    if (grid == &run.task && run.task.N == run.fine.N) break;  // one grid: one baseline
    Baseline b{grid->N, grid->N == run.tracked.N ? run.plan : backends::SolveResult{}, {}};
    if (grid->N != run.tracked.N) {
      if (!o.quiet) std::printf("stride mpc: the open-loop baseline's plan (N = %d)\n", grid->N);
      b.plan = mpc::solve_plan(*grid, solver, base);
    }
    if (b.plan.x.size() != problem::Layout(*grid).num_variables()) continue;
    b.replay = mpc::replay_open_loop(*grid, run.rc.mpc, b.plan);
    run.baselines.push_back(std::move(b));
  }
}

/// The data files in `root`; their names, summary.json's first.
nlohmann::json write_files(const fs::path& root, const MpcRun& run) {
  const problem::ProblemConfig& task = run.task;
  std::ofstream((root / "config.yaml").string()) << to_yaml(run.rc);
  nlohmann::json outputs = {"summary.json", "config.yaml"};
  if (run.plan_fits) {
    problem::CollocationNlp nlp(run.tracked);
    write_trajectory((root / "plan.csv").string(), nlp, run.plan.x);
    outputs.push_back("plan.csv");
  }
  for (const Baseline& b : run.baselines) {
    const std::string file = baseline_file(b, run.fine.N);
    write_samples(root / file, task.model, b.replay.trajectory);
    outputs.push_back(file);
  }
  if (run.closed_ran) {
    write_samples(root / "closed_loop.csv", task.model, run.closed.trajectory);
    write_steps(root / "steps.csv", run.closed.steps);
    outputs.push_back("closed_loop.csv");
    outputs.push_back("steps.csv");
  }
  // The executed motion, on the plant's ground (its slope may be off the model's).
  const auto poses = [](const std::vector<mpc::Sample>& samples) {
    std::vector<std::vector<double>> q;
    for (const mpc::Sample& s : samples) q.push_back(s.q);
    return q;
  };
  const double plant_slope = task.slope + run.rc.mpc.mismatch.slope_offset;
  if (run.closed_ran || !run.baselines.empty()) {
    write_animation(
        (root / "animation.html").string(), task.model, plant_slope, run.rc.mpc.control_period,
        poses(run.closed_ran ? run.closed.trajectory : run.baselines[0].replay.trajectory),
        run.closed_ran ? "MPC on the plant, executed motion" : "open-loop replay on the plant");
    outputs.push_back("animation.html");
  }
  return outputs;
}

/// summary.json's account of the controller's settings.
nlohmann::json settings_json(const MpcRun& run) {
  const RunConfig& rc = run.rc;
  // JSON has no infinity: a free coordinate's half-width is null.
  const auto widths = [](const std::vector<double>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json());
    return a;
  };
  const mpc::FinalBox box = mpc::final_box(run.tracked, rc.mpc);
  const mpc::FeedbackGains gains = mpc::feedback_gains(run.task, rc.mpc);
  return {{"control_period", rc.mpc.control_period},
          {"horizon", rc.mpc.horizon},
          {"intervals", rc.mpc.intervals},
          {"step", std::min(rc.mpc.horizon, run.task.T) / rc.mpc.intervals},
          {"max_iterations", rc.mpc.max_iterations},
          {"shrinking", mpc::shrinking_name(rc.mpc.shrinking)},
          {"terminal_weight", rc.mpc.terminal_weight},
          {"step_start", mpc::step_start_name(rc.mpc.step_start)},
          {"feedback", {{"kp", gains.kp}, {"kd", gains.kd}}},
          {"final_tolerance", {{"q", widths(box.q)}, {"qd", widths(box.qd)}}},
          {"final_coordinates", mpc::final_coordinates_name(rc.mpc.final_coordinates)},
          {"reference", mpc::reference_grid_name(rc.mpc.reference)},
          {"delay", mpc::delay_name(rc.mpc.delay)},
          {"step_limit", mpc::step_limit_name(rc.mpc.step_limit)},
          {"plant_step", rc.mpc.plant_step}};
}

/// The CSV columns by kind, so that a reader (plot_mpc.py) follows the model: the travelling
/// coordinate as configured, the joints' positions apart from their rates.
nlohmann::json columns_json(const problem::ProblemConfig& task) {
  nlohmann::json positions = nlohmann::json::array(), rates = nlohmann::json::array(),
                 controls = nlohmann::json::array();
  for (const auto& joint : task.model.joints) {
    positions.push_back(joint.coordinate);
    rates.push_back(problem::rate_name(joint.coordinate));
  }
  for (const std::size_t a : task.model.actuated_joints())
    controls.push_back(problem::control_name(task.model.joints[a].coordinate));
  return {{"travel", task.model.joints[task.travel_joint].coordinate},
          {"positions", positions},
          {"rates", rates},
          {"controls", controls}};
}

/// summary.json, but for its pictures.
nlohmann::json summary_json(const MpcRun& run, nlohmann::json outputs) {
  const problem::ProblemConfig& task = run.task;
  const mpc::ClosedLoopResult& closed = run.closed;
  nlohmann::json s;
  s["stride_version"] = STRIDE_VERSION;
  s["offline_plan"] = {{"status", std::string(backends::status_name(run.plan.status))},
                       {"converged", run.plan.converged()},
                       {"objective", run.plan.objective},
                       {"iterations", run.plan.iterations},
                       {"N", run.tracked.N},
                       {"grid", mpc::reference_grid_name(run.rc.mpc.reference)}};
  s["mpc"] = settings_json(run);
  if (run.closed_ran) {
    s["closed_loop"] = task_json(task, closed);
    s["closed_loop"]["ran"] = true;
    s["closed_loop"]["interrupted"] = closed.interrupted;
    s["closed_loop"]["time_reached"] = closed.time_reached;
    // Stopped before T, the task was not carried out, whatever the errors where it stopped.
    if (closed.interrupted) s["closed_loop"]["met"] = false;
    s["steps"] = steps_json(run.rc, closed);
    if (run.rc.mpc.replan_period > 0) s["replans"] = replans_json(run.rc, closed);
  } else {
    s["closed_loop"] = {
        {"ran", false},
        {"met", false},
        {"reason", StopOnSigint::requested()
                       ? "interrupted during the offline plan"
                       : "the offline plan did not converge (" +
                             std::string(backends::status_name(run.plan.status)) + ")"}};
  }
  // open_loop: the plan on the controller's grid replayed (the fair baseline); open_loop_task_grid:
  // the plan on problem.N, where that is another grid.
  for (const Baseline& b : run.baselines) {
    nlohmann::json& j = s[b.N == run.fine.N ? "open_loop" : "open_loop_task_grid"];
    j = task_json(task, b.replay);
    j["plan_N"] = b.N;
    j["plan_converged"] = b.plan.converged();
    j["file"] = baseline_file(b, run.fine.N);
  }
  s["columns"] = columns_json(task);
  s["outputs"] = std::move(outputs);
  return s;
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
  MpcRun run;
  run.rc = std::move(*input);
  run.task = run.rc.problem;
  run.tracked = mpc::reference_task(run.task, run.rc.mpc);
  run.fine = mpc::controller_grid_task(run.task, run.rc.mpc);
  for (const std::string& w : mpc::check_options(run.tracked, run.rc.mpc)) {
    std::fprintf(stderr, "stride mpc: warning: %s\n", w.c_str());
  }
  const backends::SolveOptions base = io::solve_options_of(run.rc, &StopOnSigint::flag());
  auto solver = backends::make_solver(run.rc.backend);

  if (!o.quiet) {
    std::printf("stride mpc: the offline plan (N = %d, --strategy auto)\n", run.tracked.N);
  }
  run.plan = mpc::offline_plan(run.task, run.rc.mpc, *solver, base);
  if (run.plan.status == backends::SolveStatus::kInvalidOption) {
    std::fprintf(stderr, "stride mpc: %s\n", run.plan.message.c_str());
    return exit_status(ExitCode::kBadInput);
  }
  run.plan_fits = run.plan.x.size() == problem::Layout(run.tracked).num_variables();
  run.closed_ran = run.plan.converged() && !StopOnSigint::requested();
  if (run.closed_ran) run_closed_loop(run, o, *solver, base);
  run_baselines(run, o, *solver, base);

  const std::unique_ptr<OutputDir> made = open_output_dir(o.out, "mpc");
  if (!made) return exit_status(ExitCode::kBadInput);
  const fs::path root = made->file("");
  nlohmann::json s = summary_json(run, write_files(root, run));
  io::write_summary_file(root / "summary.json", s);
  const std::string skipped = o.pictures ? plot_mpc(root) : "not asked for (--no-pictures)";
  if (skipped.empty()) {
    s["outputs"].push_back("mpc.png");
  } else {
    s["skipped_pictures"] = {"mpc.png"};
    s["skipped_reason"] = skipped;
    if (o.pictures) std::fprintf(stderr, "stride mpc: skipped mpc.png: %s\n", skipped.c_str());
  }
  io::write_summary_file(root / "summary.json", s);
  made->commit();

  print_verdicts(run, s, o.out);
  if (StopOnSigint::requested()) return exit_status(ExitCode::kInterrupted);
  const bool ran = run.plan.converged() && run.closed.plant_ok;
  return exit_status(ran ? ExitCode::kDone : ExitCode::kFailed);
}

}  // namespace stride::apps
