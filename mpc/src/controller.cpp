#include "stride/mpc/controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>

#include "mpc_words.hpp"
#include "plan.hpp"
#include "reference_replanner.hpp"
#include "stride/mpc/disturbance_observer.hpp"
#include "stride/mpc/horizon_shift.hpp"
#include "stride/mpc/rollout.hpp"
#include "stride/mpc/task_criterion.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/config_error.hpp"
#include "stride/strategies/auto_strategy.hpp"
#include "stride/strategies/grid_transfer.hpp"

namespace stride::mpc {
namespace {

using Clock = std::chrono::steady_clock;

/// The end of horizon `c` as a cost (MpcOptions::terminal_weight): `weight` times the squared
/// distance from its final state in units of `scale_q`, `scale_qd` per coordinate, the bound on
/// it lifted; an infinite unit costs nothing (the coordinate stays free), a zero one stays an
/// exact bound.
void soften_end(problem::ProblemConfig& c, const std::vector<double>& scale_q,
                const std::vector<double>& scale_qd, double weight) {
  const std::size_t n = scale_q.size();
  // Filled in place (GCC 12 misreads locals moved into the optionals as a bad free).
  std::vector<double>& wq = c.q_final_weight.emplace(n, 0.0);
  std::vector<double>& wqd = c.qd_final_weight.emplace(n, 0.0);
  std::vector<double>& tol_q = c.q_final_tolerance.emplace(n, 0.0);
  std::vector<double>& tol_qd = c.qd_final_tolerance.emplace(n, 0.0);
  const auto soften = [&](double unit, double& w, double& tol) {
    if (unit == 0) return;  // exact
    tol = problem::ProblemConfig::kInf;
    if (std::isfinite(unit)) w = weight / (unit * unit);
  };
  for (std::size_t i = 0; i < n; ++i) {
    soften(scale_q[i], wq[i], tol_q[i]);
    soften(scale_qd[i], wqd[i], tol_qd[i]);
  }
}

/// Step k's problem: the task from `start` over `length` on `intervals`, from the measured state
/// (kept inside the bounds, which the transcription fixes it to), to the task's final state when
/// the horizon reaches T, else to the reference's state at its end (within MpcOptions::terminal_box
/// of the criterion's tolerances); its first controls fixed to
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
    if (o.terminal_weight > 0) soften_end(c, box.q, box.qd, o.terminal_weight);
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
    if (o.terminal_weight > 0) {
      const TaskCriterion criterion = task_criterion(task);
      soften_end(c, criterion.q, criterion.qd, o.terminal_weight);
    } else if (o.terminal_box > 0) {
      const TaskCriterion criterion = task_criterion(task);
      std::vector<double> bq(qf.size()), bqd(qf.size());
      for (std::size_t i = 0; i < qf.size(); ++i) {
        bq[i] = o.terminal_box * criterion.q[i];
        bqd[i] = o.terminal_box * criterion.qd[i];
      }
      c.q_final_tolerance = bq;
      c.qd_final_tolerance = bqd;
    }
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
/// solution, the step's barrier, refinement, iteration cap and tolerance (prepare's one-iteration
/// solves use them too, so that what they leave in the cache is what the steps ask for).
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
  so.tolerance = o.tolerance;
  so.analysis_cache = std::move(cache);
  return so;
}

/// One capped solve of horizon h from the reference, for its grid's analysis cache to hold the
/// linear solver's symbolic analysis before the loop: a grid's first solve otherwise pays for it
/// inside its step (8-10 ms at 120-150 intervals, docs/experiments.md, MPC).
void prepare_grid(const problem::ProblemConfig& task, const MpcOptions& o, HorizonGrids& grids,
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

/// std::invalid_argument naming Controller::`who` unless q and qd hold `dof` entries each.
void check_state(const char* who, std::size_t dof, std::span<const double> q,
                 std::span<const double> qd) {
  if (q.size() == dof && qd.size() == dof) return;
  throw std::invalid_argument(std::string("stride::mpc::Controller::") + who + ": a state of " +
                              std::to_string(q.size()) + " + " + std::to_string(qd.size()) +
                              " entries (" + std::to_string(dof) + " + " + std::to_string(dof) +
                              " expected)");
}

}  // namespace

FinalBox final_box(const problem::ProblemConfig& task, const MpcOptions& o) {
  const std::size_t n = task.q_initial.size();
  FinalBox box{std::vector<double>(n, problem::ProblemConfig::kInf),
               std::vector<double>(n, problem::ProblemConfig::kInf)};
  const TaskCriterion criterion = task_criterion(task);
  for (std::size_t i = 0; i < n; ++i) {
    if (i != task.travel_joint && o.final_coordinates == FinalCoordinates::kTravel) continue;
    box.q[i] = criterion.q[i] / kFinalBoxPositionParts;
    box.qd[i] = criterion.qd[i] / kFinalBoxRateParts;
  }
  if (o.final_tolerance_q) box.q = *o.final_tolerance_q;
  if (o.final_tolerance_qd) box.qd = *o.final_tolerance_qd;
  return box;
}

FeedbackGains feedback_gains(const problem::ProblemConfig& task, const MpcOptions& o) {
  const std::vector<std::size_t> joints = task.model.actuated_joints();
  const std::size_t m = joints.size(), n = task.model.dof();
  FeedbackGains g;
  if (o.feedback_frequency > 0) {
    // M's diagonal at the initial pose: inverse dynamics at rest, no gravity, unit accelerations.
    std::vector<double> zero(n, 0.0), e(n, 0.0);
    const double w = o.feedback_frequency;
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = joints[j];
      e[i] = 1;
      const double inertia =
          problem::inverse_dynamics<double>(task.model, task.q_initial, zero, e, {0.0, 0.0})[i];
      e[i] = 0;
      g.kp.push_back(w * w * inertia);
      g.kd.push_back(2 * o.feedback_damping * w * inertia);
    }
  }
  if (o.feedback_kp) g.kp = *o.feedback_kp;
  if (o.feedback_kd) g.kd = *o.feedback_kd;
  if (!g.kp.empty() && g.kd.empty()) g.kd.assign(m, 0.0);
  if (!g.kd.empty() && g.kp.empty()) g.kp.assign(m, 0.0);
  return g;
}

