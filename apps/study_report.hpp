#pragma once
// The report of a study: study.md (the paper's layout for the paper's grid, with its published
// figures beside ours; a table per cell for a grid of one's own), study.csv and study.json, from
// the cells' result rows (study_results.hpp).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

namespace stride::apps {

/// Writes study.md, study.csv and study.json into `out`. `paper`: the paper's grid, whole.
void write_report(const std::filesystem::path& out, const std::vector<nlohmann::json>& results,
                  bool paper);

}  // namespace stride::apps
