#include "compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "compare_report.hpp"
#include "compare_starts.hpp"
#include "compare_suite.hpp"
#include "exit_codes.hpp"
#include "interrupt.hpp"
#include "output_dir.hpp"
#include "plot_runner.hpp"
#include "plot_script.hpp"
#include "stride/backends/kkt_check.hpp"
#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/config_error.hpp"
#include "stride/strategies/registry.hpp"
#include "trajectory_io.hpp"

namespace stride::apps {
namespace {

/// Refuses a list that names something twice: counted twice, it would weigh twice.
template <class T>
void check_distinct(const std::vector<T>& list, const std::string& key, const std::string& what) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (list[i] == list[j]) {
        if constexpr (std::is_same_v<T, std::string>) {
          throw ConfigError(key, list[i], "each " + what + " once");
        } else {
          throw ConfigError(key, std::to_string(list[i]), "each " + what + " once");
        }
      }
    }
  }
}

/// The command line's suite: one model (the configuration), its sizes, starts and solvers (each
/// backend also with each strategy of --strategies).
Suite suite_from_options(const CompareOptions& o) {
  Suite s;
  SuiteModel m;
  // The file named the model, not the user: its stem made a safe name.
  m.name = o.config.empty() ? "reference"
                            : safe_name_from(std::filesystem::path(o.config).stem().string());
  m.config = o.config;
  m.sets = o.sets;
  m.ensemble.instances = o.ensemble;
  m.starts = o.starts;
  s.models.push_back(m);
  s.sizes = o.sizes;
  s.starts = o.starts;
  s.time_limit = o.time_limit;
  if (!(o.time_limit > 0)) {
    throw ConfigError("--time-limit", std::to_string(o.time_limit), "seconds > 0");
  }
  if (o.ensemble < 1 || o.ensemble > Ensemble::kMaxInstances) {
    throw ConfigError("--ensemble", std::to_string(o.ensemble),
                      "an integer in [1, " + std::to_string(Ensemble::kMaxInstances) + "]");
  }
  check_distinct(o.sizes, "--sizes", "size");
  for (const int N : o.sizes) {
    if (N < 2 || N > 100000)
      throw ConfigError("--sizes", std::to_string(N), "integers in [2, 100000]");
  }
  check_start_kinds(o.starts, "--starts");
  if (std::find(o.starts.begin(), o.starts.end(), "near_coarse") != o.starts.end()) {
    for (const int N : o.sizes) {
      if (N < 4) throw ConfigError("--sizes", std::to_string(N), "N >= 4 with near_coarse");
    }
  }
  check_distinct(o.backends, "--backends", "solver");
  check_distinct(o.strategies, "--strategies", "strategy");
  for (const std::string& st : o.strategies) {
    if (!strategies::find_strategy(st))
      throw ConfigError("--strategies", st, strategies::strategy_names_text());
  }
  for (const std::string& st : o.strategies) {
    for (const auto& name : o.backends) {
      const auto& all = builtin_entrants();
      const auto it =
          std::find_if(all.begin(), all.end(), [&](const Entrant& e) { return e.name == name; });
      if (it == all.end()) {
        std::string list;
        for (const Entrant& e : all) list += (list.empty() ? "" : ", ") + e.name;
        throw ConfigError("--backends", name, list);
      }
      Entrant e = *it;
      if (st != "single") {
        e.name += "-" + st;
        e.strategy = st;
      }
      s.solvers.push_back(e);
    }
  }
  check_suite(s);
  return s;
}

