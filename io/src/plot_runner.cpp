#include "stride/io/plot_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "plot_script.hpp"
#include "stride/io/interrupt.hpp"

extern char** environ;

namespace stride::io {

namespace fs = std::filesystem;

namespace {

/// Runs `argv` (argv[0] looked up on PATH) without a shell, so no path is ever parsed as shell
/// text; `quiet` sends its output to /dev/null. Its exit code, or -1 if it could not start.
int run_program(const std::vector<std::string>& args, bool quiet) {
  std::vector<std::string> storage = args;
  std::vector<char*> argv;
  for (auto& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (quiet) {
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
  }
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Runs `script_text` on `dir` with python3 and matplotlib.
std::string run_plot_script(const char* script_text, const fs::path& dir) {
  // STRIDE_PYTHON picks the interpreter (and lets tests simulate a machine without one).
  std::vector<std::string> candidates{"/usr/bin/python3", "python3"};
  if (const char* p = std::getenv("STRIDE_PYTHON")) candidates = {p};
  std::string python;
  for (const std::string& c : candidates) {
    if (run_program({c, "-c", "import matplotlib"}, true) == 0) {
      python = c;
      break;
    }
  }
  if (python.empty()) return "python3 with matplotlib not found (Debian: python3-matplotlib)";
  if (StopOnSigint::requested()) return "interrupted before plotting";
  const fs::path script = dir / ".plot.py";
  // Ctrl-C reaches the whole process group: the plot stops quietly (no KeyboardInterrupt
  // traceback), and stride, which has the signal too, says what was not written.
  std::ofstream(script) << "import signal\nsignal.signal(signal.SIGINT, signal.SIG_DFL)\n"
                        << script_text;
  const int exit_code = run_program({python, script.string(), dir.string()}, false);
  fs::remove(script);
  if (StopOnSigint::requested()) return "interrupted while plotting";
  if (exit_code != 0) return "the plotting script failed (exit " + std::to_string(exit_code) + ")";
  return {};
}

}  // namespace

std::string plot_solution(const fs::path& dir) { return run_plot_script(kPlotScript, dir); }
std::string plot_study(const fs::path& dir) { return run_plot_script(kStudyPlotScript, dir); }
std::string plot_compare(const fs::path& dir) { return run_plot_script(kComparePlotScript, dir); }
std::string plot_mpc(const fs::path& dir) { return run_plot_script(kMpcPlotScript, dir); }

}  // namespace stride::io
