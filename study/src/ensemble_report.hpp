#pragma once
// The ensembles of a study in its report: per cell, how many instances converged and the
// median, 90th percentile and worst of CPU time, iterations and objective; each strategy's
// spread against the single stage's median of the same slope, with auto's targets for
// `--strategy auto` judged; and ensemble.csv, one row per instance.

#include <filesystem>
#include <ostream>
#include <vector>

#include "stride/study/cell_result.hpp"

namespace stride::study {

/// The study.md section of the cells' ensembles (nothing when no row has one). `paper`: the
/// paper's grid, whose two-stage tables are measured against its reference cell.
void write_ensemble_section(std::ostream& md, const std::vector<CellResult>& results, bool paper,
                            const char* heading = "##");

/// ensemble.csv in `out`, one row per instance of every cell (nothing when no row has one).
void write_ensemble_csv(const std::filesystem::path& out, const std::vector<CellResult>& results);

}  // namespace stride::study
