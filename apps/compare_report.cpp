#include "compare_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "performance_profile.hpp"

namespace stride::apps {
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

/// A problem of the profiles: an instance from one start.
struct ProblemKey {
  std::string model;
  int N, instance;
  std::string start;
  auto operator<=>(const ProblemKey&) const = default;
};

/// Each problem's time per solver (+inf where unsolved), for the rows whose start passes
/// `keep`.
template <class Keep>
std::vector<std::vector<double>> time_table(const Suite& suite, const std::vector<CompareRow>& rows,
                                            Keep keep) {
  std::map<ProblemKey, std::vector<double>> table;
  const double inf = std::numeric_limits<double>::infinity();
  for (const CompareRow& r : rows) {
    if (!keep(r.start)) continue;
    auto [it, fresh] = table.try_emplace({r.model, r.N, r.instance, r.start},
                                         std::vector<double>(suite.solvers.size(), inf));
    (void)fresh;
    for (std::size_t s = 0; s < suite.solvers.size(); ++s) {
      if (suite.solvers[s].name == r.solver && r.solved()) it->second[s] = r.cpu_s;
    }
  }
  std::vector<std::vector<double>> out;
  for (auto& [key, times] : table) out.push_back(std::move(times));
  return out;
}

std::vector<std::string> solver_names(const Suite& suite) {
  std::vector<std::string> names;
  for (const Entrant& e : suite.solvers) names.push_back(e.name);
  return names;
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

PerformanceProfile group_profile(const Suite& suite, const std::vector<CompareRow>& rows,
                                 const std::string& group) {
  return performance_profile(time_table(suite, rows,
                                        [&](const std::string& start) {
                                          return group == "all" || start_group(start) == group;
                                        }),
                             solver_names(suite));
}

void write_csv(const std::filesystem::path& path, const std::vector<CompareRow>& rows) {
  std::ofstream f(path);
  f << "model,N,instance,parameter_value,start,start_status,start_violation,solver,backend,n_"
       "variables,"
       "n_constraints,status,converged,solved,iterations,outer_iterations,wall_s,cpu_s,"
       "objective,constraint_violation,bound_violation,message\n";
  f << std::setprecision(17);
  for (const CompareRow& r : rows) {
    f << r.model << ',' << r.N << ',' << r.instance << ',' << r.parameter_value << ',' << r.start
      << ',' << csv_text(r.start_status) << ',';
    if (std::isfinite(r.start_violation)) f << r.start_violation;
    f << ',' << r.solver << ',' << r.backend << ',' << r.n_variables << ',' << r.n_constraints
      << ',' << r.status << ',' << r.converged << ',' << r.solved() << ',' << r.iterations << ','
      << r.outer_iterations << ',' << r.wall_s << ',' << r.cpu_s << ',';
    if (r.has_point) {
      f << r.objective << ',' << r.constraint_violation << ',' << r.bound_violation;
    } else {
      f << ",,";
    }
    f << ',' << csv_text(r.message) << '\n';
  }
}

void write_profile_csv(const std::filesystem::path& path, const Suite& suite,
                       const std::vector<CompareRow>& rows) {
  std::ofstream f(path);
  f << "group,solver,tau,fraction\n" << std::setprecision(17);
  for (const std::string& group : profile_groups(suite)) {
    const PerformanceProfile p = group_profile(suite, rows, group);
    for (std::size_t s = 0; s < p.solvers.size(); ++s) {
      for (std::size_t i = 0; i < p.taus.size(); ++i) {
        f << group << ',' << p.solvers[s] << ',' << p.taus[i] << ',' << p.fraction[s][i] << '\n';
      }
    }
  }
}

struct Tally {
  int solved = 0, strict = 0, total = 0;
  std::string text() const { return std::to_string(solved) + "/" + std::to_string(total); }
};

void write_markdown(const std::filesystem::path& path, const Suite& suite,
                    const std::vector<CompareRow>& rows) {
  std::ofstream md(path);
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
     << "A solve is **solved** when its solver says converged and the returned point meets the "
        "constraints and bounds to "
     << sci(kSolvedViolation) << " (recomputed); the column `<= 1e-8` counts those within "
     << sci(kStrictViolation)
     << ". Iterations: Ipopt's; SLSQP's objective evaluations (over its restarts); Ceres's "
        "Levenberg-Marquardt steps over the outer loops. Times are the solving thread's CPU "
        "seconds; the making of a start is not counted.\n\n"
        "Starts: `naive`, the paper's guess; `relaxed`, Ipopt's optimum of the same grid at "
        "kappa/8, 8 vhat (x only); `near_kappa`, `near_coarse`, `near_distance`, `near_T`: "
        "Ipopt's optimum, with its multipliers, of the problem at kappa/2, on N/2 intervals "
        "(interpolated), with 5 % more distance, with a 5 % longer T.\n\n";

  // Solved per solver and start.
  md << "## Solved, by start\n\n| solver |";
  for (const std::string& st : suite.starts) md << ' ' << st << " | <= 1e-8 |";
  md << "\n|---|";
  for (std::size_t i = 0; i < suite.starts.size(); ++i) md << "---|---|";
  md << '\n';
  for (const Entrant& e : suite.solvers) {
    md << "| " << e.name << " |";
    for (const std::string& st : suite.starts) {
      Tally t;
      for (const CompareRow& r : rows) {
        if (r.solver != e.name || r.start != st) continue;
        ++t.total;
        t.solved += r.solved();
        t.strict += r.solved() && r.constraint_violation <= kStrictViolation;
      }
      md << ' ' << t.text() << " | " << t.strict << " |";
    }
    md << '\n';
  }

  // Cost of the solved, by start group.
  md << "\n## Time and iterations of the solved (CPU s: median / p90 / worst; iterations: "
        "median), and J against the best J any solver reached on the same problem\n\n"
        "| solver | starts | solved | CPU s | iterations | median J / best J |\n"
        "|---|---|---|---|---|---|\n";
  std::map<ProblemKey, double> best_j;
  for (const CompareRow& r : rows) {
    if (!r.solved()) continue;
    const ProblemKey k{r.model, r.N, r.instance, r.start};
    const auto it = best_j.find(k);
    if (it == best_j.end() || r.objective < it->second) best_j[k] = r.objective;
  }
  for (const Entrant& e : suite.solvers) {
    for (const std::string& group : profile_groups(suite)) {
      std::vector<double> cpu, iterations, j_ratio;
      int total = 0;
      for (const CompareRow& r : rows) {
        if (r.solver != e.name || (group != "all" && start_group(r.start) != group)) continue;
        ++total;
        if (!r.solved()) continue;
        cpu.push_back(r.cpu_s);
        iterations.push_back(r.iterations);
        const double best = best_j.at({r.model, r.N, r.instance, r.start});
        if (best > 0) j_ratio.push_back(r.objective / best);
      }
      md << "| " << e.name << " | " << group << " | " << cpu.size() << "/" << total << " | ";
      if (cpu.empty()) {
        md << "- | - | - |\n";
        continue;
      }
      md << fixed(quantile(cpu, 0.5), 3) << " / " << fixed(quantile(cpu, 0.9), 3) << " / "
         << fixed(quantile(cpu, 1.0), 3) << " | " << quantile(iterations, 0.5) << " | "
         << (j_ratio.empty() ? std::string("-") : fixed(quantile(j_ratio, 0.5), 4)) << " |\n";
    }
  }

  // The profiles at a few ratios.
  md << "\n## Performance profiles (Dolan-Moré, CPU time): the share of problems each solver "
        "solved within tau times the fastest solver's time\n\n"
        "| starts | solver | tau = 1 | 2 | 10 | 100 | any |\n|---|---|---|---|---|---|---|\n";
  for (const std::string& group : profile_groups(suite)) {
    const PerformanceProfile p = group_profile(suite, rows, group);
    for (std::size_t s = 0; s < p.solvers.size(); ++s) {
      md << "| " << group << " | " << p.solvers[s] << " |";
      for (const double tau : {1.0, 2.0, 10.0, 100.0, std::numeric_limits<double>::infinity()}) {
        md << ' ' << fixed(p.at(s, tau), 2) << " |";
      }
      md << '\n';
    }
  }

  // Solved per grid: the convergence map.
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
      md << "| " << e.name << " | " << st << " |";
      for (const auto& [model, N] : columns) {
        Tally t;
        for (const CompareRow& r : rows) {
          if (r.solver == e.name && r.start == st && r.model == model && r.N == N) {
            ++t.total;
            t.solved += r.solved();
          }
        }
        md << ' ' << t.text() << " |";
      }
      md << '\n';
    }
  }