const char* reference_grid_name(ReferenceGrid g) {
  return problem::word_of(kReferenceGridWords, g);
}

problem::ProblemConfig controller_grid_task(const problem::ProblemConfig& task,
                                            const MpcOptions& o) {
  problem::ProblemConfig c = task;
  const double step = std::min(o.horizon, task.T) / o.intervals;
  c.N = std::max(2, static_cast<int>(std::lround(task.T / step)));
  return c;
}

problem::ProblemConfig reference_task(const problem::ProblemConfig& task, const MpcOptions& o) {
  return o.reference == ReferenceGrid::kController ? controller_grid_task(task, o) : task;
}

const char* final_coordinates_name(FinalCoordinates f) {
  return problem::word_of(kFinalCoordinatesWords, f);
}

std::vector<int> grid_intervals(const problem::ProblemConfig& task, const MpcOptions& o) {
  std::set<int> n;
  for (const Horizon& h : step_horizons(task, o)) n.insert(horizon_intervals(task, o, h));
  return {n.begin(), n.end()};
}

const char* delay_name(Delay d) { return problem::word_of(kDelayWords, d); }

const char* step_limit_name(StepLimit s) { return problem::word_of(kStepLimitWords, s); }

const char* step_start_name(StepStart s) { return problem::word_of(kStepStartWords, s); }

const char* shrinking_name(Shrinking s) { return problem::word_of(kShrinkingWords, s); }

