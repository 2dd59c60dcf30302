#pragma once
// MPC of a task (reach q_final and stop at T): the controller, which a robot's loop calls. The
// offline optimum (the task solved on its own grid) is the reference. At each measurement a
// horizon [t, t + H] of a fixed number of intervals is solved from the measured state: ending on
// the reference's state at t + H (a receding horizon tracking the optimum), or, once t + H
// reaches T (and always when H >= T), in a box around the task's own final state (a shrinking
// horizon). Each solve is warm-started from the last plan moved onto its horizon (primal and
// dual, horizon_shift.hpp), under an iteration cap and a time cap, and the new plan takes over
// one control period after its measurement, its controls until then fixed to those the plant is
// given (Delay::kPeriod; or as soon as it is ready, kMeasured). Once the horizon shrinks, its
// intervals keep their length and become fewer (Shrinking). Every horizon's transcription is
// recorded before the loop, one per number of intervals, each with its own analysis cache: a
// step reconfigures one (the horizon's length, initial and final states are parameters and
// bounds). The closed loop on a simulated plant is beside it (closed_loop.hpp), through this
// API alone.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "stride/backends/solver.hpp"
#include "stride/mpc/plant.hpp"
#include "stride/problem/config.hpp"

namespace stride::mpc {

enum class Delay {
  /// A plan applies from its measurement time plus the solve's wall time.
  kMeasured,
  /// From its measurement time: the ideal controller (deterministic, for tests).
  kNone,
  /// From its measurement time plus one control period (or its solve's wall time, if longer),
  /// and its horizon's controls before then are fixed to those the plant is given (the last
  /// plan's): what it plans from its measurement is what the plant will do. Under kMeasured a
  /// plan's first controls are ones the plant never gets.
  kPeriod,
};

/// "measured", "none" or "period" (the configuration's words).
const char* delay_name(Delay d);

/// How a horizon that reaches T shrinks.
enum class Shrinking {
  /// Its intervals keep the receding horizon's length and become fewer: each step's model is the
  /// last step's, and its warm start a solution of it moved in time.
  kFewerIntervals,
  /// It keeps `intervals`, each shorter every step: each step's model differs from the last's
  /// (the contact's timing with it), so a step near T re-plans the contact (the old default,
  /// kept for comparison: docs/experiments.md, MPC).
  kShorterIntervals,
};

/// "fewer_intervals" or "shorter_intervals" (the configuration's words).
const char* shrinking_name(Shrinking s);

/// The default time limit of a step, as a share of the control period: Ipopt checks its limit
/// between iterations, so a step ends up to one iteration after it, and 0.7 keeps that inside
/// the period (measured against the whole period: docs/experiments.md, MPC).
inline constexpr double kStepTimeShare = 0.7;

/// Which coordinates the default final box holds (final_box).
enum class FinalCoordinates {
  /// The travelling coordinate alone, the others free within their bounds.
  kTravel,
  /// Every coordinate the task's criterion judges (task_criterion.hpp).
  kTask,
};

/// "travel" or "task" (the configuration's words).
const char* final_coordinates_name(FinalCoordinates f);

/// Where a step starts.
enum class StepStart {
  /// The last plan moved onto the horizon (primal and dual, horizon_shift.hpp).
  kShift,
  /// The moved plan's states re-simulated from the measured state through its controls, on the
  /// controller's model (no defect anywhere; the duals as kShift's).
  kRollout,
};

/// "shift" or "rollout" (the configuration's words).
const char* step_start_name(StepStart s);

/// The grid of the controller's reference, the offline plan.
enum class ReferenceGrid {
  /// The task's own, problem.N intervals over [0, T].
  kTask,
  /// The controller's: intervals of a step's length (controller_grid_task).
  kController,
};

/// "task" or "controller" (the configuration's words).
const char* reference_grid_name(ReferenceGrid g);

/// How a step's time budget is kept.
enum class StepLimit {
  /// The solver's time limit, checked between iterations: the iteration that crosses it still
  /// runs, so a step can end one iteration (3-5 ms with inertia corrections) past its budget.
  kTimeLimit,
  /// A deadline (SolveOptions::deadline_s, where the solver has one): the step stops before an
  /// iteration that, as long as the longest so far, would end past it. No overrun, but fewer runs
  /// met the task than under the time limit (docs/experiments.md, MPC).
  kDeadline,
};

/// "time_limit" or "deadline" (the configuration's words).
const char* step_limit_name(StepLimit s);

/// The default budget of a step under StepLimit::kDeadline, as a share of the control period:
/// the deadline already leaves room for the iteration it would not start (docs/experiments.md,
/// MPC).
inline constexpr double kStepDeadlineShare = 0.85;

/// The default final box (final_box) as parts of the task criterion's tolerance: a tenth of it
/// on the positions, a fifth on the rates, so that a plan ending inside the box meets the task
/// with room for the plant's drift in the last period.
inline constexpr double kFinalBoxPositionParts = 10, kFinalBoxRateParts = 5;

struct MpcOptions {
  double control_period = 0.02;  // s
  /// The horizon (s); at least the task's T: always to the end (shrinking).
  double horizon = 1.5;
  /// Intervals of every horizon: 150 over 1.5 s is a 10 ms step, near enough to the plant's
  /// contact timing that a step re-solves in a few iterations (docs/experiments.md, MPC).
  int intervals = 150;
  /// Below this much of the task left, the last plan is kept. A short horizon of fewer intervals
  /// is cheap, and re-planning that late keeps a plant with other masses from drifting in the
  /// end (docs/experiments.md, MPC).
  double min_horizon = 0.06;  // s
  /// Per step (SolveOptions::iteration_cap): a capped step's iterate is used (real-time
  /// iteration), so the cap bounds the step's time.
  std::int64_t max_iterations = 8;
  Shrinking shrinking = Shrinking::kFewerIntervals;
  /// The horizon that ends at T ends in a box around the task's final state of these half-widths
  /// per coordinate (ProblemConfig::q_final_tolerance; zeros: exactly on it, the old default).
  /// Absent: final_box's default, a share of the task's criterion (final_coordinates says which).
  std::optional<std::vector<double>> final_tolerance_q, final_tolerance_qd;
  /// kTask: the whole-task criterion judges every coordinate, which a box on the travelling one
  /// alone does not meet (docs/experiments.md, MPC off its table).
  FinalCoordinates final_coordinates = FinalCoordinates::kTask;
  /// A receding horizon ends within this many times the task criterion's tolerances of the
  /// reference's state (task_criterion.hpp), per coordinate; 0: exactly on it. Why: a plant the
  /// disturbance has put where the reference's state at t + H cannot be reached makes an exact
  /// end infeasible, and an infeasible step's plan is not used.
  double terminal_box = 0;
  /// Above 0, every horizon's end is a cost instead of a bound (ProblemConfig::q_final_weight):
  /// a receding one's this weight times the sum over coordinates of the squared distance from the
  /// reference's state in units of the task criterion's tolerances, the one at T this weight
  /// times that from the task's final state in units of final_box's half-widths (a coordinate
  /// the box leaves free costs nothing, one it holds exactly stays exact). Why: under a model
  /// mismatch the plant reaches states from which a bound on the end cannot be met, and a step
  /// that cannot be solved leaves the plant on a plan made for another state; a cost keeps every
  /// step solvable, as near the end as the plant can get (a soft terminal set). 0: bounds.
  double terminal_weight = 0;
  StepStart step_start = StepStart::kShift;
  /// A feedback on the actuated joints around the plan in force, at every state the loop passes
  /// (Controller::command(t, q, qd); the closed loop: every plant step):
  /// u_j = u_plan + kp_j (q_plan - q) + kd_j (qd_plan - qd) on joint i = joint j's, within the
  /// limits. Its gains by default give each joint alone, with the inertia it moves at the task's
  /// initial pose (M_ii), a natural frequency `feedback_frequency` (rad/s) and a damping ratio
  /// `feedback_damping`: kp = w^2 M_ii, kd = 2 zeta w M_ii (feedback_gains); given, kp and kd per
  /// actuated joint replace them; a frequency of 0 and no gains: no feedback. Why: between
  /// re-plans, and through steps that end capped far from converged, the plant drifts from the
  /// plan under a model mismatch until the next step starts from a state the plan cannot reach; a
  /// joint loop (the inner loop of a legged robot's controller) holds it near the plan; gains
  /// from the inertia keep a light joint stable (measured: docs/experiments.md, MPC off its
  /// table).
  double feedback_frequency = 20;  // rad/s
  double feedback_damping = 0.7;
  std::optional<std::vector<double>> feedback_kp{}, feedback_kd{};
  /// Above 0, the steps plan with an estimate of what the model is missing, a constant
  /// generalized force per coordinate (disturbance_observer.hpp), each measurement moving it by
  /// this share of the force that explains the motion since the last; 0: none, the default: it
  /// fixes the slopes and loses the held-out table as a whole, every step dearer
  /// (docs/experiments.md, MPC off its table).
  double disturbance_gain = 0;
  /// Above 0, the reference is re-planned every this many seconds (reference_replanner.hpp): the
  /// task from the measured state to T on the controller's intervals, with the disturbance
  /// estimate, on a thread of its own, each taken one period after its measurement while the
  /// horizon still recedes; 0: the offline plan throughout, the default: a re-planned reference
  /// is a new terminal state, which the steps cannot end on within their budget
  /// (docs/experiments.md, MPC off its table).
  double replan_period = 0;
  /// Each re-plan's iteration cap: a re-plan that has not converged by then is not used.
  std::int64_t replan_max_iterations = 100;
  /// The grid of the offline plan the controller tracks (controller_grid_task): the controller's
  /// own, which a plan interpolated from a coarser grid does not match (docs/experiments.md, MPC
  /// off its table).
  ReferenceGrid reference = ReferenceGrid::kController;
  /// Where each step's barrier starts (SolveOptions::initial_barrier): the last plan is nearly
  /// optimal, and a barrier restarted higher leaves it (docs/experiments.md, MPC).
  double initial_barrier = 1e-6;
  /// Where each step's barrier ends (SolveOptions::final_barrier; 0: the solver's default, 0).
  /// Ending at the initial barrier makes steps cheaper but met the task less often off the table
  /// it was measured on (docs/experiments.md, MPC).
  double final_barrier = 0;
  /// SolveOptions::refinement_on_demand for every step: one back-solve less an iteration
  /// (docs/experiments.md, MPC).
  bool refinement_on_demand = true;
  /// Each step's optimality tolerance (Ipopt's tol, unless the backend's options give one): a
  /// step starts near its solution (the steps were measured with 1e-6: docs/experiments.md, MPC).
  /// The controller applies it to its steps, their preparation and the re-plans, whatever the
  /// caller's SolveOptions say; not to the offline plan.
  double tolerance = 1e-6;
  /// Each step's time budget; 0: kStepTimeShare (time limit) or kStepDeadlineShare (deadline)
  /// of the control period.
  double max_step_seconds = 0;
  StepLimit step_limit = StepLimit::kTimeLimit;
  double plant_step = 1e-3;  // s
  Mismatch mismatch{};
  std::vector<Push> pushes{};
  double noise_q = 0, noise_qd = 0;  // standard deviations of the measurement noise
  std::uint64_t seed = 1;
  /// kPeriod: a plan's first controls are the plant's (docs/experiments.md, MPC).
  Delay delay = Delay::kPeriod;
};

/// The task on the controller's grid: N such that T / N is a step's interval,
/// min(horizon, T) / intervals. The fair open-loop baseline's plan is solved on it.
problem::ProblemConfig controller_grid_task(const problem::ProblemConfig& task,
                                            const MpcOptions& o);

/// The task whose plan the controller tracks: `task`, or under ReferenceGrid::kController the
/// task on the controller's grid.
problem::ProblemConfig reference_task(const problem::ProblemConfig& task, const MpcOptions& o);

/// The box the horizon that ends at T ends in: MpcOptions::final_tolerance_q/qd, or by default a
/// tenth of the criterion's position tolerance and a fifth of its rate tolerance
/// (task_criterion.hpp: 2 mm and 1 cm/s on the travelling coordinate) on the coordinates
/// MpcOptions::final_coordinates names, the others free within their bounds. Why a box: the exact
/// final pose made the steps near T re-plan the contact (hundreds of iterations under a
/// mismatch, docs/experiments.md, MPC); why a share of the criterion: the last held plan's drift
/// stays inside it.
struct FinalBox {
  std::vector<double> q, qd;
};
FinalBox final_box(const problem::ProblemConfig& task, const MpcOptions& o);

/// The feedback's gains per actuated joint (MpcOptions::feedback_frequency, feedback_kp, ...);
/// empty when there is no feedback.
struct FeedbackGains {
  std::vector<double> kp, kd;
};
FeedbackGains feedback_gains(const problem::ProblemConfig& task, const MpcOptions& o);

/// The number of intervals of each grid a Controller records before its loop (one per horizon
/// length a step can meet), for a caller to judge the memory they take (~2 MB per 150 intervals of
/// the PRR, with their linear solvers' analyses).
std::vector<int> grid_intervals(const problem::ProblemConfig& task, const MpcOptions& o);

/// One replanning step.
struct StepLog {
  double time = 0;  // of the measurement (s)
  double horizon = 0;
  int intervals = 0;  // of its horizon
  /// Its first intervals whose controls were fixed to the plant's (Delay::kPeriod).
  int fixed_intervals = 0;
  int iterations = 0;
  backends::SolveStatus status = backends::SolveStatus::kConverged;
  bool used = false;  // its plan replaced the last one
  double wall_s = 0;  // the step's compute time: shift, reconfigure, solve
  /// Where it went: the solve (of which derivative evaluations and the linear solver's
  /// factorizations and solves); the rest of wall_s is the step's own set-up.
  double solve_s = 0, eval_s = 0, linear_solver_s = 0;
  /// The linear solver's factorizations (-1: not counted) and the iterations that perturbed the
  /// Hessian to correct the KKT matrix's inertia (each costs one more factorization at least).
  std::int64_t factorizations = 0;
  int inertia_corrections = 0;
  /// Under StepStart::kRollout, the intervals of its start re-simulated (all but where the
  /// model's step failed or left the bounds), and the rollout's wall time (part of wall_s).
  int rollout_intervals = 0;
  double rollout_s = 0;
  double applied_at = 0;  // when its plan took over (Delay)
  bool overrun = false;   // wall_s above the control period
  double objective = 0;
  /// Its plan's largest violation of the horizon's constraints (the dynamics): what a capped
  /// step's iterate leaves unmet; and that of its start (the last plan moved onto the horizon,
  /// from the measurement).
  double violation = 0, start_violation = 0;
  /// The generalized force per coordinate the step planned with (MpcOptions::disturbance_gain;
  /// empty without an observer).
  std::vector<double> disturbance{};
  double observer_s = 0;  // the observer's update (part of wall_s)
};

/// One re-plan of the reference (MpcOptions::replan_period), as the steps took it.
struct ReplanLog {
  double measured_at = 0;  // the state it started from (s)
  double taken_at = 0;     // the measurement from which the steps tracked it (s)
  int intervals = 0;
  int iterations = 0;
  backends::SolveStatus status = backends::SolveStatus::kConverged;
  bool used = false;  // it replaced the reference
  /// Its own compute time (recording, analysis, solve), on its thread: above the period it had
  /// (taken_at - measured_at), a robot would have had to wait for it.
  double wall_s = 0;
};

/// A plan of `grid` exactly as configured (its N over [0, T]) by `--strategy auto`: what an
/// open-loop baseline replays.
backends::SolveResult solve_plan(const problem::ProblemConfig& grid, backends::Solver& solver,
                                 const backends::SolveOptions& base);

/// The offline plan: solve_plan of reference_task(task, o) (options checked first): the
/// controller's reference and first plan, on the grid a Controller of (task, o) expects.
backends::SolveResult offline_plan(const problem::ProblemConfig& task, const MpcOptions& o,
                                   backends::Solver& solver, const backends::SolveOptions& base);

/// An offline plan whose intervals are more than this many times the controller's is warned about
/// (check_options): at 3x (the paper's N = 200 against 10 ms) the PRR tracks it; at 15x (N = 40)
/// it ended 7.6 m off.
inline constexpr double kCoarsePlanRatio = 4;

/// Throws problem::ConfigError naming the mpc.* key, its value and what is allowed, for options
/// this controller cannot carry out on `task` (checked once, here, for every caller); returns a
/// warning, with its reason, for each setting it can carry out but probably not as meant.
std::vector<std::string> check_options(const problem::ProblemConfig& task, const MpcOptions& o);

/// What the controller commands at a time: a control to hold (zero-order) until `until`, when
/// the plan's interval ends or the next plan takes over (infinite: until told otherwise).
struct Command {
  std::vector<double> u;
  double until = 0;
};

/// The controller, with no simulation inside: a robot's loop (or any simulator) calls step() with
/// each measured state and command() for what to apply. prepare() first: the offline plan (given,
/// or solved) becomes the reference and the first plan in force, and every horizon's grid is
/// recorded and analysed, so that no step pays for it.
///
/// A step's plan takes over at its StepLog::applied_at (MpcOptions::delay); under Delay::kPeriod
/// its first controls are those of the plan in force at the measurement, which command() goes on
/// returning until then. A step is charged its own wall time; the loop decides when the next
/// measurement is (run_mpc: the first control period after the step's compute).
class Controller {
 public:
  /// Copies reference_task(task, o) and the options (checked: check_options); `solver` must
  /// outlive it.
  Controller(const problem::ProblemConfig& task, const MpcOptions& o, backends::Solver& solver,
             const backends::SolveOptions& base);
  ~Controller();
  Controller(Controller&&) noexcept;
  Controller& operator=(Controller&&) noexcept;

