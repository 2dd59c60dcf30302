#pragma once
// A study cell's outcome, read back from the summary.json its solve wrote: one row per cell
// (cell_result.hpp), the same fields whether the cell converged, failed, or left nothing readable.

#include <filesystem>

#include "stride/study/cell_result.hpp"
#include "stride/study/grid.hpp"

namespace stride::study {

/// One run's outcome; a summary that is missing or cannot be read (a cell that crashed
/// mid-write, a file of another shape) is a row with status "missing" or "unreadable", never an
/// exception.
CellResult cell_result(const Cell& c, const std::filesystem::path& dir);

/// Where run k (0-based) of instance i of a cell writes: the cell's folder for the first run of
/// instance 0, siblings `<id>.i<i>` and `.run<k+1>` after.
std::filesystem::path run_dir(const std::filesystem::path& cells, const Cell& c, int k,
                              int instance = 0);

/// Instance i of a cell solved `repeat` times, as the run with the median CPU time (see the
/// definition).
CellResult repeated_cell_result(const Cell& c, const std::filesystem::path& cells, int repeat,
                                int instance = 0);

/// A cell's row: its nominal instance's (repeated_cell_result), and with more than one
/// instance an `ensemble` object: every instance's outcome, how many converged, and the median,
/// 90th percentile and worst of CPU time, iterations and objective.
CellResult ensemble_cell_result(const Cell& c, const std::filesystem::path& cells, int repeat,
                                const config::Ensemble& e);

/// The median, 90th percentile (nearest rank: the smallest value at least 90 % of them do not
/// exceed) and worst (largest) of `v`; absent fields for no values.
Spread spread(std::vector<double> v);

}  // namespace stride::study