namespace {

using problem::ConfigError;

std::string number(double x) { return problem::number_text(x); }

/// The period, the horizon and its intervals, the plant's step and the iteration cap.
void check_timing(const problem::ProblemConfig& task, const MpcOptions& o) {
  if (!(o.control_period > 0 && o.control_period < task.T)) {
    throw ConfigError("mpc.control_period", number(o.control_period),
                      "a number in (0, problem.T = " + number(task.T) + ")");
  }
  if (o.intervals < 2) {
    throw ConfigError("mpc.intervals", std::to_string(o.intervals), "an integer >= 2");
  }
  if (!(o.horizon >= o.control_period)) {
    throw ConfigError("mpc.horizon", number(o.horizon),
                      "at least mpc.control_period = " + number(o.control_period) +
                          " (a step must plan past the next measurement)");
  }
  // A plan whose interval outlasts the period is re-planned before its first control ends: the
  // controls fixed for the delay would be none, and those the plant gets not the plan's.
  const double span = std::min(o.horizon, task.T);
  if (span / o.intervals > o.control_period * (1 + 1e-9)) {
    throw ConfigError(
        "mpc.intervals", std::to_string(o.intervals),
        "at least " +
            std::to_string(static_cast<long long>(std::ceil(span / o.control_period - 1e-9))) +
            " (min(mpc.horizon, problem.T) = " + number(span) +
            " in intervals no longer than mpc.control_period = " + number(o.control_period) + ")");
  }
  if (!(o.plant_step > 0 && o.plant_step <= o.control_period)) {
    throw ConfigError("mpc.plant.step", number(o.plant_step),
                      "a number in (0, mpc.control_period = " + number(o.control_period) + "]");
  }
  if (o.max_iterations < 1) {
    throw ConfigError("mpc.max_iterations", std::to_string(o.max_iterations), "an integer >= 1");
  }
}

/// The feedback's, the observer's and the re-planner's numbers.
void check_gains(const MpcOptions& o) {
  if (!(o.feedback_frequency >= 0 && std::isfinite(o.feedback_frequency))) {
    throw ConfigError("mpc.feedback.frequency", number(o.feedback_frequency),
                      "a finite number >= 0 (rad/s; 0: no feedback unless gains are given)");
  }
  if (!(o.feedback_damping >= 0 && std::isfinite(o.feedback_damping))) {
    throw ConfigError("mpc.feedback.damping", number(o.feedback_damping), "a finite number >= 0");
  }
  if (!(o.replan_period >= 0 && std::isfinite(o.replan_period))) {
    throw ConfigError("mpc.replan.period", number(o.replan_period),
                      "a finite number >= 0 (s; 0: the offline plan throughout)");
  }
  if (o.replan_max_iterations < 1) {
    throw ConfigError("mpc.replan.max_iterations", std::to_string(o.replan_max_iterations),
                      "an integer >= 1");
  }
  if (!(o.disturbance_gain >= 0 && o.disturbance_gain <= 1)) {
    throw ConfigError("mpc.disturbance.gain", number(o.disturbance_gain),
                      "a number in [0, 1] (0: no disturbance observer)");
  }
}

/// The lists: one gain per actuated joint, one tolerance per coordinate, pushes on links.
void check_lists(const problem::ProblemConfig& task, const MpcOptions& o) {
  const std::size_t dof = task.model.dof();
  const auto per_coordinate = [&](const char* key, const std::optional<std::vector<double>>& v) {
    if (v && v->size() != dof) {
      throw ConfigError(key, std::to_string(v->size()) + " entries",
                        std::to_string(dof) + " entries (one per coordinate)");
    }
  };
  const std::size_t actuated = task.model.num_actuated();
  const auto per_actuated = [&](const char* key, const std::optional<std::vector<double>>& gains) {
    if (!gains) return;
    const std::vector<double>& v = *gains;
    if (v.size() != actuated) {
      throw ConfigError(key, std::to_string(v.size()) + " entries",
                        std::to_string(actuated) + " entries (one per actuated joint)");
    }
    for (std::size_t j = 0; j < v.size(); ++j) {
      if (!(v[j] >= 0 && std::isfinite(v[j]))) {
        throw ConfigError(std::string(key) + "[" + std::to_string(j) + "]", number(v[j]),
                          "a finite gain >= 0");
      }
    }
  };
  per_actuated("mpc.feedback.kp", o.feedback_kp);
  per_actuated("mpc.feedback.kd", o.feedback_kd);
  per_coordinate("mpc.final_tolerance.q", o.final_tolerance_q);
  per_coordinate("mpc.final_tolerance.qd", o.final_tolerance_qd);
  for (std::size_t i = 0; i < o.pushes.size(); ++i) {
    const std::string key = "mpc.pushes[" + std::to_string(i) + "]";
    if (o.pushes[i].link >= dof) {
      throw ConfigError(key + ".link", std::to_string(o.pushes[i].link),
                        "the index of one of the " + std::to_string(dof) + " links");
    }
    if (!(o.pushes[i].time >= 0 && o.pushes[i].time <= task.T)) {
      throw ConfigError(key + ".time", number(o.pushes[i].time),
                        "a time in [0, problem.T = " + number(task.T) + "]");
    }
  }
}

/// Settings that are allowed but do not do what they seem to.
std::vector<std::string> option_warnings(const problem::ProblemConfig& task, const MpcOptions& o) {
  const double span = std::min(o.horizon, task.T);
  std::vector<std::string> warnings;
  if (o.terminal_weight > 0 && o.terminal_box > 0) {
    warnings.push_back("mpc.terminal_box = " + number(o.terminal_box) +
                       " has no effect: mpc.terminal_weight = " + number(o.terminal_weight) +
                       " makes every horizon's end a cost instead of a box");
  }
  // The feedback acts at every state the loop passes (the plant's steps): held over a step much
  // longer than its period it lags (a step of 1/5 of the period of 20 rad/s: 60 ms).
  constexpr double kFeedbackStepsPerPeriod = 5;
  if (!feedback_gains(task, o).kp.empty() && o.feedback_frequency > 0 &&
      o.plant_step * o.feedback_frequency > 2 * std::numbers::pi / kFeedbackStepsPerPeriod) {
    warnings.push_back("mpc.plant.step = " + number(o.plant_step) +
                       " s is more than a fifth of the joint feedback's period (mpc.feedback."
                       "frequency = " +
                       number(o.feedback_frequency) +
                       " rad/s): held that long it lags (lower the step, or the frequency)");
  }
  if (o.replan_period > 0 && 2 * o.replan_period + o.horizon >= task.T) {
    warnings.push_back("mpc.replan.period = " + number(o.replan_period) +
                       " has no effect: a re-plan is taken one period after its measurement "
                       "(the first at twice the period) and only while the horizon (mpc.horizon "
                       "= " +
                       number(o.horizon) + ") ends before problem.T = " + number(task.T));
  }
  if (o.horizon > task.T) {
    warnings.push_back("mpc.horizon = " + number(o.horizon) + " is longer than problem.T = " +
                       number(task.T) + ": every step plans to T (a shrinking horizon)");
  }
  // The reference is interpolated onto the controller's grid: much coarser, it is a motion the
  // plant does not follow (N = 40 against 10 ms intervals: the PRR ended 7.6 m off).
  const int plan_N = reference_task(task, o).N;
  const double plan_step = task.T / plan_N, step = span / o.intervals;
  if (plan_step > kCoarsePlanRatio * step) {
    warnings.push_back("problem.N = " + std::to_string(plan_N) +
                       ": the offline plan's intervals (" + number(plan_step) +
                       " s) are more than " + number(kCoarsePlanRatio) + "x the controller's (" +
                       number(step) +
                       " s); the reference may be too coarse to track (raise problem.N)");
  }
  return warnings;
}

}  // namespace