  /// The offline plan of task() solved (offline_plan), then prepare(plan) when it converged.
  /// Its result either way: a controller whose plan failed is not prepared.
  backends::SolveResult prepare();
  /// `plan` (on the reference's grid: task().N intervals over [0, T]; throws
  /// std::invalid_argument otherwise) as the reference and first plan; every horizon's grid
  /// recorded and analysed.
  void prepare(const backends::SolveResult& plan);
  bool prepared() const;
  /// The wall time of the last prepare(plan) (s).
  double preparation_wall_s() const;

  /// Whether a measurement at t is re-planned: false once less than MpcOptions::min_horizon of
  /// the task is left (the last plan is kept to the end).
  bool replans_at(double t) const;

  /// Re-plans from the state measured at t (prepared first: throws std::logic_error otherwise).
  /// The new plan takes over at the log's applied_at, if the log says `used`.
  StepLog step(double t, std::span<const double> q, std::span<const double> qd);

  /// The control at t from the plan in force (a taken-over plan replaces the last at its time).
  Command command(double t);
  /// The control at the state (q, qd) measured at t: command(t) with MpcOptions' feedback around
  /// the plan in force, to hold until the next state (`until` is t: call it at every one); with
  /// no feedback configured, command(t).
  Command command(double t, std::span<const double> q, std::span<const double> qd);
  /// Whether MpcOptions configure a feedback (command(t, q, qd) differs from command(t)).
  bool has_feedback() const;

  const problem::ProblemConfig& task() const;
  const MpcOptions& options() const;
  /// The reference's re-plans taken so far (MpcOptions::replan_period).
  const std::vector<ReplanLog>& replans() const;

 private:
  /// The plan in force's control at t, unrecorded.
  Command planned(double t);

  /// A re-plan due at `t` put in force (before the step's clock starts).
  void take_due_replan(double t);

  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace stride::mpc
