#include "stride/io/solve_summary.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <type_traits>

#include "stride/backends/kkt_check.hpp"
#include "stride/io/plot_runner.hpp"
#include "stride/io/trajectory_io.hpp"
#include "stride/problem/config_keys.hpp"

namespace stride::io {

using config::RunConfig;

namespace {

namespace fs = std::filesystem;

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
    const problem::KeyValue v = k.get(c);
    const bool absent_flag = k.kind == problem::ValueKind::kFlag && v.index() == 0;
    (*at)[name] = absent_flag ? nlohmann::json(false) : json_value(v);
  }
  j["q_final"] = c.final_configuration();
  j["h"] = c.step();
  return j;
}

std::string make_pictures(const fs::path& dir) { return plot_solution(dir); }

/// The common first-order test at the returned point, as stride compare applies it to every
/// backend: whether the point is a KKT point whatever the solver said.
KktSummary kkt_summary(problem::CollocationNlp& nlp, const std::vector<double>& x) {
  KktSummary s;
  if (x.size() != nlp.num_variables()) return s;
  const backends::KktReport k = backends::kkt_check(nlp, x);
  const auto finite = [](double v) {
    return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
  };
  s.evaluated = k.evaluated;
  s.passed = k.passed();
  s.detail = KktDetail{finite(k.stationarity), finite(k.complementarity), finite(k.residual()),
                       finite(k.violation),    backends::kKktTolerance,   k.most_violated};
  return s;
}

EvalCount eval_count(const backends::EvalTiming& t) { return {t.wall_s, t.calls}; }

}  // namespace

/// The summary of one solve, before its pictures are drawn.
SolveSummary solve_summary(problem::CollocationNlp& nlp, const RunConfig& rc,
                           const strategies::StageResult& stage, const std::string& warm_start) {
  const problem::ProblemConfig& pc = stage.config;
  const backends::SolveResult& r = stage.result;
  SolveSummary s;
  s.stride_version = STRIDE_VERSION;
  // The spec's benchmark is the PRR robot; any other model is named as the config names it.
  s.problem = rc.model_name == "prr" ? "prr-benchmark" : rc.model_name;
  s.status = std::string(backends::status_name(r.status));
  s.converged = r.converged();
  s.interrupted = r.status == backends::SolveStatus::kInterrupted;
  s.solver_message = r.message;
  s.backend = r.backend;
  s.iterations = r.iterations;
  s.outer_iterations = r.outer_iterations;
  s.restoration_iterations = r.restoration_iterations;
  s.objective = r.objective;
  s.constraint_violation = r.constraint_violation;
  s.bound_violation = r.bound_violation;
  s.kkt = kkt_summary(nlp, r.x);
  s.wall_s = r.timings.wall_s;
  s.cpu_s = r.timings.cpu_s;
  // Building the NLP the solve ran on (recording and colouring, or reconfiguring a recorded one
  // when a strategy only changed parameters) is part of what a solve costs.
  s.setup_s = stage.setup_s;
  s.setup_cpu_s = stage.setup_cpu_s;
  s.total_cpu_s = r.timings.cpu_s + stage.setup_cpu_s;
  s.eval_wall_s = r.timings.eval_wall_s();
  s.solver_wall_s = r.timings.solver_wall_s();
  s.eval = {eval_count(r.timings.f), eval_count(r.timings.grad), eval_count(r.timings.g),
            eval_count(r.timings.jac), eval_count(r.timings.hess)};
  if (const backends::LinearSolverReport& ls = r.linear_solver; !ls.name.empty()) {
    s.linear_solver = LinearSolverSummary{ls.name,
                                          ls.factorization_wall_s,
                                          ls.backsolve_wall_s,
                                          ls.factorizations,
                                          ls.solves,
                                          ls.singular,
                                          ls.delayed_pivots,
                                          ls.analyses,
                                          ls.analyses_reused,
                                          ls.inertia_corrections};
  }
  s.failed_evaluations = r.failed_evaluations;
  s.last_failure = r.last_failure;
  s.n_variables = nlp.num_variables();
  s.n_constraints = nlp.num_constraints();
  s.jac_nnz = nlp.jacobian_pattern().nnz();
  s.hess_nnz = nlp.hessian_pattern().nnz();
  s.parameters = parameters_json(pc);
  s.solver = {rc.backend, option_json(rc.backend_options()), rc.option_file};
  s.warm_start = warm_start;
  const StickFigure figure = stick_figure(pc.model);
  s.model = {pc.model.dof(), pc.model.num_actuated(), pc.model.contacts.size(), figure.body_points,
             figure.segments};
  s.outputs = {"summary.json",   "trajectory.csv", "skeleton.csv",
               "animation.html", "trajectory.png", "frames.png"};
  return s;
}