  // Why the others did not solve: counts by status, and one message each.
  md << "\n## What ended the solves that did not solve\n\n| solver | status | solves | starts | "
        "an example |\n|---|---|---|---|---|\n";
  for (const Entrant& e : suite.solvers) {
    std::map<std::string, std::vector<const CompareRow*>> by_status;
    for (const CompareRow& r : rows) {
      if (r.solver == e.name && !r.solved()) {
        by_status[r.converged ? "converged, violated" : r.status].push_back(&r);
      }
    }
    for (const auto& [status, list] : by_status) {
      std::map<std::string, int> starts;
      for (const CompareRow* r : list) ++starts[r->start];
      std::string where;
      for (const auto& [st, n] : starts)
        where += (where.empty() ? "" : ", ") + st + " " + std::to_string(n);
      const CompareRow& ex = *list.front();
      md << "| " << e.name << " | " << status << " | " << list.size() << " | " << where << " | "
         << ex.model << " N " << ex.N << " #" << ex.instance << " " << ex.start << ": "
         << md_text(ex.message) << " |\n";
    }
  }

  // Starts whose making solve did not converge.
  std::set<std::string> unconverged;
  for (const CompareRow& r : rows) {
    if (r.start != "naive" && r.start_status != "converged" && r.start_status != "acceptable") {
      unconverged.insert(r.model + " N " + std::to_string(r.N) + " #" + std::to_string(r.instance) +
                         " " + r.start + " (" + r.start_status + ")");
    }
  }
  if (!unconverged.empty()) {
    md << "\n## Starts whose Ipopt solve did not converge (still used, as they are)\n\n";
    for (const std::string& u : unconverged) md << "- " << u << '\n';
  }
}

}  // namespace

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
  return {{"model", r.model},
          {"N", r.N},
          {"instance", r.instance},
          {"parameter_value", r.parameter_value},
          {"start", r.start},
          {"start_status", r.start_status},
          {"start_violation",
           std::isfinite(r.start_violation) ? json(r.start_violation) : json(nullptr)},
          {"solver", r.solver},
          {"backend", r.backend},
          {"n_variables", r.n_variables},
          {"n_constraints", r.n_constraints},
          {"status", r.status},
          {"converged", r.converged},
          {"solved", r.solved()},
          {"iterations", r.iterations},
          {"outer_iterations", r.outer_iterations},
          {"wall_s", r.wall_s},
          {"cpu_s", r.cpu_s},
          {"eval_wall_s", r.eval_wall_s},
          {"objective", r.has_point ? json(r.objective) : json(nullptr)},
          {"constraint_violation", r.has_point ? json(r.constraint_violation) : json(nullptr)},
          {"bound_violation", r.has_point ? json(r.bound_violation) : json(nullptr)},
          {"time_limit_s", time_limit},
          {"message", r.message}};
}

void write_compare_report(const std::filesystem::path& dir, const Suite& suite,
                          const std::vector<CompareRow>& rows) {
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
    all["solvers"].push_back({{"name", e.name}, {"backend", e.backend}, {"options", options}});
  }
  all["models"] = json::array();
  for (const SuiteModel& m : suite.models) {
    all["models"].push_back({{"name", m.name},
                             {"config", m.config},
                             {"sets", m.sets},
                             {"instances", m.ensemble.instances},
                             {"ensemble_parameter", m.ensemble.parameter},
                             {"ensemble_scale", m.ensemble.scale}});
  }
  all["solved_violation"] = kSolvedViolation;
  all["runs"] = json::array();
  for (const CompareRow& r : rows) all["runs"].push_back(row_json(r, suite.time_limit));
  std::ofstream(dir / "compare.json") << all.dump(2) << "\n";
  write_csv(dir / "compare.csv", rows);
  write_profile_csv(dir / "profile.csv", suite, rows);
  write_markdown(dir / "compare.md", suite, rows);
}

}  // namespace stride::apps
