#pragma once
// `stride mpc`: the task of the configuration driven on a simulated plant by MPC (mpc/), against
// the offline optimum replayed open loop on the same plant; the closed loop's and the replay's
// trajectories, every step's log, a summary and pictures written.

#include <string>
#include <vector>

namespace stride::apps {

struct MpcCommandOptions {
  std::string config;             // YAML file, empty: the reference problem and mpc defaults
  std::vector<std::string> sets;  // key=value overrides
  std::string out = "out/mpc";
  bool quiet = false;    // no line per second of simulated time
  bool pictures = true;  // mpc.png (--no-pictures: without)
  bool print_config = false;
};

/// Exit codes: 0 the loop ran to T (the task's verdict is in summary.json), 1 the offline plan
/// or the plant failed (results written), 2 bad input, 130 interrupted.
int run_mpc_command(const MpcCommandOptions& options);

}  // namespace stride::apps
