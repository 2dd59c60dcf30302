#include "solve_command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <type_traits>

#include "exit_codes.hpp"
#include "interrupt.hpp"
#include "output_dir.hpp"
#include "plot_script.hpp"
#include "run_config.hpp"
#include "strategy_registry.hpp"
#include "stride/problem/config_keys.hpp"
#include "stride/problem/fd_check.hpp"
#include "stride/strategies/auto_strategy.hpp"
#include "stride/strategies/continuation.hpp"
#include "stride/strategies/race.hpp"
#include "trajectory_io.hpp"

extern char** environ;

namespace stride::apps {
namespace {

namespace fs = std::filesystem;

nlohmann::json timing_json(const backends::EvalTiming& t) {
  return {{"wall_s", t.wall_s}, {"calls", t.calls}};
}

nlohmann::json option_json(const backends::OptionMap& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& kv : m) std::visit([&](const auto& x) { j[kv.first] = x; }, kv.second);
  return j;
}

nlohmann::json json_value(const problem::KeyValue& v) {
  return std::visit(
      [](const auto& x) -> nlohmann::json {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::monostate>) {
          return nullptr;
        } else {
          return x;
        }
      },
      v);
}

/// Every problem key (problem_keys(): a dotted one nested), the effective q_final and the step h.
nlohmann::json parameters_json(const problem::ProblemConfig& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& k : problem::problem_keys()) {
    nlohmann::json* at = &j;
    std::string name = k.name;
    for (auto dot = name.find('.'); dot != std::string::npos; dot = name.find('.')) {
      at = &(*at)[name.substr(0, dot)];
      name.erase(0, dot + 1);
    }
    (*at)[name] = json_value(k.get(c));
  }
  j["q_final"] = c.final_configuration();
  j["h"] = c.step();
  return j;
}

}  // namespace

