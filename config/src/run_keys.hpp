#pragma once
// The run's own configuration keys (solver.*, warm_start, strategy.*, mpc.*), each registered once
// like the problem's (stride/problem/config_keys.hpp): the reader, the writer and docs/config.md
// read this table. The mpc.* keys are the MPC's (stride/mpc/mpc_keys.hpp), lifted into it. The keys
// whose values are maps (problem, solver.<backend>, strategy.stage1, strategy.stages, mpc.pushes)
// are read by hand in run_config.cpp.

#include <string>
#include <vector>

#include "stride/config/run_config.hpp"
#include "stride/problem/key_table.hpp"

namespace stride::config {

const std::vector<problem::Key<RunConfig>>& run_keys();

/// The top-level sections and map-valued keys the reader takes besides run_keys(), dotted.
const std::vector<std::string>& run_map_keys();

}  // namespace stride::config