std::vector<std::string> check_options(const problem::ProblemConfig& task, const MpcOptions& o) {
  if (task.periodic) {
    // A receding horizon ends inside the task, where a cycle's end means nothing.
    throw problem::ConfigError("problem.periodic", "true",
                               "false for stride mpc (a controller drives travel-and-stop tasks)");
  }
  check_timing(task, o);
  check_gains(o);
  check_lists(task, o);
  return option_warnings(task, o);
}

backends::SolveResult solve_plan(const problem::ProblemConfig& grid, backends::Solver& solver,
                                 const backends::SolveOptions& base) {
  const strategies::StrategyResult r =
      strategies::run_auto(grid, solver, strategies::WarmStartMode::kIpopt, base);
  return r.answer().result;
}

backends::SolveResult offline_plan(const problem::ProblemConfig& task, const MpcOptions& o,
                                   backends::Solver& solver, const backends::SolveOptions& base) {
  check_options(task, o);
  return solve_plan(reference_task(task, o), solver, base);
}

struct Controller::State {
  State(const problem::ProblemConfig& t, const MpcOptions& options, backends::Solver& s,
        const backends::SolveOptions& b)
      : task(t), o(options), solver(s), base(b) {}

  problem::ProblemConfig task;
  MpcOptions o;
  backends::Solver& solver;
  backends::SolveOptions base;
  std::optional<Plan> reference;
  std::unique_ptr<HorizonGrids> grids;
  std::optional<Plan> current, pending;
  /// The controller's model stepped on the horizons' interval (StepStart::kRollout).
  std::unique_ptr<Plant> model;
  /// What the model is missing (MpcOptions::disturbance_gain), fed every command and measurement.
  std::unique_ptr<DisturbanceObserver> observer;
  /// The reference re-planned beside the steps (MpcOptions::replan_period).
  std::unique_ptr<ReferenceReplanner> replanner;
  std::vector<ReplanLog> replans;
  FeedbackGains gains;
  double pending_at = 0;
  double preparation_wall_s = 0;