namespace {

/// Runs `argv` (argv[0] looked up on PATH) without a shell, so no path is ever parsed as shell
/// text; `quiet` sends its output to /dev/null. Its exit code, or -1 if it could not start.
int run_program(const std::vector<std::string>& args, bool quiet) {
  std::vector<std::string> storage = args;
  std::vector<char*> argv;
  for (auto& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (quiet) {
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
  }
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string run_plot_script(const char* script_text, const fs::path& dir) {
  // STRIDE_PYTHON picks the interpreter (and lets tests simulate a machine without one).
  std::vector<std::string> candidates{"/usr/bin/python3", "python3"};
  if (const char* p = std::getenv("STRIDE_PYTHON")) candidates = {p};
  std::string python;
  for (const std::string& c : candidates) {
    if (run_program({c, "-c", "import matplotlib"}, true) == 0) {
      python = c;
      break;
    }
  }
  if (python.empty()) return "python3 with matplotlib not found (Debian: python3-matplotlib)";
  if (StopOnSigint::requested()) return "interrupted before plotting";
  const fs::path script = dir / ".plot.py";
  // Ctrl-C reaches the whole process group: the plot stops quietly (no KeyboardInterrupt
  // traceback), and stride, which has the signal too, says what was not written.
  std::ofstream(script) << "import signal\nsignal.signal(signal.SIGINT, signal.SIG_DFL)\n"
                        << script_text;
  const int exit_code = run_program({python, script.string(), dir.string()}, false);
  fs::remove(script);
  if (StopOnSigint::requested()) return "interrupted while plotting";
  if (exit_code != 0) return "the plotting script failed (exit " + std::to_string(exit_code) + ")";
  return {};
}

namespace {

std::string make_pictures(const fs::path& dir) { return run_plot_script(kPlotScript, dir); }

/// summary.json, trajectory.csv, skeleton.csv, animation.html and the pictures of one solve.
nlohmann::json write_solve(const fs::path& dir, const problem::CollocationNlp& nlp,
                           const RunConfig& rc, const strategies::StageResult& stage,
                           const std::string& warm_start, bool pictures) {
  const problem::ProblemConfig& pc = stage.config;
  const backends::SolveResult& r = stage.result;
  fs::create_directories(dir);
  nlohmann::json s;
  s["stride_version"] = STRIDE_VERSION;
  // The spec's benchmark is the PRR robot; any other model is named as the config names it.
  s["problem"] = rc.model_name == "prr" ? "prr-benchmark" : rc.model_name;
  s["status"] = std::string(backends::status_name(r.status));
  s["converged"] = r.converged();
  s["interrupted"] = r.status == backends::SolveStatus::kInterrupted;
  s["solver_message"] = r.message;
  s["backend"] = r.backend;
  s["iterations"] = r.iterations;
  s["outer_iterations"] = r.outer_iterations;              // penalty backends (Ceres): outer loops
  s["restoration_iterations"] = r.restoration_iterations;  // Ipopt: where long solves go
  s["objective"] = r.objective;
  s["constraint_violation"] = r.constraint_violation;
  s["bound_violation"] = r.bound_violation;
  s["wall_s"] = r.timings.wall_s;
  s["cpu_s"] = r.timings.cpu_s;
  // Building the NLP the solve ran on (recording and colouring, or reconfiguring a recorded one
  // when a strategy only changed parameters) is part of what a solve costs.
  s["setup_s"] = stage.setup_s;
  s["setup_cpu_s"] = stage.setup_cpu_s;
  s["total_cpu_s"] = r.timings.cpu_s + stage.setup_cpu_s;
  s["eval_wall_s"] = r.timings.eval_wall_s();
  s["solver_wall_s"] = r.timings.solver_wall_s();
  s["eval"] = {{"f", timing_json(r.timings.f)},
               {"grad_f", timing_json(r.timings.grad)},
               {"g", timing_json(r.timings.g)},
               {"jac_g", timing_json(r.timings.jac)},
               {"hess", timing_json(r.timings.hess)}};
  if (!r.linear_solver.name.empty()) {
    const backends::LinearSolverReport& ls = r.linear_solver;
    // -1: not counted by that solver (MUMPS runs inside Ipopt, out of our sight).
    s["linear_solver"] = {{"name", ls.name},
                          {"factorization_wall_s", ls.factorization_wall_s},
                          {"backsolve_wall_s", ls.backsolve_wall_s},
                          {"factorizations", ls.factorizations},
                          {"solves", ls.solves},
                          {"singular_factorizations", ls.singular},
                          {"delayed_pivots", ls.delayed_pivots},
                          {"analyses", ls.analyses},
                          {"analyses_reused", ls.analyses_reused},
                          {"inertia_corrections", ls.inertia_corrections}};
  }
  s["failed_evaluations"] = r.failed_evaluations;
  s["last_failure"] = r.last_failure;
  s["n_variables"] = nlp.num_variables();
  s["n_constraints"] = nlp.num_constraints();
  s["jac_nnz"] = nlp.jacobian_pattern().nnz();
  s["hess_nnz"] = nlp.hessian_pattern().nnz();
  s["parameters"] = parameters_json(pc);
  s["solver"] = {{"backend", rc.backend},
                 {"options", option_json(rc.backend_options())},
                 {"option_file", rc.option_file}};
  s["warm_start"] = warm_start;
  s["model"] = {{"dof", pc.model.dof()},
                {"actuated", pc.model.num_actuated()},
                {"contacts", pc.model.contacts.size()},
                {"chain_points", pc.model.dof() + 1}};
  s["outputs"] = {"summary.json",   "trajectory.csv", "skeleton.csv",
                  "animation.html", "trajectory.png", "frames.png"};
  std::ofstream((dir / "summary.json").string()) << s.dump(2) << "\n";  // the pictures read it
  write_trajectory((dir / "trajectory.csv").string(), nlp, r.x);
  write_skeleton((dir / "skeleton.csv").string(), nlp, r.x);
  write_animation((dir / "animation.html").string(), nlp, r.x);
  const std::string skipped = pictures ? make_pictures(dir) : "not asked for (--no-pictures)";
  if (!skipped.empty()) {
    s["skipped_pictures"] = {"trajectory.png", "frames.png"};
    s["skipped_reason"] = skipped;
    s["outputs"] = {"summary.json", "trajectory.csv", "skeleton.csv", "animation.html"};
    std::ofstream((dir / "summary.json").string()) << s.dump(2) << "\n";
    if (pictures) {
      std::fprintf(stderr, "stride solve: skipped trajectory.png and frames.png: %s\n",
                   skipped.c_str());
    }
  }
  return s;
}

/// The solver's name as people write it, for the progress lines.
std::string backend_label(const std::string& backend) {
  if (backend == "ipopt") return "Ipopt";
  if (backend == "slsqp") return "SLSQP";
  if (backend == "ceres") return "Ceres";
  return backend;
}

void print_iteration(const backends::IterationInfo& i) {
  if (i.iteration % 20 == 0) {
    std::printf("%5s %14s %10s %10s %7s %10s %7s\n", "iter", "objective", "inf_pr", "inf_du",
                "lg(mu)", "alpha_pr", "lg(rg)");
  }
  char reg[16] = "-";
  if (i.regularization > 0) std::snprintf(reg, sizeof reg, "%.1f", std::log10(i.regularization));
  std::printf("%4d%s %14.7e %10.3e %10.3e %7.2f %10.3e %7s\n", i.iteration,
              i.restoration ? "r" : " ", i.objective, i.primal_infeasibility, i.dual_infeasibility,
              std::log10(i.mu), i.step_primal, reg);
  std::fflush(stdout);
}

/// With --quiet, says where a long solve is, every `every_s` seconds of a stage: which stage,
/// which iteration, and whether the solver is in its restoration phase (and how many of the
/// stage's iterations were spent there). Why: a solve can take 10x its median on a nearby
/// instance, and a silent one looks hung.
class LongRunReport {
 public:
  explicit LongRunReport(double every_s) : every_s_(every_s) {}
  void start(const std::string& label) {
    label_ = label;
    t0_ = std::chrono::steady_clock::now();
    next_s_ = every_s_;
    restoration_ = 0;
  }
  void operator()(const backends::IterationInfo& i) {
    restoration_ += i.restoration;
    if (every_s_ <= 0) return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    if (t < next_s_) return;
    while (next_s_ <= t) next_s_ += every_s_;
    std::printf(
        "stride solve [%s]: still running after %.1f s: iteration %d, %s (%d of this stage's "
        "iterations in it), primal infeasibility %.2e, objective %.7g\n",
        label_.c_str(), t, i.iteration,
        i.restoration ? "in the restoration phase" : "not in the restoration phase", restoration_,
        i.primal_infeasibility, i.objective);
    std::fflush(stdout);
  }

 private:
  double every_s_;
  std::string label_ = "solve";
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  double next_s_ = 0;
  int restoration_ = 0;
};

/// summary.json's account of a race: who won, and what each entrant did.
nlohmann::json race_json(const strategies::RaceResult& race) {
  nlohmann::json entrants = nlohmann::json::array();
  for (const auto& e : race.entrants) {
    const auto& stages = e.result.stages;
    entrants.push_back({{"name", e.name},
                        {"converged", e.result.converged()},
                        {"status", stages.empty() ? "none"
                                                  : std::string(backends::status_name(
                                                        e.result.answer().result.status))},
                        {"stopped_by_race", e.stopped},
                        {"solves", stages.size()},
                        {"iterations", e.result.iterations()},
                        {"work", e.work},
                        {"objective", stages.empty() ? 0.0 : e.result.answer().result.objective},
                        {"wall_s", e.wall_s},
                        {"cpu_s", e.result.cpu_s()}});
  }
  return {{"winner", race.won().name},
          {"wall_s", race.wall_s},
          {"cpu_s", race.cpu_s()},
          {"concurrent", race.concurrent},
          {"work_model", "iterations on N intervals count (N + 30) / (target N + 30)"},
          {"entrants", entrants}};
}

}  // namespace

int run_solve(const SolveCommandOptions& o) {
  const StopOnSigint stop_on_sigint;
  RunConfig rc;
  std::unique_ptr<problem::CollocationNlp> nlp;
  std::optional<strategies::StartPoint> warm;
  try {
    std::vector<std::string> sets = o.sets;
    if (!o.strategy.empty()) sets.push_back("strategy.type=" + o.strategy);
    rc = load_run_config(o.config, sets);
    if (o.print_config) {
      std::fputs(to_yaml(rc).c_str(), stdout);
      return exit_status(ExitCode::kDone);
    }
    OutputDir::check(o.out);  // before any solving: a refusal comes at once
    if (!rc.warm_start.empty()) {
      warm = read_trajectory(rc.warm_start, rc.problem.model, rc.problem.T);
    }
    if (const std::string notice = setup_notice(rc.problem); !notice.empty()) {
      std::printf("stride solve: %s\n", notice.c_str());
      std::fflush(stdout);
    }
    nlp = std::make_unique<problem::CollocationNlp>(rc.problem);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride solve: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }
  const problem::ProblemConfig& pc = rc.problem;

  backends::SolveOptions so;
  so.options = rc.backend_options();
  so.option_file = rc.option_file;
  so.solver_log = rc.solver_log;
  so.stop = &StopOnSigint::flag();
  LongRunReport long_run(o.report_every_s);
  if (o.quiet) {
    so.on_iteration = [&long_run](const backends::IterationInfo& i) { long_run(i); };
  } else {
    so.on_iteration = print_iteration;
  }
  auto solver = backends::make_solver(rc.backend);

  // The stages: the preliminary ones of the strategy, then the problem itself.
  const StrategyKind kind = strategy_kind(rc.strategy);
  std::vector<strategies::Stage> stages;
  if (kind == StrategyKind::kAuto) {
    stages = strategies::auto_schedule(pc, so);
  } else {
    for (std::size_t i = 0; i < rc.preliminary.size(); ++i) {
      stages.push_back({"stage" + std::to_string(i + 1), rc.preliminary[i], so});
    }
    stages.push_back(
        {rc.preliminary.empty() ? "solve" : "stage" + std::to_string(stages.size() + 1), pc, so});
    for (auto& st : stages) {
      st.physical_transfer = rc.physical_transfer;
      st.predict = rc.predict;
    }
  }
  const strategies::WarmStartMode mode = strategies::parse_mode(rc.warm_start_mode);
  const auto print_stage = [&](const std::string& prefix, const strategies::Stage& st) {
    const problem::Layout sizes_only(st.config);  // sizes without recording tapes
    std::printf(
        "stride solve [%s%s]: N = %d, T = %g s, slope = %.6g rad, kappa = %g, vhat = %g;"
        " %zu variables, %zu constraints\n",
        prefix.c_str(), st.label.c_str(), st.config.N, st.config.T, st.config.slope,
        st.config.contact.kappa, st.config.contact.vhat, sizes_only.num_variables(),
        sizes_only.num_constraints());
  };
  const auto announce = [&](const strategies::Stage& st) {
    if (o.quiet) {
      long_run.start(st.label);
      return;
    }
    print_stage("", st);
  };
  const strategies::StartPoint* start = warm ? &*warm : nullptr;
  std::optional<strategies::RaceResult> race;
  if (kind == StrategyKind::kRace) {
    // Two threads at once: their iteration tables would interleave, so each says only which
    // stage it starts and, when one runs long, where it is.
    std::vector<LongRunReport> long_runs(2, long_run);
    strategies::RaceCallbacks callbacks;
    callbacks.on_stage_start = [&](std::size_t entrant, const strategies::Stage& st) {
      LongRunReport& report = long_runs.at(entrant);
      report.start((entrant == 0 ? "auto/" : "") + st.label);
      if (!o.quiet) print_stage(entrant == 0 ? "auto/" : "", st);
    };
    callbacks.on_iteration = [&](std::size_t entrant, const backends::IterationInfo& i) {
      long_runs.at(entrant)(i);
    };
    const std::string backend = rc.backend;
    race = strategies::run_race(
        pc, [&] { return backends::make_solver(backend); }, mode, so, callbacks, start);
  }
  const strategies::StrategyResult sr =
      race ? race->won().result
      : kind == StrategyKind::kAuto
          ? strategies::run_auto(pc, *solver, mode, so, announce, start)
          : strategies::run_continuation(stages, *solver, mode, start, announce);

  const backends::SolveResult& r = sr.answer().result;
  if (r.status == backends::SolveStatus::kInvalidOption ||
      r.status == backends::SolveStatus::kRefused) {
    std::fprintf(stderr, "stride solve: %s\n", r.message.c_str());
    return exit_status(ExitCode::kBadInput);
  }

  std::unique_ptr<OutputDir> made;
  try {
    made = std::make_unique<OutputDir>(o.out);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride solve: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }
  OutputDir& out = *made;
  const fs::path root = out.file("");
  // What this run used, in full: `stride solve <dir>/config.yaml` runs it again.
  std::ofstream((root / "config.yaml").string()) << to_yaml(rc);
  if (!race && stages.size() == 1 && sr.stages.size() == 1) {
    write_solve(root, *nlp, rc, sr.stages.back(), rc.warm_start, o.pictures);
  } else {
    nlohmann::json top;
    top["stride_version"] = STRIDE_VERSION;
    top["strategy"] = rc.strategy;
    top["warm_start_mode"] = rc.warm_start_mode;
    top["converged"] = sr.converged();
    top["stopped_early"] = sr.stopped_early;
    top["status"] = std::string(backends::status_name(r.status));
    top["objective"] = r.objective;
    top["constraint_violation"] = r.constraint_violation;
    top["total_wall_s"] = race ? race->wall_s : sr.wall_s();
    top["total_cpu_s"] = race ? race->cpu_s() : sr.cpu_s();
    top["total_iterations"] = sr.iterations();
    if (race) top["race"] = race_json(*race);
    top["stages"] = nlohmann::json::array();
    std::unique_ptr<problem::CollocationNlp> recorded;  // one recording per grid, as the solve
    for (const auto& st : sr.stages) {
      const problem::CollocationNlp& stage_nlp = problem::reuse_recording(recorded, st.config);
      write_solve(root / st.label, stage_nlp, rc, st,
                  &st == &sr.stages.front() ? rc.warm_start : "", o.pictures);
      top["stages"].push_back({{"label", st.label},
                               {"N", st.config.N},
                               {"kappa", st.config.contact.kappa},
                               {"vhat", st.config.contact.vhat},
                               {"slope", st.config.slope},
                               {"status", std::string(backends::status_name(st.result.status))},
                               {"iterations", st.result.iterations},
                               {"restoration_iterations", st.result.restoration_iterations},
                               {"factorizations", st.result.linear_solver.factorizations},
                               {"objective", st.result.objective},
                               {"wall_s", st.result.timings.wall_s},
                               {"cpu_s", st.result.timings.cpu_s},
                               {"setup_s", st.setup_s},
                               {"setup_cpu_s", st.setup_cpu_s},
                               {"predicted", st.predicted},
                               {"dir", st.label}});
    }
    // The answer's result at the top, where a single solve writes its own: a user looks there
    // first, not in stage11/ (summary.json stays the chain's).
    const std::string& last = sr.answer().label;
    top["final_stage"] = last;
    if (!sr.answer_note.empty()) top["answer_note"] = sr.answer_note;
    for (const char* file :
         {"trajectory.csv", "skeleton.csv", "animation.html", "trajectory.png", "frames.png"}) {
      if (fs::exists(root / last / file)) {
        fs::copy_file(root / last / file, root / file, fs::copy_options::overwrite_existing);
      }
    }
    std::ofstream((root / "summary.json").string()) << top.dump(2) << "\n";
  }
  out.commit();

  for (const auto& st : sr.stages) {
    const auto& sres = st.result;
    std::printf(
        "stride solve [%s]: %s (%s) after %d iterations: objective %.8g, constraint "
        "violation %.2e; wall %.2f s (evaluations %.3f s, %s %.2f s), cpu %.2f s\n",
        st.label.c_str(), std::string(backends::status_name(sres.status)).c_str(),
        sres.message.c_str(), sres.iterations, sres.objective, sres.constraint_violation,
        sres.timings.wall_s, sres.timings.eval_wall_s(), backend_label(sres.backend).c_str(),
        sres.timings.solver_wall_s(), sres.timings.cpu_s);
  }
  if (race) {
    for (const auto& e : race->entrants) {
      std::printf(
          "stride solve: race entrant %s: %s after %zu solves, %d iterations (work %.1f), "
          "%.2f s wall, %.2f s cpu%s\n",
          e.name.c_str(), e.result.converged() ? "converged" : "not converged",
          e.result.stages.size(), e.result.iterations(), e.work, e.wall_s, e.result.cpu_s(),
          e.stopped ? " (stopped: beaten)" : "");
    }
    // A race that no entrant finished (stopped, or both failed) has no winner to name.
    std::printf("stride solve: %s %s: %d iterations; the race %.2f s wall, %.2f s cpu%s\n",
                sr.converged() ? "race won by" : "race not won; its best entrant",
                race->won().name.c_str(), sr.iterations(), race->wall_s, race->cpu_s(),
                race->concurrent ? "" : " (in turn: this linear solver cannot run two at once)");
  } else if (sr.stages.size() > 1) {
    std::printf("stride solve: %s strategy, %zu stages: %d iterations, %.2f s wall, %.2f s cpu\n",
                rc.strategy.c_str(), sr.stages.size(), sr.iterations(), sr.wall_s(), sr.cpu_s());
  }
  if (!sr.answer_note.empty()) std::printf("stride solve: %s\n", sr.answer_note.c_str());
  std::printf("  results in %s\n", o.out.c_str());
  if (r.status == backends::SolveStatus::kInterrupted) return exit_status(ExitCode::kInterrupted);
  if (StopOnSigint::requested()) {  // after the solve: while its results were written
    std::printf("stride solve: interrupted while writing the pictures; the data files are whole\n");
    return exit_status(ExitCode::kInterrupted);
  }
  return exit_status(sr.converged() ? ExitCode::kDone : ExitCode::kFailed);
}

int run_check_derivatives(const SolveCommandOptions& o) {
  RunConfig rc;
  std::unique_ptr<problem::CollocationNlp> nlp;
  try {
    rc = load_run_config(o.config, o.sets);
    nlp = std::make_unique<problem::CollocationNlp>(rc.problem);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride check-derivatives: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  std::vector<double> lambda(nlp->num_constraints());
  for (auto& l : lambda) l = d(rng);
  bool all_ok = true;
  for (int which = 0; which < 2; ++which) {
    std::vector<double> x(nlp->initial_point().begin(), nlp->initial_point().end());
    if (which == 1) {
      for (auto& v : x) v += 0.05 * d(rng);
    }
    const problem::FdReport r = problem::check_with_finite_differences(*nlp, x, 1.0, lambda);
    std::printf("at the %s point:\n", which == 0 ? "initial" : "random");
    for (const auto& [what, w] :
         {std::pair{"Jacobian", &r.jacobian}, std::pair{"gradient", &r.gradient},
          std::pair{"Hessian", &r.hessian}}) {
      std::printf("  %-9s worst relative error %.2e at %s (AD %.10g, FD %.10g)\n", what, w->error,
                  w->where.c_str(), w->ad, w->fd);
    }
    for (const auto& [what, w] :
         {std::pair{"Jacobian", &r.jacobian_outside}, std::pair{"Hessian", &r.hessian_outside}}) {
      if (w->where.empty()) continue;  // no difference outside the pattern at all
      std::printf("  %-9s largest difference outside the pattern %.2e at %s\n", what, w->error,
                  w->where.c_str());
    }
    if (!r.failed_evaluation.empty())
      std::printf("  an evaluation failed: %s\n", r.failed_evaluation.c_str());
    all_ok = all_ok && r.ok();
  }
  std::printf("%s\n", all_ok ? "derivatives OK" : "DERIVATIVES DISAGREE with finite differences");
  return exit_status(all_ok ? ExitCode::kDone : ExitCode::kFailed);
}

}  // namespace stride::apps
