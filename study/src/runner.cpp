#include "stride/study/runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "stride/io/interrupt.hpp"
#include "stride/study/results.hpp"

extern char** environ;

namespace stride::study {

using config::num;
using config::RunConfig;
using io::StopOnSigint;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The `stride solve` command line of instance k of a cell, writing into `dir`.
std::vector<std::string> cell_args(const Cell& c, const Grid& g, const RunConfig& base, int k,
                                   const fs::path& dir, bool pictures) {
  std::vector<std::string> a{"solve", "--quiet", "--out", dir.string()};
  if (!pictures) a.push_back("--no-pictures");
  for (const auto& s : instance_sets(c, g, base, k)) a.insert(a.end(), {"--set", s});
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

PoolResult run_cells(const std::string& exe, const std::vector<Cell>& cells, const Grid& grid,
                     const RunConfig& base, int repeat, int jobs, const fs::path& cells_dir,
                     bool pictures) {
  // One job per run of an instance of a cell, run-major, then instance-major: the R runs of a
  // cell are spread over the whole study, so a spell of machine load cannot hit all of them
  // (what the median is for), and so are the instances of a cell.
  const std::size_t instances = static_cast<std::size_t>(grid.ensemble.instances);
  const std::size_t total = cells.size() * instances * static_cast<std::size_t>(repeat);
  const auto job_cell = [&](std::size_t job) -> const Cell& { return cells[job % cells.size()]; };
  const auto job_instance = [&](std::size_t job) {
    return static_cast<int>(job / cells.size() % instances);
  };
  const auto job_run = [&](std::size_t job) {
    return static_cast<int>(job / (cells.size() * instances));
  };
  const auto job_dir = [&](std::size_t job) {
    return run_dir(cells_dir, job_cell(job), job_run(job), job_instance(job));
  };
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0, stopped = 0;
  bool forwarded = false;
  while (done + stopped < total && !(StopOnSigint::requested() && running.empty())) {
    while (!StopOnSigint::requested() && next < total && static_cast<int>(running.size()) < jobs) {
      const Cell& c = job_cell(next);
      const fs::path dir = job_dir(next);
      const fs::path log = dir.string() + ".log";
      const pid_t pid =
          spawn(exe, cell_args(c, grid, base, job_instance(next), dir, pictures), log);
      if (pid < 0) {
        std::fprintf(stderr, "stride study: could not start a solve for %s\n", c.id.c_str());
        stop_and_reap(running);
        return {PoolResult::kSpawnFailed, done, total, stopped};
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
    const fs::path dir = job_dir(job);
    running.erase(it);
    // Reaped after the stop: it was cut short (its last iterate written), not finished.
    if (StopOnSigint::requested()) {
      ++stopped;
      continue;
    }
    ++done;
    const json r = cell_result(c, dir);
    const int width = 30, filled = static_cast<int>(width * done / total);
    std::printf("[%s%s] %3zu/%zu %-24s %s %s\n", std::string(filled, '#').c_str(),
                std::string(width - filled, '.').c_str(), done, total,
                dir.filename().string().c_str(),
                r.contains("cpu_s") ? (num(r["cpu_s"].get<double>(), 4) + " s cpu").c_str() : "",
                r["status"].get<std::string>().c_str());
    std::fflush(stdout);
  }
  return {StopOnSigint::requested() ? PoolResult::kInterrupted : PoolResult::kDone, done, total,
          stopped};
}

}  // namespace stride::study
