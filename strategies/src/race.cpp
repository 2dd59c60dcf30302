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

/// A race under way: the entrants' solvers and standings, shared by their threads.
class Race {
 public:
  Race(const std::vector<RaceEntry>& entries, int target_N,
       const std::function<std::unique_ptr<backends::Solver>()>& make_solver,
       const backends::SolveOptions& options, const RaceCallbacks& callbacks)
      : entries_(entries),
        target_N_(target_N),
        options_(options),
        callbacks_(callbacks),
        tracks_(entries.size()),
        errors_(entries.size()),
        // The budget left now, which each entrant gets on its own thread's clock.
        budget_left_(options.cpu_deadline_s ? std::optional<double>(*options.cpu_deadline_s -
                                                                    backends::thread_cpu_seconds())
                                            : std::nullopt) {
    for (std::size_t i = 0; i < entries.size(); ++i) {
      solvers_.push_back(make_solver());
      if (!solvers_.back()) throw std::invalid_argument("race: make_solver gave no solver");
    }
    out_.entrants.resize(entries.size());
  }

  /// Every entrant, on threads of their own when every solver allows it.
  RaceResult run() {
    const std::size_t n = entries_.size();
    // A solver that cannot run beside another runs the entrants one after another: each later
    // one is stopped once its work passes an earlier converged one's, so the winner is the same.
    bool concurrent = true;
    for (const auto& s : solvers_) concurrent = concurrent && s->concurrent_solves(options_);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> threads;
    if (concurrent) {
      try {
        for (std::size_t i = 1; i < n; ++i) threads.emplace_back([this, i] { run_one(i); });
      } catch (...) {  // no thread to be had: end those started, then say so
        stop_all();
        for (std::thread& t : threads) t.join();
        throw;
      }
    }
    run_one(0);
    for (std::thread& t : threads) t.join();
    if (!concurrent) {
      for (std::size_t i = 1; i < n; ++i) run_one(i);
    }
    out_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const std::exception_ptr& e : errors_) {
      if (e) std::rethrow_exception(e);
    }
    for (std::size_t i = 0; i < n; ++i) {
      out_.entrants[i].name = entries_[i].name;
      out_.entrants[i].work = tracks_[i].work;
      out_.entrants[i].stopped = tracks_[i].stopped_by_race;
    }
    out_.concurrent = concurrent;
    out_.winner = pick_winner(out_);
    return std::move(out_);
  }

 private:
  /// Under the mutex: whether entrant i can no longer win.
  bool beaten(std::size_t i) const {
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
      const std::optional<double>& w = tracks_[j].converged_work;
      if (j != i && w && (*w < tracks_[i].work || (*w == tracks_[i].work && j < i))) return true;
    }
    return false;
  }

  void stop_all() {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (Track& t : tracks_) t.stop = true;
  }

  /// Entrant i's options: its own clock's budget, its own analysis cache, its own stop, and an
  /// iteration callback that counts its work and stops it once beaten.
  backends::SolveOptions options_of(std::size_t i) {
    Track& track = tracks_[i];
    backends::SolveOptions o = options_;
    if (budget_left_) o.cpu_deadline_s = backends::thread_cpu_seconds() + *budget_left_;
    // One per entrant: a shared one would be filled in an order that depends on the threads.
    o.analysis_cache = backends::make_analysis_cache();
    o.stop = &track.stop;
    o.on_iteration = [this, i](const backends::IterationInfo& info) {
      const std::lock_guard<std::mutex> lock(mutex_);
      Track& t = tracks_[i];
      t.work += t.weight;
      if (callbacks_.on_iteration) callbacks_.on_iteration(i, info);
      if (options_.stop && options_.stop->load()) {
        t.stop = true;
      } else if (beaten(i)) {
        t.stop = true;
        t.stopped_by_race = true;
      }
    };
    return o;
  }

  void run_one(std::size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    Track& track = tracks_[i];
    const backends::SolveOptions o = options_of(i);
    const auto on_stage_start = [this, i](const Stage& st) {
      const std::lock_guard<std::mutex> lock(mutex_);
      tracks_[i].weight = race_iteration_work(st.config.N, target_N_);
      if (callbacks_.on_stage_start) callbacks_.on_stage_start(i, st);
    };
    try {
      StrategyResult r = entries_[i].run(*solvers_[i], o, on_stage_start);
      const std::lock_guard<std::mutex> lock(mutex_);
      if (r.converged()) track.converged_work = track.work;
      out_.entrants[i].result = std::move(r);
    } catch (...) {
      errors_[i] = std::current_exception();
      stop_all();  // the race is void: end it soon
    }
    out_.entrants[i].wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  const std::vector<RaceEntry>& entries_;
  const int target_N_;
  const backends::SolveOptions& options_;
  const RaceCallbacks& callbacks_;
  std::vector<std::unique_ptr<backends::Solver>> solvers_;
  std::vector<Track> tracks_;
  std::vector<std::exception_ptr> errors_;
  std::mutex mutex_;
  const std::optional<double> budget_left_;
  RaceResult out_;
};

}  // namespace

RaceResult race(const std::vector<RaceEntry>& entries, int target_N,
                const std::function<std::unique_ptr<backends::Solver>()>& make_solver,
                const backends::SolveOptions& options, const RaceCallbacks& callbacks) {
  if (entries.empty()) throw std::invalid_argument("race: no entries");
  if (target_N < 1) throw std::invalid_argument("race: target_N must be at least 1");
  return Race(entries, target_N, make_solver, options, callbacks).run();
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