  /// The plan in force at t: the pending one once its time has come.
  const Plan& in_force(double t) {
    if (pending && pending_at <= t + kSameTime) {
      current = std::move(*pending);
      pending.reset();
    }
    return *current;
  }
};

Controller::Controller(const problem::ProblemConfig& task, const MpcOptions& o,
                       backends::Solver& solver, const backends::SolveOptions& base)
    : s_(std::make_unique<State>(reference_task(task, o), o, solver, base)) {
  check_options(s_->task, o);
  s_->gains = feedback_gains(s_->task, o);
}

Controller::~Controller() = default;
Controller::Controller(Controller&&) noexcept = default;
Controller& Controller::operator=(Controller&&) noexcept = default;

backends::SolveResult Controller::prepare() {
  backends::SolveResult plan = solve_plan(s_->task, s_->solver, s_->base);
  if (plan.converged()) prepare(plan);
  return plan;
}

void Controller::prepare(const backends::SolveResult& plan) {
  State& s = *s_;
  const problem::Layout layout(s.task);
  if (plan.x.size() != layout.num_variables()) {
    throw std::invalid_argument(
        "stride::mpc::Controller::prepare: the plan is not on the task's "
        "grid (" +
        std::to_string(plan.x.size()) + " variables, " + std::to_string(layout.num_variables()) +
        " expected)");
  }
  const auto t0 = Clock::now();
  s.grids.reset();
  s.reference.emplace(Plan{layout, plan.x, plan.lambda, plan.z_lower, plan.z_upper, {0, s.task.T}});
  s.grids = std::make_unique<HorizonGrids>(s.task, s.o, *s.reference);
  for (const Horizon& h : s.grids->kinds()) {
    prepare_grid(s.task, s.o, *s.grids, h, *s.reference, s.solver, s.base);
  }
  s.model.reset();
  if (s.o.step_start == StepStart::kRollout) {
    // The receding horizon's interval, the longest a step meets (a plant steps at most its step).
    s.model = std::make_unique<Plant>(s.task, std::min(s.o.horizon, s.task.T) / s.o.intervals);
  }
  s.observer.reset();
  if (s.o.disturbance_gain > 0) {
    s.observer =
        std::make_unique<DisturbanceObserver>(s.task, s.o.plant_step, s.o.disturbance_gain);
  }
  s.replanner.reset();
  s.replans.clear();
  if (s.o.replan_period > 0) {
    // The re-plans under the steps' tolerance too (a re-plan starts near its solution as well).
    backends::SolveOptions replans = s.base;
    replans.tolerance = s.o.tolerance;
    s.replanner = std::make_unique<ReferenceReplanner>(s.task, s.o, s.solver.name(), replans);
  }
  s.current = s.reference;
  s.pending.reset();
  s.preparation_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
}

