// The finite-difference checker behind `stride check-derivatives` and `ad-demo`: a NaN in a
// derivative, or an evaluation that reports failure, is a failed check — never "OK".

#include "stride/problem/fd_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dense_nlp.hpp"

namespace {

using stride::problem::check_with_finite_differences;
using stride::testing::DenseNlp;

/// HS71 with one derivative entry replaced: NaN (the evaluation still says ok, as a buggy model
/// would), or an evaluation that reports its failure.
DenseNlp hs71_with(bool nan_in_jacobian, bool failing_objective) {
  DenseNlp base = stride::testing::hs71();
  DenseNlp::Functions fn;
  auto ref = std::make_shared<DenseNlp>(base);
  using Vec = DenseNlp::Vec;
  fn.f = [=](const Vec& x) {
    double f = 0;
    ref->objective(x, f);
    return failing_objective && x[0] > 1.5 ? NAN : f;
  };
  fn.grad = [=](const Vec& x) {
    Vec g(4);
    ref->gradient(x, g);
    return g;
  };
  fn.g = [=](const Vec& x) {
    Vec g(2);
    ref->constraints(x, g);
    return g;
  };
  fn.jac = [=](const Vec& x) {
    Vec j(8);
    ref->jacobian(x, j);
    if (nan_in_jacobian) j[5] = NAN;
    return j;
  };
  fn.hess = [=](const Vec& x, double s, const Vec& l) {
    Vec h(10);
    ref->hessian(x, s, l, h);
    return h;
  };
  return DenseNlp(4, 2, fn, {1.5, 4, 4, 1.5}, {1, 1, 1, 1}, {5, 5, 5, 5}, {25, 40},
                  {stride::testing::kInf, 40});
}

/// A DenseNlp whose NaN entries still report ok: what a model bug looks like to the checker.
class SilentNan final : public stride::problem::Nlp {
 public:
  explicit SilentNan(DenseNlp inner) : in_(std::move(inner)) {}
  std::size_t num_variables() const override { return in_.num_variables(); }
  std::size_t num_constraints() const override { return in_.num_constraints(); }
  std::span<const double> variable_lower() const override { return in_.variable_lower(); }
  std::span<const double> variable_upper() const override { return in_.variable_upper(); }
  std::span<const double> constraint_lower() const override { return in_.constraint_lower(); }
  std::span<const double> constraint_upper() const override { return in_.constraint_upper(); }
  std::span<const double> initial_point() const override { return in_.initial_point(); }
  stride::problem::EvalStatus objective(std::span<const double> x, double& f) override {
    return ok(in_.objective(x, f));
  }
  stride::problem::EvalStatus gradient(std::span<const double> x, std::span<double> g) override {
    return ok(in_.gradient(x, g));
  }
  stride::problem::EvalStatus constraints(std::span<const double> x, std::span<double> g) override {
    return ok(in_.constraints(x, g));
  }
  const stride::problem::SparsityPattern& jacobian_pattern() const override {
    return in_.jacobian_pattern();
  }
  stride::problem::EvalStatus jacobian(std::span<const double> x, std::span<double> v) override {
    return ok(in_.jacobian(x, v));
  }
  const stride::problem::SparsityPattern& hessian_pattern() const override {
    return in_.hessian_pattern();
  }
  stride::problem::EvalStatus hessian(std::span<const double> x, double s,
                                      std::span<const double> l, std::span<double> v) override {
    return ok(in_.hessian(x, s, l, v));
  }
  std::string variable_name(std::size_t i) const override { return in_.variable_name(i); }
  std::string constraint_name(std::size_t j) const override { return in_.constraint_name(j); }

 private:
  static stride::problem::EvalStatus ok(stride::problem::EvalStatus) {
    stride::problem::EvalStatus s;
    s.ok = true;
    return s;
  }
  DenseNlp in_;
};

const std::vector<double> kLambda{0.3, -0.2};

TEST(FdCheck, CorrectDerivativesPass) {
  DenseNlp nlp = hs71_with(false, false);
  const auto r = check_with_finite_differences(nlp, nlp.initial_point(), 1.0, kLambda);
  EXPECT_TRUE(r.ok()) << r.jacobian.error << " " << r.gradient.error << " " << r.hessian.error;
}

/// Regression: `err > worst` is false for NaN, so a NaN entry left the report at "OK".
TEST(FdCheck, ANanInADerivativeFailsTheCheckAndIsNamed) {
  SilentNan nlp(hs71_with(true, false));
  const auto r = check_with_finite_differences(nlp, nlp.initial_point(), 1.0, kLambda);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(std::isinf(r.jacobian.error));
  EXPECT_NE(r.jacobian.where.find("g2"), std::string::npos) << r.jacobian.where;
}

/// Regression: evaluation statuses were ignored.
TEST(FdCheck, AFailedEvaluationFailsTheCheckAndSaysWhere) {
  DenseNlp nlp = hs71_with(false, true);
  const auto r = check_with_finite_differences(nlp, nlp.initial_point(), 1.0, kLambda);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.failed_evaluation.find("objective"), std::string::npos) << r.failed_evaluation;
}

}  // namespace
