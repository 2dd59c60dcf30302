#include <memory>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "study.hpp"

namespace stride::apps {

using config::Ensemble;

Command add_study_command(CLI::App& app) {
  struct Options {
    StudyOptions study;
    std::vector<std::string> merge_dirs;
    std::string merge_out = "out/study-merged";
    CLI::App* merge = nullptr;
  };
  auto o = std::make_shared<Options>();
  StudyOptions& study = o->study;
  CLI::App* cmd = app.add_subcommand(
      "study", "The paper's computational study (Tables 2-6) or a grid of one's own");
  cmd->add_option("--grid", study.grid, "paper, or a YAML grid file")->capture_default_str();
  add_out(cmd, study.out);
  cmd->add_option("--jobs", study.jobs,
                  "solves at a time (default: the number of cores); concurrent solves slow "
                  "each other by up to a third, so use 1 when the timings are the point")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--shard", study.shard, "run the i-th of n deterministic slices, i/n")
      ->check([](const std::string& v) {
        // Given but empty would otherwise mean "no shard": every cell.
        return v.empty() ? std::string("i/n with 1 <= i <= n, e.g. 2/4; got an empty value")
                         : std::string();
      });
  cmd->add_option("--repeat", study.repeat,
                  "solve each cell this many times and report its median-CPU run")
      ->capture_default_str();
  add_sets(cmd, study.sets, " of the base problem");
  cmd->add_option("--ensemble", study.ensemble.instances,
                  "solve each cell on this many instances, the parameter moved by k times the "
                  "scale (relative), k = 0..K-1, and report their median, 90th percentile and "
                  "worst (default: the grid file's, or 1)")
      ->check(CLI::Range(1, Ensemble::kMaxInstances));
  cmd->add_option("--ensemble-scale", study.ensemble.scale,
                  "the ensemble's relative perturbation step (default 1e-12)")
      ->check(number_check(false));
  cmd->add_option("--ensemble-parameter", study.ensemble.parameter,
                  "the key the ensemble perturbs (default problem.slope)");
  cmd->add_option("--backends", study.backends,
                  "a backend axis: every cell on each of these (ipopt, ceres, slsqp), each "
                  "cell's every stage on it alone (over the grid file's backends)")
      ->delimiter(',');
  cmd->add_flag("--cell-pictures", study.cell_pictures,
                "draw trajectory.png and frames.png of every cell (off: a plotting process "
                "beside the solves would disturb their timings)");
  cmd->add_flag("--in-process", study.in_process,
                "run the solves on threads of this process instead of a `stride solve` process "
                "each (the same results; a solve that crashes then takes the study with it)");
  o->merge = cmd->add_subcommand("merge", "Join shard outputs into one report");
  o->merge->add_option("dirs", o->merge_dirs, "study output directories")->required();
  add_out(o->merge, o->merge_out);
  return {cmd, [o] {
            if (*o->merge) return run_study_merge(o->merge_dirs, o->merge_out);
            return run_study(o->study);
          }};
}

}  // namespace stride::apps
