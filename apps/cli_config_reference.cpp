#include <cstdio>

#include "command_line.hpp"
#include "exit_codes.hpp"
#include "stride/compare/suite.hpp"
#include "stride/config/config_reference.hpp"
#include "stride/study/grid.hpp"

namespace stride::apps {

std::string input_reference_markdown() {
  return config::config_reference_markdown() + study::grid_reference_markdown() +
         compare::suite_reference_markdown();
}

Command add_config_reference_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "config-reference",
      "Print every configuration key with its type, default and meaning, then the keys of grid "
      "and suite files (docs/config.md is this output)");
  return {cmd, [] {
            std::fputs(input_reference_markdown().c_str(), stdout);
            return exit_status(ExitCode::kDone);
          }};
}

}  // namespace stride::apps
