#include "stride/study/runner.hpp"

#include <cstdio>
#include <mutex>
#include <thread>

#include "cell_pool.hpp"
#include "stride/study/results.hpp"

namespace stride::study {

using config::RunConfig;
using problem::ConfigError;

namespace fs = std::filesystem;

PoolResult run_cells(const std::vector<Cell>& cells, const Grid& grid, const RunConfig& base,
                     int repeat, const fs::path& cells_dir, const RunnerOptions& options) {
  const JobOrder order{cells, grid, base, repeat, cells_dir};
  return options.runner == CellRunner::kProcess ? run_processes(order, options)
                                                : run_threads(order, options);
}

StudyRun run_study(const Grid& grid, const std::vector<Cell>& cells, int repeat,
                   const fs::path& cells_dir, const RunnerOptions& options) {
  if (repeat < 1) {
    throw ConfigError("--repeat", std::to_string(repeat), "1 or more solves per cell");
  }
  const RunConfig base = config::load_run_config("", grid.base_sets);
  fs::create_directories(cells_dir);
  StudyRun run;
  run.pool = run_cells(cells, grid, base, repeat, cells_dir, options);
  if (run.pool.outcome != PoolResult::kDone) return run;
  for (const Cell& c : cells) {
    run.results.push_back(ensemble_cell_result(c, cells_dir, repeat, grid.ensemble));
  }
  return run;
}

}  // namespace stride::study
