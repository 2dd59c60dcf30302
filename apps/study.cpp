#include "study.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <thread>

#include "interrupt.hpp"
#include "output_dir.hpp"
#include "plot_script.hpp"
#include "run_config.hpp"
#include "solve_command.hpp"
#include "study_grid.hpp"

extern char** environ;

namespace stride::apps {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The `stride solve` command line of a cell, writing into `dir`.
std::vector<std::string> cell_args(const Cell& c, const Grid& g, const RunConfig& base,
                                   const fs::path& dir, bool pictures) {
  std::vector<std::string> a{"solve", "--quiet", "--out", dir.string()};
  if (!pictures) a.push_back("--no-pictures");
  for (const auto& s : cell_sets(c, g, base)) a.insert(a.end(), {"--set", s});
  return a;
}

pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> storage{exe};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  if (posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

/// One cell's outcome read from its summary.json.
json cell_result_from(const Cell& c, const fs::path& dir);

/// One cell's outcome read from its summary.json; a summary that cannot be read (a cell that
/// crashed mid-write, a file of another shape) is "unreadable", never the end of the study.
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
          {"against", c.against}};
}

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
  if (c.automatic) {
    r["status"] = s["status"];
    r["converged"] = s["converged"];
    r["stages"] = s["stages"].size();
    r["cpu_s"] = s["total_cpu_s"];
    r["wall_s"] = s["total_wall_s"];
    r["iterations"] = s["total_iterations"];
    r["objective"] = s["objective"];
    return r;
  }
  if (!c.two_stage) {
    r["status"] = s["status"];
    r["converged"] = s["converged"];
    r["cpu_s"] = s["cpu_s"];
    r["wall_s"] = s["wall_s"];
    r["iterations"] = s["iterations"];
    r["objective"] = s["objective"];
    return r;
  }
  const json& st = s["stages"];
  r["status"] = s["status"];
  r["converged"] = s["converged"];
  r["stage1_failed"] = !ok(st[0]["status"].get<std::string>());
  r["stage1"] = st[0];
  if (st.size() > 1) r["stage2"] = st[1];
  r["cpu_s"] = s["total_cpu_s"];
  r["wall_s"] = s["total_wall_s"];
  r["iterations"] = s["total_iterations"];
  r["objective"] = s["objective"];
  return r;
}

/// Where run k (0-based) of a cell writes: the cell's folder for the first, siblings after.
fs::path run_dir(const fs::path& cells, const Cell& c, int k) {
  return cells / (k == 0 ? c.id : c.id + ".run" + std::to_string(k + 1));
}

