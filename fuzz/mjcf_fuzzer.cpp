// Fuzzes the MJCF reader (`problem.model: {mjcf: FILE}`). The contract: a model that validates,
// or a ConfigError naming the element and line — never another exception, a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "stride/config/mjcf.hpp"
#include "stride/problem/config_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const stride::config::MjcfModel m = stride::config::parse_mjcf(text, "fuzz.xml");
    m.chain.validate();
    m.chain.check_inertia(std::vector<double>(m.chain.dof(), 0.0));
  } catch (const stride::problem::ConfigError&) {
    // the expected answer to a bad input
  }
  return 0;
}
