#pragma once
// The process pool of a study: every run of every cell as its own `stride solve` process,
// `jobs` at a time, so solves never share solver state and the results are the same whatever
// `jobs` is. Ctrl-C is forwarded: each solve stops at its next iteration.

#include <cstddef>
#include <filesystem>
#include <vector>

#include "stride/config/run_config.hpp"
#include "stride/study/grid.hpp"

namespace stride::study {

struct PoolResult {
  enum Outcome { kDone, kInterrupted, kSpawnFailed } outcome = kDone;
  std::size_t done = 0, total = 0;  // solves finished, solves in all
  std::size_t stopped = 0;          // solves that were running when a stop was asked for
};

/// Runs the `repeat` solves of each instance of each cell (grid.ensemble) into `cells_dir`
/// (results.hpp's run_dir), with `exe` as the `stride` binary, printing a progress line per
/// finished solve.
PoolResult run_cells(const std::string& exe, const std::vector<Cell>& cells, const Grid& grid,
                     const config::RunConfig& base, int repeat, int jobs,
                     const std::filesystem::path& cells_dir, bool pictures);

}  // namespace stride::study
