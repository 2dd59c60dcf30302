#include "stride/study/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include "ensemble_report.hpp"
#include "paper_figures.hpp"
#include "stride/study/grid.hpp"

namespace stride::study {

using config::num;

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string cell_text(const CellResult& r) {
  if (r.stage1_failed.value_or(false)) return "FAILED";
  if (r.status == "missing" || r.status == "unreadable" || !r.cpu_s) return "(" + r.status + ")";
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);
  if (r.two_stage) {
    // A two-stage row with a result has both stages (a second only when the first converged,
    // and then stage1_failed is false only with it).
    const io::StageSummary first = r.first_stage(), second = r.second_stage();
    os << first.cpu_s << " + " << second.cpu_s << " = " << *r.cpu_s;
    os << "<br><small>" << first.iterations << " + " << second.iterations << " it, J "
       << std::setprecision(4) << r.objective.value();
  } else {
    os << *r.cpu_s << "<br><small>" << r.iterations.value() << " it, J " << std::setprecision(4)
       << r.objective.value();
  }
  if (!r.is_converged()) os << ", " << r.status;
  // Converged by the backend's own test, but not a KKT point by stride's common one.
  if (r.is_converged() && !r.kkt_passed.value_or(true)) os << ", own test only";
  os << "</small>";
  return os.str();
}

/// An auto cell against the single-stage cell it names in `against`.
struct AutoComparison {
  std::string single = "-";  // the single stage's cell text
  bool both_converged = false;
  double ratio = NAN, dj = NAN;  // auto CPU / single CPU; auto J - single J
  std::string ratio_text() const { return both_converged ? num(100 * ratio, 3) + " %" : "-"; }
  std::string dj_text() const { return both_converged ? num(dj, 4) : "-"; }
};

using ById = std::map<std::string, CellResult>;

AutoComparison compare_auto(const CellResult& a, const ById& by_id) {
  AutoComparison c;
  const auto it = by_id.find(a.against);
  if (it == by_id.end()) return c;
  const CellResult& r = it->second;
  c.single = cell_text(r);
  c.both_converged = a.cpu_s && r.cpu_s && r.is_converged() && a.is_converged();
  if (c.both_converged) {
    c.ratio = *a.cpu_s / *r.cpu_s;
    c.dj = a.objective.value() - r.objective.value();
  }
  return c;
}

/// `--strategy auto` at the three slopes against the single stage of the same slope, beside the
/// paper's best two-stage figure for that slope and this run's best two-stage cell.
void write_auto_section(std::ostream& md, const ById& by_id, const CellResult* best,
                        double best_saving, const char* h) {
  md << "\n"
     << h
     << " Beyond the paper: `--strategy auto`\n\nstride's own continuation "
        "(strategies::run_auto): on N/4 a smooth start (kappa/32, 32 vhat from the naive guess, "
        "tightened to kappa/8), the target grid with contact forces recomputed, then kappa raised "
        "and vhat lowered by factors of 2^(1/3) up to the target, each step started from the "
        "secant prediction of the two before it, under a guard that falls back "
        "to a kappa/8 coarse start when a stage needs too many iterations, and to a kappa/4 one "
        "when that path goes astray too; every stage counted. "
        "Target: objective at least as good as the single stage and at most 25 % of its "
        "time.\n\n| slope | single stage | auto | auto time / "
        "single | auto J - single J | paper's best two-stage (time / single) |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& [id, label, paper_text] : paper::kBestTwoStage) {
    if (!by_id.count(id)) continue;
    const CellResult& a = by_id.at(id);
    const AutoComparison c = compare_auto(a, by_id);
    md << "| " << label << " | " << c.single << " | " << cell_text(a) << " | " << c.ratio_text()
       << " | " << c.dj_text() << " | " << paper_text << " |\n";
  }
  if (best) {
    md << "\nThis run's best two-stage cell at pi/30: " << best->id << ", "
       << num(best->cpu_s.value(), 3) << " s (" << num(100 * (1 - best_saving), 3)
       << " % of the single stage).\n";
  }
}

