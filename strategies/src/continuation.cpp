#include "stride/strategies/continuation.hpp"

#include <stdexcept>

#include "stride/problem/transcription.hpp"

namespace stride::strategies {

std::string_view mode_name(WarmStartMode m) {
  switch (m) {
    case WarmStartMode::kPrimal:
      return "primal";
    case WarmStartMode::kPrimalDual:
      return "primal-dual";
    case WarmStartMode::kIpopt:
      return "ipopt";
  }
  return "primal";
}

WarmStartMode parse_mode(const std::string& name) {
  if (name == "primal") return WarmStartMode::kPrimal;
  if (name == "primal-dual") return WarmStartMode::kPrimalDual;
  if (name == "ipopt") return WarmStartMode::kIpopt;
  throw std::invalid_argument("warm start mode '" + name +
                              "': allowed: primal, primal-dual, ipopt");
}

double StrategyResult::wall_s() const {
  double t = 0;
  for (const auto& s : stages) t += s.result.timings.wall_s + s.setup_s;
  return t;
}

double StrategyResult::cpu_s() const {
  double t = 0;
  for (const auto& s : stages) t += s.result.timings.cpu_s;
  return t;
}

int StrategyResult::iterations() const {
  int n = 0;
  for (const auto& s : stages) n += s.result.iterations;
  return n;
}

StrategyResult run_continuation(const std::vector<Stage>& stages, backends::Solver& solver,
                                WarmStartMode mode, std::span<const double> first_start,
                                const std::function<void(const Stage&)>& on_stage_start) {
  StrategyResult out;
  backends::WarmStart warm;
  std::unique_ptr<problem::Layout> previous;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const Stage& st = stages[i];
    if (on_stage_start) on_stage_start(st);
    problem::CollocationNlp nlp(st.config);
    const problem::Layout& layout = nlp.layout();
    backends::SolveOptions options = st.options;
    backends::WarmStart start;
    if (previous) {
      // Move the last solution onto this stage's grid.
      const backends::SolveResult& last = out.stages.back().result;
      start.x = problem::interpolate(*previous, last.x, layout);
      if (mode != WarmStartMode::kPrimal && !last.lambda.empty()) {
        start.lambda = problem::interpolate_constraints(*previous, last.lambda, layout);
        start.z_lower = problem::interpolate(*previous, last.z_lower, layout);
        start.z_upper = problem::interpolate(*previous, last.z_upper, layout);
      }
      if (mode == WarmStartMode::kIpopt) {
        options.options.try_emplace("warm_start_bound_push", 1e-9);
        options.options.try_emplace("warm_start_slack_bound_push", 1e-9);
        options.options.try_emplace("warm_start_mult_bound_push", 1e-9);
        options.options.try_emplace("mu_init", 1e-4);
      }
      options.warm_start = &start;
    } else if (!first_start.empty()) {
      start.x.assign(first_start.begin(), first_start.end());
      options.warm_start = &start;
    }
    StageResult r;
    r.label = st.label;
    r.config = st.config;
    r.setup_s = nlp.setup_seconds();
    r.result = solver.solve(nlp, options);
    const bool ok = r.result.converged();
    out.stages.push_back(std::move(r));
    previous = std::make_unique<problem::Layout>(layout);
    if (!ok && i + 1 < stages.size()) {
      out.stopped_early = true;
      break;
    }
  }
  return out;
}

std::vector<Stage> two_stage(const problem::ProblemConfig& target, int N1, double kappa1,
                             double vhat1, const backends::SolveOptions& options) {
  Stage first{"stage1", target, options};
  first.config.N = N1;
  first.config.contact.kappa = kappa1;
  first.config.contact.vhat = vhat1;
  Stage second{"stage2", target, options};
  return {first, second};
}

}  // namespace stride::strategies
