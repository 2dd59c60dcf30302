// Fuzzes the suite reader of `stride compare --suite FILE`. The contract: a suite whose every
// instance loads, or a ConfigError naming what was wrong — never another exception, a crash or
// a hang.

#include <cstddef>
#include <cstdint>
#include <string>

#include "stride/compare/suite.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)stride::compare::parse_suite(text, "fuzz", "", {});
  } catch (const stride::problem::ConfigError&) {
    // the expected answer to a bad input
  }
  return 0;
}