/// A grid of one's own with `auto: true`: each slope's auto solve against its single stage, and
/// how many slopes meet the issue's targets (at most 25 % of the time, J no worse).
void write_custom_auto_section(std::ostream& md, const std::vector<CellResult>& results,
                               const ById& by_id, const char* h) {
  std::vector<double> ratios;
  int rows = 0, fast = 0, better = 0;
  std::ostringstream table;
  for (const auto& a : results) {
    if (!a.automatic) continue;
    ++rows;
    const AutoComparison c = compare_auto(a, by_id);
    if (c.both_converged) {
      ratios.push_back(c.ratio);
      fast += c.ratio <= 0.25;
      better += c.dj <= 0;
    }
    table << "| " << num(a.slope, 5)
          << (a.strategy_name() == strategies::strategy_info(strategies::StrategyKind::kRace).name
                  ? " (race)"
                  : "")
          << " | " << c.single << " | " << cell_text(a) << " | " << c.ratio_text() << " | "
          << c.dj_text() << " |\n";
  }
  if (!rows) return;
  md << "\n"
     << h
     << " `--strategy auto` against the single stage of each slope\n\n| slope | single stage "
        "| auto | auto time / single | auto J - single J |\n|---|---|---|---|---|\n"
     << table.str();
  if (!ratios.empty()) {
    std::sort(ratios.begin(), ratios.end());
    const std::size_t n = ratios.size();
    const double median = n % 2 ? ratios[n / 2] : 0.5 * (ratios[n / 2 - 1] + ratios[n / 2]);
    md << "\nOver the " << n << " slopes where both converged: auto time / single "
       << num(100 * ratios.front(), 3) << "-" << num(100 * ratios.back(), 3) << " %, median "
       << num(100 * median, 3) << " %; at most 25 % at " << fast << ", objective at least as good "
       << "at " << better << ".\n";
  }
}

/// What the two-stage cells saved against the single stage of their slope, measured in this run.
struct Savings {
  double sum = 0;
  int n = 0;
  const CellResult* best = nullptr;
  double best_saving = -INFINITY;
  std::map<std::string, double> reference_cpu;  // table -> cpu
  bool paper = false;

  double reference_of(const CellResult& r) const {
    const std::string& t = r.table;
    const std::string key = paper && (t == "T2" || t == "T3" || t == "T4") ? "ref" : t;
    const auto it = reference_cpu.find(key);
    return it == reference_cpu.end() ? NAN : it->second;
  }
  json summary() const {
    json s = {{"mean_saving", n ? sum / n : NAN}, {"cells_with_stage1_converged", n}};
    if (best) s["best"] = {{"id", best->id}, {"saving", best_saving}};
    return s;
  }
};

Savings savings_of(const std::vector<CellResult>& results, bool paper) {
  Savings sv;
  sv.paper = paper;
  for (const auto& r : results) {
    if (!r.two_stage && !r.automatic && r.is_converged()) {
      sv.reference_cpu[paper && r.table == "reference" ? "ref" : r.table] = r.cpu_s.value();
    }
  }
  for (const auto& r : results) {
    if (!r.two_stage || r.stage1_failed.value_or(true) || r.status == "missing") continue;
    if (paper && r.table != "T2" && r.table != "T3" && r.table != "T4") continue;
    const double ref = sv.reference_of(r);
    if (!std::isfinite(ref)) continue;
    const double saving = 1.0 - r.cpu_s.value() / ref;
    sv.sum += saving;
    ++sv.n;
    if (saving > sv.best_saving) {
      sv.best_saving = saving;
      sv.best = &r;
    }
  }
  return sv;
}

/// The backends of the results, in their order ("" for cells of the configuration's own).
std::vector<std::string> backends_of(const std::vector<CellResult>& results) {
  std::vector<std::string> out;
  for (const auto& r : results) {
    if (std::find(out.begin(), out.end(), r.backend) == out.end()) out.push_back(r.backend);
  }
  return out;
}

/// The cells of one backend, named as a study of that backend alone names them (the backend's
/// prefix taken off the id and off the cell an auto cell is measured against), so the paper's
/// layout finds its cells.
std::vector<CellResult> cells_of(const std::vector<CellResult>& results,
                                 const std::string& backend) {
  std::vector<CellResult> out;
  const std::string prefix = backend_cell_prefix(backend);
  const auto strip = [&](std::string& field) {
    if (field.rfind(prefix, 0) == 0) field = field.substr(prefix.size());
  };
  for (const auto& r : results) {
    if (r.backend != backend) continue;
    CellResult c = r;
    strip(c.id);
    strip(c.against);
    out.push_back(std::move(c));
  }
  return out;
}

std::string optional_text(const std::optional<double>& v, int precision) {
  return v ? num(*v, precision) : "";
}

