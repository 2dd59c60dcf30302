#include "stride/mpc/controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>

#include "stride/mpc/horizon_shift.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/strategies/auto_strategy.hpp"
#include "stride/strategies/grid_transfer.hpp"

namespace stride::mpc {
namespace {

using Clock = std::chrono::steady_clock;

/// Times closer than this (s) are the same instant.
constexpr double kSameTime = 1e-9;

/// A plan: a solution, its grid and the horizon it spans.
struct Plan {
  problem::Layout layout;
  std::vector<double> x, lambda, z_lower, z_upper;
  Horizon horizon;
  Trajectory trajectory() const { return {layout, x, horizon}; }
};

/// Step k's problem: the task from `start` over `length` on `intervals`, from the measured state
/// (kept inside the bounds, which the transcription fixes it to), to the task's final state when
/// the horizon reaches T, else to the reference's state at its end; its first controls fixed to
/// `u_fixed` (fixed_controls).
problem::ProblemConfig horizon_config(const problem::ProblemConfig& task, const MpcOptions& o,
                                      int intervals, const Horizon& h, std::span<const double> q,
                                      std::span<const double> qd, const Plan& reference,
                                      std::vector<double> u_fixed) {
  problem::ProblemConfig c = task;
  c.N = intervals;
  c.T = h.length;
  c.u_fixed = std::move(u_fixed);
  for (std::size_t i = 0; i < q.size(); ++i) {
    c.q_initial[i] = std::clamp(q[i], task.q_lower[i], task.q_upper[i]);
    c.qd_initial[i] = std::clamp(qd[i], -task.qd_max[i], task.qd_max[i]);
  }
  if (h.start + h.length >= task.T - kSameTime) {
    c.q_final = task.final_configuration();
    const FinalBox box = final_box(task, o);
    c.q_final_tolerance = box.q;
    c.qd_final_tolerance = box.qd;
  } else {
    std::vector<double> qf, qdf;
    state_at(reference.trajectory(), h.start + h.length, qf, qdf);
    // Inside the bounds, as the measured state: Ipopt's bound relaxation leaves the reference
    // up to ~1e-8 outside (a joint at its limit), which the configuration refuses.
    for (std::size_t i = 0; i < qf.size(); ++i) {
      qf[i] = std::clamp(qf[i], task.q_lower[i], task.q_upper[i]);
      qdf[i] = std::clamp(qdf[i], -task.qd_max[i], task.qd_max[i]);
    }
    c.q_final = qf;
    c.qd_final = qdf;
  }
  return c;
}

/// When a step's plan takes over, after its measurement at t: at t under Delay::kNone, one control
/// period later under kPeriod; under kMeasured it is known only when the solve is done (t then).
double takeover_lead(const MpcOptions& o) {
  return o.delay == Delay::kPeriod ? o.control_period : 0.0;
}

/// The controls the plant is given on those of horizon h's intervals (`intervals` of them) that
/// end by h.start + lead: the applied plan's at each interval's start, within the limits; all
/// intervals but the last at most, so that a step has a control to choose.
std::vector<double> fixed_controls(const problem::ProblemConfig& task, const Plan& applied,
                                   int intervals, const Horizon& h, double lead) {
  const double step = h.length / intervals;
  const int count =
      std::min(intervals - 1, static_cast<int>(std::floor(lead / step + kSameTime / step)));
  std::vector<double> u;
  for (int k = 0; k < count; ++k) {
    const std::vector<double> uk = control_at(applied.trajectory(), h.start + k * step + kSameTime);
    for (std::size_t j = 0; j < uk.size(); ++j) {
      u.push_back(std::clamp(uk[j], -task.u_max[j], task.u_max[j]));
    }
  }
  return u;
}

/// The largest violation of the horizon's constraints at x moved inside the variable bounds,
/// as Ipopt starts from it (the fixed initial state at the measurement); infinite when the
/// evaluation fails.
double start_violation(problem::Nlp& nlp, std::vector<double> x) {
  const auto lo = nlp.variable_lower(), hi = nlp.variable_upper();
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  std::vector<double> g(nlp.num_constraints());
  if (!nlp.constraints(x, g).ok) return std::numeric_limits<double>::infinity();
  const auto gl = nlp.constraint_lower(), gu = nlp.constraint_upper();
  double worst = 0;
  for (std::size_t j = 0; j < g.size(); ++j) worst = std::max({worst, gl[j] - g[j], g[j] - gu[j]});
  return worst;
}

bool finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

/// The plant driven by a plan, with a plan that takes over at a given time and pushes at theirs.
class Simulation {
 public:
  Simulation(const problem::ProblemConfig& task, const MpcOptions& o, Plan first)
      : task_(task),
        plant_(plant_config(task, o.mismatch), o.plant_step),
        state_(plant_.at_rest(task.q_initial)),
        current_(std::move(first)),
        pushes_(o.pushes) {
    state_.qd = task.qd_initial;
    std::sort(pushes_.begin(), pushes_.end(),
              [](const Push& a, const Push& b) { return a.time < b.time; });
  }