/// A cell solved `repeat` times: the run with the median CPU time (the lower median for an even
/// count) stands for it — all its fields from that one run, so stage times still add up — with
/// every run's CPU time beside. Why: timings on a shared machine swing by a third from run to
/// run while the iterates do not. Runs without a result are left out and counted.
json repeated_cell_result(const Cell& c, const fs::path& cells, int repeat) {
  std::vector<json> runs, timed;
  for (int k = 0; k < repeat; ++k) runs.push_back(cell_result(c, run_dir(cells, c, k)));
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

std::string cell_text(const json& r) {
  if (r.value("stage1_failed", false)) return "FAILED";
  if (r["status"] == "missing" || r["status"] == "unreadable" || !r.contains("cpu_s"))
    return "(" + r["status"].get<std::string>() + ")";
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);
  if (r["two_stage"].get<bool>()) {
    os << r["stage1"]["cpu_s"].get<double>() << " + " << r["stage2"]["cpu_s"].get<double>() << " = "
       << r["cpu_s"].get<double>();
    os << "<br><small>" << r["stage1"]["iterations"].get<int>() << " + "
       << r["stage2"]["iterations"].get<int>() << " it, J " << std::setprecision(4)
       << r["objective"].get<double>();
  } else {
    os << r["cpu_s"].get<double>() << "<br><small>" << r["iterations"].get<int>() << " it, J "
       << std::setprecision(4) << r["objective"].get<double>();
  }
  if (!r.value("converged", false)) os << ", " << r["status"].get<std::string>();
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

AutoComparison compare_auto(const json& a, std::map<std::string, json>& by_id) {
  AutoComparison c;
  const auto it = by_id.find(a["against"].get<std::string>());
  if (it == by_id.end()) return c;
  const json& r = it->second;
  c.single = cell_text(r);
  c.both_converged = a.contains("cpu_s") && r.contains("cpu_s") && r.value("converged", false) &&
                     a.value("converged", false);
  if (c.both_converged) {
    c.ratio = a["cpu_s"].get<double>() / r["cpu_s"].get<double>();
    c.dj = a["objective"].get<double>() - r["objective"].get<double>();
  }
  return c;
}

/// `--strategy auto` at the three slopes against the single stage of the same slope, beside the
/// paper's best two-stage figure for that slope and this run's best two-stage cell.
void write_auto_section(std::ostream& md, std::map<std::string, json>& by_id, const json* best,
                        double best_saving) {
  md << "\n## Beyond the paper: `--strategy auto`\n\nstride's own continuation "
        "(strategies::run_auto): on N/4 a smooth start (kappa/32, 32 vhat from the naive guess, "
        "tightened to kappa/8), the target grid with contact forces recomputed, then kappa raised "
        "and vhat lowered by factors of 2^(1/3) up to the target, each step started from the "
        "secant prediction of the two before it, under a guard that falls back "
        "to a kappa/8 coarse start when a stage needs too many iterations; every stage counted. "
        "Target: objective at least as good as the single stage and at most 25 % of its "
        "time.\n\n| slope | single stage | auto | auto time / "
        "single | auto J - single J | paper's best two-stage (time / single) |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& [id, label, paper] :
       {std::tuple{"auto_pi30", "pi/30", "N' = 100, kappa/2, 2 vhat: 44 / 300 s = 14.7 %"},
        std::tuple{"auto_pi60", "pi/60", "91 / 403 s = 22.6 %"},
        std::tuple{"auto_pi15", "pi/15", "75 / 494 s = 15.2 %"}}) {
    if (!by_id.count(id)) continue;
    const json& a = by_id[id];
    const AutoComparison c = compare_auto(a, by_id);
    md << "| " << label << " | " << c.single << " | " << cell_text(a) << " | " << c.ratio_text()
       << " | " << c.dj_text() << " | " << paper << " |\n";
  }
  if (best) {
    md << "\nThis run's best two-stage cell at pi/30: " << (*best)["id"].get<std::string>() << ", "
       << num((*best)["cpu_s"].get<double>(), 3) << " s (" << num(100 * (1 - best_saving), 3)
       << " % of the single stage).\n";
  }
}

