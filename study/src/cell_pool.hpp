#pragma once
// The two pools behind run_cells (runner.hpp): the jobs in their order, and each way of running
// them.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <vector>

#include "stride/study/grid.hpp"
#include "stride/study/results.hpp"
#include "stride/study/runner.hpp"

namespace stride::study {

/// One job per run of an instance of a cell, run-major, then instance-major: the R runs of a
/// cell are spread over the whole study, so a spell of machine load cannot hit all of them (what
/// the median is for), and so are the instances of a cell.
struct JobOrder {
  const std::vector<Cell>& cells;
  const Grid& grid;
  const config::RunConfig& base;
  int repeat;
  const std::filesystem::path& cells_dir;

  std::size_t instances() const { return static_cast<std::size_t>(grid.ensemble.instances); }
  std::size_t total() const {
    return cells.size() * instances() * static_cast<std::size_t>(repeat);
  }
  const Cell& cell(std::size_t job) const { return cells[job % cells.size()]; }
  int instance(std::size_t job) const { return static_cast<int>(job / cells.size() % instances()); }
  int run(std::size_t job) const { return static_cast<int>(job / (cells.size() * instances())); }
  std::filesystem::path dir(std::size_t job) const {
    return run_dir(cells_dir, cell(job), run(job), instance(job));
  }
  /// The `--set` overrides of the job's solve.
  std::vector<std::string> sets(std::size_t job) const {
    return instance_sets(cell(job), grid, base, instance(job));
  }
};

inline bool stop_asked(const RunnerOptions& o) { return o.stop && o.stop->load(); }

PoolResult run_processes(const JobOrder& jobs, const RunnerOptions& options);
PoolResult run_threads(const JobOrder& jobs, const RunnerOptions& options);

}  // namespace stride::study
