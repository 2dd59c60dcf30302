#include "stride/mpc/mpc_keys.hpp"

#include "mpc_words.hpp"
#include "stride/mpc/task_criterion.hpp"

namespace stride::mpc {
namespace {

using problem::at_least;
using problem::closed;
using problem::finite;
using problem::Key;
using problem::key;
using problem::KeyValue;
using problem::left_open;
using problem::Sizing;
using problem::ValueKind;

std::vector<Key<MpcOptions>> make_mpc_keys() {
  using O = MpcOptions;
  return {
      key<O>(
          {.name = "control_period",
           .meaning = "the controller's period: the plant is measured and a horizon "
                      "solved this often",
           .range = left_open(0, 10, "s")},
          [](auto& o) -> auto& { return o.control_period; }),
      key<O>(
          {.name = "horizon",
           .meaning = "each solve's horizon, ending on the offline optimum's state; "
                      "at least problem.T: always to the task's end (shrinking)",
           .range = left_open(0, 1e6, "s")},
          [](auto& o) -> auto& { return o.horizon; }),
      key<O>(
          {.name = "intervals",
           .kind = ValueKind::kInteger,
           .meaning = "intervals of each horizon",
           .range = closed(2, 100000)},
          [](auto& o) -> auto& { return o.intervals; }),
      key<O>(
          {.name = "min_horizon",
           .meaning = "below this much of the task left, the last plan is kept",
           .range = at_least(0, "s")},
          [](auto& o) -> auto& { return o.min_horizon; }),
      key<O>(
          {.name = "max_iterations",
           .kind = ValueKind::kInteger,
           .meaning = "each step's iteration cap; a capped step's iterate is used",
           .range = closed(1, 1000000)},
          [](auto& o) -> auto& { return o.max_iterations; }),
      problem::enum_key<O>(
          {.name = "shrinking",
           .meaning = "once the horizon reaches T: fewer_intervals (each keeps its length) or "
                      "shorter_intervals (as many, each shorter: the old default)"},
          kShrinkingWords, [](auto& o) -> auto& { return o.shrinking; }),
      key<O>(
          {.name = "feedback.frequency",
           .meaning = "a feedback on the actuated joints around the plan in force, at every "
                      "plant step: each joint's natural frequency with the inertia it moves at "
                      "q_initial (kp = w^2 M_ii; 0: none unless mpc.feedback.kp is given)",
           .range = at_least(0, "rad/s")},
          [](auto& o) -> auto& { return o.feedback_frequency; }),
      key<O>(
          {.name = "feedback.damping",
           .meaning = "the feedback's damping ratio (kd = 2 zeta w M_ii)",
           .range = at_least(0)},
          [](auto& o) -> auto& { return o.feedback_damping; }),
      key<O>(
          {.name = "feedback.kp",
           .kind = ValueKind::kNumbers,
           .meaning = "per actuated joint: the feedback's u += kp (q_plan - q), in place of "
                      "mpc.feedback.frequency's",
           .range = closed(0, 1e9),
           .optional = true,
           .default_note = "from mpc.feedback.frequency"},
          [](auto& o) -> auto& { return o.feedback_kp; }),
      key<O>(
          {.name = "feedback.kd",
           .kind = ValueKind::kNumbers,
           .meaning = "per actuated joint: the feedback's u += kd (qd_plan - qd), in place of "
                      "mpc.feedback.frequency's",
           .range = closed(0, 1e9),
           .optional = true,
           .default_note = "from mpc.feedback.frequency and mpc.feedback.damping"},
          [](auto& o) -> auto& { return o.feedback_kd; }),
      key<O>(
          {.name = "disturbance.gain",
           .meaning = "above 0, the steps plan with an estimated constant generalized force per "
                      "coordinate (what the model is missing), each measurement moving it by this "
                      "share of the force that explains the motion since the last",
           .range = closed(0, 1)},
          [](auto& o) -> auto& { return o.disturbance_gain; }),
      key<O>(
          {.name = "replan.period",
           .meaning = "above 0, the reference re-planned every this many seconds: the task from "
                      "the measured state to T, on a thread of its own, taken one period later "
                      "while the horizon recedes (0: the offline plan throughout)",
           .range = at_least(0, "s")},
          [](auto& o) -> auto& { return o.replan_period; }),
      key<O>(
          {.name = "replan.max_iterations",
           .kind = ValueKind::kInteger,
           .meaning = "each re-plan's iteration cap; a re-plan not converged by then is not used",
           .range = closed(1, 1000000)},
          [](auto& o) -> auto& { return o.replan_max_iterations; }),
      problem::enum_key<O>(
          {.name = "step_start",
           .meaning = "where a step starts: the last plan moved onto its horizon (shift), or "
                      "that plan's states re-simulated from the measurement through its controls "
                      "on the model (rollout)"},
          kStepStartWords, [](auto& o) -> auto& { return o.step_start; }),
      key<O>(
          {.name = "final_tolerance.q",
           .kind = ValueKind::kNumbers,
           .meaning = "the horizon that ends at T: half-widths of a box around the task's "
                      "q_final (.inf: free; zeros: exactly on it)",
           .range = closed(0, problem::Range::kInf),
           .sizing = problem::Sizing::kPerCoordinate,
           .optional = true,
           .default_note = "the task criterion's tolerance on mpc.final_coordinates / " +
                           std::to_string(static_cast<int>(kFinalBoxPositionParts)) + " (" +
                           problem::number_text(kTravelTolerance / kFinalBoxPositionParts) +
                           " on the travelling coordinate), .inf on the others"},
          [](auto& o) -> auto& { return o.final_tolerance_q; }),
      key<O>(
          {.name = "final_tolerance.qd",
           .kind = ValueKind::kNumbers,
           .meaning = "the horizon that ends at T: half-widths of a box around the task's "
                      "qd_final (.inf: free; zeros: exactly on it)",
           .range = closed(0, problem::Range::kInf),
           .sizing = problem::Sizing::kPerCoordinate,
           .optional = true,
           .default_note = "the task criterion's tolerance on mpc.final_coordinates / " +
                           std::to_string(static_cast<int>(kFinalBoxRateParts)) + " (" +
                           problem::number_text(kTravelSpeedTolerance / kFinalBoxRateParts) +
                           " on the travelling coordinate), .inf on the others"},
          [](auto& o) -> auto& { return o.final_tolerance_qd; }),
      problem::enum_key<O>(
          {.name = "reference",
           .meaning = "the grid of the offline plan the controller tracks: the task's "
                      "(problem.N) or the controller's (intervals of a step's length)"},
          kReferenceGridWords, [](auto& o) -> auto& { return o.reference; }),
      key<O>(
          {.name = "terminal_box",
           .meaning = "a receding horizon ends within this many times the task criterion's "
                      "tolerances of the reference's state (0: exactly on it)",
           .range = closed(0, 1e6)},
          [](auto& o) -> auto& { return o.terminal_box; }),
      key<O>(
          {.name = "terminal_weight",
           .meaning = "above 0, every horizon's end is a cost (this weight times the squared "
                      "distance from its end state in units of the criterion's tolerances, or "
                      "of the final box's at T) instead of a bound (0)",
           .range = closed(0, 1e6)},
          [](auto& o) -> auto& { return o.terminal_weight; }),
      problem::enum_key<O>(
          {.name = "final_coordinates",
           .meaning = "the coordinates the default final box holds (a tenth of the task "
                      "criterion's position tolerance, a fifth of its rate tolerance): the "
                      "travelling one, or every one the criterion judges"},
          kFinalCoordinatesWords, [](auto& o) -> auto& { return o.final_coordinates; }),
      key<O>(
          {.name = "max_step_seconds",
           .meaning = "each step's time budget, kept as mpc.step_limit says; 0: " +
                      problem::number_text(kStepTimeShare) +
                      " of the control period (time_limit) or " +
                      problem::number_text(kStepDeadlineShare) + " (deadline)",
           .range = at_least(0, "s")},
          [](auto& o) -> auto& { return o.max_step_seconds; }),
      problem::enum_key<O>(
          {.name = "step_limit",
           .meaning = "time_limit: the solver's time limit, checked between iterations (a step "
                      "can end one iteration past it); deadline: a step stops before an "
                      "iteration that, as long as its longest, would end past it (Ipopt; no "
                      "overrun, fewer iterations)"},
          kStepLimitWords, [](auto& o) -> auto& { return o.step_limit; }),
      key<O>(
          {.name = "initial_barrier",
           .meaning = "where each step's barrier starts (Ipopt's mu_init)",
           .range = left_open(0, 1)},
          [](auto& o) -> auto& { return o.initial_barrier; }),
      key<O>(
          {.name = "final_barrier",
           .meaning = "where each step's barrier ends, its complementarity measured against it "
                      "(Ipopt's mu_target; 0: Ipopt's default, 0); 1e-6: faster steps, fewer "
                      "runs met off the tuned scenarios",
           .range = closed(0, 1)},
          [](auto& o) -> auto& { return o.final_barrier; }),
      key<O>(
          {.name = "refinement_on_demand",
           .kind = ValueKind::kFlag,
           .meaning = "each step refines its linear solves only when their residual asks for it "
                      "(Ipopt's min_refinement_steps 0; false: Ipopt's default, 1)"},
          [](auto& o) -> auto& { return o.refinement_on_demand; }),
      key<O>(
          {.name = "tolerance",
           .meaning = "each step's optimality tolerance (Ipopt's tol, unless "
                      "solver.ipopt.tol is given)",
           .range = problem::left_open(0, 1)},
          [](auto& o) -> auto& { return o.tolerance; }),
      problem::enum_key<O>(
          {.name = "delay",
           .meaning = "period: a plan applies one control period after its measurement (when its "
                      "solve is done, if later), its controls until then fixed to those the plant "
                      "is given; measured: when its solve is done (its first controls are ones "
                      "the plant never gets); none: at its measurement (the ideal controller)"},
          kDelayWords, [](auto& o) -> auto& { return o.delay; }),
      key<O>(
          {.name = "seed",
           .kind = ValueKind::kInteger,
           .meaning = "the measurement noise's seed",
           .range = closed(0, 9007199254740992.0)},
          [](auto& o) -> auto& { return o.seed; }),
      key<O>(
          {.name = "noise.q",
           .meaning = "standard deviation of the measured coordinates' noise",
           .range = at_least(0, "m or rad")},
          [](auto& o) -> auto& { return o.noise_q; }),
      key<O>(
          {.name = "noise.qd",
           .meaning = "standard deviation of the measured rates' noise",
           .range = at_least(0, "m/s or rad/s")},
          [](auto& o) -> auto& { return o.noise_qd; }),
      key<O>(
          {.name = "plant.step",
           .meaning = "the plant's integration step (at most the control period)",
           .range = left_open(0, 10, "s")},
          [](auto& o) -> auto& { return o.plant_step; }),
      key<O>(
          {.name = "plant.mass_scale",
           .meaning = "the plant's link masses and inertias, times the model's",
           .range = left_open(0, 1e3)},
          [](auto& o) -> auto& { return o.mismatch.mass_scale; }),
      key<O>(
          {.name = "plant.slope_offset",
           .meaning = "the plant's slope minus the model's",
           .range = finite("rad")},
          [](auto& o) -> auto& { return o.mismatch.slope_offset; }),
      key<O>(
          {.name = "plant.mu_scale",
           .meaning = "the plant's friction coefficient, times the model's",
           .range = closed(0, 1e3)},
          [](auto& o) -> auto& { return o.mismatch.mu_scale; }),
      key<O>(
          {.name = "plant.kappa_scale",
           .meaning = "the plant's contact stiffness, times the model's",
           .range = left_open(0, 1e3)},
          [](auto& o) -> auto& { return o.mismatch.kappa_scale; }),
      key<O>(
          {.name = "plant.vhat_scale",
           .meaning = "the plant's friction smoothing speed (problem.contact.vhat), times the "
                      "model's",
           .range = left_open(0, 1e3)},
          [](auto& o) -> auto& { return o.mismatch.vhat_scale; }),
  };
}

}  // namespace

const std::vector<Key<MpcOptions>>& mpc_keys() {
  static const std::vector<Key<MpcOptions>> keys = make_mpc_keys();
  return keys;
}

const std::vector<Key<Push>>& push_keys() {
  using P = Push;
  static const std::vector<Key<P>> keys{
      key<P>(
          {.name = "time", .meaning = "when the push happens", .range = at_least(0, "s")},
          [](auto& p) -> auto& { return p.time; }),
      key<P>(
          {.name = "link",
           .kind = ValueKind::kInteger,
           .meaning = "the link pushed, at its frame's origin (0-based)",
           .range = at_least(0)},
          [](auto& p) -> auto& { return p.link; }),
      key<P>(
          {.name = "impulse",
           .kind = ValueKind::kNumbers,
           .meaning = "the impulse in the world frame",
           .range = finite("N s"),
           .sizing = Sizing::kPair},
          [](const P& p) -> KeyValue {
            return std::vector<double>{p.impulse_x, p.impulse_y};
          },
          [](P& p, const KeyValue& v) {
            const auto& xy = std::get<std::vector<double>>(v);
            p.impulse_x = xy[0];
            p.impulse_y = xy[1];
          }),
  };
  return keys;
}

Push default_push(std::size_t) { return {}; }

}  // namespace stride::mpc
