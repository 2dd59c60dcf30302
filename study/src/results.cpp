#include "stride/study/results.hpp"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "stride/io/summary.hpp"

namespace stride::study {

using config::Ensemble;

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// What a cell is, the same in every result row, readable or not.
CellResult cell_fields(const Cell& c) {
  CellResult r;
  r.id = c.id;
  r.table = c.table;
  r.slope = c.slope;
  r.two_stage = c.two_stage;
  r.N1 = c.N1;
  r.kappa_factor = c.kappa_factor;
  r.vhat_factor = c.vhat_factor;
  r.automatic = c.automatic;
  r.strategy = std::string(strategies::strategy_info(c.strategy()).name);
  r.against = c.against;
  r.backend = c.backend;
  return r;
}

/// A row with no result: why (`status`), and for a two-stage cell its first stage failed.
CellResult without_result(const Cell& c, const char* status) {
  CellResult r = cell_fields(c);
  r.status = status;
  r.stage1_failed = c.two_stage;
  return r;
}

bool ok(const std::string& status) { return status == "converged" || status == "acceptable"; }

/// The row of a readable summary (json::exception when its shape is not a summary's).
CellResult cell_result_from(const Cell& c, const fs::path& dir) {
  std::ifstream in((dir / "summary.json").string());
  if (!in) return without_result(c, "missing");
  json s;
  try {
    in >> s;
    (void)s.at("status");
  } catch (const json::exception&) {
    return without_result(c, "unreadable");  // a cell that crashed mid-write must not end it
  }
  CellResult r = cell_fields(c);
  if (!c.automatic && !c.two_stage) {
    const auto one = s.get<io::SolveSummary>();
    r.status = one.status;
    r.converged = one.converged;
    // The common first-order test at the answer (summaries written before it: absent).
    if (s.contains("kkt")) r.kkt_passed = one.kkt.passed;
    // The solve and the building of its NLP, as the strategies' totals count them.
    r.cpu_s = one.total_cpu_s;
    r.wall_s = one.total_wall_s();
    r.iterations = one.iterations;
    r.objective = one.objective;
    return r;
  }
  const auto top = s.get<io::StrategySummary>();
  if (top.kkt) r.kkt_passed = top.kkt->passed;
  r.status = top.status;
  r.converged = top.converged;
  r.cpu_s = top.total_cpu_s;
  r.wall_s = top.total_wall_s;
  r.iterations = top.total_iterations;
  r.objective = top.objective;
  if (c.automatic) {
    r.stages = top.stages.size();
    if (s.contains("race")) r.race = s["race"];
    return r;
  }
  r.stage1_failed = !ok(top.stages.at(0).status);
  r.stage1 = s["stages"][0];
  if (top.stages.size() > 1) r.stage2 = s["stages"][1];
  return r;
}

}  // namespace

CellResult cell_result(const Cell& c, const fs::path& dir) {
  try {
    return cell_result_from(c, dir);
  } catch (const json::exception&) {
    return without_result(c, "unreadable");
  }
}

fs::path run_dir(const fs::path& cells, const Cell& c, int k, int instance) {
  std::string name = c.id;
  if (instance > 0) name += ".i" + std::to_string(instance);
  if (k > 0) name += ".run" + std::to_string(k + 1);
  return cells / name;
}

/// A cell solved `repeat` times: the run with the median CPU time (the lower median for an even
/// count) stands for it — all its fields from that one run, so stage times still add up — with
/// every run's CPU time beside. Why: timings on a shared machine swing by a third from run to
/// run while the iterates do not. Runs without a result are left out and counted.
CellResult repeated_cell_result(const Cell& c, const fs::path& cells, int repeat, int instance) {
  std::vector<CellResult> runs, timed;
  for (int k = 0; k < repeat; ++k) runs.push_back(cell_result(c, run_dir(cells, c, k, instance)));
  if (repeat == 1) return runs.front();
  std::vector<double> cpu;
  for (const auto& r : runs) {
    if (!r.cpu_s) continue;
    timed.push_back(r);
    cpu.push_back(*r.cpu_s);
  }
  if (timed.empty()) return runs.front();  // no run has a result: the cell reports why
  std::stable_sort(timed.begin(), timed.end(),
                   [](const CellResult& a, const CellResult& b) { return *a.cpu_s < *b.cpu_s; });
  CellResult r = timed[(timed.size() - 1) / 2];
  r.cpu_s_runs = cpu;
  if (timed.size() < runs.size()) r.runs_missing = runs.size() - timed.size();
  // Every run solves the same problem from the same start: anything but the times differing
  // is a determinism bug, and the report says so.
  for (const auto& t : timed) {
    if (t.iterations != timed[0].iterations || t.objective != timed[0].objective ||
        t.status != timed[0].status)
      r.runs_differ = true;
  }
  return r;
}

Spread spread(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  // Nearest rank: ceil(0.9 n), 1-based; 9 n / 10 rounded up in integers, free of rounding.
  const std::size_t rank = (9 * n + 9) / 10;
  return {median, v[rank - 1], v.back()};
}

/// Why failures stay in the figures: a run that stops at its iteration limit is exactly the
/// tail an ensemble is there to show; leaving it out would flatter the strategy that fails.
CellResult ensemble_cell_result(const Cell& c, const fs::path& cells, int repeat,
                                const Ensemble& e) {
  CellResult r = repeated_cell_result(c, cells, repeat, 0);
  if (e.instances <= 1) return r;
  EnsembleResult ensemble{e.instances, e.scale, e.parameter, 0, 0, {}, {}, {}, {}, {}};
  std::vector<double> cpu, wall, iterations, objective;
  for (int k = 0; k < e.instances; ++k) {
    const CellResult run = k == 0 ? r : repeated_cell_result(c, cells, repeat, k);
    EnsembleRun row{
        k,          instance_value(c, e, k), run.status,     run.is_converged(), run.cpu_s,
        run.wall_s, run.objective,           run.iterations, std::nullopt};
    if (run.runs_differ.value_or(false)) row.runs_differ = true;
    ensemble.converged += row.converged;
    if (run.cpu_s && run.iterations && run.objective) {
      cpu.push_back(*run.cpu_s);
      if (run.wall_s) wall.push_back(*run.wall_s);
      iterations.push_back(static_cast<double>(*run.iterations));
      objective.push_back(*run.objective);
    } else {
      ++ensemble.missing;
    }
    ensemble.runs.push_back(std::move(row));
  }
  ensemble.cpu_s = spread(cpu);
  ensemble.wall_s = spread(wall);
  ensemble.iterations = spread(iterations);
  ensemble.objective = spread(objective);
  r.ensemble = std::move(ensemble);
  return r;
}

}  // namespace stride::study
