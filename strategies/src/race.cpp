#include "stride/strategies/race.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace stride::strategies {

double race_iteration_work(int N, int target_N) {
  constexpr double kFixedIntervals = 30;  // an iteration's fixed cost, in intervals' worth
  return (N + kFixedIntervals) / (target_N + kFixedIntervals);
}

double RaceResult::cpu_s() const {
  double t = 0;
  for (const auto& e : entrants) t += e.result.cpu_s();
  return t;
}

namespace {

/// One entrant's standing. `work` and `converged_work` are read by the other entrants' threads,
/// under the race's mutex; `weight` only by the entrant's own.
struct Track {
  double work = 0;
  double weight = 1;
  std::optional<double> converged_work;
  std::atomic<bool> stop{false};
  bool stopped_by_race = false;
};

bool user_stopped(const StrategyResult& r) {
  return !r.stages.empty() && r.stages.back().result.status == backends::SolveStatus::kInterrupted;
}

/// The converged entrant with the least work (ties: the first); else the one whose last solve
/// ended closest to feasible, among those not stopped; else the first.
std::size_t pick_winner(const RaceResult& r) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < r.entrants.size(); ++i) {
    if (r.entrants[i].result.converged() && (!best || r.entrants[i].work < r.entrants[*best].work))
      best = i;
  }
  if (best) return *best;
  for (std::size_t i = 0; i < r.entrants.size(); ++i) {
    const StrategyResult& s = r.entrants[i].result;
    if (s.stages.empty() || user_stopped(s)) continue;
    const auto violation = [&](std::size_t k) {
      return r.entrants[k].result.answer().result.constraint_violation;
    };
    if (!best || violation(i) < violation(*best)) best = i;
  }
  return best.value_or(0);
}

}  // namespace

RaceResult race(const std::vector<RaceEntry>& entries, int target_N,
                const std::function<std::unique_ptr<backends::Solver>()>& make_solver,
                const backends::SolveOptions& options, const RaceCallbacks& callbacks) {
  const std::size_t n = entries.size();
  if (n == 0) throw std::invalid_argument("race: no entries");
  if (target_N < 1) throw std::invalid_argument("race: target_N must be at least 1");
  std::vector<std::unique_ptr<backends::Solver>> solvers;
  for (std::size_t i = 0; i < n; ++i) {
    solvers.push_back(make_solver());
    if (!solvers.back()) throw std::invalid_argument("race: make_solver gave no solver");
  }
  RaceResult out;
  out.entrants.resize(n);
  std::vector<Track> tracks(n);
  std::vector<std::exception_ptr> errors(n);
  std::mutex mutex;
  const std::atomic<bool>* user_stop = options.stop;
  // The budget left now, which each entrant gets on its own thread's clock.
  const std::optional<double> budget_left =
      options.cpu_deadline_s
          ? std::optional<double>(*options.cpu_deadline_s - backends::thread_cpu_seconds())
          : std::nullopt;

  // Under the mutex: whether entrant i can no longer win.
  const auto beaten = [&](std::size_t i) {
    for (std::size_t j = 0; j < n; ++j) {
      const std::optional<double>& w = tracks[j].converged_work;
      if (j != i && w && (*w < tracks[i].work || (*w == tracks[i].work && j < i))) return true;
    }
    return false;
  };
  const auto run_one = [&](std::size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    Track& track = tracks[i];
    backends::SolveOptions o = options;
    if (budget_left) o.cpu_deadline_s = backends::thread_cpu_seconds() + *budget_left;
    // One per entrant: a shared one would be filled in an order that depends on the threads.
    o.analysis_cache = backends::make_analysis_cache();
    o.stop = &track.stop;
    o.on_iteration = [&, i](const backends::IterationInfo& info) {
      const std::lock_guard<std::mutex> lock(mutex);
      track.work += track.weight;
      if (callbacks.on_iteration) callbacks.on_iteration(i, info);
      if (user_stop && user_stop->load()) {
        track.stop = true;
      } else if (beaten(i)) {
        track.stop = true;
        track.stopped_by_race = true;
      }
    };
    const auto on_stage_start = [&, i](const Stage& st) {
      const std::lock_guard<std::mutex> lock(mutex);
      track.weight = race_iteration_work(st.config.N, target_N);
      if (callbacks.on_stage_start) callbacks.on_stage_start(i, st);
    };
    try {
      StrategyResult r = entries[i].run(*solvers[i], o, on_stage_start);
      const std::lock_guard<std::mutex> lock(mutex);
      if (r.converged()) track.converged_work = track.work;
      out.entrants[i].result = std::move(r);
    } catch (...) {
      errors[i] = std::current_exception();
      const std::lock_guard<std::mutex> lock(mutex);
      for (Track& t : tracks) t.stop = true;  // the race is void: end it soon
    }
    out.entrants[i].wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  // A solver that cannot run beside another runs the entrants one after another: each later one
  // is stopped once its work passes an earlier converged one's, so the winner is the same.
  bool concurrent = true;
  for (const auto& s : solvers) concurrent = concurrent && s->concurrent_solves(options);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  const auto stop_and_join = [&] {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      for (Track& t : tracks) t.stop = true;
    }
    for (std::thread& t : threads) t.join();
  };
  if (concurrent) {
    try {
      for (std::size_t i = 1; i < n; ++i) threads.emplace_back(run_one, i);
    } catch (...) {  // no thread to be had: end those started, then say so
      stop_and_join();
      throw;
    }
  }
  run_one(0);
  for (std::thread& t : threads) t.join();
  if (!concurrent) {
    for (std::size_t i = 1; i < n; ++i) run_one(i);
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  for (std::size_t i = 0; i < n; ++i) {
    out.entrants[i].name = entries[i].name;
    out.entrants[i].work = tracks[i].work;
    out.entrants[i].stopped = tracks[i].stopped_by_race;
  }
  out.concurrent = concurrent;
  out.winner = pick_winner(out);
  return out;
}

StrategyResult run_kappa4(const problem::ProblemConfig& target, backends::Solver& solver,
                          WarmStartMode mode, const backends::SolveOptions& options,
                          const std::function<void(const Stage&)>& on_stage_start,
                          const StartPoint* first_start) {
  std::vector<Stage> stages = auto_schedule(target, options, 4);
  for (Stage& st : stages) st.label = "kappa4-" + st.label;
  return run_continuation(stages, solver, mode, first_start, on_stage_start);
}

RaceResult run_race(const problem::ProblemConfig& target,
                    const std::function<std::unique_ptr<backends::Solver>()>& make_solver,
                    WarmStartMode mode, const backends::SolveOptions& options,
                    const RaceCallbacks& callbacks, const StartPoint* first_start) {
  using Announce = std::function<void(const Stage&)>;
  const std::vector<RaceEntry> entries{
      {"auto",
       [&](backends::Solver& s, const backends::SolveOptions& o, const Announce& announce) {
         return run_auto(target, s, mode, o, announce, first_start);
       }},
      {"kappa4",
       [&](backends::Solver& s, const backends::SolveOptions& o, const Announce& announce) {
         return run_kappa4(target, s, mode, o, announce, first_start);
       }}};
  return race(entries, target.N, make_solver, options, callbacks);
}

}  // namespace stride::strategies
