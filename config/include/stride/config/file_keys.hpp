#pragma once
// The keys of stride's other YAML inputs (a study's grid file, a comparison's suite file), each
// file's listed once in a table of ConfigKey rows: its reader checks a map's keys against the
// table, and docs/config.md's sections on those files are written from it.

#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "stride/config/config_reference.hpp"

namespace stride::config {

/// A file key's row, in the order its table reads best: the key, what it allows, its default,
/// what it does.
inline ConfigKey file_key(std::string key, std::string allowed, std::string default_text,
                          std::string meaning) {
  return {std::move(key), std::move(allowed), std::move(meaning), std::move(default_text)};
}

/// Every key of `map` is one of `keys` (their `key`, without `where`) and is given once:
/// otherwise ConfigError naming `where` + the key: "(given twice)" (yaml-cpp would keep the
/// first silently), or "(present)" with the known keys and the nearest one.
void check_file_keys(const YAML::Node& map, const std::string& where,
                     const std::vector<ConfigKey>& keys);

}  // namespace stride::config