/// A grid of one's own with `auto: true`: each slope's auto solve against its single stage, and
/// how many slopes meet the targets (at most 25 % of the time, J no worse).
void write_custom_auto_section(std::ostream& md, const std::vector<json>& results,
                               std::map<std::string, json>& by_id) {
  std::vector<double> ratios;
  int rows = 0, fast = 0, better = 0;
  std::ostringstream table;
  for (const auto& a : results) {
    if (!a.value("automatic", false)) continue;
    ++rows;
    const AutoComparison c = compare_auto(a, by_id);
    if (c.both_converged) {
      ratios.push_back(c.ratio);
      fast += c.ratio <= 0.25;
      better += c.dj <= 0;
    }
    table << "| " << num(a["slope"].get<double>(), 5) << " | " << c.single << " | " << cell_text(a)
          << " | " << c.ratio_text() << " | " << c.dj_text() << " |\n";
  }
  if (!rows) return;
  md << "\n## `--strategy auto` against the single stage of each slope\n\n| slope | single stage "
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

void write_report(const fs::path& out, const std::vector<json>& results, bool paper) {
  fs::create_directories(out);
  json all = json::array();
  for (const auto& r : results) all.push_back(r);
  std::map<std::string, json> by_id;
  for (const auto& r : results) by_id[r["id"].get<std::string>()] = r;

  // Savings against the single-stage reference of the same slope, measured in this run.
  std::map<std::string, double> reference_cpu;  // table -> cpu
  for (const auto& r : results) {
    if (!r["two_stage"].get<bool>() && !r.value("automatic", false) &&
        r.value("converged", false)) {
      reference_cpu[paper && r["table"] == "reference" ? "ref" : r["table"].get<std::string>()] =
          r["cpu_s"].get<double>();
    }
  }
  auto ref_of = [&](const json& r) -> double {
    const std::string t = r["table"].get<std::string>();
    const std::string key = paper && (t == "T2" || t == "T3" || t == "T4") ? "ref" : t;
    const auto it = reference_cpu.find(key);
    return it == reference_cpu.end() ? NAN : it->second;
  };
  double saving_sum = 0;
  int saving_n = 0;
  const json* best = nullptr;
  double best_saving = -INFINITY;
  for (const auto& r : results) {
    if (!r["two_stage"].get<bool>() || r.value("stage1_failed", true) || r["status"] == "missing") {
      continue;
    }
    if (paper && r["table"] != "T2" && r["table"] != "T3" && r["table"] != "T4") continue;
    const double ref = ref_of(r);
    if (!std::isfinite(ref)) continue;
    const double saving = 1.0 - r["cpu_s"].get<double>() / ref;
    saving_sum += saving;
    ++saving_n;
    if (saving > best_saving) {
      best_saving = saving;
      best = &r;
    }
  }
  json summary = {{"cells", all},
                  {"mean_saving", saving_n ? saving_sum / saving_n : NAN},
                  {"cells_with_stage1_converged", saving_n}};
  if (best) summary["best"] = {{"id", (*best)["id"]}, {"saving", best_saving}};
  std::ofstream((out / "study.json").string()) << summary.dump(2) << "\n";

  std::ofstream csv((out / "study.csv").string());
  csv << "id,table,slope,strategy,two_stage,N1,kappa_factor,vhat_factor,status,converged,"
         "stage1_cpu_s,"
         "stage2_cpu_s,cpu_s,wall_s,stage1_iterations,stage2_iterations,iterations,objective\n";
  for (const auto& r : results) {
    const bool two = r["two_stage"].get<bool>() && r.contains("stage2");
    csv << r["id"].get<std::string>() << "," << r["table"].get<std::string>() << ","
        << num(r["slope"].get<double>(), 10) << ","
        << (r.value("automatic", false)  ? "auto"
            : r["two_stage"].get<bool>() ? "two-stage"
                                         : "single")
        << "," << (r["two_stage"].get<bool>() ? 1 : 0) << "," << r["N1"].get<int>() << ","
        << r["kappa_factor"].get<double>() << "," << r["vhat_factor"].get<double>() << ","
        << r["status"].get<std::string>() << "," << (r.value("converged", false) ? 1 : 0) << ","
        << (two ? num(r["stage1"]["cpu_s"].get<double>()) : "") << ","
        << (two ? num(r["stage2"]["cpu_s"].get<double>()) : "") << ","
        << (r.contains("cpu_s") ? num(r["cpu_s"].get<double>()) : "") << ","
        << (r.contains("wall_s") ? num(r["wall_s"].get<double>()) : "") << ","
        << (two ? std::to_string(r["stage1"]["iterations"].get<int>()) : "") << ","
        << (two ? std::to_string(r["stage2"]["iterations"].get<int>()) : "") << ","
        << (r.contains("iterations") ? std::to_string(r["iterations"].get<int>()) : "") << ","
        << (r.contains("objective") ? num(r["objective"].get<double>(), 10) : "") << "\n";
  }

  std::size_t runs = 1;
  for (const auto& r : results) runs = std::max(runs, r.value("cpu_s_runs", json::array()).size());
  std::ofstream md((out / "study.md").string());
  md << "# stride study\n\nCPU seconds of each solve (the solving thread's clock"
     << (runs > 1 ? "; each cell solved " + std::to_string(runs) +
                        " times, the run with the median time shown"
                  : std::string())
     << "), "
        "\"stage 1 + stage 2 = total\"; iterations and the final objective J below. FAILED: "
        "stage 1 did not converge. Savings are against the single-stage reference of the same "
        "slope measured in this run.\n\n";
  for (const auto& r : results) {
    if (r.value("runs_differ", false))
      md << "**Warning**: the runs of " << r["id"].get<std::string>()
         << " differ in more than their times (status, iterations or objective).\n\n";
    if (r.contains("runs_missing"))
      md << "**Note**: " << r["runs_missing"].get<int>() << " of the runs of "
         << r["id"].get<std::string>() << " left no result; the median is over the others.\n\n";
  }
  if (paper) {
    const json& ref = by_id["reference"];
    md << "## Reference (single stage, N = 200, slope pi/30, naive guess)\n\n| | stride | paper "
          "(i7-5500U, CasADi + Ipopt) |\n|---|---|---|\n| CPU s | "
       << (ref.contains("cpu_s") ? num(ref["cpu_s"].get<double>(), 4) : "-") << " | 300 |\n| "
       << "iterations | "
       << (ref.contains("iterations") ? std::to_string(ref["iterations"].get<int>()) : "-")
       << " | 671 |\n| objective | "
       << (ref.contains("objective") ? num(ref["objective"].get<double>(), 6) : "-")
       << " | - |\n\n";
    const char* titles[] = {"Table 2: kappa' = kappa", "Table 3: kappa' = kappa/2",
                            "Table 4: kappa' = kappa/4"};
    const char* paper_tables[3][3][3] = {{{"32 + 110 = 142", "34 + 33 = 67", "20 + 125 = 145"},
                                          {"97 + 82 = 179", "87 + 21 = 108", "19 + 51 = 70"},
                                          {"63 + 27 = 90", "74 + 50 = 124", "76 + 74 = 120"}},
                                         {{"37 + 372 = 409", "19 + 57 = 76", "16 + 51 = 67"},
                                          {"230 + 60 = 290", "28 + 16 = 44", "15 + 68 = 83"},
                                          {"FAILED", "82 + 22 = 104", "20 + 65 = 85"}},
                                         {{"55 + 41 = 96", "73 + 28 = 101", "11 + 71 = 82"},
                                          {"194 + 35 = 229", "35 + 120 = 155", "46 + 60 = 106"},
                                          {"FAILED", "72 + 28 = 100", "22 + 317 = 339"}}};
    const char* tid[] = {"T2", "T3", "T4"};
    const double kf[] = {1.0, 0.5, 0.25};
    const int n1s[] = {75, 100, 125};
    const double vfs[] = {1, 2, 4};
    for (int t = 0; t < 3; ++t) {
      md << "## " << titles[t] << "\n\n| | vhat' = vhat | vhat' = 2 vhat | vhat' = 4 vhat |\n"
         << "|---|---|---|---|\n";
      for (int i = 0; i < 3; ++i) {
        md << "| N' = " << n1s[i] << " |";
        for (int j = 0; j < 3; ++j) {
          const std::string id = std::string(tid[t]) + "_N" + std::to_string(n1s[i]) + "_k" +
                                 num(kf[t]) + "_v" + num(vfs[j]);
          md << " " << (by_id.count(id) ? cell_text(by_id[id]) : "-")
             << "<br><small>paper: " << paper_tables[t][i][j] << "</small> |";
        }
        md << "\n";
      }
      md << "\n";
    }
    md << "## Savings\n\n| | stride | paper |\n|---|---|---|\n| mean saving over cells whose "
          "stage 1 converged | "
       << (saving_n
               ? num(100 * saving_sum / saving_n, 3) + " % (" + std::to_string(saving_n) + " cells)"
               : "-")
       << " | 54.5 % |\n| best cell | "
       << (best ? (*best)["id"].get<std::string>() + ": " + num(100 * best_saving, 3) + " %" : "-")
       << " | N' = 100, kappa/2, 2 vhat: 85.3 % |\n\n";
    md << "## Tables 5-6: other slopes (N' = N/2, kappa/2, 2 vhat)\n\n| slope | single stage | "
          "two-stage | paper single | paper two-stage |\n|---|---|---|---|---|\n";
    for (const auto& [t, label, ps, pt] : {std::tuple{"T5", "pi/60", "403", "31 + 60 = 91"},
                                           std::tuple{"T6", "pi/15", "494", "32 + 43 = 75"}}) {
      const std::string a = std::string(t) + "_single", b = std::string(t) + "_two_stage";
      md << "| " << label << " | " << (by_id.count(a) ? cell_text(by_id[a]) : "-") << " | "
         << (by_id.count(b) ? cell_text(by_id[b]) : "-") << " | " << ps << " | " << pt << " |\n";
    }
    write_auto_section(md, by_id, best, best_saving);
  } else {
    md << "| cell | slope | N' | kappa'/kappa | vhat'/vhat | CPU s | saving |\n"
          "|---|---|---|---|---|---|---|\n";
    for (const auto& r : results) {
      const bool two = r["two_stage"].get<bool>();
      const double ref = ref_of(r);
      std::string saving = "-";
      if (two && r.contains("cpu_s") && !r.value("stage1_failed", true) && std::isfinite(ref)) {
        saving = num(100 * (1 - r["cpu_s"].get<double>() / ref), 3) + " %";
      }
      md << "| " << r["id"].get<std::string>() << " | " << num(r["slope"].get<double>(), 5) << " | "
         << (two                           ? std::to_string(r["N1"].get<int>())
             : r.value("automatic", false) ? "auto"
                                           : "single")
         << " | " << (two ? num(r["kappa_factor"].get<double>()) : "-") << " | "
         << (two ? num(r["vhat_factor"].get<double>()) : "-") << " | " << cell_text(r) << " | "
         << saving << " |\n";
    }
    write_custom_auto_section(md, results, by_id);
    if (saving_n) {
      md << "\nMean saving over cells whose stage 1 converged: "
         << num(100 * saving_sum / saving_n, 3) << " % (" << saving_n
         << " cells); best: " << (*best)["id"].get<std::string>() << " ("
         << num(100 * best_saving, 3) << " %).\n";
    }
  }
}

}  // namespace

