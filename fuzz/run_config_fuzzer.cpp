// Fuzzes the configuration a user hands `stride solve`: YAML text, then (after a NUL byte) one
// `--set key=value` per line. The contract: a RunConfig, or a ConfigError naming what was wrong —
// never another exception, a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "stride/config/run_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string yaml = input.substr(0, nul);
  std::vector<std::string> sets;
  if (nul != std::string::npos) {
    std::size_t begin = nul + 1;
    while (begin <= input.size()) {
      const std::size_t end = std::min(input.find('\n', begin), input.size());
      sets.push_back(input.substr(begin, end - begin));
      begin = end + 1;
    }
  }
  try {
    const stride::config::RunConfig rc = stride::config::parse_run_config_text(yaml, "fuzz", sets);
    (void)stride::config::to_yaml(rc);
  } catch (const stride::problem::ConfigError&) {
    // the expected answer to a bad input
  }
  return 0;
}
