#pragma once
// The keys of a key table (stride/problem/key_table.hpp) in YAML: the one place where a key's
// kind becomes YAML syntax, for the run configuration's reader and writer.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "stride/problem/key_table.hpp"

namespace stride::config {

using problem::Key;
using problem::KeySpec;
using problem::KeyValue;

/// A node as flow YAML, for messages ("[1, 2]").
std::string yaml_text(const YAML::Node& n);

/// The text of a YAML file (a configuration, a suite, a grid) read whole; ConfigError(key, path,
/// allowed) when it cannot be read or is a directory.
std::string read_yaml_file(const std::string& path, const std::string& key,
                           const std::string& allowed);

/// YAML text parsed. ConfigError naming `key` and `name` (the file, or what stands for it): at
/// the first byte no YAML text holds (NUL or another control character, as a binary file has),
/// with its position; at a syntax error, with its line.
YAML::Node parse_yaml_text(const std::string& text, const std::string& name,
                           const std::string& key);

/// Fails (ConfigError naming the key) on any key of `map` that is not the first segment of one
/// of `names` (dotted, below `where`; `where` empty: the top level) and on a key given twice,
/// and does the same inside each map that a dotted name reaches into.
void check_known(const YAML::Node& map, const std::string& where,
                 const std::vector<std::string>& names);

/// The value of `k` in `map` (at k's dotted name below it) parsed and checked against the
/// key's type and range, or nothing when `map` does not give the key. `full_name` names it in
/// errors (ConfigError).
std::optional<KeyValue> read_value(const YAML::Node& map, const KeySpec& k,
                                   const std::string& full_name);

/// Writes `v` the way read_value reads it back: numbers by problem::value_text, lists in flow
/// style, an absent value as ~ with the key's default_note as a comment.
void write_value(YAML::Emitter& e, const KeySpec& k, const KeyValue& v);

template <class Owner>
std::vector<std::string> key_names(const std::vector<Key<Owner>>& keys) {
  std::vector<std::string> names;
  for (const auto& k : keys) names.push_back(k.name);
  return names;
}

/// Applies every key of `keys` that `map` gives to `o`; `prefix` + name names a key in errors.
template <class Owner>
void read_keys(const YAML::Node& map, const std::string& prefix,
               const std::vector<Key<Owner>>& keys, Owner& o) {
  for (const Key<Owner>& k : keys) {
    if (const std::optional<KeyValue> v = read_value(map, k, prefix + k.name)) k.set(o, *v);
  }
}

/// Writes one key as an entry of the map being emitted (an absent value of a key that is not
/// optional: nothing).
template <class Owner>
void write_key(YAML::Emitter& e, const Key<Owner>& k, const Owner& o) {
  const KeyValue v = k.get(o);
  if (std::holds_alternative<std::monostate>(v) && !k.optional) return;
  e << YAML::Key << k.name << YAML::Value;
  write_value(e, k, v);
}

/// Writes the keys whose names start with `group` (empty: all) as entries of the map being
/// emitted, without the group's prefix; the keys of a dotted subgroup ("contact.f0", ...) as a
/// flow map of their own. An absent value of a key that is not optional is skipped.
template <class Owner>
void write_keys(YAML::Emitter& e, const std::vector<Key<Owner>>& keys, const Owner& o,
                const std::string& group = "") {
  std::string open;  // the subgroup whose flow map is being written
  for (const Key<Owner>& k : keys) {
    if (k.name.compare(0, group.size(), group) != 0) continue;
    const KeyValue v = k.get(o);
    if (std::holds_alternative<std::monostate>(v) && (!k.optional || k.hide_absent)) continue;
    const std::string name = k.name.substr(group.size());
    const auto dot = name.find('.');
    const std::string sub = dot == std::string::npos ? "" : name.substr(0, dot);
    if (sub != open) {
      if (!open.empty()) e << YAML::EndMap;
      if (!sub.empty()) e << YAML::Key << sub << YAML::Value << YAML::Flow << YAML::BeginMap;
      open = sub;
    }
    e << YAML::Key << (sub.empty() ? name : name.substr(dot + 1)) << YAML::Value;
    write_value(e, k, v);
  }
  if (!open.empty()) e << YAML::EndMap;
}

}  // namespace stride::config
