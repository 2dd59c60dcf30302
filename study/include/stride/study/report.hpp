#pragma once
// The report of a study: study.md (the paper's layout for the paper's grid, with its published
// figures beside ours; a table per cell for a grid of one's own), study.csv and study.json, from
// the cells' result rows (results.hpp).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stride/study/cell_result.hpp"

namespace stride::study {

/// The prefix of a cell id on a backend of the grid's backend axis ("ceres-"; empty: none).
std::string backend_cell_prefix(const std::string& backend);

/// Writes study.md, study.csv and study.json into `out`. `paper`: the paper's grid, whole. Cells
/// of several backends (a `backend` field) get a section each, in the one-backend layout.
void write_report(const std::filesystem::path& out, const std::vector<CellResult>& results,
                  bool paper);

}  // namespace stride::study
