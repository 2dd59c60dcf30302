// study.json's cells as types (cell_result.hpp): each type's keys listed once.

#include "stride/io/json_fields.hpp"
#include "stride/strategies/registry.hpp"
#include "stride/study/cell_result.hpp"

namespace stride::study {

using io::is_type;
using nlohmann::json;

template <class S, class F>
requires is_type<S, EnsembleRun>
void fields(S& s, F&& f) {
  f("instance", s.instance);
  f("value", s.value);
  f("status", s.status);
  f("converged", s.converged);
  f("cpu_s", s.cpu_s);
  f("wall_s", s.wall_s);
  f("iterations", s.iterations);
  f("objective", s.objective);
  f("runs_differ", s.runs_differ);
}

template <class S, class F>
requires is_type<S, EnsembleResult>
void fields(S& s, F&& f) {
  f("instances", s.instances);
  f("scale", s.scale);
  f("parameter", s.parameter);
  f("converged", s.converged);
  f("missing", s.missing);
  f("cpu_s", s.cpu_s);
  f("wall_s", s.wall_s);
  f("iterations", s.iterations);
  f("objective", s.objective);
  f("runs", s.runs);
}

template <class S, class F>
requires is_type<S, CellResult>
void fields(S& s, F&& f) {
  f("id", s.id);
  f("table", s.table);
  f("slope", s.slope);
  f("two_stage", s.two_stage);
  f("N1", s.N1);
  f("kappa_factor", s.kappa_factor);
  f("vhat_factor", s.vhat_factor);
  f("automatic", s.automatic);
  f("strategy", s.strategy);
  f("against", s.against);
  f("backend", s.backend);
  f("status", s.status);
  f("converged", s.converged);
  f("kkt_passed", s.kkt_passed);
  f("stage1_failed", s.stage1_failed);
  f("cpu_s", s.cpu_s);
  f("wall_s", s.wall_s);
  f("objective", s.objective);
  f("iterations", s.iterations);
  f("stages", s.stages);
  f("race", s.race);
  f("stage1", s.stage1);
  f("stage2", s.stage2);
  f("cpu_s_runs", s.cpu_s_runs);
  f("runs_missing", s.runs_missing);
  f("runs_differ", s.runs_differ);
  f("ensemble", s.ensemble);
}

// A spread's three keys are always there, null when no instance has the figure.
void to_json(json& j, const Spread& s) {
  j = {{"median", io::or_null(s.median)},
       {"p90", io::or_null(s.p90)},
       {"worst", io::or_null(s.worst)}};
}

void from_json(const json& j, Spread& s) {
  s = {};
  const io::JsonReader read{j};
  read("median", s.median);
  read("p90", s.p90);
  read("worst", s.worst);
}

void to_json(json& j, const EnsembleRun& s) { io::write_fields(j, s); }
void from_json(const json& j, EnsembleRun& s) { io::read_fields(j, s); }
void to_json(json& j, const EnsembleResult& s) { io::write_fields(j, s); }
void from_json(const json& j, EnsembleResult& s) { io::read_fields(j, s); }
void to_json(json& j, const CellResult& s) { io::write_fields(j, s); }
void from_json(const json& j, CellResult& s) { io::read_fields(j, s); }

io::StageSummary CellResult::first_stage() const {
  return stage1 ? stage1->get<io::StageSummary>() : io::StageSummary{};
}

io::StageSummary CellResult::second_stage() const {
  return stage2 ? stage2->get<io::StageSummary>() : io::StageSummary{};
}

std::string CellResult::strategy_name() const {
  if (!strategy.empty()) return strategy;
  const strategies::StrategyKind kind = automatic   ? strategies::StrategyKind::kAuto
                                        : two_stage ? strategies::StrategyKind::kTwoStage
                                                    : strategies::StrategyKind::kSingle;
  return std::string(strategies::strategy_info(kind).name);
}

}  // namespace stride::study
