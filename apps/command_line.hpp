#pragma once
// The command line, one file per command: each adds its subcommand, with its options, to the
// `stride` application, and returns it with what running it does; main() parses and runs the one
// chosen. A new command is one file and one line in main().

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace stride::apps {

struct Command {
  CLI::App* cli = nullptr;  // the subcommand: chosen when *cli is true after parsing
  std::function<int()> run;
};

Command add_ad_demo_command(CLI::App& app);
Command add_solve_command(CLI::App& app);
Command add_mpc_command(CLI::App& app);
Command add_check_derivatives_command(CLI::App& app);
Command add_study_command(CLI::App& app);  // its `merge` subcommand included
Command add_compare_command(CLI::App& app);
Command add_config_reference_command(CLI::App& app);

/// docs/config.md: the run configuration's keys, then the grid files' and the suite files'.
std::string input_reference_markdown();

/// The options the commands share, spelled once. The positional YAML configuration file:
CLI::Option* add_config_file(CLI::App* cmd, std::string& config);
/// --set KEY=VALUE, repeatable; `what` follows "override a key" in its help (e.g. ", e.g. --set
/// problem.N=100").
CLI::Option* add_sets(CLI::App* cmd, std::vector<std::string>& sets, const std::string& what);
/// --out DIR, its default shown.
CLI::Option* add_out(CLI::App* cmd, std::string& out);
/// --no-pictures: `pictures` becomes false; `help` says what is skipped.
CLI::Option* add_no_pictures(CLI::App* cmd, bool& pictures, const std::string& help);

/// CLI11's PositiveNumber and NonNegativeNumber name their bound in full ("not in range
/// 0.000000 to 17976931348623157...", 309 digits): the same checks, said in a line.
CLI::Validator number_check(bool zero_allowed);

}  // namespace stride::apps
