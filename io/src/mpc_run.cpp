// stride mpc's experiment: the offline plan, the closed loop from it, the open-loop baselines.

#include "stride/io/mpc_run.hpp"

#include <string>

#include "stride/io/solve_run.hpp"
#include "stride/mpc/task_criterion.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace stride::io {

namespace {

bool stop_requested(const MpcRunOptions& o) { return o.stop && o.stop->load(); }

void tell(const std::function<void(const std::string&)>& f, const std::string& text) {
  if (f) f(text);
}

/// The closed loop from the plan (the controller applies the steps' tolerance).
void run_closed_loop(MpcRun& run, const MpcRunOptions& o, backends::Solver& solver,
                     const backends::SolveOptions& base) {
  run.closed =
      mpc::run_mpc(run.tracked, run.rc.mpc, solver, base, run.plan, [&](const mpc::StepLog& s) {
        if (o.observer.on_step) o.observer.on_step(s);
      });
}

/// The baselines, each plan's last iterate replayed even when it did not converge (labelled
/// so); a plan not on its grid (none came back) has nothing to replay.
void run_baselines(MpcRun& run, const MpcRunOptions& o, backends::Solver& solver,
                   const backends::SolveOptions& base) {
  for (const problem::ProblemConfig* grid : {&run.fine, &run.task}) {
    if (stop_requested(o)) break;
    if (grid == &run.task && run.task.N == run.fine.N) break;  // one grid: one baseline
    MpcBaseline b{grid->N, grid->N == run.tracked.N ? run.plan : backends::SolveResult{}, {}};
    if (grid->N != run.tracked.N) {
      tell(o.observer.on_plan,
           "the open-loop baseline's plan (N = " + std::to_string(grid->N) + ")");
      b.plan = mpc::solve_plan(*grid, solver, base);
    }
    if (b.plan.x.size() != problem::Layout(*grid).num_variables()) continue;
    b.replay = mpc::replay_open_loop(*grid, run.rc.mpc, b.plan);
    run.baselines.push_back(std::move(b));
  }
}

}  // namespace

MpcRun run_mpc_experiment(const config::RunConfig& rc, const MpcRunOptions& options) {
  MpcRun run;
  run.rc = rc;
  run.task = run.rc.problem;
  run.tracked = mpc::reference_task(run.task, run.rc.mpc);
  run.fine = mpc::controller_grid_task(run.task, run.rc.mpc);
  for (const std::string& w : mpc::check_options(run.tracked, run.rc.mpc)) {
    tell(options.observer.on_warning, w);
  }
  const backends::SolveOptions base = solve_options_of(run.rc, options.stop);
  const auto solver = backends::make_solver(run.rc.backend);
  tell(options.observer.on_plan,
       "the offline plan (N = " + std::to_string(run.tracked.N) + ", --strategy auto)");
  run.plan = mpc::offline_plan(run.task, run.rc.mpc, *solver, base);
  if (run.plan.status == backends::SolveStatus::kInvalidOption) return run;
  run.plan_fits = run.plan.x.size() == problem::Layout(run.tracked).num_variables();
  run.closed_ran = run.plan.converged() && !stop_requested(options);
  if (run.closed_ran) run_closed_loop(run, options, *solver, base);
  run_baselines(run, options, *solver, base);
  run.stopped = stop_requested(options);
  return run;
}

}  // namespace stride::io
