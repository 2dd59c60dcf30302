#include "compare.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "output_dir.hpp"
#include "plot_script.hpp"
#include "run_config.hpp"
#include "solve_command.hpp"
#include "stride/backends/solver.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/config_error.hpp"
#include "trajectory_io.hpp"

namespace stride::apps {
namespace {

using nlohmann::json;

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string sci(double v) {
  std::ostringstream os;
  os << std::scientific << std::setprecision(1) << v;
  return os.str();
}

json run_json(int N, const std::string& start, const problem::CollocationNlp& nlp,
              const backends::SolveResult& r, double time_limit) {
  return {{"N", N},
          {"start", start},
          {"backend", r.backend},
          {"n_variables", nlp.num_variables()},
          {"n_constraints", nlp.num_constraints()},
          {"status", std::string(backends::status_name(r.status))},
          {"converged", r.converged()},
          {"iterations", r.iterations},
          {"outer_iterations", r.outer_iterations},
          {"wall_s", r.timings.wall_s},
          {"cpu_s", r.timings.cpu_s},
          {"eval_wall_s", r.timings.eval_wall_s()},
          {"objective", r.x.empty() ? json(nullptr) : json(r.objective)},
          {"constraint_violation", r.x.empty() ? json(nullptr) : json(r.constraint_violation)},
          {"bound_violation", r.x.empty() ? json(nullptr) : json(r.bound_violation)},
          {"time_limit_s", time_limit},
          {"message", r.message}};
}

void write_markdown(const std::string& path, const json& all, const CompareOptions& o) {
  std::ofstream md(path);
  md << "# stride compare\n\nThe same NLP ("
     << (o.config.empty() ? "the reference problem" : o.config)
     << ") at each grid size, every backend from the same start (two starts, below); "
        "time limit "
     << o.time_limit
     << " s per solve. Iterations: Ipopt's; SLSQP's objective evaluations; Ceres's "
        "Levenberg-Marquardt steps summed over the outer (augmented-Lagrangian) loops. Objective "
        "and violation are recomputed at the returned point.\n\n"
        "Starts: `naive`, the paper's guess (zero velocities and forces: the linearised "
        "constraints are rank-deficient there, see the spec); `relaxed`, Ipopt's solution of the "
        "same grid with kappa/8 and 8 vhat (its cost is not counted).\n\n"
        "| start | N | variables | backend | status | iterations | outer | wall s | CPU s | "
        "objective | max violation | note |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : all["runs"]) {
    const bool has_x = !r["objective"].is_null();
    std::string note = r["converged"].get<bool>() ? "" : r["message"].get<std::string>();
    const std::string start_status = r.value("start_status", "");
    if (r["start"] == "relaxed" && start_status != "converged" && start_status != "acceptable") {
      note = "start not converged (Ipopt's relaxed solve: " + start_status + ")" +
             (note.empty() ? "" : "; " + note);
    }
    if (note.size() > 160) note = note.substr(0, 157) + "...";
    for (char& ch : note) {
      if (ch == '|') ch = '/';
    }
    md << "| " << r["start"].get<std::string>() << " | " << r["N"].get<int>() << " | "
       << r["n_variables"].get<int>() << " | " << r["backend"].get<std::string>() << " | "
       << r["status"].get<std::string>() << " | " << r["iterations"].get<int>() << " | "
       << (r["backend"] == "ceres" ? std::to_string(r["outer_iterations"].get<int>()) : "-")
       << " | " << fixed(r["wall_s"].get<double>(), 2) << " | "
       << fixed(r["cpu_s"].get<double>(), 2) << " | "
       << (has_x ? fixed(r["objective"].get<double>(), 5) : "-") << " | "
       << (has_x ? sci(r["constraint_violation"].get<double>()) : "-") << " | " << note << " |\n";
  }
}

}  // namespace