void write_csv(const fs::path& out, const std::vector<CellResult>& results) {
  std::ofstream csv((out / "study.csv").string());
  csv << "id,table,slope,strategy,backend,two_stage,N1,kappa_factor,vhat_factor,status,converged,"
         "kkt_passed,stage1_cpu_s,"
         "stage2_cpu_s,cpu_s,wall_s,stage1_iterations,stage2_iterations,iterations,objective\n";
  for (const auto& r : results) {
    const bool two = r.two_stage && r.stage2;
    const io::StageSummary first = r.first_stage(), second = r.second_stage();
    csv << r.id << "," << r.table << "," << num(r.slope, 10) << "," << r.strategy_name() << ","
        << r.backend << "," << (r.two_stage ? 1 : 0) << "," << r.N1 << "," << r.kappa_factor << ","
        << r.vhat_factor << "," << r.status << "," << (r.is_converged() ? 1 : 0) << ","
        << (r.kkt_passed ? (*r.kkt_passed ? "1" : "0") : "") << "," << (two ? num(first.cpu_s) : "")
        << "," << (two ? num(second.cpu_s) : "") << "," << (r.cpu_s ? num(*r.cpu_s) : "") << ","
        << (r.wall_s ? num(*r.wall_s) : "") << "," << (two ? std::to_string(first.iterations) : "")
        << "," << (two ? std::to_string(second.iterations) : "") << ","
        << (r.iterations ? std::to_string(*r.iterations) : "") << ","
        << optional_text(r.objective, 10) << "\n";
  }
}

const EnsembleResult* ensemble_of(const std::vector<CellResult>& results) {
  for (const auto& r : results) {
    if (r.ensemble) return &*r.ensemble;
  }
  return nullptr;
}

/// The tables of one backend's cells (all of them, for a study of one backend).
void write_tables(std::ostream& md, const std::vector<CellResult>& results, bool paper,
                  const char* h) {
  const Savings sv = savings_of(results, paper);
  ById by_id;
  for (const auto& r : results) by_id[r.id] = r;
  if (paper) {
    const CellResult& ref = by_id["reference"];
    md << h
       << " Reference (single stage, N = 200, slope pi/30, naive guess)\n\n| | stride | paper "
          "(i7-5500U, CasADi + Ipopt) |\n|---|---|---|\n| CPU s | "
       << (ref.cpu_s ? num(*ref.cpu_s, 4) : "-") << " | " << paper::kReference.cpu_s << " |\n| "
       << "iterations | " << (ref.iterations ? std::to_string(*ref.iterations) : "-") << " | "
       << paper::kReference.iterations << " |\n| objective | "
       << (ref.objective ? num(*ref.objective, 6) : "-") << " | - |\n\n";
    const char* titles[] = {"Table 2: kappa' = kappa", "Table 3: kappa' = kappa/2",
                            "Table 4: kappa' = kappa/4"};
    const char* tid[] = {"T2", "T3", "T4"};
    const double kf[] = {1.0, 0.5, 0.25};
    const int n1s[] = {75, 100, 125};
    const double vfs[] = {1, 2, 4};
    for (int t = 0; t < 3; ++t) {
      md << h << " " << titles[t] << "\n\n| | vhat' = vhat | vhat' = 2 vhat | vhat' = 4 vhat |\n"
         << "|---|---|---|---|\n";
      for (int i = 0; i < 3; ++i) {
        md << "| N' = " << n1s[i] << " |";
        for (int j = 0; j < 3; ++j) {
          const std::string id = std::string(tid[t]) + "_N" + std::to_string(n1s[i]) + "_k" +
                                 num(kf[t]) + "_v" + num(vfs[j]);
          md << " " << (by_id.count(id) ? cell_text(by_id.at(id)) : "-")
             << "<br><small>paper: " << paper::kTwoStageTables[t][i][j] << "</small> |";
        }
        md << "\n";
      }
      md << "\n";
    }
    md << h
       << " Savings\n\n| | stride | paper |\n|---|---|---|\n| mean saving over cells whose "
          "stage 1 converged | "
       << (sv.n ? num(100 * sv.sum / sv.n, 3) + " % (" + std::to_string(sv.n) + " cells)" : "-")
       << " | " << paper::kMeanSaving << " |\n| best cell | "
       << (sv.best ? sv.best->id + ": " + num(100 * sv.best_saving, 3) + " %" : "-") << " | "
       << paper::kBestCell << " |\n\n";
    md << h
       << " Tables 5-6: other slopes (N' = N/2, kappa/2, 2 vhat)\n\n| slope | single stage | "
          "two-stage | paper single | paper two-stage |\n|---|---|---|---|---|\n";
    for (const auto& [t, label, ps, pt] : paper::kOtherSlopes) {
      const std::string a = std::string(t) + "_single", b = std::string(t) + "_two_stage";
      md << "| " << label << " | " << (by_id.count(a) ? cell_text(by_id.at(a)) : "-") << " | "
         << (by_id.count(b) ? cell_text(by_id.at(b)) : "-") << " | " << ps << " | " << pt << " |\n";
    }
    write_auto_section(md, by_id, sv.best, sv.best_saving, h);
  } else {
    md << "| cell | slope | N' | kappa'/kappa | vhat'/vhat | CPU s | saving |\n"
          "|---|---|---|---|---|---|---|\n";
    for (const auto& r : results) {
      const bool two = r.two_stage;
      const double ref = sv.reference_of(r);
      std::string saving = "-";
      if (two && r.cpu_s && !r.stage1_failed.value_or(true) && std::isfinite(ref)) {
        saving = num(100 * (1 - *r.cpu_s / ref), 3) + " %";
      }
      md << "| " << r.id << " | " << num(r.slope, 5) << " | "
         << (two ? std::to_string(r.N1) : r.strategy_name()) << " | "
         << (two ? num(r.kappa_factor) : "-") << " | " << (two ? num(r.vhat_factor) : "-") << " | "
         << cell_text(r) << " | " << saving << " |\n";
    }
    write_custom_auto_section(md, results, by_id, h);
    if (sv.n) {
      md << "\nMean saving over cells whose stage 1 converged: " << num(100 * sv.sum / sv.n, 3)
         << " % (" << sv.n << " cells); best: " << sv.best->id << " ("
         << num(100 * sv.best_saving, 3) << " %).\n";
    }
  }
  write_ensemble_section(md, results, paper, h);
}

}  // namespace

