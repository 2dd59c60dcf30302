#pragma once
// `stride study`: the paper's computational study (Tables 2-6) — or a grid of one's own — run in
// parallel, one `stride solve` process per cell (so solves never share solver state and results
// are the same whatever --jobs is), with deterministic shards and a merge step, reported as
// study.md (the paper's layout, with its figures beside ours), study.csv and study.json.

#include <string>
#include <vector>

#include "stride/study/grid.hpp"

namespace stride::apps {

struct StudyOptions {
  std::string grid = "paper";  // "paper" or a YAML grid file
  std::string out = "out/study";
  int jobs = 0;                   // 0: the number of cores
  std::string shard;              // "i/n": the i-th of n slices (1-based)
  int repeat = 1;                 // solves per cell; the cell reports its median-CPU run
  std::vector<std::string> sets;  // overrides of the base problem, key=value
  bool cell_pictures = false;     // each cell's trajectory.png and frames.png
  bool in_process = false;        // solves on threads of this process (study/runner.hpp)
  /// Instances per cell, their relative perturbation and its parameter (study_grid.hpp's
  /// Ensemble); 0 or empty: the grid file's, or one instance.
  config::EnsembleOverride ensemble{};
  /// The backend axis: every cell on each of these (empty: the grid file's, or none).
  std::vector<std::string> backends{};
};

int run_study(const StudyOptions& options);
/// Joins the cells of several study directories into one report in `out`.
int run_study_merge(const std::vector<std::string>& dirs, const std::string& out);

}  // namespace stride::apps
