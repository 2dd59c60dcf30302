#pragma once
// The names of a chain's quantities, one spelling for the NLP's variable names (q2[17]) and the
// trajectory CSV's columns (qd2, u2, ft_heel).

#include <cstddef>
#include <string>

#include "stride/problem/multibody.hpp"

namespace stride::problem {

/// The rate of a coordinate: q2 -> qd2; any other name c -> c_dot.
inline std::string rate_name(const std::string& coordinate) {
  return coordinate.size() > 1 && coordinate[0] == 'q' ? "qd" + coordinate.substr(1)
                                                       : coordinate + "_dot";
}

/// The control of an actuated coordinate: q2 -> u2; any other name c -> u_c.
inline std::string control_name(const std::string& coordinate) {
  return coordinate.size() > 1 && coordinate[0] == 'q' ? "u" + coordinate.substr(1)
                                                       : "u_" + coordinate;
}

/// What tells one contact's forces from another's: nothing for a single contact (ft, fn),
/// else _<name> (ft_heel, fn_toe).
inline std::string contact_suffix(const PlanarChain& chain, std::size_t contact) {
  return chain.contacts.size() == 1 ? std::string() : "_" + chain.contacts[contact].name;
}

}  // namespace stride::problem
