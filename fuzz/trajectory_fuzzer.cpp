// Fuzzes the warm-start reader (a trajectory.csv from stride or any other tool): the first byte
// picks the model, the rest is the file. The contract: a starting point of the model's shape,
// or a ConfigError naming the file, the line and what was wrong — never another exception, a
// crash or a hang.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "stride/io/trajectory_io.hpp"
#include "stride/problem/transcription.hpp"
#include "stride/strategies/grid_transfer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const stride::problem::PlanarChain model =
      data[0] % 2 ? stride::problem::cart_double_pendulum() : stride::problem::prr_chain();
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    const stride::strategies::StartPoint s = stride::io::parse_trajectory(in, "fuzz", model);
    if (s.x.size() != s.layout.num_variables()) throw std::logic_error("start of the wrong size");
    // Moved onto a grid of its own, as a strategy would.
    const stride::problem::Layout to(model.dof(), model.num_actuated(), model.contacts.size(), 7);
    if (stride::strategies::interpolate(s.layout, s.x, to).size() != to.num_variables())
      throw std::logic_error("interpolated start of the wrong size");
  } catch (const stride::problem::ConfigError&) {
    // the expected answer to a bad input
  }
  return 0;
}
