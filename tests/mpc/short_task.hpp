#pragma once
// The MPC tests' task: 1 m in 2 s (a short task keeps them fast), the controller's options on it
// (the plant is the model, stepped at the period; the ideal controller, no iteration limit that
// binds) and its offline plan, solved once per test binary.

#include <string>

#include "stride/backends/solver.hpp"
#include "stride/mpc/controller.hpp"
#include "stride/problem/config_error.hpp"

namespace stride::mpc::testing {

inline problem::ProblemConfig short_task() {
  problem::ProblemConfig c;
  c.N = 80;
  c.T = 2;
  c.distance = 1;
  return c;
}

inline MpcOptions short_options() {
  MpcOptions o;
  o.control_period = 0.025;
  o.horizon = 0.5;
  o.intervals = 20;      // h = 25 ms, the task's own step
  o.plant_step = 0.025;  // the plant is the model
  // No joint feedback: it acts at the plant's steps, here the period (check_options warns).
  o.feedback_frequency = 0;
  o.delay = Delay::kNone;
  o.max_iterations = 100;
  o.max_step_seconds = 10;
  return o;
}

inline const backends::SolveResult& short_plan() {
  static const backends::SolveResult plan = [] {
    auto solver = backends::make_solver("ipopt");
    return offline_plan(short_task(), short_options(), *solver, {});
  }();
  return plan;
}

/// The key check_options refuses `o` for on `task`, or "(accepted)".
inline std::string refused_key(const problem::ProblemConfig& task, const MpcOptions& o) {
  try {
    check_options(task, o);
  } catch (const problem::ConfigError& e) {
    return e.key();
  }
  return "(accepted)";
}

}  // namespace stride::mpc::testing
