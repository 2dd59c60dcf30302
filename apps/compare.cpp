#include "compare.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>

#include "compare_report.hpp"
#include "compare_starts.hpp"
#include "compare_suite.hpp"
#include "exit_codes.hpp"
#include "interrupt.hpp"
#include "output_dir.hpp"
#include "plot_runner.hpp"
#include "plot_script.hpp"
#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/config_error.hpp"
#include "trajectory_io.hpp"

namespace stride::apps {
namespace {

/// The command line's suite: one model (the configuration), its sizes, starts and solvers.
Suite suite_from_options(const CompareOptions& o) {
  Suite s;
  SuiteModel m;
  m.name = o.config.empty() ? "reference" : std::filesystem::path(o.config).stem().string();
  m.config = o.config;
  m.sets = o.sets;
  m.ensemble.instances = o.ensemble;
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
  for (const auto& st : o.starts) {
    const auto& kinds = start_kinds();
    if (std::find(kinds.begin(), kinds.end(), st) == kinds.end()) {
      throw ConfigError("--starts", st,
                        "naive, relaxed, near_kappa, near_coarse, near_distance, near_T");
    }
    if (st == "near_coarse") {
      for (const int N : o.sizes) {
        if (N < 4) throw ConfigError("--sizes", std::to_string(N), "N >= 4 with near_coarse");
      }
    }
  }
  for (const auto& name : o.backends) {
    const auto& all = builtin_entrants();
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const Entrant& e) { return e.name == name; });
    if (it == all.end()) {
      std::string list;
      for (const Entrant& e : all) list += (list.empty() ? "" : ", ") + e.name;
      throw ConfigError("--backends", name, list);
    }
    s.solvers.push_back(*it);
  }
  for (const Instance& i : suite_instances(s)) (void)i;  // every instance loads
  return s;
}

/// The options of one entrant's solve from one start: the configuration's own options for its
/// backend, then the entrant's, then the time limit unless either set one.
backends::SolveOptions solve_options(const Entrant& e, const Instance& i, const Start& start,
                                     double time_limit, const std::atomic<bool>* stop) {
  backends::SolveOptions so;
  so.options = i.config.backend_options(e.backend);
  for (const auto& [key, value] : e.options) so.options[key] = value;
  so.options.try_emplace(backends::time_limit_option(e.backend), time_limit);
  if (!start.warm.x.empty()) so.warm_start = &start.warm;
  so.warm_start_near_solution = start.primal_dual;
  so.stop = stop;
  return so;
}

CompareRow make_row(const Instance& i, const std::string& start, const Start& made,
                    const Entrant& e, const problem::CollocationNlp& nlp,
                    const backends::SolveResult& r) {
  CompareRow row;
  row.model = i.model, row.N = i.N, row.instance = i.k, row.parameter_value = i.parameter_value;
  row.start = start, row.start_status = made.status, row.start_violation = made.violation;
  row.solver = e.name, row.backend = e.backend;
  row.n_variables = nlp.num_variables(), row.n_constraints = nlp.num_constraints();
  row.status = std::string(backends::status_name(r.status));
  row.converged = r.converged();
  row.iterations = r.iterations, row.outer_iterations = r.outer_iterations;
  row.wall_s = r.timings.wall_s, row.cpu_s = r.timings.cpu_s;
  row.eval_wall_s = r.timings.eval_wall_s();
  row.has_point = r.x.size() == nlp.num_variables();
  row.objective = r.objective;
  row.constraint_violation = r.constraint_violation;
  row.bound_violation = r.bound_violation;
  row.message = r.message;
  return row;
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
  const std::size_t total = instances.size() * suite.starts.size() * suite.solvers.size();
  for (const Instance& instance : instances) {
    for (const std::string& start : suite.starts) {
      if (StopOnSigint::requested()) break;
      const Start made = make_start(start, instance.config, suite.time_limit);
      for (const Entrant& entrant : suite.solvers) {
        if (StopOnSigint::requested()) break;
        problem::CollocationNlp nlp(instance.config.problem);
        const backends::SolveOptions so =
            solve_options(entrant, instance, made, suite.time_limit, stop);
        const backends::SolveResult r = backends::make_solver(entrant.backend)->solve(nlp, so);
        if (r.status == backends::SolveStatus::kInvalidOption) {
          std::fprintf(stderr, "stride compare: solver %s (solver.%s): %s\n", entrant.name.c_str(),
                       entrant.backend.c_str(), r.message.c_str());
          return exit_status(ExitCode::kBadInput);
        }
        if (r.status == backends::SolveStatus::kInterrupted) break;
        rows.push_back(make_row(instance, start, made, entrant, nlp, r));
        const CompareRow& row = rows.back();
        if (row.has_point) {
          const std::string dir = "runs/" + instance.model + "_N" + std::to_string(instance.N) +
                                  "_i" + std::to_string(instance.k) + "_" + start + "_" +
                                  entrant.name;
          std::filesystem::create_directories(out.file(dir));
          write_trajectory(out.file(dir + "/trajectory.csv").string(), nlp, r.x);
        }
        if (!o.quiet) {
          std::printf(
              "stride compare [%zu/%zu]: %s N = %d #%d %-13s %-11s %-15s %6d it %8.2f s  J %-10s "
              "viol %s\n",
              rows.size(), total, instance.model.c_str(), instance.N, instance.k, start.c_str(),
              entrant.name.c_str(), row.status.c_str(), row.iterations, row.cpu_s,
              row.has_point ? fixed_text(row.objective, 5).c_str() : "-",
              row.has_point ? sci_text(row.constraint_violation).c_str() : "-");
          std::fflush(stdout);
        }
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
