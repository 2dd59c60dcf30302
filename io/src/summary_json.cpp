// summary.json's one to_json/from_json pair per type (summary.hpp). Each type's keys are listed
// once, in its `fields` function, which both directions walk: a key cannot be written under one
// name and read under another.
#include <fstream>

#include "stride/io/json_fields.hpp"
#include "stride/io/summary.hpp"

namespace stride::io {

using nlohmann::json;

// The fields of each type, in stride::io so that write_fields finds them by argument-dependent
// lookup.

template <class S, class F>
requires is_type<S, EvalCount>
void fields(S& s, F&& f) {
  f("wall_s", s.wall_s);
  f("calls", s.calls);
}

template <class S, class F>
requires is_type<S, SolveSummary::Eval>
void fields(S& s, F&& f) {
  f("f", s.f);
  f("grad_f", s.grad_f);
  f("g", s.g);
  f("jac_g", s.jac_g);
  f("hess", s.hess);
}

template <class S, class F>
requires is_type<S, LinearSolverSummary>
void fields(S& s, F&& f) {
  f("name", s.name);
  f("factorization_wall_s", s.factorization_wall_s);
  f("backsolve_wall_s", s.backsolve_wall_s);
  f("factorizations", s.factorizations);
  f("solves", s.solves);
  f("singular_factorizations", s.singular_factorizations);
  f("delayed_pivots", s.delayed_pivots);
  f("analyses", s.analyses);
  f("analyses_reused", s.analyses_reused);
  f("inertia_corrections", s.inertia_corrections);
}

template <class S, class F>
requires is_type<S, SolveSummary::Solver>
void fields(S& s, F&& f) {
  f("backend", s.backend);
  f("options", s.options);
  f("option_file", s.option_file);
}

template <class S, class F>
requires is_type<S, SolveSummary::Model>
void fields(S& s, F&& f) {
  f("dof", s.dof);
  f("actuated", s.actuated);
  f("contacts", s.contacts);
  f("chain_points", s.chain_points);
  f("segments", s.segments);
}

template <class S, class F>
requires is_type<S, SolveSummary>
void fields(S& s, F&& f) {
  f("stride_version", s.stride_version);
  f("problem", s.problem);
  f("status", s.status);
  f("converged", s.converged);
  f("interrupted", s.interrupted);
  f("solver_message", s.solver_message);
  f("backend", s.backend);
  f("iterations", s.iterations);
  f("outer_iterations", s.outer_iterations);              // penalty backends (Ceres): outer loops
  f("restoration_iterations", s.restoration_iterations);  // Ipopt: where long solves go
  f("objective", s.objective);
  f("constraint_violation", s.constraint_violation);
  f("bound_violation", s.bound_violation);
  f("kkt", s.kkt);
  f("wall_s", s.wall_s);
  f("cpu_s", s.cpu_s);
  f("setup_s", s.setup_s);
  f("setup_cpu_s", s.setup_cpu_s);
  f("total_cpu_s", s.total_cpu_s);
  f("eval_wall_s", s.eval_wall_s);
  f("solver_wall_s", s.solver_wall_s);
  f("eval", s.eval);
  f("linear_solver", s.linear_solver);
  f("failed_evaluations", s.failed_evaluations);
  f("last_failure", s.last_failure);
  f("n_variables", s.n_variables);
  f("n_constraints", s.n_constraints);
  f("jac_nnz", s.jac_nnz);
  f("hess_nnz", s.hess_nnz);
  f("parameters", s.parameters);
  f("solver", s.solver);
  f("warm_start", s.warm_start);
  f("model", s.model);
  f("outputs", s.outputs);
  f("skipped_pictures", s.skipped_pictures);
  f("skipped_reason", s.skipped_reason);
}

template <class S, class F>
requires is_type<S, StageSummary>
void fields(S& s, F&& f) {
  f("label", s.label);
  f("N", s.N);
  f("kappa", s.kappa);
  f("vhat", s.vhat);
  f("slope", s.slope);
  f("status", s.status);
  f("iterations", s.iterations);
  f("restoration_iterations", s.restoration_iterations);
  f("factorizations", s.factorizations);
  f("objective", s.objective);
  f("wall_s", s.wall_s);
  f("cpu_s", s.cpu_s);
  f("setup_s", s.setup_s);
  f("setup_cpu_s", s.setup_cpu_s);
  f("predicted", s.predicted);
  f("dir", s.dir);
}

template <class S, class F>
requires is_type<S, RaceSummary::Entrant>
void fields(S& s, F&& f) {
  f("name", s.name);
  f("converged", s.converged);
  f("status", s.status);
  f("stopped_by_race", s.stopped_by_race);
  f("solves", s.solves);
  f("iterations", s.iterations);
  f("work", s.work);
  f("objective", s.objective);
  f("wall_s", s.wall_s);
  f("cpu_s", s.cpu_s);
}

template <class S, class F>
requires is_type<S, RaceSummary>
void fields(S& s, F&& f) {
  f("winner", s.winner);
  f("wall_s", s.wall_s);
  f("cpu_s", s.cpu_s);
  f("concurrent", s.concurrent);
  f("work_model", s.work_model);
  f("entrants", s.entrants);
}

template <class S, class F>
requires is_type<S, StrategySummary>
void fields(S& s, F&& f) {
  f("stride_version", s.stride_version);
  f("strategy", s.strategy);
  f("warm_start_mode", s.warm_start_mode);
  f("converged", s.converged);
  f("stopped_early", s.stopped_early);
  f("status", s.status);
  f("objective", s.objective);
  f("constraint_violation", s.constraint_violation);
  f("total_wall_s", s.total_wall_s);
  f("total_cpu_s", s.total_cpu_s);
  f("total_iterations", s.total_iterations);
  f("race", s.race);
  f("stages", s.stages);
  f("kkt", s.kkt);
  f("final_stage", s.final_stage);
  f("answer_note", s.answer_note);
}

// The nested types, found by nlohmann's lookup (they live in this namespace).
void to_json(json& j, const EvalCount& s) { write_fields(j, s); }
void from_json(const json& j, EvalCount& s) { read_fields(j, s); }
void to_json(json& j, const SolveSummary::Eval& s) { write_fields(j, s); }
void from_json(const json& j, SolveSummary::Eval& s) { read_fields(j, s); }
void to_json(json& j, const LinearSolverSummary& s) { write_fields(j, s); }
void from_json(const json& j, LinearSolverSummary& s) { read_fields(j, s); }
void to_json(json& j, const SolveSummary::Solver& s) { write_fields(j, s); }
void from_json(const json& j, SolveSummary::Solver& s) { read_fields(j, s); }
void to_json(json& j, const SolveSummary::Model& s) { write_fields(j, s); }
void from_json(const json& j, SolveSummary::Model& s) { read_fields(j, s); }
void to_json(json& j, const RaceSummary::Entrant& s) { write_fields(j, s); }
void from_json(const json& j, RaceSummary::Entrant& s) { read_fields(j, s); }

// The short record (the point did not fit the NLP) has no detail; a full one has them all, its
// numbers null where they were not finite.
void to_json(json& j, const KktSummary& s) {
  j = {{"evaluated", s.evaluated}, {"passed", s.passed}};
  if (!s.detail) return;
  const KktDetail& d = *s.detail;
  j["stationarity"] = or_null(d.stationarity);
  j["complementarity"] = or_null(d.complementarity);
  j["residual"] = or_null(d.residual);
  j["tolerance"] = d.tolerance;
  j["violation"] = or_null(d.violation);
  j["most_violated"] = d.most_violated;
}

void from_json(const json& j, KktSummary& s) {
  s = {};
  const JsonReader read{j};
  read("evaluated", s.evaluated);
  read("passed", s.passed);
  if (!j.contains("tolerance")) return;
  KktDetail& d = s.detail.emplace();
  read("stationarity", d.stationarity);
  read("complementarity", d.complementarity);
  read("residual", d.residual);
  read("tolerance", d.tolerance);
  read("violation", d.violation);
  read("most_violated", d.most_violated);
}

void to_json(json& j, const SolveSummary& s) { write_fields(j, s); }

void from_json(const json& j, SolveSummary& s) {
  (void)j.at("status");  // a summary has one
  read_fields(j, s);
  // Summaries written before set-up was counted hold only the solve's time.
  if (!j.contains("total_cpu_s")) s.total_cpu_s = s.cpu_s + s.setup_cpu_s;
}

void to_json(json& j, const StageSummary& s) { write_fields(j, s); }
void from_json(const json& j, StageSummary& s) { read_fields(j, s); }
void to_json(json& j, const RaceSummary& s) { write_fields(j, s); }
void from_json(const json& j, RaceSummary& s) { read_fields(j, s); }
void to_json(json& j, const StrategySummary& s) { write_fields(j, s); }

void from_json(const json& j, StrategySummary& s) {
  (void)j.at("status");
  read_fields(j, s);
}

void write_summary_file(const std::filesystem::path& path, const json& summary) {
  std::ofstream(path.string()) << summary.dump(2) << "\n";
}

}  // namespace stride::io
