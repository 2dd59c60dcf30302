#include "stride/backends/kkt_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gradient_scaling.hpp"
#include "stride/backends/solver.hpp"
#include "stride/linalg/sparse_ldlt.hpp"

namespace stride::backends {
namespace {

/// Bounds at or beyond this are infinite (Ipopt's nlp_lower/upper_bound_inf).
constexpr double kInfiniteBound = 1e19;

/// A fixed multiplier is released only when its residual slope is below this (scaled units):
/// round-off alone does not make the loop churn.
constexpr double kReleaseSlope = 1e-12;

bool finite_bound(double b) { return std::isfinite(b) && std::abs(b) < kInfiniteBound; }

/// One multiplier of the least-squares problem: a row (of the scaled Jacobian) or a bound, its
/// side, and the scaled slack of x on that side.
struct Column {
  enum class Of { kRow, kVariable } of;
  std::size_t index;
  double sign;   // +1: upper side (or an equality), -1: lower side
  bool signed_;  // sign-constrained (an inequality side) or free (an equality, a fixed variable)
  double slack;  // 0 for a free one
};

/// What x gives: the scaled gradient, the scaled Jacobian and the scaled slacks.
struct Point {
  std::vector<double> grad, jac;
  std::vector<Column> columns;
  std::size_t finite_sides = 0;  // inequality sides and bounds that are finite (s_c's count)
};

std::string evaluation_message(problem::Nlp& nlp, const char* what, const problem::EvalStatus& s) {
  return std::string("the KKT test could not evaluate ") + what + ": " + nlp.describe(s);
}

/// The multipliers of one row or variable at `value` (scaled by `scale`) between lower and
/// upper: one free one when it is fixed (an equality), else one per finite side near it.
void add_sides(Column::Of of, std::size_t index, double value, double lower, double upper,
               double scale, double far_slack, Point& p) {
  if (lower == upper) {
    p.columns.push_back({of, index, 1, false, 0});
    return;
  }
  for (const double sign : {1.0, -1.0}) {
    const double bound = sign > 0 ? upper : lower;
    if (!finite_bound(bound)) continue;
    ++p.finite_sides;
    const double slack = std::max(0.0, scale * sign * (bound - value));
    if (slack <= far_slack) p.columns.push_back({of, index, sign, true, slack});
  }
}

/// The sides near x, in a fixed order: rows, then bounds.
void collect_columns(problem::Nlp& nlp, std::span<const double> x, std::span<const double> g,
                     const GradientScaling& scaling, double far_slack, Point& p) {
  const auto gl = nlp.constraint_lower(), gu = nlp.constraint_upper();
  for (std::size_t j = 0; j < nlp.num_constraints(); ++j) {
    add_sides(Column::Of::kRow, j, g[j], gl[j], gu[j], scaling.constraints[j], far_slack, p);
  }
  const auto xl = nlp.variable_lower(), xu = nlp.variable_upper();
  for (std::size_t i = 0; i < nlp.num_variables(); ++i) {
    add_sides(Column::Of::kVariable, i, x[i], xl[i], xu[i], 1, far_slack, p);
  }
}

/// The augmented system of the least-squares problem, [I A; A^T -D] [r; -mu] = [grad; 0], its
/// lower triangle as triplets; a column fixed at zero has its entries zeroed and D = 1, so the
/// pattern never changes between rounds.
class AugmentedSystem {
 public:
  AugmentedSystem(const ad::SparsityPattern& jp, const Point& p, double regularization)
      : jp_(jp), p_(p), n_(jp.cols), regularization_(regularization) {
    for (std::size_t i = 0; i < n_; ++i) add(i, i);
    for (std::size_t c = 0; c < p.columns.size(); ++c) {
      const Column& col = p.columns[c];
      const std::size_t row = n_ + c;
      if (col.of == Column::Of::kVariable) {
        add(row, col.index);
      } else {
        for (auto k = jp.row_begin[col.index]; k < jp.row_begin[col.index + 1]; ++k) {
          add(row, jp.col[k]);
        }
      }
      add(row, row);
    }
  }