  double time() const { return t_; }
  const PlantState& state() const { return state_; }
  const Plan& plan() const { return current_; }
  bool ok() const { return failure_.empty(); }
  const std::string& failure() const { return failure_; }

  /// `next` takes over at time `at` (at or after now).
  void take_over(Plan next, double at) {
    pending_ = std::move(next);
    pending_at_ = at;
    if (pending_at_ <= t_ + kSameTime) switch_plan();
  }

  std::vector<double> control() const { return control_at(current_.trajectory(), t_ + kSameTime); }

  /// Integrates up to `until`, the control piecewise constant between the plan's interval
  /// boundaries, the plan switched and pushes applied at their times. False when the plant
  /// failed (failure()).
  bool run_to(double until) {
    while (ok() && until - t_ > kSameTime) {
      double next = until;
      if (pending_) next = std::min(next, pending_at_);
      if (push_ < pushes_.size()) next = std::min(next, std::max(pushes_[push_].time, t_));
      const Horizon& h = current_.horizon;
      const double step = h.step(current_.layout);
      const double k = std::floor((t_ + kSameTime - h.start) / step);
      if (k >= 0 && k + 1 < static_cast<double>(current_.layout.intervals())) {
        next = std::min(next, h.start + (k + 1) * step);
      }
      if (next - t_ > kSameTime) {
        const AdvanceReport r = plant_.advance(state_, control(), next - t_);
        if (!r.ok) {
          failure_ = r.failure + " (t = " + std::to_string(t_) + " s)";
          return false;
        }
      }
      t_ = std::max(t_, next);
      while (push_ < pushes_.size() && pushes_[push_].time <= t_ + kSameTime) {
        plant_.push(state_, pushes_[push_++]);
      }
      if (pending_ && pending_at_ <= t_ + kSameTime) switch_plan();
    }
    return ok();
  }

  Sample sample() const { return {t_, state_.q, state_.qd, control(), state_.forces}; }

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
  void switch_plan() {
    current_ = std::move(*pending_);
    pending_.reset();
  }

