// stride mpc's files: the plant's samples and every step's log as CSV, summary.json (the task's
// verdict for each loop, the steps' and re-plans' times, the controller's settings), the picture.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "stride/io/mpc_run.hpp"
#include "stride/io/plot_runner.hpp"
#include "stride/io/summary.hpp"
#include "stride/io/trajectory_io.hpp"
#include "stride/mpc/task_criterion.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/names.hpp"

namespace stride::io {

using config::RunConfig;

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

/// The wall times (ms) and iteration counts of a loop's solves (its steps or re-plans).
struct SolveTimes {
  std::vector<double> wall_ms, iterations;
};
template <class Log>
SolveTimes solve_times(const std::vector<Log>& logs) {
  SolveTimes t;
  for (const Log& l : logs) {
    t.wall_ms.push_back(1e3 * l.wall_s);
    t.iterations.push_back(l.iterations);
  }
  return t;
}

nlohmann::json steps_json(const RunConfig& rc, const mpc::ClosedLoopResult& r) {
  const SolveTimes t = solve_times(r.steps);
  int overruns = 0, unused = 0;
  for (const mpc::StepLog& s : r.steps) {
    overruns += s.overrun;
    unused += !s.used;
  }
  const double covered = static_cast<double>(r.steps.size()) * rc.mpc.control_period;
  return {{"count", r.steps.size()},
          {"wall_ms",
           {{"median", quantile(t.wall_ms, 0.5)},
            {"p99", quantile(t.wall_ms, 0.99)},
            {"max", quantile(t.wall_ms, 1.0)}}},
          {"iterations", median_max(t.iterations)},
          {"overruns", overruns},
          {"plans_not_used", unused},
          {"compute_wall_s", r.compute_wall_s},
          {"preparation_wall_s", r.preparation_wall_s},
          // Simulated time the steps served per second of their compute: >= 1 keeps up.
          {"real_time_factor", r.compute_wall_s > 0 ? covered / r.compute_wall_s : 0.0}};
}

nlohmann::json replans_json(const RunConfig& rc, const mpc::ClosedLoopResult& r) {
  const SolveTimes t = solve_times(r.replans);
  int used = 0, late = 0;
  for (const mpc::ReplanLog& p : r.replans) {
    used += p.used;
    late += p.wall_s > p.taken_at - p.measured_at;  // a robot would have waited for it
  }
  return {{"period", rc.mpc.replan_period},
          {"count", r.replans.size()},
          {"used", used},
          {"longer_than_period", late},
          {"wall_ms", median_max(t.wall_ms)},
          {"iterations", median_max(t.iterations)}};
}

std::string baseline_file(const MpcBaseline& b, int controller_N) {
  return b.N == controller_N ? "open_loop.csv" : "open_loop_task_grid.csv";
}

/// The data files in `root`; their names, summary.json's first.
nlohmann::json write_files(const fs::path& root, const MpcRun& run) {
  const problem::ProblemConfig& task = run.task;
  std::ofstream((root / "config.yaml").string()) << config::to_yaml(run.rc);
  nlohmann::json outputs = {"summary.json", "config.yaml"};
  if (run.plan_fits) {
    problem::CollocationNlp nlp(run.tracked);
    write_trajectory((root / "plan.csv").string(), nlp, run.plan.x);
    outputs.push_back("plan.csv");
  }
  for (const MpcBaseline& b : run.baselines) {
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
        {"reason", run.stopped ? "interrupted during the offline plan"
                               : "the offline plan did not converge (" +
                                     std::string(backends::status_name(run.plan.status)) + ")"}};
  }
  // open_loop: the plan on the controller's grid replayed (the fair baseline); open_loop_task_grid:
  // the plan on problem.N, where that is another grid.
  for (const MpcBaseline& b : run.baselines) {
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

}  // namespace

MpcWritten write_mpc_run(const fs::path& root, const MpcRun& run, bool pictures) {
  MpcWritten w;
  w.summary = summary_json(run, write_files(root, run));
  write_summary_file(root / "summary.json", w.summary);
  w.skipped_pictures = pictures ? plot_mpc(root) : "not asked for (--no-pictures)";
  if (w.skipped_pictures.empty()) {
    w.summary["outputs"].push_back("mpc.png");
  } else {
    w.summary["skipped_pictures"] = {"mpc.png"};
    w.summary["skipped_reason"] = w.skipped_pictures;
  }
  write_summary_file(root / "summary.json", w.summary);
  return w;
}

}  // namespace stride::io