/// The options of one entrant's solves: the configuration's own options for its backend, then
/// the entrant's, then the time limit unless either set one.
backends::SolveOptions entrant_options(const Entrant& e, const RunConfig& config, double time_limit,
                                       const std::atomic<bool>* stop) {
  backends::SolveOptions so;
  so.options = config.backend_options(e.backend);
  for (const auto& [key, value] : e.options) so.options[key] = value;
  so.options.try_emplace(backends::time_limit_option(e.backend), time_limit);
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

std::string run_name(const Instance& i, const std::string& start, const Entrant& e) {
  return "runs/" + i.model + "_N" + std::to_string(i.N) + "_i" + std::to_string(i.k) + "_" + start +
         "_" + e.name;
}

void print_row(std::size_t done, std::size_t total, const CompareRow& row) {
  std::printf(
      "stride compare [%zu/%zu]: %s N = %d #%d %-13s %-15s %-15s %6d it %8.2f s  J %-10s "
      "viol %-8s kkt %-8s %s\n",
      done, total, row.model.c_str(), row.N, row.instance, row.start.c_str(), row.solver.c_str(),
      row.status.c_str(), row.iterations, row.cpu_s,
      row.has_point ? fixed_text(row.objective, 5).c_str() : "-",
      row.has_point ? sci_text(std::max(row.constraint_violation, row.bound_violation)).c_str()
                    : "-",
      row.has_point ? sci_text(row.kkt_residual).c_str() : "-", row.verdict().c_str());
  std::fflush(stdout);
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

int run_compare(const CompareOptions& o) {
  // Everything is validated before anything is solved: a bad key fails at once.
  Suite suite;
  std::vector<Instance> instances;
  try {
    suite = o.suite.empty() ? suite_from_options(o) : load_suite(o.suite, o.sets);
    if (!o.suite.empty() && o.time_limit_given) {
      if (!(o.time_limit > 0)) {
        throw ConfigError("--time-limit", std::to_string(o.time_limit), "seconds > 0");
      }
      suite.time_limit = o.time_limit;
    }
    instances = suite_instances(suite);
    OutputDir::check(o.out);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride compare: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }

  StopOnSigint stop_on_sigint;
  const std::atomic<bool>* stop = &StopOnSigint::flag();
  OutputDir out(o.out);
  std::vector<CompareRow> rows;
  const std::size_t total = count_runs(suite, instances);
  for (const Instance& instance : instances) {
    problem::CollocationNlp judge(instance.config.problem);
    for (const std::string& start : instance.starts) {
      if (StopOnSigint::requested()) break;
      const Start made = make_start(start, instance.config, suite.time_limit);
      for (const Entrant& entrant : suite.solvers) {
        if (StopOnSigint::requested()) break;
        if (entrant.runs_strategy() && start != "naive") continue;
        const Outcome outcome =
            entrant.runs_strategy()
                ? solve_by_strategy(entrant, instance, suite.time_limit, stop)
                : solve_from_start(entrant, instance, made, suite.time_limit, stop);
        const backends::SolveStatus status = outcome.result.status;
        if (status == backends::SolveStatus::kInvalidOption) {
          std::fprintf(stderr, "stride compare: solver %s (solver.%s): %s\n", entrant.name.c_str(),
                       entrant.backend.c_str(), outcome.result.message.c_str());
          return exit_status(ExitCode::kBadInput);
        }
        if (status == backends::SolveStatus::kInterrupted) break;
        rows.push_back(make_row(instance, start, made, entrant, judge, outcome));
        if (rows.back().has_point) {
          const std::string dir = run_name(instance, start, entrant);
          std::filesystem::create_directories(out.file(dir));
          write_trajectory(out.file(dir + "/trajectory.csv").string(), judge, outcome.result.x);
        }
        if (!o.quiet) print_row(rows.size(), total, rows.back());
      }
    }
  }
  if (StopOnSigint::requested()) {
    std::fprintf(stderr, "stride compare: interrupted after %zu of %zu solves; %s not written\n",
                 rows.size(), total, o.out.c_str());
    return exit_status(ExitCode::kInterrupted);
  }
  write_compare_report(out.root(), suite, rows);
  const std::string skipped = run_plot_script(kComparePlotScript, out.root());
  if (StopOnSigint::requested()) {
    std::fprintf(stderr, "stride compare: interrupted while writing its report; %s not written\n",
                 o.out.c_str());
    return exit_status(ExitCode::kInterrupted);
  }
  out.commit();
  if (!skipped.empty()) {
    std::fprintf(stderr, "stride compare: skipped the pictures: %s\n", skipped.c_str());
  }
  std::printf("stride compare: wrote %s/compare.md, compare.csv, compare.json, profile.csv%s\n",
              o.out.c_str(), skipped.empty() ? ", profile.png, convergence.png" : "");
  return exit_status(ExitCode::kDone);
}

}  // namespace stride::apps
