// The `stride` command: `solve` (the paper's reference problem by default), `study`, `compare`,
// `mpc`, `check-derivatives`, `ad-demo`, `config-reference`; each command's options and run are
// its own file's (command_line.hpp).

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "exit_codes.hpp"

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

  namespace apps = stride::apps;
  // In the order `stride --help` lists them.
  const std::vector<apps::Command> commands{
      apps::add_ad_demo_command(app),
      apps::add_solve_command(app),
      apps::add_mpc_command(app),
      apps::add_check_derivatives_command(app),
      apps::add_study_command(app),
      apps::add_compare_command(app),
      apps::add_config_reference_command(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return apps::exit_status(code == 0 ? apps::ExitCode::kDone : apps::ExitCode::kBadInput);
  }
  return apps::run_guarded([&] {
    for (const apps::Command& c : commands) {
      if (*c.cli) return c.run();
    }
    return apps::exit_status(apps::ExitCode::kDone);
  });
}
