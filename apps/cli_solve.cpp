#include <memory>

#include "command_line.hpp"
#include "solve_command.hpp"
#include "stride/strategies/registry.hpp"

namespace stride::apps {

Command add_solve_command(CLI::App& app) {
  auto o = std::make_shared<SolveCommandOptions>();
  SolveCommandOptions& solve = *o;
  CLI::App* cmd = app.add_subcommand(
      "solve", "Solve the problem (default: the spec's reference problem) and write its results");
  add_config_file(cmd, solve.config);
  add_sets(cmd, solve.sets, ", e.g. --set problem.N=100");
  add_out(cmd, solve.out);
  cmd->add_flag("--quiet", solve.quiet, "no per-iteration progress lines");
  cmd->add_option("--report-every", solve.report_every_s,
                  "with --quiet: every this many seconds of a long solve, a line saying where "
                  "it is (stage, iteration, restoration phase); 0: never")
      ->check(number_check(true))
      ->capture_default_str();
  add_no_pictures(cmd, solve.pictures,
                  "skip trajectory.png and frames.png (the CSVs and animation.html stay)");
  cmd->add_flag("--print-config", solve.print_config,
                "print the effective configuration (the file and every --set applied) as "
                "YAML and exit; every key is in docs/config.md");
  cmd->add_option("--strategy", solve.strategy, strategies::strategy_help_text())
      ->check(CLI::IsMember(strategies::strategy_names()));
  return {cmd, [o] { return run_solve(*o); }};
}

Command add_check_derivatives_command(CLI::App& app) {
  auto o = std::make_shared<SolveCommandOptions>();
  o->out.clear();
  CLI::App* cmd = app.add_subcommand(
      "check-derivatives",
      "Compare the NLP's derivatives with finite differences at the initial and a random point");
  add_config_file(cmd, o->config);
  add_sets(cmd, o->sets, "");
  return {cmd, [o] { return run_check_derivatives(*o); }};
}

}  // namespace stride::apps