std::string backend_cell_prefix(const std::string& backend) {
  return backend.empty() ? std::string() : backend + "-";
}

void write_report(const fs::path& out, const std::vector<CellResult>& results, bool paper) {
  fs::create_directories(out);
  json all = json::array();
  for (const auto& r : results) all.push_back(r);
  const std::vector<std::string> backends = backends_of(results);
  const bool by_backend = backends.size() > 1 || (backends.size() == 1 && !backends[0].empty());
  json summary = {{"cells", all}};
  if (by_backend) {
    summary["backends"] = json::object();
    for (const std::string& b : backends) {
      const std::vector<CellResult> mine = cells_of(results, b);
      summary["backends"][b] = savings_of(mine, paper).summary();
    }
  } else {
    summary.update(savings_of(results, paper).summary());
  }
  const EnsembleResult* ensemble = ensemble_of(results);
  if (ensemble) {
    summary["ensemble"] = {{"instances", ensemble->instances},
                           {"scale", ensemble->scale},
                           {"parameter", ensemble->parameter}};
  }
  std::ofstream((out / "study.json").string()) << summary.dump(2) << "\n";
  write_csv(out, results);

  std::size_t runs = 1;
  for (const auto& r : results) runs = std::max(runs, r.cpu_s_runs ? r.cpu_s_runs->size() : 0);
  std::ofstream md((out / "study.md").string());
  md << "# stride study\n\nCPU seconds of each solve (the solving thread's clock"
     << (runs > 1 ? "; each cell solved " + std::to_string(runs) +
                        " times, the run with the median time shown"
                  : std::string())
     << "), "
        "\"stage 1 + stage 2 = total\"; iterations and the final objective J below. FAILED: "
        "stage 1 did not converge. Savings are against the single-stage reference of the same "
        "slope measured in this run."
     << (ensemble
             ? " Each cell was solved on an ensemble of " + std::to_string(ensemble->instances) +
                   " instances: the tables show instance 0, the cell itself; the last "
                   "section all of them."
             : std::string())
     << (by_backend ? " Every cell was solved on each backend of the grid's axis, every stage "
                      "on that backend alone: a section per backend."
                    : std::string())
     << "\n\n";
  for (const auto& r : results) {
    if (r.runs_differ.value_or(false))
      md << "**Warning**: the runs of " << r.id
         << " differ in more than their times (status, iterations or objective).\n\n";
    if (r.runs_missing)
      md << "**Note**: " << *r.runs_missing << " of the runs of " << r.id
         << " left no result; the median is over the others.\n\n";
  }
  if (by_backend) {
    for (const std::string& b : backends) {
      md << "\n## Backend: " << (b.empty() ? std::string("the configuration's") : b) << "\n\n";
      write_tables(md, cells_of(results, b), paper, "###");
    }
  } else {
    write_tables(md, results, paper, "##");
  }
  write_ensemble_csv(out, results);
}

}  // namespace stride::study
