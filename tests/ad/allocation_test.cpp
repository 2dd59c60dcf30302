// Hot drivers allocate nothing per call: every heap allocation is counted while the drivers run
// on workspaces created beforehand. (A binary of its own: it replaces operator new.)

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "prr_like_transcription.hpp"
#include "stride/ad/batch.hpp"
#include "stride/ad/derivatives.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace stride::ad {
namespace {

namespace st = stride::testing;

TEST(Allocation, DriversAllocateNothingPerCall) {
  const st::PrrLikeLayout lay{23};
  BatchFunction batch(lay.num_vars(), lay.num_outputs(), 6, st::prr_like_blocks(lay));
  const Tape stage = record(16, 6, [](const std::vector<Var>& z, const std::vector<Var>& p) {
    return st::prr_like_stage(z, p);
  });
  SparseJacobian jac(stage);
  SparseHessian hess(stage);
  InterpretedHessian interp(stage);
  Sweeps sweeps(stage);
  auto wt = stage.make_workspace();
  auto wj = jac.make_workspace();
  auto wh = hess.make_workspace();
  const auto p = st::prr_like_params();
  std::vector<double> x(lay.num_vars(), 0.1), w(lay.num_outputs(), 0.5), z(16, 0.2), ws(9, 0.3);
  std::vector<double> y(lay.num_outputs()), jv(batch.jacobian_pattern().nnz()),
      hv(batch.hessian_pattern().nnz()), ys(9), js(jac.pattern().nnz()), hs(hess.pattern().nnz()),
      g(16);
  // First calls may size buffers.
  batch.values(x, p, y);
  batch.jacobian(x, p, jv);
  batch.hessian(x, p, w, hv);
  hess.evaluate(z, p, ws, hs, wh);

  const long before = g_allocations.load();
  for (int rep = 0; rep < 3; ++rep) {
    ASSERT_TRUE(batch.values(x, p, y).ok);
    ASSERT_TRUE(batch.jacobian(x, p, jv).ok);
    ASSERT_TRUE(batch.hessian(x, p, w, hv).ok);
    ASSERT_TRUE(stage.evaluate(z, p, ys, wt).ok);
    ASSERT_TRUE(jac.evaluate(z, p, js, wj).ok);
    ASSERT_TRUE(hess.evaluate(z, p, ws, hs, wh).ok);
    ASSERT_TRUE(interp.evaluate(z, p, ws, hs).ok);
    ASSERT_TRUE(sweeps.gradient(z, p, 8, g).ok);
    ASSERT_TRUE(sweeps.hvp(z, p, ws, z, g).ok);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace stride::ad
