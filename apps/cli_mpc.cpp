#include <memory>

#include "command_line.hpp"
#include "mpc_command.hpp"

namespace stride::apps {

Command add_mpc_command(CLI::App& app) {
  struct Options {
    MpcCommandOptions mpc;
    bool no_pictures = false;
  };
  auto o = std::make_shared<Options>();
  MpcCommandOptions& mpc = o->mpc;
  CLI::App* cmd = app.add_subcommand(
      "mpc",
      "Drive the task on a simulated plant by model predictive control (the mpc section of the "
      "configuration), against the offline optimum replayed open loop");
  add_config_file(cmd, mpc.config);
  add_sets(cmd, mpc.sets, ", e.g. --set mpc.plant.mass_scale=1.2");
  add_out(cmd, mpc.out);
  cmd->add_flag("--quiet", mpc.quiet, "no progress line per second of simulated time");
  cmd->add_flag("--no-pictures", o->no_pictures, "skip mpc.png");
  cmd->add_flag("--print-config", mpc.print_config,
                "print the effective configuration, the mpc section included, and exit");
  return {cmd, [o] {
            o->mpc.pictures = !o->no_pictures;
            return run_mpc_command(o->mpc);
          }};
}

}  // namespace stride::apps
