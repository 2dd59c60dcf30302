// The transcribed NLP: sizes and non-zero counts at N = 200, every Jacobian and Lagrangian
// Hessian entry against central finite differences (and every FD non-zero inside the declared
// pattern), the naive guess, interpolation between grids, names, and the values against an
// independent hand-written evaluation of the spec.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "collocation_points.hpp"
#include "derivative_checks.hpp"
#include "prr_closed_form.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "stride/problem/fd_check.hpp"

namespace stride::problem {
namespace {

using testing::random_point;

/// The PRR stage written straight from the spec with doubles, closed-form B, C, G.
std::vector<double> spec_stage(const ProblemConfig& c, const double* z) {
  const double a = 0.5, b = 0.5, H = std::sqrt(2.0) / 2, h = c.step();
  double q[3], qd[3], dqd[3];
  for (int i = 0; i < 3; ++i) {
    q[i] = 0.5 * (z[i] + z[10 + i]);
    qd[i] = 0.5 * (z[3 + i] + z[13 + i]);
    dqd[i] = z[13 + i] - z[3 + i];
  }
  const double u2 = z[6], u3 = z[7], ft = z[8], fn = z[9];
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
  const stride::testing::PrrClosedForm cf(q, qd, c.slope, c.gravity);
  const double gn = H - a * c2 - b * c23;
  const double vt = qd[0] + (a * c2 + b * c23) * qd[1] + b * c23 * qd[2];
  const double Q1 = ft, Q2 = (a * c2 + b * c23) * ft + (a * s2 + b * s23) * fn + u2,
               Q3 = b * c23 * ft + b * s23 * fn + u3;
  const auto& k = c.contact;
  std::vector<double> out(9);
  for (int i = 0; i < 3; ++i) out[i] = z[10 + i] - z[i] - h * qd[i];
  const double Q[3] = {Q1, Q2, Q3};
  for (int i = 0; i < 3; ++i) {
    out[3 + i] = cf.B[i][0] * dqd[0] + cf.B[i][1] * dqd[1] + cf.B[i][2] * dqd[2] +
                 h * (cf.Cqd[i] + cf.G[i] - Q[i]);
  }
  out[6] = fn - k.f0 * std::log2(1 + std::exp2(-k.kappa * gn / k.f0));
  out[7] = ft - k.mu * fn * (-std::tanh(vt / k.vhat));
  const double um = 50;
  out[8] = h * (1.0 * (u2 * u2 + u3 * u3) / (um * um) +
                1e-3 * (dqd[0] * dqd[0] + dqd[1] * dqd[1] + dqd[2] * dqd[2]) / (h * h) +
                1e-2 * (-ft * vt));
  return out;
}

TEST(Transcription, SizesAndNonzerosAtN200) {
  CollocationNlp nlp{ProblemConfig{}};
  EXPECT_EQ(nlp.num_variables(), 2006u);    // 2n(N+1) + (m+2)N
  EXPECT_EQ(nlp.num_constraints(), 1600u);  // 8N
  EXPECT_GT(nlp.setup_seconds(), 0.0);
  // Per stage: kinematic rows 3 x 4; dynamic rows 11, 13, 13 (the prismatic row reads neither
  // q1 nor fn nor the torques); normal contact 5 (fn, q2, q3 at both nodes); tangential 12.
  EXPECT_EQ(nlp.jacobian_pattern().nnz(), 66u * 200);
  const auto& jp = nlp.jacobian_pattern();
  for (std::size_t r = 0; r < 8; ++r) {
    const std::size_t len = jp.row_begin[r + 1] - jp.row_begin[r];
    const std::size_t expect[8] = {4, 4, 4, 11, 13, 13, 5, 12};
    EXPECT_EQ(len, expect[r]) << nlp.constraint_name(r);
  }
  // Every stage's Hessian block lives in its 16 variables (plus the coupling terms).
  EXPECT_GT(nlp.hessian_pattern().nnz(), 50u * 200);
  EXPECT_LT(nlp.hessian_pattern().nnz(), 136u * 200 + 36u * 200);
  for (const auto& [i, j] : nlp.hessian_pattern().entries()) {
    EXPECT_LE(i - j, 2 * nlp.layout().stage_stride());
  }
}

/// The parameter vector and the coupling window are laid out in one place each: every named
/// parameter holds its configuration value, and every window entry is the variable its name says.
TEST(Transcription, ParametersAndTheCouplingWindowAreFoundByName) {
  ProblemConfig c;
  c.model.contacts.push_back({"heel", 2, 0.1, 0.0});  // two contacts, two controls
  c.u_max.back() = 7.0;
  c.contact.kappa = 1234;
  c.weights.force_rate = 0.5;
  c.generalized_force = std::vector<double>{-4.0, 0.5, 0.25};
  const std::vector<double> p = parameter_vector(c);
  const std::size_t m = c.model.num_actuated(), contacts = c.model.contacts.size();
  const std::size_t n = c.model.dof();
  ASSERT_EQ(p.size(), parameter_index(Param::kCount) + m + n);
  const Parameters<double> P(p);
  EXPECT_EQ(P[Param::kKappa], 1234);
  EXPECT_EQ(P[Param::kWeightForceRate], 0.5);
  EXPECT_EQ(P[Param::kStep], c.step());
  EXPECT_EQ(P.u_max(m - 1), 7.0);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(P.generalized_force(m, i), (*c.generalized_force)[i]);
  }
  c.generalized_force.reset();  // absent: zeros
  EXPECT_EQ(parameter_vector(c)[generalized_force_parameter(m, 0)], 0.0);

