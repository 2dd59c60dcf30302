#pragma once
// "Did you mean": the known name nearest a misspelt one, for the messages that refuse an unknown
// key or word. Nearness is the optimal string alignment distance (insertions, deletions,
// substitutions and swaps of two neighbours, one each), and a name is offered only when it is
// within a third of the given one's length (at least one edit) and nearer than any other.

#include <span>
#include <string>
#include <string_view>

namespace stride::problem {

/// Edits between a and b (optimal string alignment).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The one name of `names` nearest `given` and near enough (above), or "" when there is none or
/// two are as near.
std::string nearest_name(std::string_view given, std::span<const std::string> names);

/// " (did you mean NAME?)" for nearest_name's answer, or "".
std::string did_you_mean(std::string_view given, std::span<const std::string> names);

}  // namespace stride::problem
