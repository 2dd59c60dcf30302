#pragma once
// Every configuration key `stride solve` reads, with its type and meaning: the table behind
// docs/config.md (`stride config-reference` prints it). The defaults are not written here but
// taken from to_yaml of a default RunConfig, and a test holds the table and the reader to the
// same keys, so the reference cannot drift from the code.

#include <string>
#include <vector>

namespace stride::apps {

struct ConfigKey {
  std::string key;           // dotted; `[]` marks a list element, `<option>` any backend option
  std::string type;          // what a value may be
  std::string meaning;       // one line
  std::string default_text;  // when the default is not a value of the default configuration
};

const std::vector<ConfigKey>& config_keys();

/// docs/config.md: a Markdown table of config_keys() with each key's default.
std::string config_reference_markdown();

/// The dotted leaf keys of a YAML text as config_keys() spells them: list elements as `[]`,
/// entries of solver.<backend> as `<option>`. For the tests that hold table and reader together.
std::vector<std::string> leaf_keys(const std::string& yaml_text);

}  // namespace stride::apps
