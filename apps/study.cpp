#include "study.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "exit_codes.hpp"
#include "stride/config/run_config.hpp"
#include "stride/io/interrupt.hpp"
#include "stride/io/output_dir.hpp"
#include "stride/io/plot_runner.hpp"
#include "stride/study/grid.hpp"
#include "stride/study/report.hpp"
#include "stride/study/results.hpp"
#include "stride/study/runner.hpp"

namespace stride::apps {

using config::Ensemble;
using config::EnsembleOverride;
using config::load_run_config;
using config::num;
using config::RunConfig;
using io::OutputDir;
using io::plot_study;
using io::StopOnSigint;
using problem::ConfigError;
using study::Cell;
using study::cell_result;
using study::ensemble_cell_result;
using study::Grid;
using study::make_grid;
using study::PoolResult;
using study::shard_cells;
using study::write_report;

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// A line per finished solve: a bar, the count, the run's directory, its CPU time and status.
void print_progress(const study::SolveDone& d) {
  const json r = cell_result(d.cell, d.dir);
  const int width = 30, filled = static_cast<int>(width * d.done / d.total);
  std::printf("[%s%s] %3zu/%zu %-24s %s %s\n", std::string(filled, '#').c_str(),
              std::string(width - filled, '.').c_str(), d.done, d.total,
              d.dir.filename().string().c_str(),
              r.contains("cpu_s") ? (num(r["cpu_s"].get<double>(), 4) + " s cpu").c_str() : "",
              r["status"].get<std::string>().c_str());
  std::fflush(stdout);
}

}  // namespace

int run_study(const StudyOptions& o) {
  const StopOnSigint stop_on_sigint;
  Grid grid;
  std::vector<Cell> cells;
  try {
    grid = make_grid(o.grid, o.sets, o.ensemble, o.backends);
    (void)load_run_config("", grid.base_sets);  // a bad base is refused before anything runs
    cells = shard_cells(grid.cells, o.shard);
    if (o.repeat < 1) {
      throw ConfigError("--repeat", std::to_string(o.repeat), "1 or more solves per cell");
    }
    OutputDir::check(o.out);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride study: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }
  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int repeat = o.repeat;
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  // Everything goes into a temporary directory that becomes --out only when the study is done:
  // an interrupted study leaves nothing that could pass for a whole one.
  OutputDir output(o.out);
  const fs::path out = output.root();
  fs::create_directories(out / "cells");
  json grid_json = {{"grid", o.grid},   {"paper", grid.paper}, {"base_sets", o.sets},
                    {"shard", o.shard}, {"repeat", repeat},    {"backends", grid.backends}};
  const Ensemble& ensemble = grid.ensemble;
  if (ensemble.instances > 1) {
    grid_json["ensemble"] = {{"instances", ensemble.instances},
                             {"scale", ensemble.scale},
                             {"parameter", ensemble.parameter}};
  }
  std::ofstream((out / "grid.json").string()) << grid_json.dump(2) << "\n";
  const std::size_t total = cells.size() * static_cast<std::size_t>(ensemble.instances) *
                            static_cast<std::size_t>(repeat);
  const std::string instances =
      ensemble.instances > 1 ? ", " + std::to_string(ensemble.instances) + " instances per cell (" +
                                   ensemble.parameter + " x (1 + k " + num(ensemble.scale) + "))"
                             : "";
  std::printf("stride study: %zu solves (%s grid%s%s%s), %d at a time, into %s\n", total,
              grid.paper ? "the paper's" : o.grid.c_str(),
              o.shard.empty() ? "" : (", shard " + o.shard).c_str(), instances.c_str(),
              repeat > 1
                  ? (std::string(ensemble.instances > 1 ? ", each instance " : ", each cell ") +
                     std::to_string(repeat) + " times")
                        .c_str()
                  : "",
              jobs, o.out.c_str());
  const bool races = std::any_of(cells.begin(), cells.end(), [](const Cell& c) { return c.race; });
  if (races && jobs > 1) {
    std::printf(
        "stride study: note: a race cell runs two threads; with %d solves at a time they "
        "share the cores, and their times measure that (--jobs 1 gives each the machine)\n",
        jobs);
  }
  std::fflush(stdout);
  const fs::path cells_dir = out / "cells";
  study::RunnerOptions runner;
  runner.runner = o.in_process ? study::CellRunner::kInProcess : study::CellRunner::kProcess;
  runner.exe = exe;
  runner.jobs = jobs;
  runner.pictures = o.cell_pictures;
  runner.stop = &StopOnSigint::flag();
  runner.on_done = print_progress;
  const study::StudyRun run = study::run_study(grid, cells, repeat, cells_dir, runner);
  const PoolResult& pool = run.pool;
  if (pool.outcome == PoolResult::kSpawnFailed) return exit_status(ExitCode::kFailed);
  if (StopOnSigint::requested()) {
    std::fprintf(stderr,
                 "stride study: interrupted: %zu of %zu solves finished, %zu stopped mid-solve; "
                 "%s not written\n",
                 pool.done, pool.total, pool.stopped, o.out.c_str());
    return exit_status(ExitCode::kInterrupted);
  }
  const std::vector<json>& results = run.results;
  write_report(out, results, grid.paper && o.shard.empty());
  const std::string skipped = plot_study(out);
  if (StopOnSigint::requested()) {
    std::fprintf(stderr, "stride study: interrupted while writing its report; %s not written\n",
                 o.out.c_str());
    return exit_status(ExitCode::kInterrupted);
  }
  try {
    output.commit();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride study: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }
  if (!skipped.empty())
    std::fprintf(stderr, "stride study: skipped study.png: %s\n", skipped.c_str());
  std::printf("stride study: wrote %s/study.md, study.csv, study.json%s\n", o.out.c_str(),
              skipped.empty() ? ", study.png" : "");
  return exit_status(ExitCode::kDone);
}

