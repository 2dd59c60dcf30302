#include "stride/compare/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "stride/compare/performance_profile.hpp"

namespace stride::compare {
namespace {

using nlohmann::json;

std::string fixed(double v, int digits) { return fixed_text(v, digits); }
std::string sci(double v) { return sci_text(v); }

std::string csv_text(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string md_text(std::string s, std::size_t max = 160) {
  if (s.size() > max) s = s.substr(0, max - 3) + "...";
  for (char& c : s) {
    if (c == '|') c = '/';
    if (c == '\n') c = ' ';
  }
  return s;
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/// The nearest-rank quantile q of `v` (not empty).
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

/// The groups of starts the report and the profiles are split by.
std::string start_group(const std::string& start) {
  return start.rfind("near_", 0) == 0 ? "near" : start;
}
bool in_group(const CompareRow& r, const std::string& group) {
  return group == "all" || start_group(r.start) == group;
}

/// A problem of the comparison: one NLP (its J is the same whichever start a solver took).
struct ProblemKey {
  std::string model;
  int N, instance;
  auto operator<=>(const ProblemKey&) const = default;
};
ProblemKey problem_of(const CompareRow& r) { return {r.model, r.N, r.instance}; }

/// A problem of the profiles: an instance from one start.
struct StartKey {
  std::string model;
  int N, instance;
  std::string start;
  auto operator<=>(const StartKey&) const = default;
};

/// What a profile counts as solved: solved, or solved at the best J (within kBestObjectiveRatio).
enum class Measure { kSolved, kBestObjective };
std::string_view measure_name(Measure m) {
  return m == Measure::kSolved ? "solved" : "best_objective";
}
bool counts_for(const CompareRow& r, Measure m) {
  if (!r.solved()) return false;
  return m == Measure::kSolved ||
         (std::isfinite(r.objective_ratio) && r.objective_ratio <= kBestObjectiveRatio);
}

/// The entrants with a counted row in `group`: a strategy entrant has naive rows only, and a
/// group it never entered must not count against it.
std::vector<std::string> entrants_in(const Suite& suite, const std::vector<CompareRow>& rows,
                                     const std::string& group) {
  std::vector<std::string> names;
  for (const Entrant& e : suite.solvers) {
    const bool entered = std::any_of(rows.begin(), rows.end(), [&](const CompareRow& r) {
      return r.solver == e.name && r.counted() && in_group(r, group);
    });
    if (entered) names.push_back(e.name);
  }
  return names;
}

PerformanceProfile group_profile(const Suite& suite, const std::vector<CompareRow>& rows,
                                 const std::string& group, Measure measure) {
  const std::vector<std::string> names = entrants_in(suite, rows, group);
  std::map<StartKey, std::vector<double>> table;
  const double inf = std::numeric_limits<double>::infinity();
  for (const CompareRow& r : rows) {
    if (!r.counted() || !in_group(r, group)) continue;
    auto [it, fresh] = table.try_emplace({r.model, r.N, r.instance, r.start},
                                         std::vector<double>(names.size(), inf));
    (void)fresh;
    for (std::size_t s = 0; s < names.size(); ++s) {
      if (names[s] == r.solver && counts_for(r, measure)) it->second[s] = r.cpu_s;
    }
  }
  std::vector<std::vector<double>> times;
  for (auto& [key, t] : table) times.push_back(std::move(t));
  return performance_profile(times, names);
}

/// The profile groups: every start, then each group present.
std::vector<std::string> profile_groups(const Suite& suite) {
  std::vector<std::string> groups{"all"};
  for (const std::string& st : suite.starts) {
    const std::string g = start_group(st);
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  return groups;
}

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

void write_csv(const std::filesystem::path& path, const std::vector<CompareRow>& rows) {
  std::ofstream f(path);
  f << "model,N,instance,parameter_value,start,start_status,start_violation,start_kkt_residual,"
       "start_solved,solver,backend,strategy,stages,stage_backends,n_variables,n_constraints,"
       "status,converged_own_test,kkt_passed,solved,verdict,iterations,outer_iterations,wall_s,"
       "cpu_s,objective,objective_ratio,constraint_violation,bound_violation,stationarity,"
       "complementarity,kkt_residual,message\n";
  f << std::setprecision(17);
  const auto number = [&f](double v) {
    if (std::isfinite(v)) f << v;
  };
  for (const CompareRow& r : rows) {
    f << r.model << ',' << r.N << ',' << r.instance << ',' << r.parameter_value << ',' << r.start
      << ',' << csv_text(r.start_status) << ',';
    number(r.start_violation);
    f << ',';
    number(r.start_kkt_residual);
    f << ',' << r.start_solved << ',' << r.solver << ',' << r.backend << ',' << csv_text(r.strategy)
      << ',' << r.stages << ',' << joined(r.stage_backends, ";") << ',' << r.n_variables << ','
      << r.n_constraints << ',' << r.status << ',' << r.converged_own_test << ',' << r.kkt_passed
      << ',' << r.solved() << ',' << r.verdict() << ',' << r.iterations << ',' << r.outer_iterations
      << ',' << r.wall_s << ',' << r.cpu_s << ',';
    if (r.has_point) {
      f << r.objective << ',';
      number(r.objective_ratio);
      f << ',' << r.constraint_violation << ',' << r.bound_violation << ',';
      number(r.stationarity);
      f << ',';
      number(r.complementarity);
      f << ',';
      number(r.kkt_residual);
    } else {
      f << ",,,,,,";
    }
    f << ',' << csv_text(r.message) << '\n';
  }
}

void write_profile_csv(const std::filesystem::path& path, const Suite& suite,
                       const std::vector<CompareRow>& rows) {
  std::ofstream f(path);
  f << "measure,group,solver,tau,fraction\n" << std::setprecision(17);
  for (const Measure measure : {Measure::kSolved, Measure::kBestObjective}) {
    for (const std::string& group : profile_groups(suite)) {
      const PerformanceProfile p = group_profile(suite, rows, group, measure);
      for (std::size_t s = 0; s < p.solvers.size(); ++s) {
        for (std::size_t i = 0; i < p.taus.size(); ++i) {
          f << measure_name(measure) << ',' << group << ',' << p.solvers[s] << ',' << p.taus[i]
            << ',' << p.fraction[s][i] << '\n';
        }
      }
    }
  }
}

struct Tally {
  int solved = 0, strict = 0, total = 0;
  std::string text() const {
    return total ? std::to_string(solved) + "/" + std::to_string(total) : std::string("-");
  }
};

/// `count`/`of` and its percentage.
std::string share(int count, int of) {
  if (of == 0) return "-";
  return std::to_string(count) + "/" + std::to_string(of) + " (" +
         std::to_string(static_cast<int>(std::lround(100.0 * count / of))) + " %)";
}

/// The rows that count of one entrant (and, when given, one group of starts).
std::vector<const CompareRow*> counted_rows(const std::vector<CompareRow>& rows,
                                            const std::string& solver,
                                            const std::string& group = "all") {
  std::vector<const CompareRow*> out;
  for (const CompareRow& r : rows) {
    if (r.solver == solver && r.counted() && in_group(r, group)) out.push_back(&r);
  }
  return out;
}

void write_intro(std::ostream& md, const Suite& suite, const std::vector<CompareRow>& rows) {
  md << "# stride compare\n\n"
     << (suite.source.empty() ? std::string("The command line's suite")
                              : "The suite `" + suite.source + "`")
     << ": " << suite.models.size() << " model(s) (";
  for (std::size_t m = 0; m < suite.models.size(); ++m) {
    md << (m ? ", " : "") << suite.models[m].name << " x " << suite.models[m].ensemble.instances
       << " instance(s)";
  }
  md << ") at N = ";
  for (std::size_t i = 0; i < suite.sizes.size(); ++i) md << (i ? ", " : "") << suite.sizes[i];
  md << ", every solver from the same starts, " << suite.time_limit << " s per solve. "
     << rows.size() << " solves.\n\n"
     << "A solve is **solved** when the point it returned passes stride's common test, the same "
        "for every solver whatever it said: the constraints and bounds met to "
     << sci(backends::kKktViolation)
     << " (recomputed, in the problem's units) and the first-order conditions to "
     << sci(backends::kKktTolerance)
     << ": least-squares multipliers at the point, sign-constrained on the active sides and "
        "bounds, leave a stationarity and a complementarity residual, scaled as Ipopt scales its "
        "own (docs/usage.md, the common test). `converged (own test)` is the solver's own word: "
        "a solver that says converged where the common test fails is counted under `own test "
        "only`, never solved. The column `<= 1e-8` counts the solved within "
     << sci(kStrictViolation)
     << ". Iterations: Ipopt's; SLSQP's objective evaluations (over its restarts); Ceres's "
        "Levenberg-Marquardt steps over the outer loops; a strategy's, summed over its solves. "
        "Times are the solving thread's CPU seconds (a strategy's: every stage's, its coarse "
        "grids' set-up included); the making of a start is not counted.\n\n"
        "Starts: `naive`, the paper's guess; `relaxed`, Ipopt's optimum of the same grid at "
        "kappa/8, 8 vhat (x only); `near_kappa`, `near_coarse`, `near_distance`, `near_T`, "
        "`near_gravity`: Ipopt's optimum, with its multipliers, of the problem at kappa/2, on N/2 "
        "intervals (interpolated), with 5 % more distance, with a 5 % longer T, with 5 % more "
        "gravity. A start that already passes the common test is a problem solved at its "
        "start: its rows are listed at the end and counted nowhere. A solver with a strategy "
        "starts from the naive guess only and builds its own stages with its own backend.\n\n";
  std::vector<std::string> strategies;
  for (const Entrant& e : suite.solvers) {
    if (e.runs_strategy())
      strategies.push_back("`" + e.name + "`: " + e.backend + ", " + e.strategy);
  }
  if (!strategies.empty()) md << "Strategy entrants: " << joined(strategies, "; ") << ".\n\n";
}

void write_verdicts(std::ostream& md, const Suite& suite, const std::vector<CompareRow>& rows) {
  md << "## The common test against each solver's own\n\n"
        "| solver | solves | converged (own test) | solved (common test) | own test only | "
        "solved, own test not | KKT residual of the own-converged: median / worst |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const Entrant& e : suite.solvers) {
    const auto mine = counted_rows(rows, e.name);
    int own = 0, solved = 0, own_only = 0, common_only = 0;
    std::vector<double> residuals;
    for (const CompareRow* r : mine) {
      own += r->converged_own_test;
      solved += r->solved();
      own_only += r->converged_own_test && !r->solved();
      common_only += !r->converged_own_test && r->solved();
      if (r->converged_own_test && r->has_point) residuals.push_back(r->kkt_residual);
    }
    md << "| " << e.name << " | " << mine.size() << " | " << own << " | " << solved << " | "
       << own_only << " | " << common_only << " | "
       << (residuals.empty() ? std::string("-")
                             : sci(quantile(residuals, 0.5)) + " / " + sci(quantile(residuals, 1)))
       << " |\n";
  }
}

void write_solved_by_start(std::ostream& md, const Suite& suite,
                           const std::vector<CompareRow>& rows) {
  md << "\n## Solved, by start\n\n| solver |";
  for (const std::string& st : suite.starts) md << ' ' << st << " | <= 1e-8 |";
  md << "\n|---|";
  for (std::size_t i = 0; i < suite.starts.size(); ++i) md << "---|---|";
  md << '\n';
  for (const Entrant& e : suite.solvers) {
    md << "| " << e.name << " |";
    for (const std::string& st : suite.starts) {
      Tally t;
      for (const CompareRow* r : counted_rows(rows, e.name)) {
        if (r->start != st) continue;
        ++t.total;
        t.solved += r->solved();
        t.strict += r->solved() && r->constraint_violation <= kStrictViolation &&
                    r->bound_violation <= kStrictViolation;
      }
      md << ' ' << t.text() << " | " << (t.total ? std::to_string(t.strict) : "-") << " |";
    }
    md << '\n';
  }
}

void write_cost_and_quality(std::ostream& md, const Suite& suite,
                            const std::vector<CompareRow>& rows) {
  md << "\n## Time, iterations and J of the solved\n\n"
        "CPU s: median / p90 / worst; iterations: median; J / best J: J over the least J any "
        "solver reached on the same problem (model, N, instance; from any start), median / p90 "
        "/ worst.\n\n"
        "| solver | starts | solved | CPU s | iterations | J / best J |\n"
        "|---|---|---|---|---|---|\n";
  for (const Entrant& e : suite.solvers) {
    for (const std::string& group : profile_groups(suite)) {
      const auto mine = counted_rows(rows, e.name, group);
      if (mine.empty()) continue;
      std::vector<double> cpu, iterations, ratio;
      for (const CompareRow* r : mine) {
        if (!r->solved()) continue;
        cpu.push_back(r->cpu_s);
        iterations.push_back(r->iterations);
        if (std::isfinite(r->objective_ratio)) ratio.push_back(r->objective_ratio);
      }
      md << "| " << e.name << " | " << group << " | " << cpu.size() << "/" << mine.size() << " | ";
      if (cpu.empty()) {
        md << "- | - | - |\n";
        continue;
      }
      md << fixed(quantile(cpu, 0.5), 3) << " / " << fixed(quantile(cpu, 0.9), 3) << " / "
         << fixed(quantile(cpu, 1.0), 3) << " | " << quantile(iterations, 0.5) << " | "
         << (ratio.empty()
                 ? std::string("-")
                 : fixed(quantile(ratio, 0.5), 4) + " / " + fixed(quantile(ratio, 0.9), 4) + " / " +
                       fixed(quantile(ratio, 1.0), 3))
         << " |\n";
    }
  }

  md << "\n## Local optima: where the solved landed against the best J of their problem\n\n"
        "| solver | solved | at the best J (<= 1 %) | 1-10 % above | more than 10 % above | "
        "the worst |\n|---|---|---|---|---|---|\n";
  for (const Entrant& e : suite.solvers) {
    int solved = 0, best = 0, near = 0, far = 0;
    const CompareRow* worst = nullptr;
    for (const CompareRow* r : counted_rows(rows, e.name)) {
      if (!r->solved() || !std::isfinite(r->objective_ratio)) continue;
      ++solved;
      const double q = r->objective_ratio;
      (q <= kBestObjectiveRatio ? best : q <= 1.1 ? near : far) += 1;
      if (!worst || q > worst->objective_ratio) worst = r;
    }
    md << "| " << e.name << " | " << solved << " | " << share(best, solved) << " | "
       << share(near, solved) << " | " << share(far, solved) << " | ";
    if (worst) {
      md << fixed(worst->objective_ratio, 3) << "x: " << worst->model << " N " << worst->N << " #"
         << worst->instance << " " << worst->start;
    } else {
      md << "-";
    }
    md << " |\n";
  }
}

void write_profiles(std::ostream& md, const Suite& suite, const std::vector<CompareRow>& rows) {
  md << "\n## Performance profiles (Dolan-Moré, CPU time)\n\n"
        "The share of problems each solver solved within tau times the fastest solver's time; "
        "`solved`: by the common test; `best J`: solved with J within 1 % of the best J any "
        "solver reached on the problem. A group lists the solvers that entered it.\n\n"
        "| counted | starts | solver | tau = 1 | 2 | 10 | 100 | any |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const std::string& group : profile_groups(suite)) {
    for (const Measure measure : {Measure::kSolved, Measure::kBestObjective}) {
      const PerformanceProfile p = group_profile(suite, rows, group, measure);
      for (std::size_t s = 0; s < p.solvers.size(); ++s) {
        md << "| " << (measure == Measure::kSolved ? "solved" : "best J") << " | " << group << " | "
           << p.solvers[s] << " |";
        for (const double tau : {1.0, 2.0, 10.0, 100.0, std::numeric_limits<double>::infinity()}) {
          md << ' ' << fixed(p.at(s, tau), 2) << " |";
        }
        md << '\n';
      }
    }
  }
}

void write_convergence_map(std::ostream& md, const Suite& suite,
                           const std::vector<CompareRow>& rows) {
  md << "\n## Convergence map: solved / instances, per model and N\n\n| solver | start |";
  std::vector<std::pair<std::string, int>> columns;
  for (const SuiteModel& m : suite.models) {
    for (const int N : suite.sizes) {
      columns.emplace_back(m.name, N);
      md << ' ' << m.name << " " << N << " |";
    }
  }
  md << "\n|---|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) md << "---|";
  md << '\n';
  for (const Entrant& e : suite.solvers) {
    for (const std::string& st : suite.starts) {
      const auto mine = counted_rows(rows, e.name);
      if (std::none_of(mine.begin(), mine.end(),
                       [&](const CompareRow* r) { return r->start == st; }))
        continue;
      md << "| " << e.name << " | " << st << " |";
      for (const auto& [model, N] : columns) {
        Tally t;
        for (const CompareRow* r : mine) {
          if (r->start == st && r->model == model && r->N == N) {
            ++t.total;
            t.solved += r->solved();
          }
        }
        md << ' ' << t.text() << " |";
      }
      md << '\n';
    }
  }
}

void write_failures(std::ostream& md, const Suite& suite, const std::vector<CompareRow>& rows) {
  md << "\n## What ended the solves that did not solve\n\n| solver | verdict: status | solves | "
        "starts | an example |\n|---|---|---|---|---|\n";
  for (const Entrant& e : suite.solvers) {
    std::map<std::string, std::vector<const CompareRow*>> by_status;
    for (const CompareRow* r : counted_rows(rows, e.name)) {
      if (!r->solved()) by_status[r->verdict() + ": " + r->status].push_back(r);
    }
    for (const auto& [status, list] : by_status) {
      std::map<std::string, int> starts;
      for (const CompareRow* r : list) ++starts[r->start];
      std::string where;
      for (const auto& [st, n] : starts)
        where += (where.empty() ? "" : ", ") + st + " " + std::to_string(n);
      const CompareRow& ex = *list.front();
      std::string example = ex.message;
      if (ex.converged_own_test && ex.has_point) {
        example = "KKT residual " + sci(ex.kkt_residual) + ", violation " +
                  sci(std::max(ex.constraint_violation, ex.bound_violation)) + "; " + example;
      }
      md << "| " << e.name << " | " << status << " | " << list.size() << " | " << where << " | "
         << ex.model << " N " << ex.N << " #" << ex.instance << " " << ex.start << ": "
         << md_text(example) << " |\n";
    }
  }
}

void write_start_notes(std::ostream& md, const std::vector<CompareRow>& rows) {
  std::set<std::string> solved_at_start, unconverged;
  for (const CompareRow& r : rows) {
    const std::string where =
        r.model + " N " + std::to_string(r.N) + " #" + std::to_string(r.instance) + " " + r.start;
    if (r.start_solved)
      solved_at_start.insert(where + " (KKT residual " + sci(r.start_kkt_residual) + ")");
    if (r.start != "naive" && r.start_status != "converged" && r.start_status != "acceptable") {
      unconverged.insert(where + " (" + r.start_status + ")");
    }
  }
  if (!solved_at_start.empty()) {
    md << "\n## Problems solved at their start (listed, counted nowhere)\n\n"
          "Their start already passes the common test: the neighbour's change did not move "
          "the optimum.\n\n";
    for (const std::string& u : solved_at_start) md << "- " << u << '\n';
  }
  if (!unconverged.empty()) {
    md << "\n## Starts whose Ipopt solve did not converge (still used, as they are)\n\n";
    for (const std::string& u : unconverged) md << "- " << u << '\n';
  }
}

void write_markdown(const std::filesystem::path& path, const Suite& suite,
                    const std::vector<CompareRow>& rows) {
  std::ofstream md(path);
  write_intro(md, suite, rows);
  write_verdicts(md, suite, rows);
  write_solved_by_start(md, suite, rows);
  write_cost_and_quality(md, suite, rows);
  write_profiles(md, suite, rows);
  write_convergence_map(md, suite, rows);
  write_failures(md, suite, rows);
  write_start_notes(md, rows);
}

}  // namespace

std::string CompareRow::verdict() const {
  if (solved()) return "solved";
  return converged_own_test ? "own test only" : "not converged";
}

std::string fixed_text(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string sci_text(double v) {
  std::ostringstream os;
  os << std::scientific << std::setprecision(1) << v;
  return os.str();
}

json row_json(const CompareRow& r, double time_limit) {
  const auto point = [&r](double v) { return r.has_point ? number_or_null(v) : json(nullptr); };
  return {{"model", r.model},
          {"N", r.N},
          {"instance", r.instance},
          {"parameter_value", r.parameter_value},
          {"start", r.start},
          {"start_status", r.start_status},
          {"start_violation", number_or_null(r.start_violation)},
          {"start_kkt_residual", number_or_null(r.start_kkt_residual)},
          {"start_solved", r.start_solved},
          {"solver", r.solver},
          {"backend", r.backend},
          {"strategy", r.strategy.empty() ? json(nullptr) : json(r.strategy)},
          {"stages", r.stages},
          {"stage_backends", r.stage_backends},
          {"n_variables", r.n_variables},
          {"n_constraints", r.n_constraints},
          {"status", r.status},
          {"converged_own_test", r.converged_own_test},
          {"kkt_passed", r.kkt_passed},
          {"solved", r.solved()},
          {"verdict", r.verdict()},
          {"iterations", r.iterations},
          {"outer_iterations", r.outer_iterations},
          {"wall_s", r.wall_s},
          {"cpu_s", r.cpu_s},
          {"eval_wall_s", r.eval_wall_s},
          {"objective", point(r.objective)},
          {"objective_ratio", point(r.objective_ratio)},
          {"constraint_violation", point(r.constraint_violation)},
          {"bound_violation", point(r.bound_violation)},
          {"stationarity", point(r.stationarity)},
          {"complementarity", point(r.complementarity)},
          {"kkt_residual", point(r.kkt_residual)},
          {"time_limit_s", time_limit},
          {"message", r.message}};
}

void set_objective_ratios(std::vector<CompareRow>& rows) {
  std::map<ProblemKey, double> best;
  for (const CompareRow& r : rows) {
    if (!r.solved() || !r.counted() || !std::isfinite(r.objective)) continue;
    const auto [it, fresh] = best.try_emplace(problem_of(r), r.objective);
    if (!fresh) it->second = std::min(it->second, r.objective);
  }
  for (CompareRow& r : rows) {
    r.objective_ratio = NAN;
    const auto it = best.find(problem_of(r));
    if (r.solved() && it != best.end() && it->second > 0)
      r.objective_ratio = r.objective / it->second;
  }
}

void write_compare_report(const std::filesystem::path& dir, const Suite& suite,
                          std::vector<CompareRow> rows) {
  set_objective_ratios(rows);
  json all;
  all["suite"] = suite.source;
  all["time_limit_s"] = suite.time_limit;
  all["sizes"] = suite.sizes;
  all["starts"] = suite.starts;
  all["solvers"] = json::array();
  for (const Entrant& e : suite.solvers) {
    json options = json::object();
    // A named reference, not a structured binding: C++17 lambdas cannot capture the latter.
    for (const auto& option : e.options) {
      const std::string& key = option.first;
      std::visit([&](const auto& x) { options[key] = x; }, option.second);
    }
    all["solvers"].push_back({{"name", e.name},
                              {"backend", e.backend},
                              {"options", options},
                              {"strategy", e.runs_strategy() ? json(e.strategy) : json(nullptr)}});
  }
  all["models"] = json::array();
  for (const SuiteModel& m : suite.models) {
    all["models"].push_back({{"name", m.name},
                             {"config", m.config},
                             {"sets", m.sets},
                             {"starts", m.starts},
                             {"instances", m.ensemble.instances},
                             {"ensemble_parameter", m.ensemble.parameter},
                             {"ensemble_scale", m.ensemble.scale}});
  }
  all["solved_violation"] = backends::kKktViolation;
  all["kkt_tolerance"] = backends::kKktTolerance;
  all["best_objective_ratio"] = kBestObjectiveRatio;
  all["runs"] = json::array();
  for (const CompareRow& r : rows) all["runs"].push_back(row_json(r, suite.time_limit));
  std::ofstream(dir / "compare.json") << all.dump(2) << "\n";
  write_csv(dir / "compare.csv", rows);
  write_profile_csv(dir / "profile.csv", suite, rows);
  write_markdown(dir / "compare.md", suite, rows);
}

}  // namespace stride::compare
