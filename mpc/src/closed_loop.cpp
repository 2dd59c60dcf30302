#include "stride/mpc/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "plan.hpp"

namespace stride::mpc {
namespace {

/// The plant driven by a source of commands (the controller, or a plan replayed), with pushes at
/// their times.
class Simulation {
 public:
  /// The command at a time and the plant's state then (a feedback re-reads it each step).
  using Source = std::function<Command(double, const PlantState&)>;

  Simulation(const problem::ProblemConfig& task, const MpcOptions& o, Source source)
      : task_(task),
        plant_(plant_config(task, o.mismatch), o.plant_step),
        state_(plant_.at_rest(task.q_initial)),
        source_(std::move(source)),
        pushes_(o.pushes) {
    state_.qd = task.qd_initial;
    std::sort(pushes_.begin(), pushes_.end(),
              [](const Push& a, const Push& b) { return a.time < b.time; });
  }

  double time() const { return t_; }
  const PlantState& state() const { return state_; }
  bool ok() const { return failure_.empty(); }
  const std::string& failure() const { return failure_; }

  /// Integrates up to `until`, each command held until it changes, pushes applied at their
  /// times. False when the plant failed (failure()).
  bool run_to(double until) {
    while (ok() && until - t_ > kSameTime) {
      const Command c = source_(t_, state_);
      double next = std::min(until, c.until);
      if (until - next <= kSameTime) next = until;  // a feedback's steps add up to it, nearly
      if (push_ < pushes_.size()) next = std::min(next, std::max(pushes_[push_].time, t_));
      if (next - t_ > kSameTime) {
        const AdvanceReport r = plant_.advance(state_, c.u, next - t_);
        if (!r.ok) {
          failure_ = r.failure + " (t = " + std::to_string(t_) + " s)";
          return false;
        }
      }
      t_ = std::max(t_, next);
      while (push_ < pushes_.size() && pushes_[push_].time <= t_ + kSameTime) {
        plant_.push(state_, pushes_[push_++]);
      }
    }
    return ok();
  }

  Sample sample() { return {t_, state_.q, state_.qd, source_(t_, state_).u, state_.forces}; }

  /// How far the plant is beyond the task's bounds.
  double bound_violation() const {
    double worst = 0;
    for (std::size_t i = 0; i < state_.q.size(); ++i) {
      worst = std::max({worst, task_.q_lower[i] - state_.q[i], state_.q[i] - task_.q_upper[i],
                        std::fabs(state_.qd[i]) - task_.qd_max[i]});
    }
    return worst;
  }