namespace {

/// The shards merged are all n of one split, each once (or a single whole study).
void check_shards(const std::map<std::string, std::string>& shards) {
  if (shards.size() == 1 && shards.begin()->second.empty()) return;  // one whole study
  int n = 0;
  std::map<int, std::string> seen;  // i -> the directory that ran it
  for (const auto& [d, shard] : shards) {
    int i = 0, count = 0;
    char slash = 0;
    std::istringstream is(shard);
    if (shard.empty() || !(is >> i >> slash >> count) || slash != '/') {
      throw ConfigError("study merge", d,
                        "shards of one study (--shard i/n); this one is a whole study");
    }
    if (n == 0) n = count;
    if (count != n) {
      throw ConfigError("study merge", d + " (shard " + shard + ")",
                        "shards of one split into " + std::to_string(n));
    }
    if (!seen.emplace(i, d).second) {
      throw ConfigError("study merge", d + " (shard " + shard + ")",
                        "each shard once (" + seen[i] + " is shard " + shard + " too)");
    }
  }
  for (int i = 1; i <= n; ++i) {
    if (!seen.count(i)) {
      throw ConfigError("study merge", "shard " + std::to_string(i) + "/" + std::to_string(n),
                        "all " + std::to_string(n) + " shards of the study (this one is missing)");
    }
  }
}

}  // namespace

