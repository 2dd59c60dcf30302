#pragma once
// When a run has carried out its task: the whole final state the task fixes, within stated
// tolerances, not the travelling coordinate alone. The travelling coordinate (and any other
// prismatic one) within 2 cm and 5 cm/s: 2 cm of 3 m, 0.05 m/s at T (the MPC test of
// docs/experiments.md). A revolute joint within the angle that moves the chain beyond it by
// those 2 cm at its far end (2 cm over its reach, the lengths of its link and the links after
// it), and the rate that moves it by 5 cm/s: for the PRR 0.02 rad and 0.05 rad/s at the hip
// (1 m), 0.04 and 0.1 at the knee. A coordinate the task leaves free (an infinite
// ProblemConfig::q_final_tolerance) is not judged; one the task gives a tolerance of its own is
// judged within the larger of the two.

#include <span>
#include <string>
#include <vector>

#include "stride/problem/config.hpp"

namespace stride::mpc {

/// The travelling coordinate's tolerances: position (m or rad) and speed at T.
inline constexpr double kTravelTolerance = 0.02, kTravelSpeedTolerance = 0.05;
/// A revolute joint's reach is at least this (m): a short foot's angle is not judged to the
/// micro-radian.
inline constexpr double kShortestReach = 0.1;

/// The tolerance of each coordinate's position and rate at T; infinite: not judged.
struct TaskCriterion {
  std::vector<double> q, qd;
};

/// Called by every step whose horizon ends at T (final_box): numbers only.
TaskCriterion task_criterion(const problem::ProblemConfig& task);

/// What the criterion asks, for a report: "the final state within q1 +-0.02, q1_dot +-0.05; ...".
std::string criterion_text(const problem::ProblemConfig& task);

/// A final state judged by the criterion.
struct TaskOutcome {
  bool met = false;
  std::vector<double> q_error, qd_error;  // from the task's final state, per coordinate
  /// The coordinate nearest its tolerance, or furthest beyond it (|error| as a multiple of it:
  /// `worst_ratio`), named by the model's coordinates ("q2", "qd2").
  std::string worst;
  double worst_ratio = 0;
};

TaskOutcome judge_task(const problem::ProblemConfig& task, std::span<const double> q,
                       std::span<const double> qd);

}  // namespace stride::mpc
