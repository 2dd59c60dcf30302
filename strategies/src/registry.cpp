#include "stride/strategies/registry.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "stride/strategies/auto_strategy.hpp"

namespace stride::strategies {
namespace {

/// single, two-stage and continuation: the listed stages as a continuation.
StrategyRun run_listed(const StrategyRequest& r, const StrategyCallbacks& callbacks) {
  const std::unique_ptr<backends::Solver> solver = backends::make_solver(r.backend);
  StrategyRun run;
  run.result = run_continuation(listed_stages(r), *solver, r.options.warm_start_mode, r.start,
                                callbacks.on_stage_start, r.recordings);
  return run;
}

StrategyRun run_auto_entry(const StrategyRequest& r, const StrategyCallbacks& callbacks) {
  const std::unique_ptr<backends::Solver> solver = backends::make_solver(r.backend);
  StrategyRun run;
  run.result = run_auto(r.problem, *solver, r.options.warm_start_mode, r.solve,
                        callbacks.on_stage_start, r.start, r.recordings);
  return run;
}

StrategyRun run_race_entry(const StrategyRequest& r, const StrategyCallbacks& callbacks) {
  const std::string backend = r.backend;
  StrategyRun run;
  run.race = run_race(
      r.problem, [&] { return backends::make_solver(backend); }, r.options.warm_start_mode, r.solve,
      callbacks.race, r.start);
  run.result = run.race->won().result;
  return run;
}

std::vector<StrategyInfo> make_table() {
  const std::string d = std::to_string(kTwoStageDivisor);
  return {
      {StrategyKind::kSingle, "single", "single", "directly", Preliminary::kNone, &run_listed},
      {StrategyKind::kTwoStage, "two-stage",
       "two-stage (default stage 1: N/" + d + ", kappa/" + d + ", " + d + " vhat)",
       "after a coarse stage", Preliminary::kDefault, &run_listed},
      {StrategyKind::kContinuation, "continuation", "continuation (strategy.stages in the config)",
       "after listed stages", Preliminary::kListed, &run_listed},
      {StrategyKind::kAuto, "auto", "auto (stride's schedule)",
       "by stride's schedule (directly above N = " + std::to_string(kAutoLargestContinuationN) +
           ", where continuation was measured not to pay; also directly, the lower J kept, at N "
           "<= " +
           std::to_string(kAutoAlwaysDirectN) +
           " or where the chain leaves its branch; where all that fails on a slope, from gentler "
           "ground, the slope raised in steps)",
       Preliminary::kNone, &run_auto_entry},
      {StrategyKind::kRace, "race",
       "race (auto against the kappa/4 schedule on two threads: the first to converge by work "
       "wins)",
       "by a race of that schedule and the kappa/4 one on two threads (the wall time's tail cut, "
       "about twice the CPU time)",
       Preliminary::kNone, &run_race_entry},
  };
}

const std::vector<StrategyInfo>& table() {
  static const std::vector<StrategyInfo> t = make_table();
  return t;
}

/// The entries' `field`, joined by ", " and, before the last, `last_separator`.
std::string listed(std::string StrategyInfo::*field, std::string_view last_separator) {
  const std::vector<StrategyInfo>& t = table();
  std::string text;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0) text += i + 1 == t.size() ? last_separator : std::string_view(", ");
    text += t[i].*field;
  }
  return text;
}

}  // namespace

std::span<const StrategyInfo> strategy_table() { return table(); }

const StrategyInfo* find_strategy(std::string_view name) {
  for (const StrategyInfo& s : table()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const StrategyInfo& strategy_info(StrategyKind kind) {
  for (const StrategyInfo& s : table()) {
    if (s.kind == kind) return s;
  }
  throw std::logic_error("strategy_info: a kind without an entry");
}

StrategyKind strategy_kind(std::string_view name) {
  const StrategyInfo* s = find_strategy(name);
  if (!s) throw std::invalid_argument("not a strategy: " + std::string(name));
  return s->kind;
}

std::string strategy_names_text() { return listed(&StrategyInfo::name, " or "); }

std::vector<std::string> strategy_names() {
  std::vector<std::string> names;
  for (const StrategyInfo& s : table()) names.push_back(s.name);
  return names;
}

std::string strategy_help_text() { return listed(&StrategyInfo::help, " or "); }

std::string strategy_how_text() {
  return "how the problem is solved: " + listed(&StrategyInfo::how, ", or ");
}

problem::ProblemConfig two_stage_first(const problem::ProblemConfig& problem) {
  problem::ProblemConfig first = problem;
  first.N = std::max(2, problem.N / kTwoStageDivisor);
  first.contact.kappa = problem.contact.kappa / kTwoStageDivisor;
  first.contact.vhat = kTwoStageDivisor * problem.contact.vhat;
  return first;
}

std::vector<Stage> listed_stages(const StrategyRequest& r) {
  std::vector<Stage> stages;
  for (std::size_t i = 0; i < r.preliminary.size(); ++i) {
    stages.push_back({"stage" + std::to_string(i + 1), r.preliminary[i], r.solve});
  }
  stages.push_back({r.preliminary.empty() ? "solve" : "stage" + std::to_string(stages.size() + 1),
                    r.problem, r.solve});
  for (Stage& st : stages) {
    st.physical_transfer = r.options.physical_transfer;
    st.predict = r.options.predict;
  }
  return stages;
}

StrategyRun run_strategy(const StrategyRequest& request, const StrategyCallbacks& callbacks) {
  const StrategyInfo* s = find_strategy(request.options.type);
  if (!s) throw std::invalid_argument("not a strategy: " + request.options.type);
  return s->run(request, callbacks);
}

}  // namespace stride::strategies
