#include "compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "exit_codes.hpp"
#include "stride/backends/solver.hpp"
#include "stride/compare/report.hpp"
#include "stride/compare/run.hpp"
#include "stride/compare/suite.hpp"
#include "stride/io/interrupt.hpp"
#include "stride/io/output_dir.hpp"
#include "stride/io/plot_runner.hpp"
#include "stride/io/trajectory_io.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/config_error.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::apps {

using compare::builtin_entrants;
using compare::check_start_kinds;
using compare::check_suite;
using compare::CompareRow;
using compare::Entrant;
using compare::fixed_text;
using compare::Instance;
using compare::load_suite;
using compare::run_suite;
using compare::safe_name_from;
using compare::sci_text;
using compare::Suite;
using compare::suite_instances;
using compare::SuiteModel;
using compare::SuiteObserver;
using compare::SuiteProgress;
using compare::SuiteRun;
using compare::write_compare_report;
using config::Ensemble;
using io::OutputDir;
using io::plot_compare;
using io::StopOnSigint;
using io::write_trajectory;
using problem::ConfigError;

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
  OutputDir out(o.out);
  SuiteObserver observer;
  observer.stop = &StopOnSigint::flag();
  observer.on_row = [&](const SuiteProgress& p, const CompareRow& row, const Instance& instance,
                        problem::CollocationNlp& judge, const backends::SolveResult& result) {
    if (row.has_point) {
      const std::string dir = run_name(instance, row.start, p.entrant);
      std::filesystem::create_directories(out.file(dir));
      write_trajectory(out.file(dir + "/trajectory.csv").string(), judge, result.x);
    }
    if (!o.quiet) print_row(p.done, p.total, row);
  };
  const SuiteRun run = run_suite(suite, instances, observer);
  if (run.invalid_option) {
    std::fprintf(stderr, "stride compare: %s\n", run.invalid_option->c_str());
    return exit_status(ExitCode::kBadInput);
  }
  const std::vector<CompareRow>& rows = run.rows;
  const std::size_t total = run.total;
  if (StopOnSigint::requested()) {
    std::fprintf(stderr, "stride compare: interrupted after %zu of %zu solves; %s not written\n",
                 rows.size(), total, o.out.c_str());
    return exit_status(ExitCode::kInterrupted);
  }
  write_compare_report(out.root(), suite, rows);
  const std::string skipped = plot_compare(out.root());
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
