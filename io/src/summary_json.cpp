// summary.json's one to_json/from_json pair per type (summary.hpp). Keys are spelled here only.
#include <fstream>

#include "stride/io/summary.hpp"

namespace stride::io {

using nlohmann::json;

namespace {

/// `v` from `j[key]` when it is there and not null; otherwise `v` keeps its default.
template <class T>
void read(const json& j, const char* key, T& v) {
  const auto it = j.find(key);
  if (it != j.end() && !it->is_null()) it->get_to(v);
}

template <class T>
void read(const json& j, const char* key, std::optional<T>& v) {
  const auto it = j.find(key);
  if (it != j.end() && !it->is_null()) v = it->get<T>();
}

template <class T>
json or_null(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

json eval_json(const EvalCount& e) { return {{"wall_s", e.wall_s}, {"calls", e.calls}}; }

void read_eval(const json& j, const char* key, EvalCount& e) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_object()) return;
  read(*it, "wall_s", e.wall_s);
  read(*it, "calls", e.calls);
}

json linear_solver_json(const LinearSolverSummary& l) {
  return {{"name", l.name},
          {"factorization_wall_s", l.factorization_wall_s},
          {"backsolve_wall_s", l.backsolve_wall_s},
          {"factorizations", l.factorizations},
          {"solves", l.solves},
          {"singular_factorizations", l.singular_factorizations},
          {"delayed_pivots", l.delayed_pivots},
          {"analyses", l.analyses},
          {"analyses_reused", l.analyses_reused},
          {"inertia_corrections", l.inertia_corrections}};
}

LinearSolverSummary linear_solver_of(const json& j) {
  LinearSolverSummary l;
  read(j, "name", l.name);
  read(j, "factorization_wall_s", l.factorization_wall_s);
  read(j, "backsolve_wall_s", l.backsolve_wall_s);
  read(j, "factorizations", l.factorizations);
  read(j, "solves", l.solves);
  read(j, "singular_factorizations", l.singular_factorizations);
  read(j, "delayed_pivots", l.delayed_pivots);
  read(j, "analyses", l.analyses);
  read(j, "analyses_reused", l.analyses_reused);
  read(j, "inertia_corrections", l.inertia_corrections);
  return l;
}

}  // namespace

void to_json(json& j, const KktSummary& s) {
  j = {{"evaluated", s.evaluated}, {"passed", s.passed}};
  if (!s.detail) return;
  const KktSummary::Detail& d = *s.detail;
  j["stationarity"] = or_null(d.stationarity);
  j["complementarity"] = or_null(d.complementarity);
  j["residual"] = or_null(d.residual);
  j["tolerance"] = d.tolerance;
  j["violation"] = or_null(d.violation);
  j["most_violated"] = d.most_violated;
}

void from_json(const json& j, KktSummary& s) {
  s = {};
  read(j, "evaluated", s.evaluated);
  read(j, "passed", s.passed);
  if (!j.contains("tolerance")) return;
  KktSummary::Detail& d = s.detail.emplace();
  read(j, "stationarity", d.stationarity);
  read(j, "complementarity", d.complementarity);
  read(j, "residual", d.residual);
  read(j, "tolerance", d.tolerance);
  read(j, "violation", d.violation);
  read(j, "most_violated", d.most_violated);
}

