// The process pool: every solve as its own `stride solve` process.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <map>
#include <string>

#include "cell_pool.hpp"

extern char** environ;

namespace stride::study {
namespace {

namespace fs = std::filesystem;

/// The `stride solve` command line of a job, writing into its directory.
std::vector<std::string> solve_args(const JobOrder& jobs, std::size_t job, bool pictures) {
  std::vector<std::string> a{"solve", "--quiet", "--out", jobs.dir(job).string()};
  if (!pictures) a.push_back("--no-pictures");
  for (const auto& s : jobs.sets(job)) a.insert(a.end(), {"--set", s});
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

PoolResult run_processes(const JobOrder& jobs, const RunnerOptions& o) {
  const std::size_t total = jobs.total();
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0, stopped = 0;
  bool forwarded = false;
  while (done + stopped < total && !(stop_asked(o) && running.empty())) {
    while (!stop_asked(o) && next < total && static_cast<int>(running.size()) < o.jobs) {
      const fs::path log = jobs.dir(next).string() + ".log";
      const pid_t pid = spawn(o.exe, solve_args(jobs, next, o.pictures), log);
      if (pid < 0) {
        std::fprintf(stderr, "stride study: could not start a solve for %s\n",
                     jobs.cell(next).id.c_str());
        stop_and_reap(running);
        return {PoolResult::kSpawnFailed, done, total, stopped};
      }
      running[pid] = next++;
    }
    if (stop_asked(o) && !forwarded) {
      // Each solve stops at its next iteration and writes its last iterate; wait for them all.
      for (const auto& kv : running) kill(kv.first, SIGINT);
      forwarded = true;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;  // a stop: handled above
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t job = it->second;
    running.erase(it);
    // Reaped after the stop: it was cut short (its last iterate written), not finished.
    if (stop_asked(o)) {
      ++stopped;
      continue;
    }
    ++done;
    if (o.on_done) o.on_done({jobs.cell(job), jobs.dir(job), done, total});
  }
  return {stop_asked(o) ? PoolResult::kInterrupted : PoolResult::kDone, done, total, stopped};
}

}  // namespace stride::study
