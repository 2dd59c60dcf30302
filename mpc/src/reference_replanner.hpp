#pragma once
// The reference re-planned beside the steps (MpcOptions::replan_period): the task re-solved from a
// measured state to T, on the controller's intervals, with the disturbance estimate the steps plan
// with, on a thread of its own (a planner beside the controller, as MuJoCo MPC's asynchronous
// planner and OCS2's two threads). Why: under a model mismatch the plant drifts from the offline
// optimum, and a receding horizon that must end on that optimum's state asks for a correction its
// steps cannot make within their budget; a reference solved from where the plant is asks for none.
//
// A re-plan is started at a measurement and taken at the first measurement one period later,
// waiting for it if it is not done: what the steps see does not depend on the machine's speed
// (its iteration cap, not a clock, ends it), and how long it took is logged beside the period it
// had.

#include <future>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "plan.hpp"
#include "stride/backends/solver.hpp"
#include "stride/problem/config.hpp"

namespace stride::mpc {

class ReferenceReplanner {
 public:
  /// `task` is the reference's (the controller's grid: task.N intervals over [0, T]); `backend`
  /// names the solver a re-plan makes for itself.
  ReferenceReplanner(const problem::ProblemConfig& task, const MpcOptions& o, std::string backend,
                     const backends::SolveOptions& base);
  ~ReferenceReplanner();  // waits for a re-plan under way

  /// Whether a re-plan measured at t would be taken while the horizon still recedes.
  bool starts_at(double t) const;
  /// Starts a re-plan from (q, qd) measured at t, warm-started from the plan `applied` moved onto
  /// [t, T] with `reference` after its end, with `disturbance` (empty: none) as the task's
  /// generalized force. One at a time.
  void start(double t, std::span<const double> q, std::span<const double> qd, const Plan& applied,
             const Plan& reference, const std::vector<double>& disturbance);
  bool running() const;
  /// At a measurement at t: the re-plan under way, if its time has come (waiting for it), with its
  /// plan over [measured_at, T] when it converged.
  std::optional<ReplanLog> take(double t, std::optional<Plan>& plan);

 private:
  struct Job;
  problem::ProblemConfig task_;
  MpcOptions o_;
  std::string backend_;
  backends::SolveOptions base_;
  std::unique_ptr<Job> job_;
};

}  // namespace stride::mpc
