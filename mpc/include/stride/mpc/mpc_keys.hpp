#pragma once
// The MPC's configuration keys, each registered once: MpcOptions' (mpc_keys(), names below the
// configuration's `mpc.` section) and those of each entry of mpc.pushes (push_keys()). The
// command line's reader, writer and docs/config.md read these tables (apps/ lifts them into the
// run's); the cross-field checks are check_options's (controller.hpp).

#include <vector>

#include "stride/mpc/controller.hpp"
#include "stride/problem/key_table.hpp"

namespace stride::mpc {

/// MpcOptions' keys, named below `mpc.` ("control_period", "plant.mass_scale").
const std::vector<problem::Key<MpcOptions>>& mpc_keys();

/// The keys of each entry of mpc.pushes.
const std::vector<problem::Key<Push>>& push_keys();
Push default_push(std::size_t i);

}  // namespace stride::mpc
