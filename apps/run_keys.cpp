#include "run_keys.hpp"

#include "strategy_registry.hpp"

namespace stride::apps {
namespace {

using problem::Key;
using problem::KeyValue;
using problem::ValueKind;

/// Empty text is how RunConfig says "none" for a path; the writer leaves an absent one out.
KeyValue path_value(const std::string& path) { return path.empty() ? KeyValue{} : KeyValue{path}; }
void set_path(std::string& path, const KeyValue& v) {
  path = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : std::string();
}

std::vector<Key<RunConfig>> make_run_keys() {
  using R = RunConfig;
  return {
      problem::key<R>(
          {.name = "solver.backend",
           .kind = ValueKind::kWord,
           .meaning = "the NLP solver",
           .words = backends::backend_names()},
          [](auto& r) -> auto& { return r.backend; }),
      problem::key<R>(
          {.name = "solver.log",
           .kind = ValueKind::kWord,
           .meaning = "stride's progress lines, or the solver's own log",
           .words = {"progress", "solver"}},
          [](const R& r) -> KeyValue { return std::string(r.solver_log ? "solver" : "progress"); },
          [](R& r, const KeyValue& v) { r.solver_log = std::get<std::string>(v) == "solver"; }),
      problem::key<R>(
          {.name = "solver.option_file",
           .kind = ValueKind::kPath,
           .meaning = "an Ipopt option file (ipopt.opt format), read before solver.ipopt; "
                      "relative: beside the configuration file",
           .default_note = "(none)"},
          [](const R& r) { return path_value(r.option_file); },
          [](R& r, const KeyValue& v) { set_path(r.option_file, v); }),
      problem::key<R>(
          {.name = "warm_start",
           .kind = ValueKind::kPath,
           .meaning = "start from an earlier trajectory.csv instead of the naive guess; "
                      "relative: beside the configuration file",
           .default_note = "(none)"},
          [](const R& r) { return path_value(r.warm_start); },
          [](R& r, const KeyValue& v) { set_path(r.warm_start, v); }),
      problem::key<R>(
          {.name = "strategy.type",
           .kind = ValueKind::kWord,
           .meaning = strategy_how_text(),
           .words = strategy_names()},
          [](auto& r) -> auto& { return r.strategy; }),
      problem::key<R>(
          {.name = "strategy.warm_start_mode",
           .kind = ValueKind::kWord,
           .meaning = "what a stage hands the next",
           .words = {"primal", "primal-dual", "ipopt"}},
          [](auto& r) -> auto& { return r.warm_start_mode; }),
      problem::key<R>(
          {.name = "strategy.physical_transfer",
           .kind = ValueKind::kFlag,
           .meaning = "continuation: recompute contact forces and scale multipliers "
                      "when the grid changes"},
          [](auto& r) -> auto& { return r.physical_transfer; }),
      problem::key<R>(
          {.name = "strategy.predict",
           .kind = ValueKind::kFlag,
           .meaning = "continuation: start a stage from the secant of the two "
                      "before it"},
          [](auto& r) -> auto& { return r.predict; }),
      // stride mpc (mpc/controller.hpp; docs/experiments.md, MPC).
      problem::key<R>(
          {.name = "mpc.control_period",
           .meaning = "the controller's period: the plant is measured and a horizon "
                      "solved this often",
           .range = problem::left_open(0, 10, "s")},
          [](auto& r) -> auto& { return r.mpc.control_period; }),
      problem::key<R>(
          {.name = "mpc.horizon",
           .meaning = "each solve's horizon, ending on the offline optimum's state; "
                      "at least problem.T: always to the task's end (shrinking)",
           .range = problem::left_open(0, 1e6, "s")},
          [](auto& r) -> auto& { return r.mpc.horizon; }),
      problem::key<R>(
          {.name = "mpc.intervals",
           .kind = ValueKind::kInteger,
           .meaning = "intervals of each horizon",
           .range = problem::closed(2, 100000)},
          [](auto& r) -> auto& { return r.mpc.intervals; }),
      problem::key<R>(
          {.name = "mpc.min_horizon",
           .meaning = "below this much of the task left, the last plan is kept",
           .range = problem::at_least(0, "s")},
          [](auto& r) -> auto& { return r.mpc.min_horizon; }),
      problem::key<R>(
          {.name = "mpc.max_iterations",
           .kind = ValueKind::kInteger,
           .meaning = "each step's iteration cap; a capped step's iterate is used",
           .range = problem::closed(1, 1000000)},
          [](auto& r) -> auto& { return r.mpc.max_iterations; }),
      problem::key<R>(
          {.name = "mpc.shrinking",
           .kind = ValueKind::kWord,
           .meaning = "once the horizon reaches T: fewer_intervals (each keeps its length) or "
                      "shorter_intervals (as many, each shorter: the old default)",
           .words = {"fewer_intervals", "shorter_intervals"}},
          [](const R& r) -> KeyValue { return std::string(mpc::shrinking_name(r.mpc.shrinking)); },
          [](R& r, const KeyValue& v) {
            r.mpc.shrinking = std::get<std::string>(v) == "shorter_intervals"
                                  ? mpc::Shrinking::kShorterIntervals
                                  : mpc::Shrinking::kFewerIntervals;
          }),
      problem::key<R>(
          {.name = "mpc.final_tolerance.q",
           .kind = ValueKind::kNumbers,
           .meaning = "the horizon that ends at T: half-widths of a box around the task's "
                      "q_final (.inf: free; zeros: exactly on it)",
           .range = problem::closed(0, problem::Range::kInf),
           .sizing = problem::Sizing::kPerCoordinate,
           .optional = true,
           .default_note = "a tenth of the task criterion's tolerance on mpc.final_coordinates "
                           "(0.002 on the travelling coordinate), .inf on the others"},
          [](auto& r) -> auto& { return r.mpc.final_tolerance_q; }),
      problem::key<R>(
          {.name = "mpc.final_tolerance.qd",
           .kind = ValueKind::kNumbers,
           .meaning = "the horizon that ends at T: half-widths of a box around the task's "
                      "qd_final (.inf: free; zeros: exactly on it)",
           .range = problem::closed(0, problem::Range::kInf),
           .sizing = problem::Sizing::kPerCoordinate,
           .optional = true,
           .default_note = "a fifth of the task criterion's tolerance on mpc.final_coordinates "
                           "(0.01 on the travelling coordinate), .inf on the others"},
          [](auto& r) -> auto& { return r.mpc.final_tolerance_qd; }),
      problem::key<R>(
          {.name = "mpc.reference",
           .kind = ValueKind::kWord,
           .meaning = "the grid of the offline plan the controller tracks: the task's "
                      "(problem.N) or the controller's (intervals of a step's length)",
           .words = {"task", "controller"}},
          [](const R& r) -> KeyValue {
            return std::string(mpc::reference_grid_name(r.mpc.reference));
          },
          [](R& r, const KeyValue& v) {
            r.mpc.reference = std::get<std::string>(v) == "controller"
                                  ? mpc::ReferenceGrid::kController
                                  : mpc::ReferenceGrid::kTask;
          }),
      problem::key<R>(
          {.name = "mpc.terminal_box",
           .meaning = "a receding horizon ends within this many times the task criterion's "
                      "tolerances of the reference's state (0: exactly on it)",
           .range = problem::closed(0, 1e6)},
          [](auto& r) -> auto& { return r.mpc.terminal_box; }),
      problem::key<R>(
          {.name = "mpc.final_coordinates",
           .kind = ValueKind::kWord,
           .meaning = "the coordinates the default final box holds (a tenth of the task "
                      "criterion's position tolerance, a fifth of its rate tolerance): the "
                      "travelling one, or every one the criterion judges",
           .words = {"travel", "task"}},
          [](const R& r) -> KeyValue {
            return std::string(mpc::final_coordinates_name(r.mpc.final_coordinates));
          },
          [](R& r, const KeyValue& v) {
            r.mpc.final_coordinates = std::get<std::string>(v) == "task"
                                          ? mpc::FinalCoordinates::kTask
                                          : mpc::FinalCoordinates::kTravel;
          }),
      problem::key<R>(
          {.name = "mpc.max_step_seconds",
           .meaning = "each step's time budget, kept as mpc.step_limit says; 0: 0.7 of the "
                      "control period (time_limit) or 0.85 (deadline)",
           .range = problem::at_least(0, "s")},
          [](auto& r) -> auto& { return r.mpc.max_step_seconds; }),
      problem::key<R>(
          {.name = "mpc.step_limit",
           .kind = ValueKind::kWord,
           .meaning = "time_limit: the solver's time limit, checked between iterations (a step "
                      "can end one iteration past it); deadline: a step stops before an "
                      "iteration that, as long as its longest, would end past it (Ipopt; no "
                      "overrun, fewer iterations)",
           .words = {"time_limit", "deadline"}},
          [](const R& r) -> KeyValue {
            return std::string(mpc::step_limit_name(r.mpc.step_limit));
          },
          [](R& r, const KeyValue& v) {
            r.mpc.step_limit = std::get<std::string>(v) == "deadline" ? mpc::StepLimit::kDeadline
                                                                      : mpc::StepLimit::kTimeLimit;
          }),
      problem::key<R>(
          {.name = "mpc.initial_barrier",
           .meaning = "where each step's barrier starts (Ipopt's mu_init)",
           .range = problem::left_open(0, 1)},
          [](auto& r) -> auto& { return r.mpc.initial_barrier; }),
      problem::key<R>(
          {.name = "mpc.final_barrier",
           .meaning = "where each step's barrier ends, its complementarity measured against it "
                      "(Ipopt's mu_target; 0: Ipopt's default, 0); 1e-6: faster steps, fewer "
                      "runs met off the tuned scenarios",
           .range = problem::closed(0, 1)},
          [](auto& r) -> auto& { return r.mpc.final_barrier; }),
      problem::key<R>(
          {.name = "mpc.refinement_on_demand",
           .kind = ValueKind::kFlag,
           .meaning = "each step refines its linear solves only when their residual asks for it "
                      "(Ipopt's min_refinement_steps 0; false: Ipopt's default, 1)"},
          [](auto& r) -> auto& { return r.mpc.refinement_on_demand; }),
      problem::key<R>(
          {.name = "mpc.tolerance",
           .meaning = "each step's optimality tolerance (Ipopt's tol, unless "
                      "solver.ipopt.tol is given)",
           .range = problem::left_open(0, 1)},
          [](auto& r) -> auto& { return r.mpc_tolerance; }),
      problem::key<R>(
          {.name = "mpc.delay",
           .kind = ValueKind::kWord,
           .meaning = "period: a plan applies one control period after its measurement (when its "
                      "solve is done, if later), its controls until then fixed to those the plant "
                      "is given; measured: when its solve is done (its first controls are ones "
                      "the plant never gets); none: at its measurement (the ideal controller)",
           .words = {"period", "measured", "none"}},
          [](const R& r) -> KeyValue { return std::string(mpc::delay_name(r.mpc.delay)); },
          [](R& r, const KeyValue& v) {
            const std::string& w = std::get<std::string>(v);
            r.mpc.delay = w == "none"     ? mpc::Delay::kNone
                          : w == "period" ? mpc::Delay::kPeriod
                                          : mpc::Delay::kMeasured;
          }),
      problem::key<R>(
          {.name = "mpc.seed",
           .kind = ValueKind::kInteger,
           .meaning = "the measurement noise's seed",
           .range = problem::closed(0, 9007199254740992.0)},
          [](auto& r) -> auto& { return r.mpc.seed; }),
      problem::key<R>(
          {.name = "mpc.noise.q",
           .meaning = "standard deviation of the measured coordinates' noise",
           .range = problem::at_least(0, "m or rad")},
          [](auto& r) -> auto& { return r.mpc.noise_q; }),
      problem::key<R>(
          {.name = "mpc.noise.qd",
           .meaning = "standard deviation of the measured rates' noise",
           .range = problem::at_least(0, "m/s or rad/s")},
          [](auto& r) -> auto& { return r.mpc.noise_qd; }),
      problem::key<R>(
          {.name = "mpc.plant.step",
           .meaning = "the plant's integration step (at most the control period)",
           .range = problem::left_open(0, 10, "s")},
          [](auto& r) -> auto& { return r.mpc.plant_step; }),
      problem::key<R>(
          {.name = "mpc.plant.mass_scale",
           .meaning = "the plant's link masses and inertias, times the model's",
           .range = problem::left_open(0, 1e3)},
          [](auto& r) -> auto& { return r.mpc.mismatch.mass_scale; }),
      problem::key<R>(
          {.name = "mpc.plant.slope_offset",
           .meaning = "the plant's slope minus the model's",
           .range = problem::finite("rad")},
          [](auto& r) -> auto& { return r.mpc.mismatch.slope_offset; }),
      problem::key<R>(
          {.name = "mpc.plant.mu_scale",
           .meaning = "the plant's friction coefficient, times the model's",
           .range = problem::closed(0, 1e3)},
          [](auto& r) -> auto& { return r.mpc.mismatch.mu_scale; }),
      problem::key<R>(
          {.name = "mpc.plant.kappa_scale",
           .meaning = "the plant's contact stiffness, times the model's",
           .range = problem::left_open(0, 1e3)},
          [](auto& r) -> auto& { return r.mpc.mismatch.kappa_scale; }),
      problem::key<R>(
          {.name = "mpc.plant.vhat_scale",
           .meaning = "the plant's friction smoothing speed (problem.contact.vhat), times the "
                      "model's",
           .range = problem::left_open(0, 1e3)},
          [](auto& r) -> auto& { return r.mpc.mismatch.vhat_scale; }),
  };
}

}  // namespace

const std::vector<Key<RunConfig>>& run_keys() {
  static const std::vector<Key<RunConfig>> keys = make_run_keys();
  return keys;
}

const std::vector<std::string>& run_map_keys() {
  static const std::vector<std::string> keys{"problem",      "solver.ipopt",    "solver.slsqp",
                                             "solver.ceres", "strategy.stage1", "strategy.stages",
                                             "mpc.pushes"};
  return keys;
}

const std::vector<Key<mpc::Push>>& push_keys() {
  using P = mpc::Push;
  static const std::vector<Key<P>> keys{
      problem::key<P>(
          {.name = "time", .meaning = "when the push happens", .range = problem::at_least(0, "s")},
          [](auto& p) -> auto& { return p.time; }),
      problem::key<P>(
          {.name = "link",
           .kind = ValueKind::kInteger,
           .meaning = "the link pushed, at its frame's origin (0-based)",
           .range = problem::at_least(0)},
          [](auto& p) -> auto& { return p.link; }),
      problem::key<P>(
          {.name = "impulse",
           .kind = ValueKind::kNumbers,
           .meaning = "the impulse in the world frame",
           .range = problem::finite("N s"),
           .sizing = problem::Sizing::kPair},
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

mpc::Push default_push(std::size_t) { return {}; }

}  // namespace stride::apps