int run_study_merge(const std::vector<std::string>& dirs, const std::string& out) {
  // Every cell directory of every shard, in the order of the full grid where known.
  bool paper = true;
  std::string grid_name;
  std::vector<std::string> sets;
  std::map<std::string, int> repeats;         // study directory -> runs per cell
  std::map<std::string, Ensemble> ensembles;  // study directory -> its instances
  EnsembleOverride ensemble;
  std::vector<std::string> backends;
  Grid grid;
  std::map<std::string, std::string> shards;  // study directory -> its --shard ("" for whole)
  std::string first_dir;
  try {
    std::set<std::string> given;
    for (const auto& d : dirs) {
      if (!given.insert(fs::weakly_canonical(d).string()).second) {
        throw ConfigError("study merge", d, "each study once (it is given twice)");
      }
    }
    for (const auto& d : dirs) {
      std::ifstream g((fs::path(d) / "grid.json").string());
      json gj;
      const ConfigError not_a_study("study merge", d,
                                    "a study output directory (with a readable grid.json)");
      if (!g) throw not_a_study;
      try {
        g >> gj;
        paper = paper && gj.at("paper").get<bool>();
        const std::string this_grid = gj.at("grid").get<std::string>();
        const auto this_sets = gj.at("base_sets").get<std::vector<std::string>>();
        // Shards of one study only: the same grid, --set and --repeat.
        if (first_dir.empty()) {
          first_dir = d;
          grid_name = this_grid;
          sets = this_sets;
        } else if (this_grid != grid_name || this_sets != sets) {
          throw ConfigError("study merge", d,
                            "shards of one study: the grid and --set of " + first_dir +
                                " (this one ran " + this_grid + " with other settings)");
        }
        repeats[d] = gj.value("repeat", 1);
        if (repeats[d] != repeats[first_dir]) {
          throw ConfigError("study merge", d,
                            "shards of one study: --repeat " + std::to_string(repeats[first_dir]) +
                                " as " + first_dir);
        }
        shards[d] = gj.value("shard", std::string());
        Ensemble& e = ensembles[d];
        if (gj.contains("ensemble")) {
          e.instances = gj["ensemble"].at("instances").get<int>();
          e.scale = gj["ensemble"].at("scale").get<double>();
          e.parameter = gj["ensemble"].at("parameter").get<std::string>();
        }
        ensemble = {e.instances, e.scale, e.parameter};
        const auto these = gj.value("backends", std::vector<std::string>{});
        if (d != first_dir && these != backends) {
          throw ConfigError("study merge", d,
                            "shards of one study: the backend axis of " + first_dir);
        }
        backends = these;
      } catch (const json::exception&) {
        throw not_a_study;
      }
    }
    for (const auto& [d, e] : ensembles) {
      if (e.instances != ensemble.instances || e.scale != ensemble.scale ||
          e.parameter != ensemble.parameter) {
        throw ConfigError("study merge", d,
                          "studies of the same ensemble (instances, scale and parameter)");
      }
    }
    check_shards(shards);
    grid = make_grid(grid_name, sets, ensemble, backends);
    for (const auto& c : grid.cells) {
      const bool found = std::any_of(dirs.begin(), dirs.end(), [&](const std::string& d) {
        return fs::exists(fs::path(d) / "cells" / c.id / "summary.json");
      });
      if (!found) {
        throw ConfigError("study merge", "cell " + c.id,
                          "every cell of the grid in one of the studies merged (none has it)");
      }
    }
    OutputDir::check(out);
    // The report replaces --out whole: it must not take a shard's cells with it.
    const fs::path target = fs::weakly_canonical(out);
    for (const auto& d : dirs) {
      const fs::path input = fs::weakly_canonical(d);
      const auto [a, b] = std::mismatch(target.begin(), target.end(), input.begin(), input.end());
      const auto [c, e] = std::mismatch(input.begin(), input.end(), target.begin(), target.end());
      if (a == target.end() || c == input.end()) {
        throw ConfigError("--out", out, "a directory apart from the studies merged (" + d + ")");
      }
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride study merge: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }
  std::vector<json> results;
  for (const auto& c : grid.cells) {
    for (const auto& d : dirs) {
      const fs::path dir = fs::path(d) / "cells" / c.id;
      if (fs::exists(dir / "summary.json")) {
        results.push_back(
            ensemble_cell_result(c, fs::path(d) / "cells", repeats[d], grid.ensemble));
        break;
      }
    }
  }
  OutputDir output(out);
  write_report(output.root(), results, paper && grid.paper);
  const std::string skipped = plot_study(output.root());
  try {
    output.commit();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride study merge: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }
  if (!skipped.empty())
    std::fprintf(stderr, "stride study: skipped study.png: %s\n", skipped.c_str());
  std::printf("stride study merge: %zu cells into %s/study.md\n", results.size(), out.c_str());
  return exit_status(ExitCode::kDone);
}

}  // namespace stride::apps
