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
json cell_fields(const Cell& c) {
  return {{"id", c.id},
          {"table", c.table},
          {"slope", c.slope},
          {"two_stage", c.two_stage},
          {"N1", c.N1},
          {"kappa_factor", c.kappa_factor},
          {"vhat_factor", c.vhat_factor},
          {"automatic", c.automatic},
          {"strategy", std::string(strategies::strategy_info(c.strategy()).name)},
          {"against", c.against},
          {"backend", c.backend}};
}

/// The row of a readable summary (json::exception when its shape is not a summary's).
json cell_result_from(const Cell& c, const fs::path& dir) {
  json r = cell_fields(c);
  std::ifstream in((dir / "summary.json").string());
  if (!in) {
    r["status"] = "missing";
    r["stage1_failed"] = c.two_stage;
    return r;
  }
  json s;
  try {
    in >> s;
    (void)s.at("status");
  } catch (const json::exception&) {
    r["status"] = "unreadable";  // a cell that crashed mid-write must not end the study
    r["stage1_failed"] = c.two_stage;
    return r;
  }
  auto ok = [](const std::string& st) { return st == "converged" || st == "acceptable"; };
  if (!c.automatic && !c.two_stage) {
    const auto one = s.get<io::SolveSummary>();
    r["status"] = one.status;
    r["converged"] = one.converged;
    // The common first-order test at the answer (summaries written before it: absent).
    if (s.contains("kkt")) r["kkt_passed"] = one.kkt.passed;
    // The solve and the building of its NLP, as the strategies' totals count them.
    r["cpu_s"] = one.total_cpu_s;
    r["wall_s"] = one.total_wall_s();
    r["iterations"] = one.iterations;
    r["objective"] = one.objective;
    return r;
  }
  const auto top = s.get<io::StrategySummary>();
  if (top.kkt) r["kkt_passed"] = top.kkt->passed;
  r["status"] = top.status;
  r["converged"] = top.converged;
  r["cpu_s"] = top.total_cpu_s;
  r["wall_s"] = top.total_wall_s;
  r["iterations"] = top.total_iterations;
  r["objective"] = top.objective;
  // The stage rows and the race go into study.json as the summary wrote them.
  if (c.automatic) {
    r["stages"] = top.stages.size();
    if (top.race) r["race"] = s["race"];
    return r;
  }
  r["stage1_failed"] = !ok(top.stages.at(0).status);
  r["stage1"] = s["stages"][0];
  if (top.stages.size() > 1) r["stage2"] = s["stages"][1];
  return r;
}

}  // namespace

json cell_result(const Cell& c, const fs::path& dir) {
  try {
    return cell_result_from(c, dir);
  } catch (const json::exception&) {
    json r = cell_fields(c);
    r["status"] = "unreadable";
    r["stage1_failed"] = c.two_stage;
    return r;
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
json repeated_cell_result(const Cell& c, const fs::path& cells, int repeat, int instance) {
  std::vector<json> runs, timed;
  for (int k = 0; k < repeat; ++k) runs.push_back(cell_result(c, run_dir(cells, c, k, instance)));
  if (repeat == 1) return runs.front();
  json cpu = json::array();
  for (const auto& r : runs) {
    if (!r.contains("cpu_s")) continue;
    timed.push_back(r);
    cpu.push_back(r["cpu_s"]);
  }
  if (timed.empty()) return runs.front();  // no run has a result: the cell reports why
  std::sort(timed.begin(), timed.end(), [](const json& a, const json& b) {
    return a["cpu_s"].get<double>() < b["cpu_s"].get<double>();
  });
  json r = timed[(timed.size() - 1) / 2];
  r["cpu_s_runs"] = cpu;
  if (timed.size() < runs.size()) r["runs_missing"] = runs.size() - timed.size();
  // Every run solves the same problem from the same start: anything but the times differing
  // is a determinism bug, and the report says so.
  for (const auto& t : timed) {
    if (t["iterations"] != timed[0]["iterations"] || t["objective"] != timed[0]["objective"] ||
        t["status"] != timed[0]["status"])
      r["runs_differ"] = true;
  }
  return r;
}

json spread(std::vector<double> v) {
  if (v.empty()) return {{"median", nullptr}, {"p90", nullptr}, {"worst", nullptr}};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  // Nearest rank: ceil(0.9 n), 1-based; 9 n / 10 rounded up in integers, free of rounding.
  const std::size_t rank = (9 * n + 9) / 10;
  return {{"median", median}, {"p90", v[rank - 1]}, {"worst", v.back()}};
}

/// Why failures stay in the figures: a run that stops at its iteration limit is exactly the
/// tail an ensemble is there to show; leaving it out would flatter the strategy that fails.
json ensemble_cell_result(const Cell& c, const fs::path& cells, int repeat, const Ensemble& e) {
  json r = repeated_cell_result(c, cells, repeat, 0);
  if (e.instances <= 1) return r;
  json instances = json::array();
  std::vector<double> cpu, wall, iterations, objective;
  int converged = 0, missing = 0;
  for (int k = 0; k < e.instances; ++k) {
    const json run = k == 0 ? r : repeated_cell_result(c, cells, repeat, k);
    json row = {{"instance", k}, {"value", instance_value(c, e, k)}, {"status", run["status"]}};
    row["converged"] = run.value("converged", false);
    for (const char* f : {"cpu_s", "wall_s", "iterations", "objective"}) {
      if (run.contains(f)) row[f] = run[f];
    }
    if (run.value("runs_differ", false)) row["runs_differ"] = true;
    converged += row["converged"].get<bool>();
    const auto number = [&](const char* f) { return run.contains(f) && run[f].is_number(); };
    if (number("cpu_s") && number("iterations") && number("objective")) {
      cpu.push_back(run["cpu_s"].get<double>());
      if (number("wall_s")) wall.push_back(run["wall_s"].get<double>());
      iterations.push_back(run["iterations"].get<double>());
      objective.push_back(run["objective"].get<double>());
    } else {
      ++missing;
    }
    instances.push_back(row);
  }
  r["ensemble"] = {{"instances", e.instances},
                   {"scale", e.scale},
                   {"parameter", e.parameter},
                   {"converged", converged},
                   {"missing", missing},
                   {"cpu_s", spread(cpu)},
                   {"wall_s", spread(wall)},
                   {"iterations", spread(iterations)},
                   {"objective", spread(objective)},
                   {"runs", instances}};
  return r;
}

}  // namespace stride::study