  const problem::ProblemConfig& task_;
  Plant plant_;
  PlantState state_;
  Plan current_;
  std::optional<Plan> pending_;
  double pending_at_ = 0;
  std::vector<Push> pushes_;
  std::size_t push_ = 0;
  double t_ = 0;
  std::string failure_;
};

/// The warm start of horizon `to` (of `layout`, configured as `config`): the last plan moved onto
/// it, primal and dual, the reference filling in past the last plan's end (a receding horizon
/// moved on).
backends::WarmStart moved_onto(const Plan& last, const Plan& reference,
                               const problem::ProblemConfig& config, const problem::Layout& layout,
                               const Horizon& to) {
  backends::WarmStart start;
  const Trajectory ref = reference.trajectory();
  const Trajectory ref_lambda{reference.layout, reference.lambda, reference.horizon};
  const Trajectory ref_zl{reference.layout, reference.z_lower, reference.horizon};
  const Trajectory ref_zu{reference.layout, reference.z_upper, reference.horizon};
  const bool ref_duals = reference.lambda.size() == reference.layout.num_constraints() &&
                         reference.z_lower.size() == reference.layout.num_variables() &&
                         reference.z_upper.size() == reference.layout.num_variables();
  start.x = shift_variables(last.trajectory(), layout, to, &ref);
  strategies::project_contact_forces(config, start.x);
  if (last.lambda.size() == last.layout.num_constraints()) {
    start.lambda = shift_constraints({last.layout, last.lambda, last.horizon}, layout, to,
                                     ref_duals ? &ref_lambda : nullptr);
  }
  if (last.z_lower.size() == last.layout.num_variables() &&
      last.z_upper.size() == last.layout.num_variables()) {
    start.z_lower = shift_variables({last.layout, last.z_lower, last.horizon}, layout, to,
                                    ref_duals ? &ref_zl : nullptr);
    start.z_upper = shift_variables({last.layout, last.z_upper, last.horizon}, layout, to,
                                    ref_duals ? &ref_zu : nullptr);
  }
  return start;
}

/// The horizon of a step at t: to the reference's state at t + H or to the task's end.
Horizon horizon_from(const problem::ProblemConfig& task, const MpcOptions& o, double t) {
  return {t, std::min(o.horizon, task.T - t)};
}

/// Every horizon a step can meet: measurements fall on the period's multiples.
std::vector<Horizon> step_horizons(const problem::ProblemConfig& task, const MpcOptions& o) {
  std::vector<Horizon> out;
  for (long m = 0; static_cast<double>(m) * o.control_period < task.T - kSameTime; ++m) {
    const double t = static_cast<double>(m) * o.control_period;
    if (m > 0 && task.T - t < o.min_horizon) break;
    out.push_back(horizon_from(task, o, t));
  }
  return out;
}

int horizon_intervals(const problem::ProblemConfig& task, const MpcOptions& o, const Horizon& h) {
  if (o.shrinking == Shrinking::kShorterIntervals) return o.intervals;
  const double step = std::min(o.horizon, task.T) / o.intervals;
  return std::clamp(static_cast<int>(std::lround(h.length / step)), 2, o.intervals);
}

/// The horizons' transcriptions, one per number of intervals, recorded before the loop (as
/// acados generates its solver before it runs): a step only reconfigures its grid's. Each has its
/// own analysis cache, since a grid's KKT pattern is its own.
class HorizonGrids {
 public:
  struct Grid {
    int intervals = 0;
    std::unique_ptr<problem::CollocationNlp> nlp;
    std::shared_ptr<backends::AnalysisCache> cache;
  };

  HorizonGrids(const problem::ProblemConfig& task, const MpcOptions& o, const Plan& reference)
      : task_(task), o_(o), reference_(reference) {
    std::set<std::pair<int, bool>> seen;
    for (const Horizon& h : step_horizons(task, o)) {
      add(h);
      if (seen.emplace(horizon_intervals(task, o, h), ends_at_T(h)).second) kinds_.push_back(h);
    }
  }

  /// One horizon of each kind a step can meet: each grid, and of the one that both recedes and
  /// reaches T, both ends (the final box frees variables a receding end fixes: another KKT
  /// pattern).
  const std::vector<Horizon>& kinds() const { return kinds_; }

  Horizon horizon(double t) const { return horizon_from(task_, o_, t); }

  /// The grid of horizon h (recorded now if no measurement time was expected to meet it).
  Grid& at(const Horizon& h) {
    const int n = horizon_intervals(task_, o_, h);
    auto it = grids_.find(n);
    return it != grids_.end() ? it->second : add(h);
  }

