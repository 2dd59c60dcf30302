#include "stride/config/file_keys.hpp"

#include <algorithm>
#include <set>

#include "stride/problem/config_error.hpp"
#include "stride/problem/near_miss.hpp"

namespace stride::config {

void check_file_keys(const YAML::Node& map, const std::string& where,
                     const std::vector<ConfigKey>& keys) {
  std::vector<std::string> known;
  for (const ConfigKey& k : keys) known.push_back(k.key);
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (!seen.insert(k).second)
      throw problem::ConfigError(where + k, "(given twice)", "each key once");
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::string list;
      for (const auto& x : known) list += (list.empty() ? "" : ", ") + x;
      throw problem::ConfigError(where + k, "(present)",
                                 "a known key: " + list + problem::did_you_mean(k, known));
    }
  }
}

}  // namespace stride::config