void to_json(json& j, const SolveSummary& s) {
  j = json::object();
  j["stride_version"] = s.stride_version;
  j["problem"] = s.problem;
  j["status"] = s.status;
  j["converged"] = s.converged;
  j["interrupted"] = s.interrupted;
  j["solver_message"] = s.solver_message;
  j["backend"] = s.backend;
  j["iterations"] = s.iterations;
  j["outer_iterations"] = s.outer_iterations;              // penalty backends (Ceres): outer loops
  j["restoration_iterations"] = s.restoration_iterations;  // Ipopt: where long solves go
  j["objective"] = s.objective;
  j["constraint_violation"] = s.constraint_violation;
  j["bound_violation"] = s.bound_violation;
  j["kkt"] = s.kkt;
  j["wall_s"] = s.wall_s;
  j["cpu_s"] = s.cpu_s;
  j["setup_s"] = s.setup_s;
  j["setup_cpu_s"] = s.setup_cpu_s;
  j["total_cpu_s"] = s.total_cpu_s;
  j["eval_wall_s"] = s.eval_wall_s;
  j["solver_wall_s"] = s.solver_wall_s;
  j["eval"] = {{"f", eval_json(s.f)},
               {"grad_f", eval_json(s.grad_f)},
               {"g", eval_json(s.g)},
               {"jac_g", eval_json(s.jac_g)},
               {"hess", eval_json(s.hess)}};
  if (s.linear_solver) j["linear_solver"] = linear_solver_json(*s.linear_solver);
  j["failed_evaluations"] = s.failed_evaluations;
  j["last_failure"] = s.last_failure;
  j["n_variables"] = s.n_variables;
  j["n_constraints"] = s.n_constraints;
  j["jac_nnz"] = s.jac_nnz;
  j["hess_nnz"] = s.hess_nnz;
  j["parameters"] = s.parameters;
  j["solver"] = {{"backend", s.solver.backend},
                 {"options", s.solver.options},
                 {"option_file", s.solver.option_file}};
  j["warm_start"] = s.warm_start;
  j["model"] = {{"dof", s.model.dof},
                {"actuated", s.model.actuated},
                {"contacts", s.model.contacts},
                {"chain_points", s.model.chain_points}};
  j["outputs"] = s.outputs;
  if (s.skipped_pictures) j["skipped_pictures"] = *s.skipped_pictures;
  if (s.skipped_reason) j["skipped_reason"] = *s.skipped_reason;
}

void from_json(const json& j, SolveSummary& s) {
  s = {};
  j.at("status").get_to(s.status);
  read(j, "stride_version", s.stride_version);
  read(j, "problem", s.problem);
  read(j, "converged", s.converged);
  read(j, "interrupted", s.interrupted);
  read(j, "solver_message", s.solver_message);
  read(j, "backend", s.backend);
  read(j, "iterations", s.iterations);
  read(j, "outer_iterations", s.outer_iterations);
  read(j, "restoration_iterations", s.restoration_iterations);
  read(j, "objective", s.objective);
  read(j, "constraint_violation", s.constraint_violation);
  read(j, "bound_violation", s.bound_violation);
  read(j, "kkt", s.kkt);
  read(j, "wall_s", s.wall_s);
  read(j, "cpu_s", s.cpu_s);
  read(j, "setup_s", s.setup_s);
  read(j, "setup_cpu_s", s.setup_cpu_s);
  s.total_cpu_s = s.cpu_s + s.setup_cpu_s;
  read(j, "total_cpu_s", s.total_cpu_s);
  read(j, "eval_wall_s", s.eval_wall_s);
  read(j, "solver_wall_s", s.solver_wall_s);
  if (const auto e = j.find("eval"); e != j.end()) {
    read_eval(*e, "f", s.f);
    read_eval(*e, "grad_f", s.grad_f);
    read_eval(*e, "g", s.g);
    read_eval(*e, "jac_g", s.jac_g);
    read_eval(*e, "hess", s.hess);
  }
  if (const auto l = j.find("linear_solver"); l != j.end()) s.linear_solver = linear_solver_of(*l);
  read(j, "failed_evaluations", s.failed_evaluations);
  read(j, "last_failure", s.last_failure);
  read(j, "n_variables", s.n_variables);
  read(j, "n_constraints", s.n_constraints);
  read(j, "jac_nnz", s.jac_nnz);
  read(j, "hess_nnz", s.hess_nnz);
  read(j, "parameters", s.parameters);
  if (const auto v = j.find("solver"); v != j.end()) {
    read(*v, "backend", s.solver.backend);
    read(*v, "options", s.solver.options);
    read(*v, "option_file", s.solver.option_file);
  }
  read(j, "warm_start", s.warm_start);
  if (const auto m = j.find("model"); m != j.end()) {
    read(*m, "dof", s.model.dof);
    read(*m, "actuated", s.model.actuated);
    read(*m, "contacts", s.model.contacts);
    read(*m, "chain_points", s.model.chain_points);
  }
  read(j, "outputs", s.outputs);
  read(j, "skipped_pictures", s.skipped_pictures);
  read(j, "skipped_reason", s.skipped_reason);
}

void to_json(json& j, const StageSummary& s) {
  j = {{"label", s.label},
       {"N", s.N},
       {"kappa", s.kappa},
       {"vhat", s.vhat},
       {"slope", s.slope},
       {"status", s.status},
       {"iterations", s.iterations},
       {"restoration_iterations", s.restoration_iterations},
       {"factorizations", s.factorizations},
       {"objective", s.objective},
       {"wall_s", s.wall_s},
       {"cpu_s", s.cpu_s},
       {"setup_s", s.setup_s},
       {"setup_cpu_s", s.setup_cpu_s},
       {"predicted", s.predicted},
       {"dir", s.dir}};
}

