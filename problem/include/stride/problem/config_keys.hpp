#pragma once
// The problem's configuration keys, each registered once (key_table.hpp): ProblemConfig's
// (below `problem.`, the model aside) and the chain-as-data's (below `problem.model.`). Their
// validation (ProblemConfig::validate, PlanarChain::validate), the app's YAML reader and
// writer, the summary's parameters and docs/config.md all read these tables; a new key is one
// entry here and its field.

#include <vector>

#include "stride/problem/config.hpp"
#include "stride/problem/key_table.hpp"

namespace stride::problem {

/// Every ProblemConfig key but `model`, in the order the configuration is written.
const std::vector<Key<ProblemConfig>>& problem_keys();

/// The chain's own keys (base.x, base.y, base.angle), and those of each joint, link and contact
/// point (`joints[i].type`...), in the order they are written.
const std::vector<Key<PlanarChain>>& chain_keys();
const std::vector<Key<Joint>>& joint_keys();
const std::vector<Key<Link>>& link_keys();
const std::vector<Key<ContactPoint>>& contact_point_keys();

/// A chain element as a reader starts it, before its keys are applied: the defaults of its
/// type, named by its index i (0-based) when no name is given: q1, link1, contact0 (the
/// names docs/config.md gives).
Joint default_joint(std::size_t i);
Link default_link(std::size_t i);
ContactPoint default_contact_point(std::size_t i);

}  // namespace stride::problem