bool Controller::prepared() const { return s_->grids != nullptr; }
double Controller::preparation_wall_s() const { return s_->preparation_wall_s; }
bool Controller::has_feedback() const { return !s_->gains.kp.empty(); }

Command Controller::command(double t, std::span<const double> q, std::span<const double> qd) {
  if (!has_feedback()) return command(t);
  if (!prepared()) throw std::logic_error("stride::mpc::Controller::command before prepare");
  Command c = planned(t);
  State& s = *s_;
  check_state("command", s.task.model.dof(), q, qd);
  std::vector<double> q_plan, qd_plan;
  state_at(s.current->trajectory(), t, q_plan, qd_plan);
  const std::vector<std::size_t> joints = s.task.model.actuated_joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const std::size_t i = joints[j];
    const double kp = s.gains.kp[j], kd = s.gains.kd[j];
    c.u[j] = std::clamp(c.u[j] + kp * (q_plan[i] - q[i]) + kd * (qd_plan[i] - qd[i]),
                        -s.task.u_max[j], s.task.u_max[j]);
  }
  c.until = t;
  if (s.observer) s.observer->commanded(t, c.u);
  return c;
}

const problem::ProblemConfig& Controller::task() const { return s_->task; }
const MpcOptions& Controller::options() const { return s_->o; }
const std::vector<ReplanLog>& Controller::replans() const { return s_->replans; }

bool Controller::replans_at(double t) const {
  return t < s_->task.T - kSameTime && s_->task.T - t >= s_->o.min_horizon;
}

Command Controller::planned(double t) {
  Command c = command_of(s_->in_force(t), t);
  if (s_->pending) c.until = std::min(c.until, s_->pending_at);
  return c;
}

Command Controller::command(double t) {
  if (!prepared()) throw std::logic_error("stride::mpc::Controller::command before prepare");
  Command c = planned(t);
  if (s_->observer) s_->observer->commanded(t, c.u);
  return c;
}

namespace {

/// The solve's account in a step's log: its iterations, status, times and answer.
void log_result(const backends::SolveResult& r, StepLog& log) {
  log.iterations = r.iterations;
  log.status = r.status;
  log.solve_s = r.timings.wall_s;
  log.eval_s = r.timings.eval_wall_s();
  log.linear_solver_s = r.linear_solver.factorization_wall_s + r.linear_solver.backsolve_wall_s;
  log.factorizations = r.linear_solver.factorizations;
  log.inertia_corrections = r.linear_solver.inertia_corrections;
  log.objective = r.objective;
  log.violation = r.constraint_violation;
}

/// A step's solve options with its time cap: a deadline (which stops before an iteration that
/// would not fit) where asked for and supported, else a time limit (which stops after it; an
/// option of the backend's may only tighten it).
backends::SolveOptions capped(backends::SolveOptions so, const MpcOptions& o,
                              const backends::Solver& solver) {
  const bool deadlines = o.step_limit == StepLimit::kDeadline && solver.capabilities().deadline;
  const double share = deadlines ? kStepDeadlineShare : kStepTimeShare;
  const double time_cap = o.max_step_seconds > 0 ? o.max_step_seconds : share * o.control_period;
  if (deadlines) {
    so.deadline_s = time_cap;
  } else {
    so.time_limit_s = time_cap;
  }
  return so;
}

}  // namespace

