// The `stride` command: `solve` (the paper's reference problem by default), `study`, `compare`,
// `mpc`, `check-derivatives`, `ad-demo`.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ad_demo.hpp"
#include "compare.hpp"
#include "config_reference.hpp"
#include "exit_codes.hpp"
#include "mpc_command.hpp"
#include "solve_command.hpp"
#include "stride/strategies/registry.hpp"
#include "study.hpp"

namespace {

/// CLI11's PositiveNumber and NonNegativeNumber name their bound in full ("not in range
/// 0.000000 to 17976931348623157...", 309 digits): the same checks, said in a line.
CLI::Validator number_check(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool parsed = end != text.c_str() && *end == '\0';
        if (parsed && std::isfinite(v) && (v > 0 || (zero_allowed && v == 0))) return std::string();
        return "value " + text + ": allowed: a finite number " + (zero_allowed ? ">= 0" : "> 0");
      },
      zero_allowed ? "NONNEGATIVE" : "POSITIVE");
}

}  // namespace

int main(int argc, char** argv) {
  // MUMPS allocates and frees its workspace on every factorization; served by mmap, each block
  // came back as fresh zeroed pages. Kept in the heap (docs/experiments.md: MUMPS).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  CLI::App app{
      "stride: trajectory optimisation of multibody systems through contact.\n"
      "Configuration: YAML files and --set key=value; every key with its default in docs/config.md "
      "(stride config-reference prints it; stride solve --print-config shows a run's)."};
  app.set_version_flag("--version", std::string("stride ") + STRIDE_VERSION);
  app.require_subcommand(1);

  stride::apps::AdDemoOptions demo;
  CLI::App* ad_demo = app.add_subcommand(
      "ad-demo",
      "Derivatives of the PRR benchmark NLP: checked against finite differences and timed");
  ad_demo->add_option("--stages", demo.stages, "number of stages N")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  ad_demo->add_option("--threads", demo.threads, "threads across stages")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  ad_demo->add_option("--repeat", demo.repeat, "calls per timing batch")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  ad_demo->add_option("--seed", demo.seed, "seed of the random evaluation point")
      ->capture_default_str();
  ad_demo->add_option("--out", demo.out, "output directory")->capture_default_str();

  stride::apps::SolveCommandOptions solve;
  CLI::App* solve_cmd = app.add_subcommand(
      "solve", "Solve the problem (default: the spec's reference problem) and write its results");
  solve_cmd->add_option("config", solve.config, "YAML configuration file")
      ->check(CLI::ExistingFile);
  solve_cmd
      ->add_option("--set", solve.sets,
                   "override a key, e.g. --set problem.N=100 (keys: stride config-reference)")
      ->type_name("KEY=VALUE");
  solve_cmd->add_option("--out", solve.out, "output directory")->capture_default_str();
  solve_cmd->add_flag("--quiet", solve.quiet, "no per-iteration progress lines");
  solve_cmd
      ->add_option("--report-every", solve.report_every_s,
                   "with --quiet: every this many seconds of a long solve, a line saying where "
                   "it is (stage, iteration, restoration phase); 0: never")
      ->check(number_check(true))
      ->capture_default_str();
  bool no_pictures = false;
  solve_cmd->add_flag("--no-pictures", no_pictures,
                      "skip trajectory.png and frames.png (the CSVs and animation.html stay)");
  solve_cmd->add_flag("--print-config", solve.print_config,
                      "print the effective configuration (the file and every --set applied) as "
                      "YAML and exit; every key is in docs/config.md");
  solve_cmd->add_option("--strategy", solve.strategy, stride::strategies::strategy_help_text())
      ->check(CLI::IsMember(stride::strategies::strategy_names()));

  stride::apps::MpcCommandOptions mpc;
  CLI::App* mpc_cmd = app.add_subcommand(
      "mpc",
      "Drive the task on a simulated plant by model predictive control (the mpc section of the "
      "configuration), against the offline optimum replayed open loop");
  mpc_cmd->add_option("config", mpc.config, "YAML configuration file")->check(CLI::ExistingFile);
  mpc_cmd
      ->add_option("--set", mpc.sets,
                   "override a key, e.g. --set mpc.plant.mass_scale=1.2 (keys: stride "
                   "config-reference)")
      ->type_name("KEY=VALUE");
  mpc_cmd->add_option("--out", mpc.out, "output directory")->capture_default_str();
  mpc_cmd->add_flag("--quiet", mpc.quiet, "no progress line per second of simulated time");
  bool mpc_no_pictures = false;
  mpc_cmd->add_flag("--no-pictures", mpc_no_pictures, "skip mpc.png");
  mpc_cmd->add_flag("--print-config", mpc.print_config,
                    "print the effective configuration, the mpc section included, and exit");

  stride::apps::SolveCommandOptions check;
  check.out.clear();
  CLI::App* check_cmd = app.add_subcommand(
      "check-derivatives",
      "Compare the NLP's derivatives with finite differences at the initial and a random point");
  check_cmd->add_option("config", check.config, "YAML configuration file")
      ->check(CLI::ExistingFile);
  check_cmd->add_option("--set", check.sets, "override a key (keys: stride config-reference)")
      ->type_name("KEY=VALUE");

  stride::apps::StudyOptions study;
  CLI::App* study_cmd = app.add_subcommand(
      "study", "The paper's computational study (Tables 2-6) or a grid of one's own");
  study_cmd->add_option("--grid", study.grid, "paper, or a YAML grid file")->capture_default_str();
  study_cmd->add_option("--out", study.out, "output directory")->capture_default_str();
  study_cmd
      ->add_option("--jobs", study.jobs,
                   "solves at a time (default: the number of cores); concurrent solves slow "
                   "each other by up to a third, so use 1 when the timings are the point")
      ->check(CLI::Range(0, 1024));
  study_cmd->add_option("--shard", study.shard, "run the i-th of n deterministic slices, i/n")
      ->check([](const std::string& v) {
        // Given but empty would otherwise mean "no shard": every cell.
        return v.empty() ? std::string("i/n with 1 <= i <= n, e.g. 2/4; got an empty value")
                         : std::string();
      });
  study_cmd
      ->add_option("--repeat", study.repeat,
                   "solve each cell this many times and report its median-CPU run")
      ->capture_default_str();
  study_cmd
      ->add_option("--set", study.sets,
                   "override a key of the base problem (keys: stride config-reference)")
      ->type_name("KEY=VALUE");
  study_cmd
      ->add_option("--ensemble", study.ensemble.instances,
                   "solve each cell on this many instances, the parameter moved by k times the "
                   "scale (relative), k = 0..K-1, and report their median, 90th percentile and "
                   "worst (default: the grid file's, or 1)")
      ->check(CLI::Range(1, stride::apps::Ensemble::kMaxInstances));
  study_cmd
      ->add_option("--ensemble-scale", study.ensemble.scale,
                   "the ensemble's relative perturbation step (default 1e-12)")
      ->check(number_check(false));
  study_cmd->add_option("--ensemble-parameter", study.ensemble.parameter,
                        "the key the ensemble perturbs (default problem.slope)");
  study_cmd
      ->add_option("--backends", study.backends,
                   "a backend axis: every cell on each of these (ipopt, ceres, slsqp), each "
                   "cell's every stage on it alone (over the grid file's backends)")
      ->delimiter(',');
  study_cmd->add_flag("--cell-pictures", study.cell_pictures,
                      "draw trajectory.png and frames.png of every cell (off: a plotting process "
                      "beside the solves would disturb their timings)");
  std::vector<std::string> merge_dirs;
  std::string merge_out = "out/study-merged";
  CLI::App* merge_cmd = study_cmd->add_subcommand("merge", "Join shard outputs into one report");
  merge_cmd->add_option("dirs", merge_dirs, "study output directories")->required();
  merge_cmd->add_option("--out", merge_out, "output directory")->capture_default_str();

  stride::apps::CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare",
      "The same NLP instances, from the same starts, through every solver (Ipopt, SLSQP, Ceres): "
      "a suite file's, or one configuration's at several sizes");
  CLI::Option* compare_config =
      compare_cmd->add_option("config", compare.config, "YAML configuration file")
          ->check(CLI::ExistingFile);
  CLI::Option* compare_suite =
      compare_cmd->add_option("--suite", compare.suite,
                              "a suite file: models, N, starts, ensemble, solvers, time_limit "
                              "(bench/suites/solvers.yaml)");
  compare_cmd
      ->add_option("--set", compare.sets,
                   "override a key, problem or solver options (keys: stride config-reference)")
      ->type_name("KEY=VALUE");
  compare_cmd->add_option("--out", compare.out, "output directory")->capture_default_str();
  CLI::Option* compare_sizes = compare_cmd->add_option("--sizes", compare.sizes, "grid sizes N")
                                   ->delimiter(',')
                                   ->check(CLI::Range(2, 100000))
                                   ->capture_default_str();
  CLI::Option* compare_backends =
      compare_cmd
          ->add_option("--backends", compare.backends,
                       "solvers: ipopt, ipopt-mumps, ipopt-lbfgs, slsqp, ceres, slsqp-plain, "
                       "ceres-plain")
          ->delimiter(',')
          ->capture_default_str();
  CLI::Option* compare_starts =
      compare_cmd
          ->add_option("--starts", compare.starts,
                       "naive, relaxed, near_kappa, near_coarse, near_distance, near_T, "
                       "near_gravity")
          ->delimiter(',')
          ->capture_default_str();
  CLI::Option* compare_strategies =
      compare_cmd
          ->add_option("--strategies", compare.strategies,
                       "strategies each backend also runs from the naive guess, as entrants "
                       "<backend>-<strategy>: " +
                           stride::strategies::strategy_names_text() +
                           " (single: the plain solver)")
          ->delimiter(',')
          ->capture_default_str();
  CLI::Option* compare_ensemble =
      compare_cmd->add_option("--ensemble", compare.ensemble, "instances per size (slope moved)")
          ->check(CLI::Range(1, 1000))
          ->capture_default_str();
  for (CLI::Option* o : {compare_config, compare_sizes, compare_backends, compare_starts,
                         compare_ensemble, compare_strategies}) {
    compare_suite->excludes(o);
  }
  CLI::Option* compare_time_limit =
      compare_cmd
          ->add_option("--time-limit", compare.time_limit, "seconds per solve (over a suite's)")
          ->check(number_check(false))
          ->capture_default_str();
  compare_cmd->add_flag("--quiet", compare.quiet, "no line per finished solve");

  CLI::App* reference_cmd =
      app.add_subcommand("config-reference",
                         "Print every configuration key with its type, default and meaning "
                         "(docs/config.md is this output)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return stride::apps::exit_status(code == 0 ? stride::apps::ExitCode::kDone
                                               : stride::apps::ExitCode::kBadInput);
  }
  solve.pictures = !no_pictures;
  mpc.pictures = !mpc_no_pictures;
  compare.time_limit_given = compare_time_limit->count() > 0;
  return stride::apps::run_guarded([&] {
    if (*ad_demo) return stride::apps::run_ad_demo(demo);
    if (*reference_cmd) {
      std::fputs(stride::apps::config_reference_markdown().c_str(), stdout);
      return stride::apps::exit_status(stride::apps::ExitCode::kDone);
    }
    if (*solve_cmd) return stride::apps::run_solve(solve);
    if (*check_cmd) return stride::apps::run_check_derivatives(check);
    if (*mpc_cmd) return stride::apps::run_mpc_command(mpc);
    if (*compare_cmd) return stride::apps::run_compare(compare);
    if (*merge_cmd) return stride::apps::run_study_merge(merge_dirs, merge_out);
    if (*study_cmd) return stride::apps::run_study(study);
    return stride::apps::exit_status(stride::apps::ExitCode::kDone);
  });
}
