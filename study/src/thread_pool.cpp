// The in-process pool: every solve on a thread of this process.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <fstream>
#include <mutex>
#include <thread>

#include "cell_pool.hpp"
#include "stride/io/solve_run.hpp"

namespace stride::study {
namespace {

namespace fs = std::filesystem;

/// One job's solve into its directory. What `stride solve` would have said of a solve it could
/// not run goes to `<dir>.log`, as the process pool's log holds it; the cell then reads as
/// missing.
void solve_job(const JobOrder& jobs, std::size_t job, const RunnerOptions& o) {
  const fs::path dir = jobs.dir(job);
  std::string failure;
  try {
    const config::RunConfig rc = config::load_run_config("", jobs.sets(job));
    const io::SolveInto done = io::solve_into(rc, dir, {.stop = o.stop, .pictures = o.pictures});
    if (!done.written) failure = done.run.result.answer().result.message;
  } catch (const std::exception& e) {  // a cell that cannot run must not end the study
    failure = e.what();
  }
  if (!failure.empty()) std::ofstream(dir.string() + ".log") << "stride solve: " << failure << "\n";
}

}  // namespace

PoolResult run_threads(const JobOrder& jobs, const RunnerOptions& o) {
  const std::size_t total = jobs.total();
  std::mutex mutex;  // guards the counts and on_done
  std::size_t next = 0, done = 0, stopped = 0;
  const auto work = [&] {
    for (;;) {
      std::size_t job = 0;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        if (next == total || stop_asked(o)) return;
        job = next++;
      }
      solve_job(jobs, job, o);
      const std::lock_guard<std::mutex> lock(mutex);
      if (stop_asked(o)) {  // ended by the stop: cut short, not finished
        ++stopped;
        continue;
      }
      ++done;
      if (o.on_done) o.on_done({jobs.cell(job), jobs.dir(job), done, total});
    }
  };
  const int threads = std::max(1, std::min<int>(o.jobs, static_cast<int>(total)));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return {stop_asked(o) ? PoolResult::kInterrupted : PoolResult::kDone, done, total, stopped};
}

}  // namespace stride::study
