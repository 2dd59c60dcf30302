#pragma once
// The controller (controller.hpp) on a simulated plant (plant.hpp), through the controller's API
// alone: every control period the plant's state is measured (with noise) and, when the controller
// is free, handed to Controller::step; the plant is driven by Controller::command. A step's wall
// time is charged against the control period, and one that overruns delays its plan and the next
// measurement, as on a robot. Beside it the baseline: a plan replayed on the same plant with no
// feedback.

#include <functional>
#include <string>
#include <vector>

#include "stride/mpc/controller.hpp"
#include "stride/mpc/plant.hpp"

namespace stride::mpc {

/// The plant at one instant, with the control it was given.
struct Sample {
  double time = 0;
  std::vector<double> q, qd, u, forces;
};

struct ClosedLoopResult {
  std::vector<StepLog> steps;
  std::vector<ReplanLog> replans;  // the reference's (MpcOptions::replan_period)
  std::vector<Sample> trajectory;  // every control period, and at T
  bool plant_ok = true;
  std::string failure;  // the plant's, when it failed
  /// The offline plan the loop started from (also what open-loop replay applies).
  backends::SolveResult plan;
  double compute_wall_s = 0;  // all steps' wall time
  /// Before the loop: every horizon's grid recorded and its linear solver's analysis done (s).
  double preparation_wall_s = 0;
  /// The task's error at T: distance of every coordinate from q_final, and the velocities.
  std::vector<double> final_error, final_velocity;
  /// The plant's worst excursion beyond its bounds (q_lower/q_upper, qd_max) over the run.
  double max_bound_violation = 0;
  /// Stopped (SolveOptions::stop, e.g. Ctrl-C) before T: the run ends at time_reached, and
  /// final_error and final_velocity are the plant's there, not at T.
  bool interrupted = false;
  double time_reached = 0;
};

/// The closed loop from `plan` (offline_plan's): a Controller prepared with it, on the plant.
/// `on_step` is told of each step as it ends. base.stop ends the run where it is (interrupted).
ClosedLoopResult run_mpc(const problem::ProblemConfig& task, const MpcOptions& o,
                         backends::Solver& solver, const backends::SolveOptions& base,
                         const backends::SolveResult& plan,
                         const std::function<void(const StepLog&)>& on_step = {});

/// The plan's controls applied to the plant with no feedback (the same plant, mismatch, pushes;
/// no measurement, so no noise).
ClosedLoopResult replay_open_loop(const problem::ProblemConfig& task, const MpcOptions& o,
                                  const backends::SolveResult& plan);

}  // namespace stride::mpc