int run_compare(const CompareOptions& o) {
  // Validate every instance before solving anything: a bad key fails at once.
  std::vector<RunConfig> configs;
  try {
    for (const int N : o.sizes) {
      std::vector<std::string> sets = o.sets;
      sets.push_back("problem.N=" + std::to_string(N));
      configs.push_back(load_run_config(o.config, sets));
    }
    for (const auto& b : o.backends) {
      const auto names = backends::backend_names();
      if (std::find(names.begin(), names.end(), b) == names.end()) {
        throw ConfigError("--backends", b, "ipopt, slsqp, ceres");
      }
    }
    for (const auto& st : o.starts) {
      if (st != "naive" && st != "relaxed") throw ConfigError("--starts", st, "naive, relaxed");
    }
    if (!(o.time_limit > 0)) {
      throw ConfigError("--time-limit", std::to_string(o.time_limit), "seconds > 0");
    }
    OutputDir::check(o.out);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride compare: %s\n", e.what());
    return 2;
  }

  OutputDir out(o.out);
  json all = {{"config", o.config}, {"sets", o.sets}, {"time_limit_s", o.time_limit}};
  all["runs"] = json::array();
  for (const auto& start : o.starts) {
    for (std::size_t i = 0; i < o.sizes.size(); ++i) {
      const RunConfig& rc = configs[i];
      backends::WarmStart warm;
      std::string start_status = "naive guess";
      if (start == "relaxed") {
        problem::ProblemConfig relaxed = rc.problem;
        relaxed.contact.kappa /= 8;
        relaxed.contact.vhat *= 8;
        problem::CollocationNlp relaxed_nlp(relaxed);
        // The start is made with the user's own Ipopt settings (and the time limit), so a
        // setting that keeps Ipopt from converging shows in the rows that start from it.
        backends::SolveOptions relaxed_options;
        relaxed_options.options = rc.backend_options("ipopt");
        relaxed_options.options.try_emplace(backends::time_limit_option("ipopt"), o.time_limit);
        const backends::SolveResult made =
            backends::make_ipopt_solver()->solve(relaxed_nlp, relaxed_options);
        warm.x = made.x;
        // A start that did not converge is still a start, but not the one the table promises:
        // every row from it says so.
        start_status = std::string(backends::status_name(made.status));
      }
      for (const auto& name : o.backends) {
        problem::CollocationNlp nlp(rc.problem);
        backends::SolveOptions so;
        so.options = rc.backend_options(name);
        so.options.try_emplace(backends::time_limit_option(name), o.time_limit);
        if (!warm.x.empty()) so.warm_start = &warm;
        auto solver = backends::make_solver(name);
        const backends::SolveResult r = solver->solve(nlp, so);
        if (r.status == backends::SolveStatus::kInvalidOption) {
          std::fprintf(stderr, "stride compare: solver.%s: %s\n", name.c_str(), r.message.c_str());
          return 2;
        }
        json row = run_json(o.sizes[i], start, nlp, r, o.time_limit);
        row["start_status"] = start_status;
        all["runs"].push_back(row);
        if (!r.x.empty()) {
          const std::string dir = "runs/" + start + "_N" + std::to_string(o.sizes[i]) + "_" + name;
          std::filesystem::create_directories(out.file(dir));
          write_trajectory(out.file(dir + "/trajectory.csv").string(), nlp, r.x);
        }
        if (!o.quiet) {
          std::printf("stride compare: %-7s N = %3d %-6s %-15s %6d it %8.2f s  J %-10s viol %s\n",
                      start.c_str(), o.sizes[i], name.c_str(),
                      std::string(backends::status_name(r.status)).c_str(), r.iterations,
                      r.timings.wall_s, r.x.empty() ? "-" : fixed(r.objective, 5).c_str(),
                      r.x.empty() ? "-" : sci(r.constraint_violation).c_str());
          std::fflush(stdout);
        }
      }
    }
  }
  std::ofstream(out.file("compare.json")) << all.dump(2) << "\n";
  write_markdown(out.file("compare.md").string(), all, o);
  const std::string skipped = run_plot_script(kComparePlotScript, out.file(""));
  out.commit();
  if (!skipped.empty())
    std::fprintf(stderr, "stride compare: skipped compare.png: %s\n", skipped.c_str());
  std::printf("stride compare: wrote %s/compare.md, compare.json%s\n", o.out.c_str(),
              skipped.empty() ? ", compare.png" : "");
  return 0;
}

}  // namespace stride::apps
