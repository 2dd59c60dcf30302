#include "ensemble_report.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "stride/study/grid.hpp"

namespace stride::study {

using config::num;

namespace fs = std::filesystem;

namespace {

/// The targets for `--strategy auto` (docs/experiments.md, the auto strategy), as fractions of the
/// single stage's median CPU time.
constexpr double kAutoMedianTarget = 0.2, kAutoP90Target = 0.35, kAutoWorstTarget = 1.0;

bool has_ensemble(const std::vector<CellResult>& results) {
  for (const auto& r : results) {
    if (r.ensemble) return true;
  }
  return false;
}

std::string figure(const std::optional<double>& v, int precision) {
  return v ? num(*v, precision) : "-";
}

/// "median / p90 / worst" of one spread.
std::string spread_text(const Spread& s, int precision) {
  return figure(s.median, precision) + " / " + figure(s.p90, precision) + " / " +
         figure(s.worst, precision);
}

std::string converged_text(const EnsembleResult& e) {
  return std::to_string(e.converged) + "/" + std::to_string(e.instances);
}

/// The id of the single-stage cell a cell is measured against (itself for a single stage).
std::string single_of(const CellResult& r, bool paper) {
  const std::string& table = r.table;
  if (r.automatic) return r.against;
  if (paper && (table == "T2" || table == "T3" || table == "T4" || table == "reference"))
    return "reference";
  return table + "_single";
}

double ratio(const std::optional<double>& a, const std::optional<double>& b) {
  return a && b && *b > 0 ? *a / *b : NAN;
}

std::string ratio_text(double x) { return std::isfinite(x) ? num(x, 3) : "-"; }

/// What an auto cell misses of its targets (kAutoMedianTarget ...; "met" when nothing).
std::string auto_verdict(const EnsembleResult& e, double median, double p90, double worst,
                         const std::optional<double>& j, const std::optional<double>& single_j) {
  std::string missed;
  const auto miss = [&](const std::string& what) { missed += (missed.empty() ? "" : ", ") + what; };
  if (e.converged != e.instances) miss("converged " + converged_text(e));
  if (!(median <= kAutoMedianTarget)) miss("median " + ratio_text(median));
  if (!(p90 <= kAutoP90Target)) miss("p90 " + ratio_text(p90));
  if (!(worst <= kAutoWorstTarget)) miss("worst " + ratio_text(worst));
  if (!(j && single_j && *j <= *single_j)) miss("median J");
  return missed.empty() ? "met" : "missed: " + missed;
}

/// The table of every cell's spread over its instances.
void write_spread_table(std::ostream& md, const std::vector<CellResult>& results, const char* h) {
  const EnsembleResult* first = nullptr;
  for (const auto& r : results) {
    if (r.ensemble) {
      first = &*r.ensemble;
      break;
    }
  }
  const EnsembleResult& e0 = *first;
  const int instances = e0.instances;
  md << "\n"
     << h << " Ensembles: " << instances << " instances per cell\n\nInstance k of a cell solves it "
     << "with `" << e0.parameter << "` times (1 + k " << num(e0.scale) << "), k = 0.."
     << instances - 1
     << ": physically the same problem. Instance 0 is the cell itself, the one in the tables "
        "above. A solve of this problem is one draw from a heavy tail, so these are the figures "
        "to judge a strategy by. Median, 90th percentile (nearest rank) and worst over the "
        "instances with a result, failures included: a run stopped at its iteration limit is "
        "the tail an ensemble is there to show.\n\n| cell | converged | CPU s: median / p90 / "
        "worst | iterations: median / p90 / worst | J: median / p90 / worst |\n"
        "|---|---|---|---|---|\n";
  for (const auto& r : results) {
    if (!r.ensemble) continue;
    const EnsembleResult& e = *r.ensemble;
    md << "| " << r.id << " | " << converged_text(e) << " | " << spread_text(e.cpu_s, 3) << " | "
       << spread_text(e.iterations, 6) << " | " << spread_text(e.objective, 4) << " |\n";
    if (e.missing > 0) {
      md << "| | " << e.missing << " instance(s) left no result | | | |\n";
    }
  }
}

/// The comparisons with the single stage of the same slope: a row per cell, and for race cells
/// a row of the wall-time table; how many auto cells met every target.
struct AgainstSingle {
  std::ostringstream table, race_table;
  int auto_cells = 0, auto_met = 0;
};

void compare_with_single(const std::vector<CellResult>& results, bool paper, AgainstSingle& a) {
  std::map<std::string, const CellResult*> by_id;
  for (const auto& r : results) by_id[r.id] = &r;
  for (const auto& r : results) {
    if (!r.ensemble || (!r.two_stage && !r.automatic)) continue;
    const auto it = by_id.find(single_of(r, paper));
    if (it == by_id.end() || !it->second->ensemble) continue;
    const EnsembleResult& e = *r.ensemble;
    const EnsembleResult& s = *it->second->ensemble;
    const std::optional<double>& single_median = s.cpu_s.median;
    const double median = ratio(e.cpu_s.median, single_median);
    const double p90 = ratio(e.cpu_s.p90, single_median);
    const double worst = ratio(e.cpu_s.worst, single_median);
    const std::optional<double>& j = e.objective.median;
    const std::optional<double>& single_j = s.objective.median;
    std::string verdict = "-";
    if (r.automatic) {
      verdict = auto_verdict(e, median, p90, worst, j, single_j);
      ++a.auto_cells;
      a.auto_met += verdict == "met";
    }
    if (r.strategy == strategies::strategy_info(strategies::StrategyKind::kRace).name) {
      // Two threads: the wall time is what a race buys, its CPU time what it costs.
      const std::optional<double>& single_wall = s.wall_s.median;
      a.race_table << "| " << r.id << " | " << ratio_text(ratio(e.wall_s.median, single_wall))
                   << " / " << ratio_text(ratio(e.wall_s.p90, single_wall)) << " / "
                   << ratio_text(ratio(e.wall_s.worst, single_wall)) << " | " << ratio_text(median)
                   << " / " << ratio_text(p90) << " / " << ratio_text(worst) << " |\n";
    }
    a.table << "| " << r.id << " | " << it->first << " | " << converged_text(e) << " ("
            << converged_text(s) << ") | " << ratio_text(median) << " | " << ratio_text(p90)
            << " | " << ratio_text(worst) << " | " << figure(j, 4) << " (" << figure(single_j, 4)
            << ") | " << verdict << " |\n";
  }
}

}  // namespace

void write_ensemble_section(std::ostream& md, const std::vector<CellResult>& results, bool paper,
                            const char* heading) {
  const char* h = heading;
  if (!has_ensemble(results)) return;
  write_spread_table(md, results, h);
  AgainstSingle against;
  compare_with_single(results, paper, against);
  const std::ostringstream& table = against.table;
  const std::ostringstream& race_table = against.race_table;
  const int auto_cells = against.auto_cells, auto_met = against.auto_met;
  if (table.str().empty()) return;
  md << "\n### Against the single stage's median\n\nEach cell's median, 90th percentile and worst "
        "CPU time over the median CPU time of the single stage of the same slope, and its median "
        "J beside the single stage's. The targets for `--strategy auto`: every "
        "instance converged, median <= "
     << kAutoMedianTarget << ", p90 <= " << kAutoP90Target << ", worst <= " << kAutoWorstTarget
     << ", median J no worse.\n\n| cell | single stage | converged (single) | median / single "
        "median | p90 / single median | worst / single median | median J (single) | auto "
        "targets |\n|---|---|---|---|---|---|---|---|\n"
     << table.str();
  if (auto_cells) {
    md << "\n"
       << (race_table.str().empty() ? "`--strategy auto` meets" : "auto and race meet")
       << " every target in " << auto_met << " of " << auto_cells << " cells.\n";
  }
  if (!race_table.str().empty()) {
    md << "\n### The race in wall time\n\n`--strategy race` runs two schedules on two threads: "
          "its wall time over the single stage's median wall time, beside its CPU time (both "
          "threads) over the single stage's median CPU time.\n\n| cell | wall: median / p90 / "
          "worst | CPU: median / p90 / worst |\n|---|---|---|\n"
       << race_table.str();
  }
}

void write_ensemble_csv(const fs::path& out, const std::vector<CellResult>& results) {
  if (!has_ensemble(results)) return;
  std::ofstream csv((out / "ensemble.csv").string());
  csv << "id,instance,parameter,value,status,converged,cpu_s,wall_s,iterations,objective\n";
  const auto field = [](const std::optional<double>& v, int precision) {
    return v ? num(*v, precision) : std::string();
  };
  for (const auto& r : results) {
    if (!r.ensemble) continue;
    const EnsembleResult& e = *r.ensemble;
    for (const EnsembleRun& row : e.runs) {
      const std::string iterations =
          row.iterations ? num(static_cast<double>(*row.iterations), 10) : std::string();
      csv << r.id << "," << row.instance << "," << e.parameter << "," << num(row.value, 17) << ","
          << row.status << "," << (row.converged ? 1 : 0) << "," << field(row.cpu_s, 6) << ","
          << field(row.wall_s, 6) << "," << iterations << "," << field(row.objective, 10) << "\n";
    }
  }
}

}  // namespace stride::study
