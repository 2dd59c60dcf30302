// `stride check-derivatives`: every derivative of a configuration's NLP against central finite
// differences, at the naive guess and at a random point near it.

#include <cstdio>
#include <random>

#include "exit_codes.hpp"
#include "solve_command.hpp"
#include "stride/config/run_config.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/fd_check.hpp"

namespace stride::apps {

using config::load_run_config;
using config::RunConfig;
using problem::ConfigError;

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
