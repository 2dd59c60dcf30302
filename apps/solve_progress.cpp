#include "solve_progress.hpp"

#include <cmath>
#include <cstdio>

#include "stride/problem/transcription.hpp"

namespace stride::apps {

using config::RunConfig;

namespace {

/// The solver's name as people write it, for the progress lines.
std::string backend_label(const std::string& backend) {
  for (const backends::BackendInfo& b : backends::backend_table()) {
    if (b.name == backend) return b.display_name;
  }
  return backend;
}

}  // namespace

void print_iteration(const backends::IterationInfo& i) {
  if (i.iteration % 20 == 0) {
    std::printf("%5s %14s %10s %10s %7s %10s %7s\n", "iter", "objective", "inf_pr", "inf_du",
                "lg(mu)", "alpha_pr", "lg(rg)");
  }
  char reg[16] = "-";
  if (i.regularization > 0) std::snprintf(reg, sizeof reg, "%.1f", std::log10(i.regularization));
  std::printf("%4d%s %14.7e %10.3e %10.3e %7.2f %10.3e %7s\n", i.iteration,
              i.restoration ? "r" : " ", i.objective, i.primal_infeasibility, i.dual_infeasibility,
              std::log10(i.mu), i.step_primal, reg);
  std::fflush(stdout);
}

/// With --quiet, says where a long solve is, every `every_s` seconds of a stage: which stage,
/// which iteration, and whether the solver is in its restoration phase (and how many of the
/// stage's iterations were spent there). Why: a solve can take 10x its median on a nearby
/// instance, and a silent one looks hung.
void LongRunReport::start(const std::string& label) {
  label_ = label;
  t0_ = std::chrono::steady_clock::now();
  next_s_ = every_s_;
  restoration_ = 0;
}

void LongRunReport::operator()(const backends::IterationInfo& i) {
  restoration_ += i.restoration;
  if (every_s_ <= 0) return;
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  if (t < next_s_) return;
  while (next_s_ <= t) next_s_ += every_s_;
  std::printf(
      "stride solve [%s]: still running after %.1f s: iteration %d, %s (%d of this stage's "
      "iterations in it), primal infeasibility %.2e, objective %.7g\n",
      label_.c_str(), t, i.iteration,
      i.restoration ? "in the restoration phase" : "not in the restoration phase", restoration_,
      i.primal_infeasibility, i.objective);
  std::fflush(stdout);
}

void print_stage(const std::string& prefix, const strategies::Stage& st) {
  const problem::Layout sizes_only(st.config);  // sizes without recording tapes
  std::printf(
      "stride solve [%s%s]: N = %d, T = %g s, slope = %.6g rad, kappa = %g, vhat = %g;"
      " %zu variables, %zu constraints\n",
      prefix.c_str(), st.label.c_str(), st.config.N, st.config.T, st.config.slope,
      st.config.contact.kappa, st.config.contact.vhat, sizes_only.num_variables(),
      sizes_only.num_constraints());
}

void print_results(const RunConfig& rc, const strategies::StrategyResult& sr,
                   const strategies::RaceResult* race, const std::string& out) {
  for (const auto& st : sr.stages) {
    const auto& sres = st.result;
    std::printf(
        "stride solve [%s]: %s (%s) after %d iterations: objective %.8g, constraint "
        "violation %.2e; wall %.2f s (evaluations %.3f s, %s %.2f s), cpu %.2f s\n",
        st.label.c_str(), std::string(backends::status_name(sres.status)).c_str(),
        sres.message.c_str(), sres.iterations, sres.objective, sres.constraint_violation,
        sres.timings.wall_s, sres.timings.eval_wall_s(), backend_label(sres.backend).c_str(),
        sres.timings.solver_wall_s(), sres.timings.cpu_s);
  }
  if (race) {
    for (const auto& e : race->entrants) {
      std::printf(
          "stride solve: race entrant %s: %s after %zu solves, %d iterations (work %.1f), "
          "%.2f s wall, %.2f s cpu%s\n",
          e.name.c_str(), e.result.converged() ? "converged" : "not converged",
          e.result.stages.size(), e.result.iterations(), e.work, e.wall_s, e.result.cpu_s(),
          e.stopped ? " (stopped: beaten)" : "");
    }
    // A race that no entrant finished (stopped, or both failed) has no winner to name.
    std::printf("stride solve: %s %s: %d iterations; the race %.2f s wall, %.2f s cpu%s\n",
                sr.converged() ? "race won by" : "race not won; its best entrant",
                race->won().name.c_str(), sr.iterations(), race->wall_s, race->cpu_s(),
                race->concurrent ? "" : " (in turn: this linear solver cannot run two at once)");
  } else if (sr.stages.size() > 1) {
    std::printf("stride solve: %s strategy, %zu stages: %d iterations, %.2f s wall, %.2f s cpu\n",
                rc.strategy.type.c_str(), sr.stages.size(), sr.iterations(), sr.wall_s(),
                sr.cpu_s());
  }
  if (!sr.answer_note.empty()) std::printf("stride solve: %s\n", sr.answer_note.c_str());
  std::printf("  results in %s\n", out.c_str());
}

}  // namespace stride::apps