void from_json(const json& j, StageSummary& s) {
  s = {};
  read(j, "label", s.label);
  read(j, "N", s.N);
  read(j, "kappa", s.kappa);
  read(j, "vhat", s.vhat);
  read(j, "slope", s.slope);
  read(j, "status", s.status);
  read(j, "iterations", s.iterations);
  read(j, "restoration_iterations", s.restoration_iterations);
  read(j, "factorizations", s.factorizations);
  read(j, "objective", s.objective);
  read(j, "wall_s", s.wall_s);
  read(j, "cpu_s", s.cpu_s);
  read(j, "setup_s", s.setup_s);
  read(j, "setup_cpu_s", s.setup_cpu_s);
  read(j, "predicted", s.predicted);
  read(j, "dir", s.dir);
}

void to_json(json& j, const RaceSummary& s) {
  json entrants = json::array();
  for (const RaceSummary::Entrant& e : s.entrants) {
    entrants.push_back({{"name", e.name},
                        {"converged", e.converged},
                        {"status", e.status},
                        {"stopped_by_race", e.stopped_by_race},
                        {"solves", e.solves},
                        {"iterations", e.iterations},
                        {"work", e.work},
                        {"objective", e.objective},
                        {"wall_s", e.wall_s},
                        {"cpu_s", e.cpu_s}});
  }
  j = {{"winner", s.winner},         {"wall_s", s.wall_s},         {"cpu_s", s.cpu_s},
       {"concurrent", s.concurrent}, {"work_model", s.work_model}, {"entrants", entrants}};
}

void from_json(const json& j, RaceSummary& s) {
  s = {};
  read(j, "winner", s.winner);
  read(j, "wall_s", s.wall_s);
  read(j, "cpu_s", s.cpu_s);
  read(j, "concurrent", s.concurrent);
  read(j, "work_model", s.work_model);
  for (const json& e : j.value("entrants", json::array())) {
    RaceSummary::Entrant& x = s.entrants.emplace_back();
    read(e, "name", x.name);
    read(e, "converged", x.converged);
    read(e, "status", x.status);
    read(e, "stopped_by_race", x.stopped_by_race);
    read(e, "solves", x.solves);
    read(e, "iterations", x.iterations);
    read(e, "work", x.work);
    read(e, "objective", x.objective);
    read(e, "wall_s", x.wall_s);
    read(e, "cpu_s", x.cpu_s);
  }
}

void to_json(json& j, const StrategySummary& s) {
  j = json::object();
  j["stride_version"] = s.stride_version;
  j["strategy"] = s.strategy;
  j["warm_start_mode"] = s.warm_start_mode;
  j["converged"] = s.converged;
  j["stopped_early"] = s.stopped_early;
  j["status"] = s.status;
  j["objective"] = s.objective;
  j["constraint_violation"] = s.constraint_violation;
  j["total_wall_s"] = s.total_wall_s;
  j["total_cpu_s"] = s.total_cpu_s;
  j["total_iterations"] = s.total_iterations;
  if (s.race) j["race"] = *s.race;
  j["stages"] = s.stages;
  if (s.kkt) j["kkt"] = *s.kkt;
  j["final_stage"] = s.final_stage;
  if (s.answer_note) j["answer_note"] = *s.answer_note;
}

void from_json(const json& j, StrategySummary& s) {
  s = {};
  j.at("status").get_to(s.status);
  read(j, "stride_version", s.stride_version);
  read(j, "strategy", s.strategy);
  read(j, "warm_start_mode", s.warm_start_mode);
  read(j, "converged", s.converged);
  read(j, "stopped_early", s.stopped_early);
  read(j, "objective", s.objective);
  read(j, "constraint_violation", s.constraint_violation);
  read(j, "total_wall_s", s.total_wall_s);
  read(j, "total_cpu_s", s.total_cpu_s);
  read(j, "total_iterations", s.total_iterations);
  read(j, "race", s.race);
  read(j, "stages", s.stages);
  read(j, "kkt", s.kkt);
  read(j, "final_stage", s.final_stage);
  read(j, "answer_note", s.answer_note);
}

void write_summary_file(const std::filesystem::path& path, const json& summary) {
  std::ofstream(path.string()) << summary.dump(2) << "\n";
}

}  // namespace stride::io
