#include "stride/strategies/continuation.hpp"

#include <stdexcept>

namespace stride::strategies {

std::string_view mode_name(WarmStartMode m) { return problem::word_of(kWarmStartModeWords, m); }

WarmStartMode parse_mode(const std::string& name) {
  if (const auto m = problem::value_of(kWarmStartModeWords, name)) return *m;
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
  for (const auto& s : stages) t += s.result.timings.cpu_s + s.setup_cpu_s;
  return t;
}

int StrategyResult::iterations() const {
  int n = 0;
  for (const auto& s : stages) n += s.result.iterations;
  return n;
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
