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
  const study::CellResult r = cell_result(d.cell, d.dir);
  const int width = 30, filled = static_cast<int>(width * d.done / d.total);
  std::printf("[%s%s] %3zu/%zu %-24s %s %s\n", std::string(filled, '#').c_str(),
              std::string(width - filled, '.').c_str(), d.done, d.total,
              d.dir.filename().string().c_str(),
              r.cpu_s ? (num(*r.cpu_s, 4) + " s cpu").c_str() : "", r.status.c_str());
  std::fflush(stdout);
}

}  // namespace

namespace {

/// grid.json: what the study ran, for `stride study merge` to check its shards against.
void write_grid_json(const fs::path& out, const StudyOptions& o, const Grid& grid) {
  json grid_json = {{"grid", o.grid},   {"paper", grid.paper}, {"base_sets", o.sets},
                    {"shard", o.shard}, {"repeat", o.repeat},  {"backends", grid.backends}};
  const Ensemble& ensemble = grid.ensemble;
  if (ensemble.instances > 1) {
    grid_json["ensemble"] = {{"instances", ensemble.instances},
                             {"scale", ensemble.scale},
                             {"parameter", ensemble.parameter}};
  }
  std::ofstream((out / "grid.json").string()) << grid_json.dump(2) << "\n";
}

/// The study's first lines: how many solves, of what, how many at a time, and where.
void print_start(const StudyOptions& o, const Grid& grid, const std::vector<Cell>& cells,
                 int jobs) {
  const Ensemble& ensemble = grid.ensemble;
  const std::size_t total = cells.size() * static_cast<std::size_t>(ensemble.instances) *
                            static_cast<std::size_t>(o.repeat);
  const std::string instances =
      ensemble.instances > 1 ? ", " + std::to_string(ensemble.instances) + " instances per cell (" +
                                   ensemble.parameter + " x (1 + k " + num(ensemble.scale) + "))"
                             : "";
  std::printf("stride study: %zu solves (%s grid%s%s%s), %d at a time, into %s\n", total,
              grid.paper ? "the paper's" : o.grid.c_str(),
              o.shard.empty() ? "" : (", shard " + o.shard).c_str(), instances.c_str(),
              o.repeat > 1
                  ? (std::string(ensemble.instances > 1 ? ", each instance " : ", each cell ") +
                     std::to_string(o.repeat) + " times")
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
}

/// The report and its picture written into `output`, then committed as --out.
int write_and_commit(OutputDir& output, const StudyOptions& o, const Grid& grid,
                     const std::vector<study::CellResult>& results) {
  const fs::path out = output.root();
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
  // Everything goes into a temporary directory that becomes --out only when the study is done:
  // an interrupted study leaves nothing that could pass for a whole one.
  OutputDir output(o.out);
  const fs::path out = output.root();
  fs::create_directories(out / "cells");
  write_grid_json(out, o, grid);
  print_start(o, grid, cells, jobs);
  study::RunnerOptions runner;
  runner.runner = o.in_process ? study::CellRunner::kInProcess : study::CellRunner::kProcess;
  runner.exe = fs::read_symlink("/proc/self/exe").string();
  runner.jobs = jobs;
  runner.pictures = o.cell_pictures;
  runner.stop = &StopOnSigint::flag();
  runner.on_done = print_progress;
  const study::StudyRun run = study::run_study(grid, cells, o.repeat, out / "cells", runner);
  const PoolResult& pool = run.pool;
  if (pool.outcome == PoolResult::kSpawnFailed) return exit_status(ExitCode::kFailed);
  if (StopOnSigint::requested()) {
    std::fprintf(stderr,
                 "stride study: interrupted: %zu of %zu solves finished, %zu stopped mid-solve; "
                 "%s not written\n",
                 pool.done, pool.total, pool.stopped, o.out.c_str());
    return exit_status(ExitCode::kInterrupted);
  }
  return write_and_commit(output, o, grid, run.results);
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

namespace {

/// What one study directory's grid.json says it ran.
struct StudyHeader {
  bool paper = false;
  std::string grid;
  std::vector<std::string> sets;
  int repeat = 1;
  std::string shard;  // "" for a whole study
  Ensemble ensemble;
  std::vector<std::string> backends;
};

StudyHeader read_header(const std::string& d) {
  std::ifstream g((fs::path(d) / "grid.json").string());
  const ConfigError not_a_study("study merge", d,
                                "a study output directory (with a readable grid.json)");
  if (!g) throw not_a_study;
  try {
    json gj;
    g >> gj;
    StudyHeader h;
    h.paper = gj.at("paper").get<bool>();
    h.grid = gj.at("grid").get<std::string>();
    h.sets = gj.at("base_sets").get<std::vector<std::string>>();
    h.repeat = gj.value("repeat", 1);
    h.shard = gj.value("shard", std::string());
    if (gj.contains("ensemble")) {
      h.ensemble.instances = gj["ensemble"].at("instances").get<int>();
      h.ensemble.scale = gj["ensemble"].at("scale").get<double>();
      h.ensemble.parameter = gj["ensemble"].at("parameter").get<std::string>();
    }
    h.backends = gj.value("backends", std::vector<std::string>{});
    return h;
  } catch (const json::exception&) {
    throw not_a_study;
  }
}

/// Shards of one study only: the same grid, --set, --repeat, ensemble and backend axis as the
/// first directory's.
void check_same_study(const std::string& d, const StudyHeader& h, const std::string& first_dir,
                      const StudyHeader& first) {
  if (h.grid != first.grid || h.sets != first.sets) {
    throw ConfigError("study merge", d,
                      "shards of one study: the grid and --set of " + first_dir +
                          " (this one ran " + h.grid + " with other settings)");
  }
  if (h.repeat != first.repeat) {
    throw ConfigError(
        "study merge", d,
        "shards of one study: --repeat " + std::to_string(first.repeat) + " as " + first_dir);
  }
  if (h.backends != first.backends) {
    throw ConfigError("study merge", d, "shards of one study: the backend axis of " + first_dir);
  }
  const Ensemble& e = h.ensemble;
  if (e.instances != first.ensemble.instances || e.scale != first.ensemble.scale ||
      e.parameter != first.ensemble.parameter) {
    throw ConfigError("study merge", d,
                      "studies of the same ensemble (instances, scale and parameter)");
  }
}

/// The report replaces --out whole: it must not take a shard's cells with it.
void check_apart(const std::string& out, const std::vector<std::string>& dirs) {
  const fs::path target = fs::weakly_canonical(out);
  for (const auto& d : dirs) {
    const fs::path input = fs::weakly_canonical(d);
    const auto [a, b] = std::mismatch(target.begin(), target.end(), input.begin(), input.end());
    const auto [c, e] = std::mismatch(input.begin(), input.end(), target.begin(), target.end());
    if (a == target.end() || c == input.end()) {
      throw ConfigError("--out", out, "a directory apart from the studies merged (" + d + ")");
    }
  }
}

/// The merged study: its grid (rebuilt from the shards' common settings) and each directory's
/// runs per cell. Throws ConfigError for anything that is not one study's whole split.
struct MergeInput {
  bool paper = true;
  Grid grid;
  std::map<std::string, int> repeats;  // study directory -> runs per cell
};

MergeInput read_merge(const std::vector<std::string>& dirs, const std::string& out) {
  std::set<std::string> given;
  for (const auto& d : dirs) {
    if (!given.insert(fs::weakly_canonical(d).string()).second) {
      throw ConfigError("study merge", d, "each study once (it is given twice)");
    }
  }
  MergeInput m;
  std::map<std::string, std::string> shards;  // study directory -> its --shard ("" for whole)
  StudyHeader first;
  for (const auto& d : dirs) {
    const StudyHeader h = read_header(d);
    if (d == dirs.front()) first = h;
    check_same_study(d, h, dirs.front(), first);
    m.paper = m.paper && h.paper;
    m.repeats[d] = h.repeat;
    shards[d] = h.shard;
  }
  check_shards(shards);
  const Ensemble& e = first.ensemble;
  m.grid = make_grid(first.grid, first.sets, {e.instances, e.scale, e.parameter}, first.backends);
  for (const auto& c : m.grid.cells) {
    const bool found = std::any_of(dirs.begin(), dirs.end(), [&](const std::string& d) {
      return fs::exists(fs::path(d) / "cells" / c.id / "summary.json");
    });
    if (!found) {
      throw ConfigError("study merge", "cell " + c.id,
                        "every cell of the grid in one of the studies merged (none has it)");
    }
  }
  OutputDir::check(out);
  check_apart(out, dirs);
  return m;
}

}  // namespace

int run_study_merge(const std::vector<std::string>& dirs, const std::string& out) {
  MergeInput m;
  try {
    m = read_merge(dirs, out);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride study merge: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  }
  // Every cell, in the order of the full grid, from the first study that has it.
  std::vector<study::CellResult> results;
  for (const auto& c : m.grid.cells) {
    for (const auto& d : dirs) {
      if (fs::exists(fs::path(d) / "cells" / c.id / "summary.json")) {
        results.push_back(
            ensemble_cell_result(c, fs::path(d) / "cells", m.repeats[d], m.grid.ensemble));
        break;
      }
    }
  }
  OutputDir output(out);
  write_report(output.root(), results, m.paper && m.grid.paper);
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
