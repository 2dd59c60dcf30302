#pragma once
// A study cell's outcome, read back from the summary.json its `stride solve` wrote: one JSON row
// per cell, the same fields whether the cell converged, failed, or left nothing readable.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "study_grid.hpp"

namespace stride::apps {

/// One run's outcome; a summary that is missing or cannot be read (a cell that crashed
/// mid-write, a file of another shape) is a row with status "missing" or "unreadable", never an
/// exception.
nlohmann::json cell_result(const Cell& c, const std::filesystem::path& dir);

/// Where run k (0-based) of a cell writes: the cell's folder for the first, siblings after.
std::filesystem::path run_dir(const std::filesystem::path& cells, const Cell& c, int k);

/// A cell solved `repeat` times, as the run with the median CPU time (see the definition).
nlohmann::json repeated_cell_result(const Cell& c, const std::filesystem::path& cells, int repeat);

}  // namespace stride::apps