 private:
  Grid& add(const Horizon& h) {
    const int n = horizon_intervals(task_, o_, h);
    Grid& g = grids_[n];
    if (!g.nlp) {
      g.intervals = n;
      g.nlp = std::make_unique<problem::CollocationNlp>(
          horizon_config(task_, o_, n, h, task_.q_initial, task_.qd_initial, reference_,
                         fixed_controls(task_, reference_, n, h, takeover_lead(o_))));
      g.cache = backends::make_analysis_cache();
    }
    return g;
  }

  bool ends_at_T(const Horizon& h) const { return h.start + h.length >= task_.T - kSameTime; }

  const problem::ProblemConfig& task_;
  const MpcOptions& o_;
  const Plan& reference_;
  std::map<int, Grid> grids_;
  std::vector<Horizon> kinds_;
};

/// The solve options of a step from `start` on a grid with `cache`: a warm start near its
/// solution, the step's barrier, refinement and iteration cap (prepare's one-iteration solves
/// use them too, so that what they leave in the cache is what the steps ask for).
backends::SolveOptions step_options(const backends::SolveOptions& base, const MpcOptions& o,
                                    const backends::WarmStart& start,
                                    std::shared_ptr<backends::AnalysisCache> cache) {
  backends::SolveOptions so = base;
  so.warm_start = &start;
  so.warm_start_near_solution = true;
  so.initial_barrier = o.initial_barrier;
  if (o.final_barrier > 0) so.final_barrier = o.final_barrier;
  so.refinement_on_demand = o.refinement_on_demand;
  so.iteration_cap = o.max_iterations;
  so.analysis_cache = std::move(cache);
  return so;
}

/// One capped solve of horizon h from the reference, for its grid's analysis cache to hold the
/// linear solver's symbolic analysis before the loop: a grid's first solve otherwise pays for it
/// inside its step (8-10 ms at 120-150 intervals, docs/experiments.md, MPC).
void prepare(const problem::ProblemConfig& task, const MpcOptions& o, HorizonGrids& grids,
             const Horizon& h, const Plan& reference, backends::Solver& solver,
             const backends::SolveOptions& base) {
  HorizonGrids::Grid& grid = grids.at(h);
  std::vector<double> q, qd;
  state_at(reference.trajectory(), h.start, q, qd);
  // Its first controls fixed as a step's are (the KKT matrix's pattern is the step's).
  const problem::ProblemConfig config =
      horizon_config(task, o, grid.intervals, h, q, qd, reference,
                     fixed_controls(task, reference, grid.intervals, h, takeover_lead(o)));
  grid.nlp->reconfigure(config);
  const backends::WarmStart start = moved_onto(reference, reference, config, grid.nlp->layout(), h);
  backends::SolveOptions so = step_options(base, o, start, grid.cache);
  so.iteration_cap = 1;
  solver.solve(*grid.nlp, so);
}

void check(const problem::ProblemConfig& task, const MpcOptions& o) {
  const auto bad = [](const std::string& what) {
    throw std::invalid_argument("stride::mpc: " + what);
  };
  if (!(o.control_period > 0 && o.control_period < task.T)) {
    bad("control_period must be in (0, T)");
  }
  if (o.intervals < 2) bad("intervals must be at least 2");
  if (!(o.horizon > 0)) bad("horizon must be positive");
  if (!(o.plant_step > 0 && o.plant_step <= o.control_period)) {
    bad("plant_step must be in (0, control_period]");
  }
  if (o.max_iterations < 1) bad("max_iterations must be at least 1");
}

void finish(const problem::ProblemConfig& task, Simulation& sim, ClosedLoopResult& out) {
  out.plant_ok = sim.ok();
  out.failure = sim.failure();
  out.trajectory.push_back(sim.sample());
  const std::vector<double> qf = task.final_configuration();
  for (std::size_t i = 0; i < qf.size(); ++i) {
    out.final_error.push_back(sim.state().q[i] - qf[i]);
    out.final_velocity.push_back(sim.state().qd[i]);
  }
}

}  // namespace

FinalBox final_box(const problem::ProblemConfig& task, const MpcOptions& o) {
  constexpr double kTravel = 0.002, kTravelSpeed = 0.01;  // the criterion's 1/10 and 1/5
  const std::size_t n = task.q_initial.size();
  FinalBox box{std::vector<double>(n, problem::ProblemConfig::kInf),
               std::vector<double>(n, problem::ProblemConfig::kInf)};
  if (task.travel_joint < n) box.q[task.travel_joint] = kTravel;
  if (task.travel_joint < n) box.qd[task.travel_joint] = kTravelSpeed;
  if (o.final_tolerance_q) box.q = *o.final_tolerance_q;
  if (o.final_tolerance_qd) box.qd = *o.final_tolerance_qd;
  return box;
}

std::vector<int> grid_intervals(const problem::ProblemConfig& task, const MpcOptions& o) {
  std::set<int> n;
  for (const Horizon& h : step_horizons(task, o)) n.insert(horizon_intervals(task, o, h));
  return {n.begin(), n.end()};
}

const char* delay_name(Delay d) {
  switch (d) {
    case Delay::kNone:
      return "none";
    case Delay::kPeriod:
      return "period";
    case Delay::kMeasured:
      break;
  }
  return "measured";
}

const char* step_limit_name(StepLimit s) {
  return s == StepLimit::kDeadline ? "deadline" : "time_limit";
}

const char* shrinking_name(Shrinking s) {
  return s == Shrinking::kShorterIntervals ? "shorter_intervals" : "fewer_intervals";
}

backends::SolveResult offline_plan(const problem::ProblemConfig& task, const MpcOptions& o,
                                   backends::Solver& solver, const backends::SolveOptions& base) {
  check(task, o);
  const strategies::StrategyResult r =
      strategies::run_auto(task, solver, strategies::WarmStartMode::kIpopt, base);
  return r.answer().result;
}

ClosedLoopResult run_mpc(const problem::ProblemConfig& task, const MpcOptions& o,
                         backends::Solver& solver, const backends::SolveOptions& base,
                         const backends::SolveResult& plan,
                         const std::function<void(const StepLog&)>& on_step) {
  check(task, o);
  ClosedLoopResult out;
  out.plan = plan;
  const Plan reference{problem::Layout(task), plan.x,       plan.lambda,
                       plan.z_lower,          plan.z_upper, {0, task.T}};
  if (plan.x.size() != reference.layout.num_variables()) {
    throw std::invalid_argument("stride::mpc::run_mpc: the plan is not on the task's grid");
  }
  const auto prepare0 = Clock::now();
  HorizonGrids grids(task, o, reference);
  for (const Horizon& h : grids.kinds()) prepare(task, o, grids, h, reference, solver, base);
  out.preparation_wall_s = std::chrono::duration<double>(Clock::now() - prepare0).count();
  Simulation sim(task, o, reference);
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dt = o.control_period;
  // A deadline stops a step before an iteration that would not fit; a time limit after it.
  const bool deadlines = o.step_limit == StepLimit::kDeadline && solver.capabilities().deadline;
  const double share = deadlines ? kStepDeadlineShare : kStepTimeShare;
  const double time_cap = o.max_step_seconds > 0 ? o.max_step_seconds : share * dt;
  const std::string time_limit = backends::time_limit_option(solver.name());

  long measurement = 1;  // the next measurement is at measurement * dt
  out.trajectory.push_back(sim.sample());
  // Every period boundary is sampled; a measurement (and a step) is at those the controller is
  // free for.
  for (long period = 1; sim.ok() && task.T - sim.time() > kSameTime; ++period) {
    if (!sim.run_to(std::min(static_cast<double>(period) * dt, task.T))) break;
    const double t = sim.time();
    if (task.T - t <= kSameTime) break;
    out.trajectory.push_back(sim.sample());
    out.max_bound_violation = std::max(out.max_bound_violation, sim.bound_violation());
    if (period < measurement) continue;  // still solving the last step
    if (task.T - t < o.min_horizon) {
      ++measurement;
      continue;
    }
    std::vector<double> q = sim.state().q, qd = sim.state().qd;
    for (double& v : q) v += o.noise_q * unit(rng);
    for (double& v : qd) v += o.noise_qd * unit(rng);

    const auto wall0 = Clock::now();
    const Horizon to = grids.horizon(t);
    HorizonGrids::Grid& grid = grids.at(to);
    problem::CollocationNlp& nlp = *grid.nlp;
    const problem::Layout& layout = nlp.layout();
    const problem::ProblemConfig config =
        horizon_config(task, o, grid.intervals, to, q, qd, reference,
                       fixed_controls(task, sim.plan(), grid.intervals, to, takeover_lead(o)));
    nlp.reconfigure(config);
    const backends::WarmStart start = moved_onto(sim.plan(), reference, config, layout, to);
    backends::SolveOptions so = step_options(base, o, start, grid.cache);
    if (deadlines) {
      so.deadline_s = time_cap;
    } else if (!so.options.count(time_limit)) {
      so.options[time_limit] = time_cap;
    }
    const backends::SolveResult r = solver.solve(nlp, so);
    const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
    // What the step started from, for the log (how far a capped iterate got): measured after
    // the step's clock stopped, since no control depends on it.
    const double violation0 = start_violation(nlp, start.x);

    StepLog log;
    log.time = t;
    log.horizon = to.length;
    log.intervals = grid.intervals;
    log.fixed_intervals =
        static_cast<int>(config.u_fixed.size() / std::max<std::size_t>(layout.actuated(), 1));
    log.iterations = r.iterations;
    log.status = r.status;
    log.wall_s = wall;
    log.solve_s = r.timings.wall_s;
    log.eval_s = r.timings.eval_wall_s();
    log.linear_solver_s = r.linear_solver.factorization_wall_s + r.linear_solver.backsolve_wall_s;
    log.factorizations = r.linear_solver.factorizations;
    log.inertia_corrections = r.linear_solver.inertia_corrections;
    log.overrun = wall > dt;
    log.objective = r.objective;
    log.violation = r.constraint_violation;
    // A capped solve's iterate is the real-time iteration's answer; a failed one is not used.
    // (Only those that violate the dynamics no more than the step's start: fewer runs met the
    // task, docs/experiments.md, MPC.)
    const bool capped = r.status == backends::SolveStatus::kMaxIterations ||
                        r.status == backends::SolveStatus::kTimeLimit;
    log.start_violation = violation0;
    log.used = (r.converged() || capped) && r.x.size() == layout.num_variables() && finite(r.x);
    const double delay = o.delay == Delay::kNone ? 0.0 : std::max(wall, takeover_lead(o));
    log.applied_at = t + delay;
    if (log.used) {
      sim.take_over({layout, r.x, r.lambda, r.z_lower, r.z_upper, to}, t + delay);
    }
    out.compute_wall_s += wall;
    out.steps.push_back(log);
    if (on_step) on_step(log);
    // The next measurement: the first period boundary after this step's compute.
    const double busy = o.delay == Delay::kNone ? 0.0 : wall;
    measurement =
        std::max(measurement + 1, static_cast<long>(std::floor((t + busy) / dt + kSameTime)) + 1);
    if (r.status == backends::SolveStatus::kInterrupted) break;
  }
  if (sim.ok()) sim.run_to(task.T);
  finish(task, sim, out);
  out.max_bound_violation = std::max(out.max_bound_violation, sim.bound_violation());
  return out;
}

ClosedLoopResult replay_open_loop(const problem::ProblemConfig& task, const MpcOptions& o,
                                  const backends::SolveResult& plan) {
  check(task, o);
  ClosedLoopResult out;
  out.plan = plan;
  Simulation sim(task, o, {problem::Layout(task), plan.x, {}, {}, {}, {0, task.T}});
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
