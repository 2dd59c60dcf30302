#include "starts.hpp"

#include <algorithm>
#include <stdexcept>

#include "stride/backends/kkt_check.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/strategies/grid_transfer.hpp"

namespace stride::compare {

using config::RunConfig;

problem::ProblemConfig neighbour_problem(const std::string& kind,
                                         const problem::ProblemConfig& config) {
  problem::ProblemConfig p = config;
  if (kind == "naive") return p;
  if (kind == "relaxed") {
    p.contact.kappa /= 8;
    p.contact.vhat *= 8;
  } else if (kind == "near_kappa") {
    p.contact.kappa /= 2;
  } else if (kind == "near_coarse") {
    p.N = config.N / 2;
  } else if (kind == "near_distance") {
    // 5 % more travel, whether the configuration gives it as `distance` or as q_final.
    const std::size_t j = config.travel_joint;
    const double travel = config.final_configuration()[j] - config.q_initial[j];
    p.distance = config.distance + 0.05 * travel;
    if (p.q_final) (*p.q_final)[j] += 0.05 * travel;
  } else if (kind == "near_T") {
    p.T *= 1.05;
  } else if (kind == "near_gravity") {
    p.gravity *= 1.05;
  } else {
    throw std::invalid_argument("neighbour_problem: no start kind '" + kind + "'");
  }
  return p;
}

namespace {

Start made_start(const std::string& kind, const RunConfig& config, double time_limit) {
  Start s;
  if (kind == "naive") {
    s.status = "naive guess";
    return s;
  }
  const problem::ProblemConfig neighbour = neighbour_problem(kind, config.problem);
  problem::CollocationNlp nlp(neighbour);
  backends::SolveOptions options;
  options.options = config.backend_options("ipopt");
  options.time_limit_s = time_limit;
  backends::SolveResult made = backends::make_ipopt_solver()->solve(nlp, options);
  s.status = std::string(backends::status_name(made.status));
  if (made.x.size() != nlp.num_variables()) return s;  // nothing to start from: the naive guess
  if (kind == "relaxed") {  // a rough start: x only, as a user's earlier trajectory would be
    s.warm.x = std::move(made.x);
    return s;
  }
  s.primal_dual = made.lambda.size() == nlp.num_constraints() &&
                  made.z_lower.size() == nlp.num_variables() &&
                  made.z_upper.size() == nlp.num_variables();
  if (kind != "near_coarse") {
    s.warm.x = std::move(made.x);
    if (s.primal_dual) {
      s.warm.lambda = std::move(made.lambda);
      s.warm.z_lower = std::move(made.z_lower);
      s.warm.z_upper = std::move(made.z_upper);
    }
    return s;
  }
  // The coarse optimum moved onto the instance's grid the way a continuation moves it; the
  // contact-law multipliers scale with the interval (grid_transfer.hpp).
  const problem::Layout from(neighbour), to(config.problem);
  s.warm.x = strategies::interpolate(from, made.x, to);
  strategies::project_contact_forces(config.problem, s.warm.x);
  if (s.primal_dual) {
    s.warm.lambda = strategies::interpolate_constraints(from, made.lambda, to);
    strategies::rescale_multipliers(to, config.problem.step() / neighbour.step(), s.warm.lambda);
    s.warm.z_lower = strategies::interpolate(from, made.z_lower, to);
    s.warm.z_upper = strategies::interpolate(from, made.z_upper, to);
  }
  return s;
}

}  // namespace

Start make_start(const std::string& kind, const RunConfig& config, double time_limit) {
  Start s = made_start(kind, config, time_limit);
  if (!s.warm.x.empty()) {
    // Judged on the instance itself: its constraints and bounds (a neighbour's end state
    // violates the instance's bounds) and its first-order test.
    problem::CollocationNlp nlp(config.problem);
    const backends::KktReport kkt = backends::kkt_check(nlp, s.warm.x);
    s.violation = kkt.evaluated ? kkt.violation : INFINITY;
    s.kkt_residual = kkt.residual();
    s.solved_at_start = kkt.passed();
  }
  return s;
}

}  // namespace stride::compare
