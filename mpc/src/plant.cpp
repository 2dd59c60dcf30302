#include "stride/mpc/plant.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "stride/ad/recorder.hpp"

namespace stride::mpc {
namespace {

/// Newton's iterations per step before the step is halved.
constexpr int kMaxNewtonIterations = 25;
/// A step is solved when no unknown moves by more than this, relative to its size (plus one).
constexpr double kNewtonTolerance = 1e-11;
/// A step that will not converge is retried as two halves, at most this many times nested.
constexpr int kMaxHalvings = 6;
/// Newton's step is shortened (halved, at most this many times) until the residual's norm
/// falls: the contact laws are stiff (at the spec's kappa 1 mm of gap is 10 N), and a full
/// step from an explicit guess overshoots into a penetration whose force is astronomically
/// large.
constexpr int kMaxBacktracks = 30;

double norm2(const std::vector<double>& y, std::size_t rows) {
  double s = 0;
  for (std::size_t r = 0; r < rows; ++r) s += y[r] * y[r];
  return s;
}

}  // namespace

problem::ProblemConfig plant_config(const problem::ProblemConfig& model, const Mismatch& m) {
  problem::ProblemConfig c = model;
  for (problem::Link& l : c.model.links) {
    l.mass *= m.mass_scale;
    l.inertia *= m.mass_scale;
  }
  c.slope += m.slope_offset;
  c.contact.mu *= m.mu_scale;
  c.contact.kappa *= m.kappa_scale;
  c.contact.vhat *= m.vhat_scale;
  c.validate();
  return c;
}

Plant::Plant(const problem::ProblemConfig& config, double step)
    : config_(config),
      step_(step),
      window_(config.model.dof(), config.model.num_actuated(), config.model.contacts.size(), 1) {
  if (!(step > 0 && std::isfinite(step))) {
    throw std::invalid_argument("stride::mpc::Plant: step must be a positive number of seconds");
  }
  config_.validate();
  const problem::PlanarChain& chain = config_.model;
  const std::size_t np = problem::parameter_vector(config_).size();
  tape_ = ad::record(window_.stage_window(), np,
                     [&](const std::vector<ad::Var>& z, const std::vector<ad::Var>& p) {
                       return problem::stage_function<ad::Var>(chain, z, p);
                     });
  jacobian_ = std::make_unique<ad::SparseJacobian>(tape_);
  jacobian_ws_ = jacobian_->make_workspace();
  values_ws_ = tape_.make_workspace();
  const std::size_t n = window_.dof(), c = window_.contacts();
  for (std::size_t i = 0; i < n; ++i) unknowns_.push_back(window_.q(1, i));
  for (std::size_t i = 0; i < n; ++i) unknowns_.push_back(window_.qd(1, i));
  for (std::size_t a = 0; a < c; ++a) {
    unknowns_.push_back(window_.ft(0, a));
    unknowns_.push_back(window_.fn(0, a));
  }
  unknown_of_.assign(window_.stage_window(), -1);
  for (std::size_t k = 0; k < unknowns_.size(); ++k)
    unknown_of_[unknowns_[k]] = static_cast<int>(k);
  params_ = problem::parameter_vector(config_);
}

Plant::~Plant() = default;
Plant::Plant(Plant&&) noexcept = default;

void Plant::set_generalized_force(std::span<const double> force) {
  const std::size_t n = window_.dof(), m = window_.actuated();
  if (force.size() != n) {
    throw std::invalid_argument(
        "stride::mpc::Plant::set_generalized_force: " + std::to_string(force.size()) +
        " values, the model has " + std::to_string(n) + " coordinates");
  }
  config_.generalized_force.emplace(force.begin(), force.end());
  for (std::size_t i = 0; i < n; ++i) {
    params_[problem::generalized_force_parameter(m, i)] = force[i];
  }
}

PlantState Plant::at_rest(std::span<const double> q) const {
  if (q.size() != window_.dof()) {
    throw std::invalid_argument("stride::mpc::Plant::at_rest: q holds " + std::to_string(q.size()) +
                                " values, the model has " + std::to_string(window_.dof()) +
                                " coordinates");
  }
  return {std::vector<double>(q.begin(), q.end()), std::vector<double>(q.size(), 0.0),
          std::vector<double>(2 * window_.contacts(), 0.0)};
}

bool Plant::try_step(PlantState& s, std::span<const double> u, double h, int& iterations) {
  const std::size_t n = window_.dof(), m = window_.actuated(), c = window_.contacts();
  std::vector<double>& p = params_;
  p[problem::parameter_index(problem::Param::kStep)] = h;
  std::vector<double> z(window_.stage_window(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    z[window_.q(0, i)] = s.q[i];
    z[window_.qd(0, i)] = s.qd[i];
    z[window_.q(1, i)] = s.q[i] + h * s.qd[i];  // an explicit step as the first guess
    z[window_.qd(1, i)] = s.qd[i];
  }
  for (std::size_t j = 0; j < m; ++j) z[window_.u(0, j)] = u[j];
  for (std::size_t a = 0; a < c; ++a) {
    z[window_.ft(0, a)] = s.forces[2 * a];
    z[window_.fn(0, a)] = s.forces[2 * a + 1];
  }
  const std::size_t rows = window_.constraints_per_stage();  // = unknowns_.size()
  const ad::SparsityPattern& pattern = jacobian_->pattern();
  std::vector<double> y(tape_.num_outputs()), values(pattern.nnz());
  Eigen::MatrixXd A(rows, rows);
  Eigen::VectorXd r(rows);
  if (!tape_.evaluate(z, p, y, values_ws_).ok) return false;
  double merit = norm2(y, rows);
  std::vector<double> trial = z;
  for (int it = 1; it <= kMaxNewtonIterations; ++it) {
    ++iterations;
    if (!jacobian_->evaluate(z, p, values, jacobian_ws_).ok) return false;
    A.setZero();
    for (std::size_t row = 0; row < rows; ++row) {
      r[static_cast<Eigen::Index>(row)] = -y[row];
      for (auto e = pattern.row_begin[row]; e < pattern.row_begin[row + 1]; ++e) {
        if (const int k = unknown_of_[pattern.col[e]]; k >= 0) {
          A(static_cast<Eigen::Index>(row), k) = values[e];
        }
      }
    }
    const Eigen::VectorXd dx = A.partialPivLu().solve(r);
    if (!dx.allFinite()) return false;
    // Backtracking on the residual's norm; a full step that is not worse is always taken, so
    // Newton's quadratic convergence near the solution is kept.
    double alpha = 1, worst = 0;
    for (int b = 0;; ++b) {
      worst = 0;
      for (std::size_t k = 0; k < unknowns_.size(); ++k) {
        const double d = alpha * dx[static_cast<Eigen::Index>(k)];
        trial[unknowns_[k]] = z[unknowns_[k]] + d;
        worst = std::max(worst, std::fabs(d) / (1 + std::fabs(z[unknowns_[k]])));
      }
      const bool evaluated = tape_.evaluate(trial, p, y, values_ws_).ok;
      const double next = evaluated ? norm2(y, rows) : std::numeric_limits<double>::infinity();
      if (next <= (1 - 1e-4 * alpha) * merit || (evaluated && worst <= kNewtonTolerance)) {
        merit = next;
        break;
      }
      if (b == kMaxBacktracks) return false;
      alpha /= 2;
    }
    z.swap(trial);
    trial = z;
    if (worst <= kNewtonTolerance) {
      for (std::size_t i = 0; i < n; ++i) {
        s.q[i] = z[window_.q(1, i)];
        s.qd[i] = z[window_.qd(1, i)];
      }
      for (std::size_t a = 0; a < c; ++a) {
        s.forces[2 * a] = z[window_.ft(0, a)];
        s.forces[2 * a + 1] = z[window_.fn(0, a)];
      }
      return true;
    }
  }
  return false;
}

AdvanceReport Plant::advance(PlantState& s, std::span<const double> u, double duration) {
  AdvanceReport report;
  if (u.size() != window_.actuated()) {
    throw std::invalid_argument("stride::mpc::Plant::advance: u holds " + std::to_string(u.size()) +
                                " values, the model has " + std::to_string(window_.actuated()) +
                                " actuated joints");
  }
  if (s.q.size() != window_.dof() || s.qd.size() != window_.dof() ||
      s.forces.size() != 2 * window_.contacts()) {
    throw std::invalid_argument("stride::mpc::Plant::advance: a state of another model");
  }
  // A step, halved where Newton fails (each half may be halved again, kMaxHalvings deep).
  const auto take = [&](auto&& self, double h, int depth) -> bool {
    ++report.steps;
    if (try_step(s, u, h, report.newton_iterations)) return true;
    if (depth == kMaxHalvings) return false;
    ++report.halvings;
    return self(self, h / 2, depth + 1) && self(self, h / 2, depth + 1);
  };
  double t = 0;
  while (duration - t > 1e-12 * std::max(1.0, duration)) {
    const double h = std::min(step_, duration - t);
    if (!take(take, h, 0)) {
      report.ok = false;
      report.failure = "the plant's Newton iteration did not converge at t + " + std::to_string(t) +
                       " s (step " + std::to_string(h) + " s, halved " +
                       std::to_string(kMaxHalvings) + " times)";
      return report;
    }
    t += h;
  }
  return report;
}

std::vector<double> Plant::mass_matrix(std::span<const double> q) const {
  const std::size_t n = window_.dof();
  std::vector<double> M(n * n), zero(n, 0.0), e(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    e[i] = 1;
    const std::vector<double> column =
        problem::inverse_dynamics<double>(config_.model, q, zero, e, {0.0, 0.0});
    for (std::size_t r = 0; r < n; ++r) M[r * n + i] = column[r];
    e[i] = 0;
  }
  return M;
}

double Plant::energy(const PlantState& s) const {
  const std::size_t n = window_.dof();
  const std::vector<double> M = mass_matrix(s.q);
  double kinetic = 0;
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t k = 0; k < n; ++k) kinetic += 0.5 * s.qd[r] * M[r * n + k] * s.qd[k];
  }
  // The world frame is aligned with the slope: gravity has a component along it.
  const double gx = -config_.gravity * std::sin(config_.slope);
  const double gy = -config_.gravity * std::cos(config_.slope);
  const problem::ChainPose<double> pose = problem::chain_pose<double>(config_.model, s.q);
  double potential = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const problem::Link& l = config_.model.links[i];
    const problem::Vec2<double> com = problem::point_position(pose, i, l.com_x, l.com_y);
    potential -= l.mass * (gx * com.x + gy * com.y);
  }
  return kinetic + potential;
}

void Plant::push(PlantState& s, const Push& p) const {
  const std::size_t n = window_.dof();
  if (p.link >= n) {
    throw std::invalid_argument("stride::mpc::Plant::push: link " + std::to_string(p.link) +
                                " of a chain of " + std::to_string(n));
  }
  const problem::ChainPose<double> pose = problem::chain_pose<double>(config_.model, s.q);
  std::vector<double> Q(n, 0.0);
  problem::add_point_force<double>(config_.model, pose,
                                   problem::point_offsets(pose, p.link, 0.0, 0.0),
                                   {p.impulse_x, p.impulse_y}, Q);
  const std::vector<double> M = mass_matrix(s.q);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
      mass(M.data(), static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  const Eigen::VectorXd dqd =
      mass.ldlt().solve(Eigen::Map<const Eigen::VectorXd>(Q.data(), static_cast<Eigen::Index>(n)));
  for (std::size_t i = 0; i < n; ++i) s.qd[i] += dqd[static_cast<Eigen::Index>(i)];
}

}  // namespace stride::mpc