void Controller::take_due_replan(double t) {
  State& s = *s_;
  if (!s.replanner) return;
  std::optional<Plan> fresh;
  if (std::optional<ReplanLog> taken = s.replanner->take(t, fresh)) {
    if (fresh) *s.reference = std::move(*fresh);
    s.replans.push_back(*taken);
  }
}

StepLog Controller::step(double t, std::span<const double> q, std::span<const double> qd) {
  if (!prepared()) throw std::logic_error("stride::mpc::Controller::step before prepare");
  State& s = *s_;
  check_state("step", s.task.model.dof(), q, qd);
  const problem::ProblemConfig& task = s.task;
  const MpcOptions& o = s.o;
  // A re-plan due now is taken before the step's clock starts: waiting for it is the simulation
  // keeping the steps independent of the machine's speed, not the step's work (its own wall
  // time is logged against the period it had).
  take_due_replan(t);
  const auto wall0 = Clock::now();
  const Plan& applied = s.in_force(t);
  const Horizon to = s.grids->horizon(t);
  HorizonGrids::Grid& grid = s.grids->at(to);
  problem::CollocationNlp& nlp = *grid.nlp;
  const problem::Layout& layout = nlp.layout();
  problem::ProblemConfig config =
      horizon_config(task, o, grid.intervals, to, q, qd, *s.reference,
                     fixed_controls(task, applied, grid.intervals, to, takeover_lead(o)));
  StepLog log;
  if (s.observer) {
    const auto o0 = Clock::now();
    s.observer->measured(t, q, qd);
    log.observer_s = std::chrono::duration<double>(Clock::now() - o0).count();
    config.generalized_force = s.observer->estimate();
    if (s.model) s.model->set_generalized_force(s.observer->estimate());
  }
  if (s.replanner && !s.replanner->running() && s.replanner->starts_at(t)) {
    s.replanner->start(t, q, qd, applied, *s.reference,
                       s.observer ? s.observer->estimate() : std::vector<double>{});
  }
  nlp.reconfigure(config);
  backends::WarmStart start = moved_onto(applied, *s.reference, config, layout, to);
  if (s.model) {
    const auto r0 = Clock::now();
    log.rollout_intervals = static_cast<int>(roll_out(*s.model, config, layout, start.x).intervals);
    log.rollout_s = std::chrono::duration<double>(Clock::now() - r0).count();
  }
  const backends::SolveResult r =
      s.solver.solve(nlp, capped(step_options(s.base, o, start, grid.cache), o, s.solver));
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();

  log.time = t;
  log.horizon = to.length;
  log.intervals = grid.intervals;
  log.fixed_intervals =
      static_cast<int>(config.u_fixed.size() / std::max<std::size_t>(layout.actuated(), 1));
  log_result(r, log);
  log.wall_s = wall;
  if (s.observer) log.disturbance = s.observer->estimate();
  log.overrun = wall > o.control_period;
  // What the step started from, for the log (how far a capped iterate got): measured after the
  // step's clock stopped, since no control depends on it.
  log.start_violation = start_violation(nlp, start.x);
  // A capped solve's iterate is the real-time iteration's answer; a failed one is not used.
  // (Only those that violate the dynamics no more than the step's start: fewer runs met the
  // task, docs/experiments.md, MPC.)
  const bool capped_end = r.status == backends::SolveStatus::kMaxIterations ||
                          r.status == backends::SolveStatus::kTimeLimit;
  log.used = (r.converged() || capped_end) && r.x.size() == layout.num_variables() && finite(r.x);
  const double delay = o.delay == Delay::kNone ? 0.0 : std::max(wall, takeover_lead(o));
  log.applied_at = t + delay;
  if (log.used) {
    s.pending.emplace(Plan{layout, r.x, r.lambda, r.z_lower, r.z_upper, to});
    s.pending_at = log.applied_at;
  }
  return log;
}

}  // namespace stride::mpc
