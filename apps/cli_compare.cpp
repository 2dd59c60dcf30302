#include <memory>

#include "command_line.hpp"
#include "compare.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::apps {

Command add_compare_command(CLI::App& app) {
  struct Options {
    CompareOptions compare;
    CLI::Option* time_limit = nullptr;
  };
  auto o = std::make_shared<Options>();
  CompareOptions& compare = o->compare;
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "The same NLP instances, from the same starts, through every solver (Ipopt, SLSQP, Ceres): "
      "a suite file's, or one configuration's at several sizes");
  CLI::Option* config = add_config_file(cmd, compare.config);
  CLI::Option* suite = cmd->add_option("--suite", compare.suite,
                                       "a suite file: models, N, starts, ensemble, solvers, "
                                       "time_limit (bench/suites/solvers.yaml)");
  add_sets(cmd, compare.sets, ", problem or solver options");
  add_out(cmd, compare.out);
  CLI::Option* sizes = cmd->add_option("--sizes", compare.sizes, "grid sizes N")
                           ->delimiter(',')
                           ->check(CLI::Range(2, 100000))
                           ->capture_default_str();
  CLI::Option* backends =
      cmd->add_option("--backends", compare.backends,
                      "solvers: ipopt, ipopt-mumps, ipopt-lbfgs, slsqp, ceres, slsqp-plain, "
                      "ceres-plain")
          ->delimiter(',')
          ->capture_default_str();
  CLI::Option* starts =
      cmd->add_option("--starts", compare.starts,
                      "naive, relaxed, near_kappa, near_coarse, near_distance, near_T, "
                      "near_gravity")
          ->delimiter(',')
          ->capture_default_str();
  CLI::Option* strategy_list =
      cmd->add_option("--strategies", compare.strategies,
                      "strategies each backend also runs from the naive guess, as entrants "
                      "<backend>-<strategy>: " +
                          strategies::strategy_names_text() + " (single: the plain solver)")
          ->delimiter(',')
          ->capture_default_str();
  CLI::Option* ensemble =
      cmd->add_option("--ensemble", compare.ensemble, "instances per size (slope moved)")
          ->check(CLI::Range(1, 1000))
          ->capture_default_str();
  for (CLI::Option* other : {config, sizes, backends, starts, ensemble, strategy_list}) {
    suite->excludes(other);
  }
  o->time_limit =
      cmd->add_option("--time-limit", compare.time_limit, "seconds per solve (over a suite's)")
          ->check(number_check(false))
          ->capture_default_str();
  cmd->add_flag("--quiet", compare.quiet, "no line per finished solve");
  return {cmd, [o] {
            o->compare.time_limit_given = o->time_limit->count() > 0;
            return run_compare(o->compare);
          }};
}

}  // namespace stride::apps
