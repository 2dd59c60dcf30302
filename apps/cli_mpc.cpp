#include <memory>

#include "command_line.hpp"
#include "mpc_command.hpp"

namespace stride::apps {

Command add_mpc_command(CLI::App& app) {
  auto o = std::make_shared<MpcCommandOptions>();
  MpcCommandOptions& mpc = *o;
  CLI::App* cmd = app.add_subcommand(
      "mpc",
      "Drive the task on a simulated plant by model predictive control (the mpc section of the "
      "configuration), against the offline optimum replayed open loop");
  add_config_file(cmd, mpc.config);
  add_sets(cmd, mpc.sets, ", e.g. --set mpc.plant.mass_scale=1.2");
  add_out(cmd, mpc.out);
  cmd->add_flag("--quiet", mpc.quiet, "no progress line per second of simulated time");
  add_no_pictures(cmd, mpc.pictures, "skip mpc.png");
  cmd->add_flag("--print-config", mpc.print_config,
                "print the effective configuration, the mpc section included, and exit");
  return {cmd, [o] { return run_mpc_command(*o); }};
}

}  // namespace stride::apps
