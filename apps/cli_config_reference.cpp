#include <cstdio>

#include "command_line.hpp"
#include "exit_codes.hpp"
#include "stride/config/config_reference.hpp"

namespace stride::apps {

using config::config_reference_markdown;

Command add_config_reference_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("config-reference",
                                     "Print every configuration key with its type, default and "
                                     "meaning (docs/config.md is this output)");
  return {cmd, [] {
            std::fputs(config_reference_markdown().c_str(), stdout);
            return exit_status(ExitCode::kDone);
          }};
}

}  // namespace stride::apps
