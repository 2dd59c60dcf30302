#include "reference_replanner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "stride/problem/collocation_nlp.hpp"
#include "stride/strategies/grid_transfer.hpp"

namespace stride::mpc {

struct ReferenceReplanner::Job {
  struct Outcome {
    backends::SolveResult result;
    double wall_s = 0;
  };
  double measured_at = 0;
  problem::Layout layout;
  std::future<Outcome> outcome;
};

ReferenceReplanner::ReferenceReplanner(const problem::ProblemConfig& task, const MpcOptions& o,
                                       std::string backend, const backends::SolveOptions& base)
    : task_(task), o_(o), backend_(std::move(backend)), base_(base) {
  // Nothing reported from the re-plan's thread: the caller's callbacks are not made for it.
  base_.on_iteration = nullptr;
  base_.on_kkt_matrix = nullptr;
  base_.solver_log = false;
  // A budget on the calling thread's CPU clock means nothing on the re-plan's thread; a re-plan
  // is bounded by its iteration cap.
  base_.cpu_deadline_s.reset();
}

ReferenceReplanner::~ReferenceReplanner() {
  if (job_ && job_->outcome.valid()) job_->outcome.wait();
}

bool ReferenceReplanner::starts_at(double t) const {
  // Taken one period on, it must still be what a receding horizon ends on.
  return o_.replan_period > 0 && t >= o_.replan_period - kSameTime &&
         t + o_.replan_period + o_.horizon < task_.T - kSameTime;
}

bool ReferenceReplanner::running() const { return job_ != nullptr; }

void ReferenceReplanner::start(double t, std::span<const double> q, std::span<const double> qd,
                               const Plan& applied, const Plan& reference,
                               const std::vector<double>& disturbance) {
  problem::ProblemConfig c = task_;
  const double step = task_.T / task_.N;
  c.T = task_.T - t;
  c.N = std::max(2, static_cast<int>(std::lround(c.T / step)));
  c.q_final = task_.final_configuration();  // the task's, not one from the new initial state
  for (std::size_t i = 0; i < q.size(); ++i) {
    c.q_initial[i] = std::clamp(q[i], task_.q_lower[i], task_.q_upper[i]);
    c.qd_initial[i] = std::clamp(qd[i], -task_.qd_max[i], task_.qd_max[i]);
  }
  if (!disturbance.empty()) c.generalized_force = disturbance;

  const problem::Layout layout(c);
  const Horizon horizon{t, c.T};
  // The plan in force up to its horizon's end, which is on the reference's state there, and the
  // reference after it: a start nearly feasible from the measured state.
  auto start =
      std::make_shared<backends::WarmStart>(moved_onto(applied, reference, c, layout, horizon));
  backends::SolveOptions so = base_;
  so.warm_start_near_solution = true;
  so.initial_barrier = o_.initial_barrier;
  so.iteration_cap = o_.replan_max_iterations;
  so.analysis_cache = backends::make_analysis_cache();

  job_ = std::make_unique<Job>(Job{t, layout, {}});
  job_->outcome = std::async(std::launch::async, [c, start, so, backend = backend_]() mutable {
    const auto t0 = std::chrono::steady_clock::now();
    problem::CollocationNlp nlp(c);
    std::unique_ptr<backends::Solver> solver = backends::make_solver(backend);
    so.warm_start = start.get();
    Job::Outcome out;
    out.result = solver->solve(nlp, so);
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  });
}

std::optional<ReplanLog> ReferenceReplanner::take(double t, std::optional<Plan>& plan) {
  plan.reset();
  if (!job_ || t < job_->measured_at + o_.replan_period - kSameTime) return std::nullopt;
  const Job::Outcome out = job_->outcome.get();
  ReplanLog log;
  log.measured_at = job_->measured_at;
  log.taken_at = t;
  log.intervals = static_cast<int>(job_->layout.intervals());
  log.iterations = out.result.iterations;
  log.status = out.result.status;
  log.wall_s = out.wall_s;
  const backends::SolveResult& r = out.result;
  log.used = r.converged() && r.x.size() == job_->layout.num_variables() &&
             std::all_of(r.x.begin(), r.x.end(), [](double v) { return std::isfinite(v); });
  if (log.used) {
    const double length = task_.T - job_->measured_at;
    plan.emplace(
        Plan{job_->layout, r.x, r.lambda, r.z_lower, r.z_upper, {job_->measured_at, length}});
  }
  job_.reset();
  return log;
}

}  // namespace stride::mpc
