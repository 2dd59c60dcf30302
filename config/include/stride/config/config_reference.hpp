#pragma once
// Every configuration key `stride solve` reads, with what it allows, its default and meaning:
// docs/config.md (`stride config-reference` prints it), made from the key tables the reader and
// writer use (problem/config_keys.hpp, run_keys.hpp, each backend's options()), plus the rows of
// the map-valued keys read by hand.

#include <string>
#include <vector>

namespace stride::config {

struct ConfigKey {
  std::string key;      // dotted; `[]` marks a list element, `<option>` any backend option
  std::string type;     // what a value may be
  std::string meaning;  // one line
  std::string default_text;
};

const std::vector<ConfigKey>& config_keys();

/// docs/config.md's first part: a Markdown table of config_keys() with each key's default. The
/// grid and suite files' keys follow it (study::grid_reference_markdown,
/// compare::suite_reference_markdown), which this layer does not know.
std::string config_reference_markdown();

/// Keys as a Markdown table: key, allowed, default, meaning.
std::string key_table_markdown(const std::vector<ConfigKey>& keys);

/// The dotted leaf keys of a YAML text as config_keys() spells them: list elements as `[]`,
/// entries of solver.<backend> as `<option>`. For the tests that hold table and reader together.
std::vector<std::string> leaf_keys(const std::string& yaml_text);

}  // namespace stride::config
