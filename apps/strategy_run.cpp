#include "strategy_run.hpp"

#include "strategy_registry.hpp"
#include "stride/strategies/auto_strategy.hpp"

namespace stride::apps {

std::vector<strategies::Stage> listed_stages(const RunConfig& rc,
                                             const backends::SolveOptions& options) {
  std::vector<strategies::Stage> stages;
  for (std::size_t i = 0; i < rc.preliminary.size(); ++i) {
    stages.push_back({"stage" + std::to_string(i + 1), rc.preliminary[i], options});
  }
  stages.push_back({rc.preliminary.empty() ? "solve" : "stage" + std::to_string(stages.size() + 1),
                    rc.problem, options});
  for (auto& st : stages) {
    st.physical_transfer = rc.physical_transfer;
    st.predict = rc.predict;
  }
  return stages;
}

StrategyRun run_strategy(const RunConfig& rc, const backends::SolveOptions& options,
                         const StrategyCallbacks& callbacks, const strategies::StartPoint* start,
                         problem::RecordingPool* recordings) {
  const StrategyKind kind = strategy_kind(rc.strategy);
  const strategies::WarmStartMode mode = strategies::parse_mode(rc.warm_start_mode);
  StrategyRun run;
  if (kind == StrategyKind::kRace) {
    const std::string backend = rc.backend;
    run.race = strategies::run_race(
        rc.problem, [&] { return backends::make_solver(backend); }, mode, options, callbacks.race,
        start);
    run.result = run.race->won().result;
    return run;
  }
  const std::unique_ptr<backends::Solver> solver = backends::make_solver(rc.backend);
  run.result = kind == StrategyKind::kAuto
                   ? strategies::run_auto(rc.problem, *solver, mode, options,
                                          callbacks.on_stage_start, start, recordings)
                   : strategies::run_continuation(listed_stages(rc, options), *solver, mode, start,
                                                  callbacks.on_stage_start, recordings);
  return run;
}

}  // namespace stride::apps