  const Layout L(c);
  const CouplingWindow W(m, contacts);
  ASSERT_GE(contacts, 2u);
  for (std::size_t k : {std::size_t{0}, std::size_t{5}}) {
    const std::vector<std::uint32_t> in = coupling_inputs(L, k);
    ASSERT_EQ(in.size(), W.size());
    std::set<std::uint32_t> distinct(in.begin(), in.end());
    EXPECT_EQ(distinct.size(), in.size());
    for (std::size_t side = 0; side < 2; ++side) {
      for (std::size_t j = 0; j < m; ++j) EXPECT_EQ(in[W.u(side, j)], L.u(k + side, j));
      for (std::size_t a = 0; a < contacts; ++a) {
        EXPECT_EQ(in[W.ft(side, a)], L.ft(k + side, a));
        EXPECT_EQ(in[W.fn(side, a)], L.fn(k + side, a));
      }
    }
  }
}

TEST(Transcription, NamesReadLikeTheSpec) {
  CollocationNlp nlp{ProblemConfig{}};
  const Layout& L = nlp.layout();
  EXPECT_EQ(nlp.variable_name(L.q(17, 1)), "q2[17]");
  EXPECT_EQ(nlp.variable_name(L.qd(3, 0)), "qd1[3]");
  EXPECT_EQ(nlp.variable_name(L.u(5, 1)), "u3[5]");
  EXPECT_EQ(nlp.variable_name(L.ft(9, 0)), "ft[9]");
  EXPECT_EQ(nlp.variable_name(L.fn(9, 0)), "fn[9]");
  EXPECT_EQ(nlp.variable_name(L.q(200, 0)), "q1[200]");
  EXPECT_EQ(nlp.constraint_name(L.dynamic_row(45, 0)), "dyn_q1[45]");
  EXPECT_EQ(nlp.constraint_name(L.kinematic_row(2, 2)), "kin_q3[2]");
  EXPECT_EQ(nlp.constraint_name(L.normal_contact_row(7, 0)), "contact_fn[7]");
  EXPECT_EQ(nlp.constraint_name(L.tangential_contact_row(7, 0)), "contact_ft[7]");
}

TEST(Transcription, NaiveGuessIsThePapers) {
  ProblemConfig c;
  CollocationNlp nlp{c};
  const auto x = nlp.initial_point();
  const Layout& L = nlp.layout();
  for (std::size_t k = 0; k <= 200; ++k) {
    const double s = k / 200.0;
    EXPECT_NEAR(x[L.q(k, 0)], 3 * (3 * s * s - 2 * s * s * s), 1e-14);
    EXPECT_DOUBLE_EQ(x[L.q(k, 1)], M_PI / 4);
    EXPECT_DOUBLE_EQ(x[L.q(k, 2)], -M_PI / 2);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(x[L.qd(k, i)], 0.0);
    if (k < 200) {
      for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(x[L.u(k, j)], 0.0);
    }
  }
  // Bounds: fixed ends, joint and torque limits, fn >= 0, ft and q1 free.
  const auto lo = nlp.variable_lower(), hi = nlp.variable_upper();
  EXPECT_EQ(lo[L.q(0, 1)], M_PI / 4);
  EXPECT_EQ(hi[L.q(0, 1)], M_PI / 4);
  EXPECT_EQ(lo[L.q(200, 0)], 3.0);
  EXPECT_EQ(hi[L.qd(200, 2)], 0.0);
  EXPECT_EQ(lo[L.q(50, 2)], -M_PI + 0.05);
  EXPECT_EQ(hi[L.q(50, 2)], 0.0);
  EXPECT_EQ(hi[L.qd(50, 0)], 20.0);
  EXPECT_EQ(lo[L.u(50, 0)], -50.0);
  EXPECT_EQ(lo[L.fn(50, 0)], 0.0);
  EXPECT_TRUE(std::isinf(lo[L.ft(50, 0)]) && std::isinf(hi[L.ft(50, 0)]));
  EXPECT_TRUE(std::isinf(lo[L.q(50, 0)]));
}

TEST(Transcription, AFinalToleranceMakesABoxAroundTheFinalStateInsideTheBounds) {
  ProblemConfig c;
  c.N = 10;
  c.q_final_tolerance = std::vector<double>{0.002, ProblemConfig::kInf, 0.1};
  c.qd_final_tolerance = std::vector<double>{0.01, ProblemConfig::kInf, 0.0};
  const CollocationNlp nlp{c};
  const Layout& L = nlp.layout();
  const auto lo = nlp.variable_lower(), hi = nlp.variable_upper();
  EXPECT_DOUBLE_EQ(lo[L.q(10, 0)], 3.0 - 0.002);
  EXPECT_DOUBLE_EQ(hi[L.q(10, 0)], 3.0 + 0.002);
  EXPECT_EQ(lo[L.q(10, 1)], -M_PI / 2);  // free: the joint's own bounds
  EXPECT_EQ(hi[L.q(10, 1)], M_PI / 2);
  EXPECT_DOUBLE_EQ(lo[L.q(10, 2)], -M_PI / 2 - 0.1);
  EXPECT_EQ(hi[L.q(10, 2)], -M_PI / 2 + 0.1);
  EXPECT_DOUBLE_EQ(lo[L.qd(10, 0)], -0.01);
  EXPECT_DOUBLE_EQ(hi[L.qd(10, 0)], 0.01);
  EXPECT_EQ(lo[L.qd(10, 1)], -20.0);
  EXPECT_EQ(hi[L.qd(10, 1)], 20.0);
  EXPECT_EQ(lo[L.qd(10, 2)], 0.0);  // zero: exact
  EXPECT_EQ(hi[L.qd(10, 2)], 0.0);
  // The box clips at the joint's bounds: q3's upper bound is 0.
  c.q_final_tolerance = std::vector<double>{0, 0, 10};
  const CollocationNlp clipped{c};
  EXPECT_EQ(clipped.variable_upper()[L.q(10, 2)], 0.0);
  EXPECT_EQ(clipped.variable_lower()[L.q(10, 2)], -M_PI + 0.05);
  // The initial state stays fixed whatever the final box.
  EXPECT_EQ(clipped.variable_lower()[L.q(0, 2)], clipped.variable_upper()[L.q(0, 2)]);
  c.q_final_tolerance = std::vector<double>{0.1, 0.1};
  EXPECT_THROW(c.validate(), ConfigError);
  c.q_final_tolerance = std::vector<double>{0.1, -0.1, 0.1};
  EXPECT_THROW(c.validate(), ConfigError);
}

TEST(Transcription, FixedFirstControlsAreFixedBoundsAndNoOthers) {
  ProblemConfig c;
  c.N = 10;
  c.u_fixed = {1.5, -2.5, 3.0, 0.0};  // intervals 0 and 1
  const CollocationNlp nlp{c};
  const Layout& L = nlp.layout();
  const auto lo = nlp.variable_lower(), hi = nlp.variable_upper();
  const double want[2][2] = {{1.5, -2.5}, {3.0, 0.0}};
  for (std::size_t k = 0; k < 2; ++k) {
    for (std::size_t j = 0; j < 2; ++j) {
      EXPECT_EQ(lo[L.u(k, j)], want[k][j]) << k << "," << j;
      EXPECT_EQ(hi[L.u(k, j)], want[k][j]) << k << "," << j;
    }
  }
  for (std::size_t k = 2; k < 10; ++k) {
    EXPECT_EQ(lo[L.u(k, 0)], -50.0) << k;
    EXPECT_EQ(hi[L.u(k, 1)], 50.0) << k;
  }
  // Nothing else moves: the same bounds as without them but for those four.
  ProblemConfig free = c;
  free.u_fixed.clear();
  const CollocationNlp other{free};
  std::size_t differ = 0;
  for (std::size_t i = 0; i < lo.size(); ++i) {
    differ += lo[i] != other.variable_lower()[i] || hi[i] != other.variable_upper()[i];
  }
  EXPECT_EQ(differ, 4u);
  c.u_fixed = {1.0};  // half an interval
  EXPECT_THROW(c.validate(), ConfigError);
  c.u_fixed = {1.0, 51.0};  // beyond u_max
  EXPECT_THROW(c.validate(), ConfigError);
  c.u_fixed.assign(2 * 11, 0.0);  // more intervals than N
  EXPECT_THROW(c.validate(), ConfigError);
  c.u_fixed.assign(2 * 10, 0.0);  // all of them
  EXPECT_NO_THROW(c.validate());
}

TEST(Transcription, ValuesAgreeWithAHandWrittenEvaluationOfTheSpec) {
  ProblemConfig c;
  CollocationNlp nlp{c};
  const Layout& L = nlp.layout();
  for (unsigned seed : {1u, 2u}) {
    const auto x = random_point(nlp, seed);
    std::vector<double> g(nlp.num_constraints());
    double f = 0;
    ASSERT_TRUE(nlp.objective(x, f).ok);
    ASSERT_TRUE(nlp.constraints(x, g).ok);
    double f_ref = 0;
    for (std::size_t k = 0; k < 200; ++k) {
      const auto out = spec_stage(c, &x[L.q(k, 0)]);
      for (std::size_t r = 0; r < 8; ++r) {
        EXPECT_NEAR(g[k * 8 + r], out[r], 1e-11 * (1 + std::fabs(out[r])))
            << nlp.constraint_name(k * 8 + r);
      }
      f_ref += out[8];
    }
    const double h = c.step();
    for (std::size_t k = 0; k + 1 < 200; ++k) {
      double du = 0, df = 0;
      for (std::size_t j = 0; j < 2; ++j)
        du += std::pow((x[L.u(k + 1, j)] - x[L.u(k, j)]) / h / 50, 2);
      for (std::size_t j = 2; j < 4; ++j) df += std::pow((x[L.u(k + 1, j)] - x[L.u(k, j)]) / h, 2);
      f_ref += h * (1e-3 * du + 1e-4 * df / 400);
    }
    EXPECT_NEAR(f, f_ref, 1e-11 * std::fabs(f_ref));
  }
}

class Derivatives : public ::testing::TestWithParam<int> {};

TEST_P(Derivatives, JacobianAndLagrangianHessianMatchFiniteDifferences) {
  // Case 0: the spec's PRR at N = 200. Case 1: the cart + double pendulum, through the same
  // transcription, on a short grid.
  const ProblemConfig c = GetParam() == 1 ? testing::short_cart(12) : ProblemConfig{};
  CollocationNlp nlp{c};
  testing::expect_exact_derivatives(nlp, random_point(nlp, 7), 8);
}

INSTANTIATE_TEST_SUITE_P(Chains, Derivatives, ::testing::Values(0, 1), [](const auto& info) {
  return info.param == 0 ? "prr_N200" : "cart_pendulum";
});

// A reconfigured NLP is the fresh recording of its new configuration, bit for bit: the tapes
// read every changed value as a parameter or a bound, none as a recorded constant.
TEST(Transcription, AReconfiguredNlpEvaluatesAsAFreshRecording) {
  ProblemConfig first;
  first.N = 12;
  first.contact.kappa = 1e4 / 8;
  ProblemConfig second = first;
  second.contact.kappa = 1e4 / 5.04;
  second.contact.vhat = 5e-3 * 5.04;
  second.slope = 0.2;
  second.T = 5.5;
  second.weights.sliding = 0.02;
  second.u_max = {40.0, 45.0};
  second.fn_min = 0.5;
  second.distance = 2.5;
  CollocationNlp reused{first};
  std::vector<double> g(reused.num_constraints());
  const std::vector<double> at_first = random_point(reused, 3);
  ASSERT_TRUE(reused.constraints(at_first, g).ok);  // fills the caches the change must drop
  ASSERT_TRUE(CollocationNlp::same_recording(first, second));
  reused.reconfigure(second);
  CollocationNlp fresh{second};
  EXPECT_EQ(reused.config(), second);

  const auto equal = [](std::span<const double> a, std::span<const double> b) {
    return std::vector<double>(a.begin(), a.end()) == std::vector<double>(b.begin(), b.end());
  };
  EXPECT_TRUE(equal(reused.variable_lower(), fresh.variable_lower()));
  EXPECT_TRUE(equal(reused.variable_upper(), fresh.variable_upper()));
  EXPECT_TRUE(equal(reused.initial_point(), fresh.initial_point()));
  EXPECT_TRUE(equal(reused.parameters(), fresh.parameters()));
  EXPECT_EQ(reused.jacobian_pattern().col, fresh.jacobian_pattern().col);
  EXPECT_EQ(reused.hessian_pattern().col, fresh.hessian_pattern().col);

  const std::vector<double> x = random_point(fresh, 5);
  std::vector<double> lambda(fresh.num_constraints());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1, 1);
  for (double& l : lambda) l = d(rng);
  double f_reused = 0, f_fresh = 0;
  std::vector<double> g_fresh(fresh.num_constraints()), grad(fresh.num_variables()),
      grad_fresh(fresh.num_variables()), jac(fresh.jacobian_pattern().nnz()), jac_fresh(jac.size()),
      hess(fresh.hessian_pattern().nnz()), hess_fresh(hess.size());
  for (const std::vector<double>* point : {&x, &at_first}) {  // at_first: the dropped cache's x
    ASSERT_TRUE(reused.objective(*point, f_reused).ok);
    ASSERT_TRUE(fresh.objective(*point, f_fresh).ok);
    EXPECT_EQ(f_reused, f_fresh);
    ASSERT_TRUE(reused.constraints(*point, g).ok);
    ASSERT_TRUE(fresh.constraints(*point, g_fresh).ok);
    EXPECT_EQ(g, g_fresh);
    ASSERT_TRUE(reused.gradient(*point, grad).ok);
    ASSERT_TRUE(fresh.gradient(*point, grad_fresh).ok);
    EXPECT_EQ(grad, grad_fresh);
    ASSERT_TRUE(reused.jacobian(*point, jac).ok);
    ASSERT_TRUE(fresh.jacobian(*point, jac_fresh).ok);
    EXPECT_EQ(jac, jac_fresh);
    ASSERT_TRUE(reused.hessian(*point, 0.7, lambda, hess).ok);
    ASSERT_TRUE(fresh.hessian(*point, 0.7, lambda, hess_fresh).ok);
    EXPECT_EQ(hess, hess_fresh);
  }
}