SolveSummary write_solve(const fs::path& dir, problem::CollocationNlp& nlp, const RunConfig& rc,
                         const strategies::StageResult& stage, const std::string& warm_start,
                         bool pictures) {
  const std::vector<double>& x = stage.result.x;
  fs::create_directories(dir);
  SolveSummary s = solve_summary(nlp, rc, stage, warm_start);
  write_summary_file(dir / "summary.json", s);  // the pictures read it
  write_trajectory((dir / "trajectory.csv").string(), nlp, x);
  write_skeleton((dir / "skeleton.csv").string(), nlp, x);
  write_animation((dir / "animation.html").string(), nlp, x);
  const std::string skipped = pictures ? make_pictures(dir) : "not asked for (--no-pictures)";
  if (!skipped.empty()) {
    s.skipped_pictures = {"trajectory.png", "frames.png"};
    s.skipped_reason = skipped;
    s.outputs = {"summary.json", "trajectory.csv", "skeleton.csv", "animation.html"};
    write_summary_file(dir / "summary.json", s);
    if (pictures) {
      std::fprintf(stderr, "stride solve: skipped trajectory.png and frames.png: %s\n",
                   skipped.c_str());
    }
  }
  return s;
}

namespace {

/// summary.json's account of a race: who won, and what each entrant did.
RaceSummary race_summary(const strategies::RaceResult& race) {
  RaceSummary s{race.won().name,
                race.wall_s,
                race.cpu_s(),
                race.concurrent,
                "iterations on N intervals count (N + 30) / (target N + 30)",
                {}};
  for (const auto& e : race.entrants) {
    const auto& stages = e.result.stages;
    s.entrants.push_back(
        {e.name, e.result.converged(),
         stages.empty() ? "none"
                        : std::string(backends::status_name(e.result.answer().result.status)),
         e.stopped, stages.size(), e.result.iterations(), e.work,
         stages.empty() ? 0.0 : e.result.answer().result.objective, e.wall_s, e.result.cpu_s()});
  }
  return s;
}

}  // namespace

StageSummary stage_summary(const strategies::StageResult& st) {
  return {st.label,
          st.config.N,
          st.config.contact.kappa,
          st.config.contact.vhat,
          st.config.slope,
          std::string(backends::status_name(st.result.status)),
          st.result.iterations,
          st.result.restoration_iterations,
          st.result.linear_solver.factorizations,
          st.result.objective,
          st.result.timings.wall_s,
          st.result.timings.cpu_s,
          st.setup_s,
          st.setup_cpu_s,
          st.predicted,
          st.label};
}

void write_strategy(const fs::path& root, const RunConfig& rc, const strategies::StrategyResult& sr,
                    const strategies::RaceResult* race, problem::RecordingPool& recordings,
                    bool pictures) {
  const backends::SolveResult& r = sr.answer().result;
  StrategySummary top;
  top.stride_version = STRIDE_VERSION;
  top.strategy = rc.strategy.type;
  top.warm_start_mode = std::string(strategies::mode_name(rc.strategy.warm_start_mode));
  top.converged = sr.converged();
  top.stopped_early = sr.stopped_early;
  top.status = std::string(backends::status_name(r.status));
  top.objective = r.objective;
  top.constraint_violation = r.constraint_violation;
  top.total_wall_s = race ? race->wall_s : sr.wall_s();
  top.total_cpu_s = race ? race->cpu_s() : sr.cpu_s();
  top.total_iterations = sr.iterations();
  if (race) top.race = race_summary(*race);
  for (const auto& st : sr.stages) {
    problem::CollocationNlp& stage_nlp = recordings.get(st.config);
    const SolveSummary written =
        write_solve(root / st.label, stage_nlp, rc, st,
                    &st == &sr.stages.front() ? rc.warm_start : "", pictures);
    if (&st == &sr.answer()) top.kkt = written.kkt;
    top.stages.push_back(stage_summary(st));
  }
  // The answer's result at the top, where a single solve writes its own: a user looks there
  // first, not in stage11/ (summary.json stays the chain's).
  const std::string& last = sr.answer().label;
  top.final_stage = last;
  if (!sr.answer_note.empty()) top.answer_note = sr.answer_note;
  for (const char* file :
       {"trajectory.csv", "skeleton.csv", "animation.html", "trajectory.png", "frames.png"}) {
    if (fs::exists(root / last / file)) {
      fs::copy_file(root / last / file, root / file, fs::copy_options::overwrite_existing);
    }
  }
  write_summary_file(root / "summary.json", top);
}

}  // namespace stride::io