  int size() const { return static_cast<int>(n_ + p_.columns.size()); }
  std::span<const int> rows() const { return rows_; }
  std::span<const int> cols() const { return cols_; }

  /// The values with the columns in `fixed` held at zero.
  std::vector<double> values(const std::vector<char>& fixed) const {
    std::vector<double> v;
    v.reserve(rows_.size());
    for (std::size_t i = 0; i < n_; ++i) v.push_back(1);
    for (std::size_t c = 0; c < p_.columns.size(); ++c) {
      const Column& col = p_.columns[c];
      const double on = fixed[c] ? 0.0 : col.sign;
      if (col.of == Column::Of::kVariable) {
        v.push_back(on);
      } else {
        for (auto k = jp_.row_begin[col.index]; k < jp_.row_begin[col.index + 1]; ++k) {
          v.push_back(on * p_.jac[k]);
        }
      }
      v.push_back(fixed[c] ? -1.0 : -(col.slack * col.slack + regularization_));
    }
    return v;
  }

 private:
  void add(std::size_t r, std::size_t c) {
    rows_.push_back(static_cast<int>(r));
    cols_.push_back(static_cast<int>(c));
  }
  const ad::SparsityPattern& jp_;
  const Point& p_;
  std::size_t n_;
  double regularization_;
  std::vector<int> rows_, cols_;
};

/// r = grad + sum_c a_c mu_c, computed from the vectors themselves (not the solve's residual).
std::vector<double> stationarity_residual(const ad::SparsityPattern& jp, const Point& p,
                                          const std::vector<double>& mu) {
  std::vector<double> r = p.grad;
  for (std::size_t c = 0; c < p.columns.size(); ++c) {
    if (mu[c] == 0) continue;
    const Column& col = p.columns[c];
    if (col.of == Column::Of::kVariable) {
      r[col.index] += col.sign * mu[c];
      continue;
    }
    for (auto k = jp.row_begin[col.index]; k < jp.row_begin[col.index + 1]; ++k) {
      r[jp.col[k]] += col.sign * mu[c] * p.jac[k];
    }
  }
  return r;
}

/// a_c^T r: the derivative of the half squared residual in mu_c at mu_c = 0.
double column_dot(const ad::SparsityPattern& jp, const Point& p, std::size_t c,
                  const std::vector<double>& r) {
  const Column& col = p.columns[c];
  if (col.of == Column::Of::kVariable) return col.sign * r[col.index];
  double d = 0;
  for (auto k = jp.row_begin[col.index]; k < jp.row_begin[col.index + 1]; ++k) {
    d += p.jac[k] * r[jp.col[k]];
  }
  return col.sign * d;
}

struct Residuals {
  double stationarity = INFINITY, complementarity = INFINITY, s_d = 1, s_c = 1;
  double worst() const { return std::max(stationarity, complementarity); }
};

Residuals residuals_of(const ad::SparsityPattern& jp, const Point& p, const std::vector<double>& mu,
                       std::size_t m, std::size_t n_bounds, double s_max) {
  Residuals out;
  double all = 0, signed_sum = 0, comp = 0;
  for (std::size_t c = 0; c < p.columns.size(); ++c) {
    all += std::abs(mu[c]);
    if (!p.columns[c].signed_) continue;
    signed_sum += mu[c];
    comp = std::max(comp, mu[c] * p.columns[c].slack);
  }
  const double count = static_cast<double>(std::max<std::size_t>(1, m + n_bounds));
  out.s_d = std::max(s_max, all / count) / s_max;
  out.s_c =
      std::max(s_max, signed_sum / static_cast<double>(std::max<std::size_t>(1, p.finite_sides))) /
      s_max;
  double r_inf = 0;
  for (const double v : stationarity_residual(jp, p, mu)) r_inf = std::max(r_inf, std::abs(v));
  out.stationarity = r_inf / out.s_d;
  out.complementarity = comp / out.s_c;
  return out;
}

/// The largest violation of a constraint's or a variable's bounds at x, and what it belongs to.
void measure_violation(problem::Nlp& nlp, std::span<const double> x, const std::vector<double>& g,
                       KktReport& report) {
  report.violation = 0;
  const auto side_violation = [](double v, double lo, double up) {
    return std::isnan(v) ? INFINITY : std::max({0.0, lo - v, v - up});
  };
  for (std::size_t r = 0; r < g.size(); ++r) {
    const double v = side_violation(g[r], nlp.constraint_lower()[r], nlp.constraint_upper()[r]);
    if (v > report.violation) {
      report.violation = v;
      report.most_violated = nlp.constraint_name(r);
    }
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double v = side_violation(x[i], nlp.variable_lower()[i], nlp.variable_upper()[i]);
    if (v > report.violation) {
      report.violation = v;
      report.most_violated = nlp.variable_name(i);
    }
  }
}

/// The best multipliers found, and their residuals.
struct Multipliers {
  std::vector<double> mu;
  Residuals residuals;
};

/// Least-squares multipliers by rounds of an active-set refinement: each round solves the
/// augmented system with the wrong-signed multipliers of the last round fixed at zero, and
/// releases the fixed ones whose release would lower the residual. The best sign-feasible
/// round wins.
Multipliers best_multipliers(const ad::SparsityPattern& jp, const Point& p, std::size_t m,
                             std::size_t n_bounds, const KktOptions& options, int& rounds) {
  const std::size_t n = p.grad.size(), columns = p.columns.size();
  const AugmentedSystem system(jp, p, options.regularization);
  linalg::LdltOptions lo;
  lo.pivot_tolerance = 0.01;  // accuracy over sparsity: a test, solved a few times
  linalg::SparseLdlt ldlt(lo);
  ldlt.analyse(system.size(), system.rows(), system.cols());

  std::vector<char> fixed(columns, 0);
  Multipliers best{std::vector<double>(columns, 0.0), {}};
  best.residuals = residuals_of(jp, p, best.mu, m, n_bounds, options.s_max);  // no multipliers
  for (int round = 0; round < options.max_rounds && columns > 0; ++round) {
    const std::vector<double> values = system.values(fixed);
    const linalg::LdltStatus status = ldlt.factorize(values);
    ++rounds;
    if (status != linalg::LdltStatus::kOk && status != linalg::LdltStatus::kSingular) break;
    std::vector<double> rhs(static_cast<std::size_t>(system.size()), 0.0);
    std::copy(p.grad.begin(), p.grad.end(), rhs.begin());
    ldlt.solve_refined(rhs.data());
    std::vector<double> mu(columns);
    bool negative = false;
    for (std::size_t c = 0; c < columns; ++c) {
      mu[c] = fixed[c] ? 0.0 : -rhs[n + c];
      if (!std::isfinite(mu[c])) mu[c] = 0;
      if (p.columns[c].signed_ && mu[c] < 0) negative = true;
    }
    // The sign-feasible version of this round's multipliers is a candidate as it is.
    std::vector<double> clamped = mu;
    for (std::size_t c = 0; c < columns; ++c) {
      if (p.columns[c].signed_) clamped[c] = std::max(0.0, clamped[c]);
    }
    const Residuals here = residuals_of(jp, p, clamped, m, n_bounds, options.s_max);
    if (here.worst() < best.residuals.worst()) best = {clamped, here};
    // Next round: the wrong-signed fixed at zero, the fixed whose release would help released.
    const std::vector<double> r = stationarity_residual(jp, p, clamped);
    bool changed = negative;
    for (std::size_t c = 0; c < columns; ++c) {
      if (!p.columns[c].signed_) continue;
      if (!fixed[c] && mu[c] < 0) {
        fixed[c] = 1;
      } else if (fixed[c] && !negative && column_dot(jp, p, c, r) < -kReleaseSlope) {
        fixed[c] = 0;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return best;
}

/// The multipliers by the problem's rows and variables, as Ipopt reports them.
void report_multipliers(const Point& p, const std::vector<double>& mu, std::size_t m, std::size_t n,
                        KktReport& report) {
  report.lambda.assign(m, 0.0);
  report.z_lower.assign(n, 0.0);
  report.z_upper.assign(n, 0.0);
  for (std::size_t c = 0; c < p.columns.size(); ++c) {
    const Column& col = p.columns[c];
    if (col.of == Column::Of::kRow) {
      report.lambda[col.index] += col.sign * mu[c];
    } else if (!col.signed_) {
      // A fixed variable's free multiplier, split as Ipopt reports one: z_lower - z_upper.
      (mu[c] < 0 ? report.z_lower[col.index] : report.z_upper[col.index]) += std::abs(mu[c]);
    } else {
      (col.sign > 0 ? report.z_upper : report.z_lower)[col.index] += mu[c];
    }
  }
}

}  // namespace

double KktReport::residual() const { return std::max(stationarity, complementarity); }

bool KktReport::passed(const KktOptions& options) const {
  return evaluated && violation <= options.violation && residual() <= options.tolerance;
}

KktReport kkt_check(problem::Nlp& nlp, std::span<const double> x, const KktOptions& options) {
  const std::size_t n = nlp.num_variables(), m = nlp.num_constraints();
  if (x.size() != n) {
    throw std::invalid_argument("kkt_check: x has " + std::to_string(x.size()) +
                                " entries, the NLP " + std::to_string(n) + " variables");
  }
  KktReport report;
  const ad::SparsityPattern& jp = nlp.jacobian_pattern();
  Point p;
  p.grad.resize(n);
  p.jac.resize(jp.nnz());
  std::vector<double> g(m);
  if (const auto s = nlp.gradient(x, p.grad); !s.ok) {
    report.message = evaluation_message(nlp, "the objective's gradient", s);
    return report;
  }
  if (const auto s = nlp.constraints(x, g); !s.ok) {
    report.message = evaluation_message(nlp, "the constraints", s);
    return report;
  }
  if (const auto s = nlp.jacobian(x, p.jac); !s.ok) {
    report.message = evaluation_message(nlp, "the constraint Jacobian", s);
    return report;
  }
  report.evaluated = true;
  measure_violation(nlp, x, g, report);

  // The problem's own scaling: at its initial point, whatever x is.
  const GradientScaling scaling = gradient_scaling(nlp, nlp.initial_point(), options.max_gradient);
  for (double& v : p.grad) v *= scaling.objective;
  for (std::size_t r = 0; r < jp.rows; ++r) {
    for (auto k = jp.row_begin[r]; k < jp.row_begin[r + 1]; ++k) p.jac[k] *= scaling.constraints[r];
  }
  collect_columns(nlp, x, g, scaling, options.far_slack, p);
  std::size_t n_bounds = 0;
  for (std::size_t i = 0; i < n; ++i) {
    n_bounds += finite_bound(nlp.variable_lower()[i]) + finite_bound(nlp.variable_upper()[i]);
  }
  const std::size_t columns = p.columns.size();
  report.columns = static_cast<int>(columns);

  const Multipliers best = best_multipliers(jp, p, m, n_bounds, options, report.rounds);
  report.stationarity = best.residuals.stationarity;
  report.complementarity = best.residuals.complementarity;
  report.s_d = best.residuals.s_d;
  report.s_c = best.residuals.s_c;
  report_multipliers(p, best.mu, m, n, report);
  return report;
}

}  // namespace stride::backends
