// Fuzzes the study grid reader (`stride study --grid FILE`). The contract: the cells of a grid,
// every one a valid solve, or a ConfigError naming what was wrong — never another exception, a
// crash or a hang.

#include <cstddef>
#include <cstdint>
#include <string>

#include "stride/study/grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const stride::study::Grid g = stride::study::parse_grid(text, "fuzz", {});
    (void)stride::study::shard_cells(g.cells, "1/2");
  } catch (const stride::problem::ConfigError&) {
    // the expected answer to a bad input
  }
  return 0;
}
