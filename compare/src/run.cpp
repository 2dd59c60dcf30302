#include "stride/compare/run.hpp"

#include <set>

#include "starts.hpp"
#include "stride/backends/kkt_check.hpp"
#include "stride/config/run_config.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::compare {

using config::RunConfig;
using config::strategy_request;

namespace {

/// The options of one entrant's solves: the configuration's own options for its backend, then
/// the entrant's, under the suite's time limit (which an option may only tighten).
backends::SolveOptions entrant_options(const Entrant& e, const RunConfig& config, double time_limit,
                                       const std::atomic<bool>* stop) {
  backends::SolveOptions so;
  so.options = config.backend_options(e.backend);
  for (const auto& [key, value] : e.options) so.options[key] = value;
  so.time_limit_s = time_limit;
  so.stop = stop;
  return so;
}

/// What an entrant's run gave, a single solve's or a whole strategy's.
struct Outcome {
  backends::SolveResult result;  // the answer
  int iterations = 0, stages = 1;
  double wall_s = 0, cpu_s = 0;
  std::vector<std::string> stage_backends;
  std::string note;  // why the answer is the one it is (a strategy's answer note)
};

Outcome solve_from_start(const Entrant& e, const Instance& i, const Start& start, double time_limit,
                         const std::atomic<bool>* stop) {
  problem::CollocationNlp nlp(i.config.problem);
  backends::SolveOptions so = entrant_options(e, i.config, time_limit, stop);
  if (!start.warm.x.empty()) so.warm_start = &start.warm;
  so.warm_start_near_solution = start.primal_dual;
  Outcome out;
  out.result = backends::make_solver(e.backend)->solve(nlp, so);
  out.iterations = out.result.iterations;
  out.wall_s = out.result.timings.wall_s;
  out.cpu_s = out.result.timings.cpu_s;
  out.stage_backends = {out.result.backend};
  return out;
}

/// The entrant's strategy from the naive guess, on its own backend alone, within the time a
/// single solve gets (SolveOptions::cpu_deadline_s: every stage has what is left). The target's
/// grid is recorded before the clock starts, as a single solve's NLP is: what the strategy is
/// charged for is its solves and the set-up of its other grids.
Outcome solve_by_strategy(const Entrant& e, const Instance& i, double time_limit,
                          const std::atomic<bool>* stop) {
  const RunConfig rc = entrant_config(i, e);
  backends::SolveOptions so = entrant_options(e, rc, time_limit, stop);
  problem::RecordingPool recordings;
  (void)recordings.get(rc.problem);
  so.cpu_deadline_s = backends::thread_cpu_seconds() + time_limit;
  const strategies::StrategyRun run =
      strategies::run_strategy(strategy_request(rc, so, nullptr, &recordings));
  Outcome out;
  out.result = run.result.answer().result;
  out.wall_s = run.wall_s();
  out.cpu_s = run.cpu_s();
  out.note = run.result.answer_note;
  out.iterations = 0;
  out.stages = 0;
  std::set<std::string> used;
  const auto count = [&](const strategies::StrategyResult& sr) {
    out.iterations += sr.iterations();
    out.stages += static_cast<int>(sr.stages.size());
    for (const auto& st : sr.stages) used.insert(st.result.backend);
  };
  if (run.race) {
    for (const auto& racer : run.race->entrants) count(racer.result);
  } else {
    count(run.result);
  }
  out.stage_backends.assign(used.begin(), used.end());
  return out;
}

/// The row of an outcome, the point judged by the common test on the instance's own NLP.
CompareRow make_row(const Instance& i, const std::string& start, const Start& made,
                    const Entrant& e, problem::CollocationNlp& judge, const Outcome& o) {
  const backends::SolveResult& r = o.result;
  CompareRow row;
  row.model = i.model, row.N = i.N, row.instance = i.k, row.parameter_value = i.parameter_value;
  row.start = start, row.start_status = made.status, row.start_violation = made.violation;
  row.start_kkt_residual = made.kkt_residual, row.start_solved = made.solved_at_start;
  row.solver = e.name, row.backend = e.backend, row.strategy = e.strategy;
  row.stages = o.stages, row.stage_backends = o.stage_backends;
  row.n_variables = judge.num_variables(), row.n_constraints = judge.num_constraints();
  row.status = std::string(backends::status_name(r.status));
  row.converged_own_test = r.converged() || r.status == backends::SolveStatus::kInaccurate;
  row.iterations = o.iterations, row.outer_iterations = r.outer_iterations;
  row.wall_s = o.wall_s, row.cpu_s = o.cpu_s;
  row.eval_wall_s = r.timings.eval_wall_s();
  row.has_point = r.x.size() == judge.num_variables();
  row.objective = r.objective;
  row.constraint_violation = r.constraint_violation;
  row.bound_violation = r.bound_violation;
  row.message = o.note.empty() ? r.message : r.message + " (" + o.note + ")";
  if (row.has_point) {
    const backends::KktReport kkt = backends::kkt_check(judge, r.x);
    row.kkt_evaluated = kkt.evaluated;
    row.kkt_passed = kkt.passed();
    row.stationarity = kkt.stationarity;
    row.complementarity = kkt.complementarity;
    row.kkt_residual = kkt.residual();
    if (!kkt.evaluated) row.message += " (" + kkt.message + ")";
  }
  return row;
}

std::size_t count_runs(const Suite& suite, const std::vector<Instance>& instances) {
  std::size_t total = 0;
  for (const Instance& i : instances) {
    for (const std::string& start : i.starts) {
      for (const Entrant& e : suite.solvers) total += !e.runs_strategy() || start == "naive";
    }
  }
  return total;
}

}  // namespace

SuiteRun run_suite(const Suite& suite, const std::vector<Instance>& instances,
                   const SuiteObserver& observer) {
  SuiteRun run;
  run.total = count_runs(suite, instances);
  const auto stopped = [&] { return observer.stop && observer.stop->load(); };
  for (const Instance& instance : instances) {
    problem::CollocationNlp judge(instance.config.problem);
    for (const std::string& start : instance.starts) {
      if (stopped()) break;
      const Start made = make_start(start, instance.config, suite.time_limit);
      for (const Entrant& entrant : suite.solvers) {
        if (stopped()) break;
        if (entrant.runs_strategy() && start != "naive") continue;
        const Outcome outcome =
            entrant.runs_strategy()
                ? solve_by_strategy(entrant, instance, suite.time_limit, observer.stop)
                : solve_from_start(entrant, instance, made, suite.time_limit, observer.stop);
        const backends::SolveStatus status = outcome.result.status;
        if (status == backends::SolveStatus::kInvalidOption) {
          run.invalid_option = "solver " + entrant.name + " (solver." + entrant.backend +
                               "): " + outcome.result.message;
          return run;
        }
        if (status == backends::SolveStatus::kInterrupted) break;
        run.rows.push_back(make_row(instance, start, made, entrant, judge, outcome));
        if (observer.on_row) {
          observer.on_row({run.rows.size(), run.total, entrant}, run.rows.back(), instance, judge,
                          outcome.result);
        }
      }
    }
  }
  run.interrupted = stopped();
  return run;
}

}  // namespace stride::compare
