#pragma once
// Running a study's solves: every run of every instance of every cell, `jobs` at a time, into
// its own directory (results.hpp's run_dir) as `stride solve --out <dir>` writes it. Two
// runners:
// - in-process (the library's default): each solve on a thread of this process, through
//   io::solve_into. Solves share nothing but the process, so the results are the same whatever
//   `jobs` is; a C++ program runs a study without a `stride` binary.
// - process (`stride study`'s): each solve as its own `stride solve` process of `exe`, its output
//   in `<dir>.log`; a solve that crashes takes only itself down.
// A stop (the `stop` flag) reaches every running solve, which ends at its next iteration with its
// last iterate written; no new solve starts.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stride/config/run_config.hpp"
#include "stride/study/cell_result.hpp"
#include "stride/study/grid.hpp"

namespace stride::study {

enum class CellRunner { kInProcess, kProcess };

/// One finished solve, for a progress line.
struct SolveDone {
  const Cell& cell;
  std::filesystem::path dir;  // its run directory
  std::size_t done, total;    // solves finished so far (this one included), solves in all
};

struct RunnerOptions {
  CellRunner runner = CellRunner::kInProcess;
  std::string exe{};                        // kProcess: the `stride` binary to run
  int jobs = 1;                             // solves at a time
  bool pictures = false;                    // each solve's trajectory.png and frames.png
  const std::atomic<bool>* stop = nullptr;  // polled: a stop asked for (null: none)
  /// After each finished solve; calls never overlap.
  std::function<void(const SolveDone&)> on_done{};
};

struct PoolResult {
  enum Outcome { kDone, kInterrupted, kSpawnFailed } outcome = kDone;
  std::size_t done = 0, total = 0;  // solves finished, solves in all
  std::size_t stopped = 0;          // solves that were running when a stop was asked for
};

/// Runs the `repeat` solves of each instance of each cell (grid.ensemble) into `cells_dir`;
/// `base` is the grid's base configuration (config::load_run_config of grid.base_sets).
PoolResult run_cells(const std::vector<Cell>& cells, const Grid& grid,
                     const config::RunConfig& base, int repeat,
                     const std::filesystem::path& cells_dir, const RunnerOptions& options);

/// A study run: its solves and each cell's result row (results.hpp's ensemble_cell_result, in
/// the order of `cells`), ready for write_report.
struct StudyRun {
  PoolResult pool;
  std::vector<CellResult> results;  // empty unless pool.outcome is kDone
};

/// Runs `cells` (of `grid`: all of them, or a shard) into `cells_dir` and reads their results.
/// Throws ConfigError when the grid's base configuration is not valid or `repeat` < 1.
StudyRun run_study(const Grid& grid, const std::vector<Cell>& cells, int repeat,
                   const std::filesystem::path& cells_dir, const RunnerOptions& options = {});

}  // namespace stride::study
