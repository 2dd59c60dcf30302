// Records f(x) = x0^2 sin(x1), evaluates its exact Hessian through the installed library.
#include <cmath>
#include <cstdio>
#include <stride/ad/derivatives.hpp>
#include <stride/ad/recorder.hpp>
#include <vector>

int main() {
  namespace ad = stride::ad;
  const ad::Tape tape = ad::record(2, 0, [](const std::vector<ad::Var>& x, const auto&) {
    return std::vector<ad::Var>{x[0] * x[0] * sin(x[1])};
  });
  ad::SparseHessian hess(tape);
  auto ws = hess.make_workspace();
  const std::vector<double> x{1.5, 0.3}, w{1.0};
  std::vector<double> h(hess.pattern().nnz());
  if (!hess.evaluate(x, {}, w, h, ws).ok || h.size() != 3) return 1;
  const double expect[3] = {2 * std::sin(0.3), 2 * 1.5 * std::cos(0.3), -1.5 * 1.5 * std::sin(0.3)};
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(h[k] - expect[k]) > 1e-14) return 1;
  }
  std::printf("consumer: find_package(stride) works; Hessian of x0^2 sin(x1) exact\n");
  return 0;
}