 private:
  const problem::ProblemConfig& task_;
  Plant plant_;
  PlantState state_;
  Source source_;
  std::vector<Push> pushes_;
  std::size_t push_ = 0;
  double t_ = 0;
  std::string failure_;
};

/// The run's end: the last sample, and the plant's errors from the task's final state there.
void finish(const problem::ProblemConfig& task, Simulation& sim, ClosedLoopResult& out) {
  out.plant_ok = sim.ok();
  out.failure = sim.failure();
  out.time_reached = sim.time();
  out.trajectory.push_back(sim.sample());
  const std::vector<double> qf = task.final_configuration();
  for (std::size_t i = 0; i < qf.size(); ++i) {
    out.final_error.push_back(sim.state().q[i] - qf[i]);
    out.final_velocity.push_back(sim.state().qd[i]);
  }
  out.max_bound_violation = std::max(out.max_bound_violation, sim.bound_violation());
}

bool stop_asked(const backends::SolveOptions& base) { return base.stop && base.stop->load(); }

}  // namespace

ClosedLoopResult run_mpc(const problem::ProblemConfig& task, const MpcOptions& o,
                         backends::Solver& solver, const backends::SolveOptions& base,
                         const backends::SolveResult& plan,
                         const std::function<void(const StepLog&)>& on_step) {
  Controller controller(task, o, solver, base);
  controller.prepare(plan);
  ClosedLoopResult out;
  out.plan = plan;
  out.preparation_wall_s = controller.preparation_wall_s();
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  // A feedback reads the state at every plant step, with measurement noise from an engine of
  // its own. (The normal distribution, which caches every second draw, is shared with the steps':
  // their noise is not that of a run without the feedback, though the same for the same seed.)
  std::mt19937_64 feedback_rng(o.seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<double> fq, fqd;
  Simulation sim(task, o, [&](double t, const PlantState& state) {
    if (!controller.has_feedback()) return controller.command(t);
    fq = state.q;
    fqd = state.qd;
    for (double& v : fq) v += o.noise_q * unit(feedback_rng);
    for (double& v : fqd) v += o.noise_qd * unit(feedback_rng);
    Command c = controller.command(t, fq, fqd);
    c.until = t + o.plant_step;
    return c;
  });
  const double dt = o.control_period;

  long measurement = 1;  // the next measurement is at measurement * dt
  out.trajectory.push_back(sim.sample());
  // Every period boundary is sampled; a measurement (and a step) is at those the controller is
  // free for.
  for (long period = 1; sim.ok() && task.T - sim.time() > kSameTime; ++period) {
    if (stop_asked(base)) {
      out.interrupted = true;
      break;
    }
    if (!sim.run_to(std::min(static_cast<double>(period) * dt, task.T))) break;
    const double t = sim.time();
    if (task.T - t <= kSameTime) break;
    out.trajectory.push_back(sim.sample());
    out.max_bound_violation = std::max(out.max_bound_violation, sim.bound_violation());
    if (period < measurement) continue;  // still solving the last step
    if (!controller.replans_at(t)) {
      ++measurement;
      continue;
    }
    std::vector<double> q = sim.state().q, qd = sim.state().qd;
    for (double& v : q) v += o.noise_q * unit(rng);
    for (double& v : qd) v += o.noise_qd * unit(rng);
    const StepLog log = controller.step(t, q, qd);
    out.compute_wall_s += log.wall_s;
    out.steps.push_back(log);
    if (on_step) on_step(log);
    // The next measurement: the first period boundary after this step's compute.
    const double busy = o.delay == Delay::kNone ? 0.0 : log.wall_s;
    measurement =
        std::max(measurement + 1, static_cast<long>(std::floor((t + busy) / dt + kSameTime)) + 1);
    if (log.status == backends::SolveStatus::kInterrupted) {
      out.interrupted = true;
      break;
    }
  }
  out.replans = controller.replans();
  if (!out.interrupted && sim.ok()) sim.run_to(task.T);
  // The last sample is at the time reached; one at a period boundary is already there.
  if (out.interrupted && !out.trajectory.empty() &&
      std::fabs(out.trajectory.back().time - sim.time()) <= kSameTime) {
    out.trajectory.pop_back();
  }
  finish(task, sim, out);
  return out;
}

ClosedLoopResult replay_open_loop(const problem::ProblemConfig& task, const MpcOptions& o,
                                  const backends::SolveResult& plan) {
  check_options(task, o);
  ClosedLoopResult out;
  out.plan = plan;
  const Plan replayed{problem::Layout(task), plan.x, {}, {}, {}, {0, task.T}};
  if (plan.x.size() != replayed.layout.num_variables()) {
    throw std::invalid_argument(
        "stride::mpc::replay_open_loop: the plan is not on the task's grid");
  }
  Simulation sim(task, o, [&](double t, const PlantState&) { return command_of(replayed, t); });
  out.trajectory.push_back(sim.sample());
  for (long k = 1; sim.ok() && task.T - sim.time() > kSameTime; ++k) {
    if (!sim.run_to(std::min(static_cast<double>(k) * o.control_period, task.T))) break;
    out.max_bound_violation = std::max(out.max_bound_violation, sim.bound_violation());
    if (task.T - sim.time() > kSameTime) out.trajectory.push_back(sim.sample());
  }
  finish(task, sim, out);
  return out;
}

}  // namespace stride::mpc