namespace {

/// Stops the solves still running and waits for each, so none writes into a directory that is
/// about to be removed.
void stop_and_reap(std::map<pid_t, std::size_t>& running) {
  for (const auto& kv : running) kill(kv.first, SIGINT);
  for (const auto& kv : running) {
    int status = 0;
    while (waitpid(kv.first, &status, 0) < 0 && errno == EINTR) {
    }
  }
  running.clear();
}

}  // namespace

int run_study(const StudyOptions& o) {
  const StopOnSigint stop_on_sigint;
  Grid grid;
  std::vector<Cell> cells;
  RunConfig base;
  try {
    grid = make_grid(o.grid, o.sets);
    base = load_run_config("", grid.base_sets);
    cells = shard_cells(grid.cells, o.shard);
    if (o.repeat < 1) {
      throw ConfigError("--repeat", std::to_string(o.repeat), "1 or more solves per cell");
    }
    OutputDir::check(o.out);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride study: %s\n", e.what());
    return 2;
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
  std::ofstream((out / "grid.json").string()) << json{{"grid", o.grid},
                                                      {"paper", grid.paper},
                                                      {"base_sets", o.sets},
                                                      {"shard", o.shard},
                                                      {"repeat", repeat}}
                                                     .dump(2)
                                              << "\n";
  // One job per run of a cell, run-major: the R runs of a cell are spread over the whole study,
  // so a spell of machine load cannot hit all of them (what the median is for).
  const std::size_t total = cells.size() * static_cast<std::size_t>(repeat);
  const auto job_cell = [&](std::size_t job) -> const Cell& { return cells[job % cells.size()]; };
  const auto job_run = [&](std::size_t job) { return static_cast<int>(job / cells.size()); };
  std::printf("stride study: %zu solves (%s grid%s%s), %d at a time, into %s\n", total,
              grid.paper ? "the paper's" : o.grid.c_str(),
              o.shard.empty() ? "" : (", shard " + o.shard).c_str(),
              repeat > 1 ? (", each cell " + std::to_string(repeat) + " times").c_str() : "", jobs,
              o.out.c_str());
  std::fflush(stdout);
  const fs::path cells_dir = out / "cells";
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0;
  bool forwarded = false;
  while (done < total && !(StopOnSigint::requested() && running.empty())) {
    while (!StopOnSigint::requested() && next < total && static_cast<int>(running.size()) < jobs) {
      const Cell& c = job_cell(next);
      const fs::path dir = run_dir(cells_dir, c, job_run(next));
      const fs::path log = dir.string() + ".log";
      const pid_t pid = spawn(exe, cell_args(c, grid, base, dir, o.cell_pictures), log);
      if (pid < 0) {
        std::fprintf(stderr, "stride study: could not start a solve for %s\n", c.id.c_str());
        stop_and_reap(running);
        return 1;
      }
      running[pid] = next++;
    }
    if (StopOnSigint::requested() && !forwarded) {
      // Each solve stops at its next iteration and writes its last iterate; wait for them all.
      for (const auto& kv : running) kill(kv.first, SIGINT);
      forwarded = true;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;  // Ctrl-C: handled above
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t job = it->second;
    const Cell& c = job_cell(job);
    const fs::path dir = run_dir(cells_dir, c, job_run(job));
    running.erase(it);
    ++done;
    if (StopOnSigint::requested()) continue;
    const json r = cell_result(c, dir);
    const int width = 30, filled = static_cast<int>(width * done / total);
    std::printf("[%s%s] %3zu/%zu %-24s %s %s\n", std::string(filled, '#').c_str(),
                std::string(width - filled, '.').c_str(), done, total,
                dir.filename().string().c_str(),
                r.contains("cpu_s") ? (num(r["cpu_s"].get<double>(), 4) + " s cpu").c_str() : "",
                r["status"].get<std::string>().c_str());
    std::fflush(stdout);
  }
  if (StopOnSigint::requested()) {
    std::fprintf(stderr, "stride study: interrupted after %zu of %zu solves; %s not written\n",
                 done, total, o.out.c_str());
    return 130;
  }
  std::vector<json> results;
  for (const auto& c : cells) results.push_back(repeated_cell_result(c, cells_dir, repeat));
  write_report(out, results, grid.paper && o.shard.empty());
  const std::string skipped = run_plot_script(kStudyPlotScript, out);
  if (StopOnSigint::requested()) {
    std::fprintf(stderr, "stride study: interrupted while writing its report; %s not written\n",
                 o.out.c_str());
    return 130;
  }
  try {
    output.commit();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride study: %s\n", e.what());
    return 2;
  }
  if (!skipped.empty())
    std::fprintf(stderr, "stride study: skipped study.png: %s\n", skipped.c_str());
  std::printf("stride study: wrote %s/study.md, study.csv, study.json%s\n", o.out.c_str(),
              skipped.empty() ? ", study.png" : "");
  return 0;
}

int run_study_merge(const std::vector<std::string>& dirs, const std::string& out) {
  // Every cell directory of every shard, in the order of the full grid where known.
  bool paper = true;
  std::string grid_name;
  std::vector<std::string> sets;
  std::map<std::string, int> repeats;  // study directory -> runs per cell
  Grid grid;
  try {
    for (const auto& d : dirs) {
      std::ifstream g((fs::path(d) / "grid.json").string());
      json gj;
      const ConfigError not_a_study("study merge", d,
                                    "a study output directory (with a readable grid.json)");
      if (!g) throw not_a_study;
      try {
        g >> gj;
        paper = paper && gj.at("paper").get<bool>();
        grid_name = gj.at("grid").get<std::string>();
        sets = gj.at("base_sets").get<std::vector<std::string>>();
        repeats[d] = gj.value("repeat", 1);
      } catch (const json::exception&) {
        throw not_a_study;
      }
    }
    grid = make_grid(grid_name, sets);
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
    return 2;
  }
  std::vector<json> results;
  for (const auto& c : grid.cells) {
    for (const auto& d : dirs) {
      const fs::path dir = fs::path(d) / "cells" / c.id;
      if (fs::exists(dir / "summary.json")) {
        results.push_back(repeated_cell_result(c, fs::path(d) / "cells", repeats[d]));
        break;
      }
    }
  }
  OutputDir output(out);
  write_report(output.root(), results, paper && grid.paper);
  const std::string skipped = run_plot_script(kStudyPlotScript, output.root());
  try {
    output.commit();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "stride study merge: %s\n", e.what());
    return 2;
  }
  if (!skipped.empty())
    std::fprintf(stderr, "stride study: skipped study.png: %s\n", skipped.c_str());
  std::printf("stride study merge: %zu cells into %s/study.md\n", results.size(), out.c_str());
  return 0;
}

}  // namespace stride::apps