TEST(Transcription, ReconfigureRefusesAnotherGridOrModelAndABadValue) {
  ProblemConfig c;
  c.N = 8;
  CollocationNlp nlp{c};
  ProblemConfig finer = c;
  finer.N = 16;
  EXPECT_FALSE(CollocationNlp::same_recording(c, finer));
  EXPECT_THROW(nlp.reconfigure(finer), std::invalid_argument);
  ProblemConfig other_model = c;
  other_model.model.links[0].mass += 1;
  EXPECT_FALSE(CollocationNlp::same_recording(c, other_model));
  EXPECT_THROW(nlp.reconfigure(other_model), std::invalid_argument);
  ProblemConfig bad = c;
  bad.contact.kappa = -1;
  EXPECT_THROW(nlp.reconfigure(bad), ConfigError);
  EXPECT_EQ(nlp.config(), c);  // nothing changed
}

TEST(Transcription, AFailedEvaluationNamesTheConstraint) {
  ProblemConfig c;
  c.N = 10;
  CollocationNlp nlp{c};
  std::vector<double> x(nlp.initial_point().begin(), nlp.initial_point().end());
  x[nlp.layout().q(4, 1)] = NAN;
  std::vector<double> g(nlp.num_constraints());
  const auto st = nlp.constraints(x, g);
  EXPECT_FALSE(st.ok);
  EXPECT_EQ(st.stage, 3);  // stage 3 reads node 4 first
  EXPECT_NE(st.message().find("[3]"), std::string::npos) << st.message();
}

}  // namespace
}  // namespace stride::problem
