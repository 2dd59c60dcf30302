// Batch evaluation: one stage tape over many stages equals the stage-by-stage loop (bit for bit),
// whatever the thread count, with derivatives scattered into one global pattern.

#include "stride/ad/batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "prr_like_transcription.hpp"
#include "stride/ad/recorder.hpp"

namespace stride::ad {
namespace {

namespace st = stride::testing;

using Layout = st::PrrLikeLayout;

std::vector<StageBlock> make_blocks(const Layout& lay) { return st::prr_like_blocks(lay); }

std::vector<double> random_vector(std::size_t n, unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-scale, scale);
  std::vector<double> v(n);
  for (auto& x : v) x = d(rng);
  return v;
}

TEST(Batch, EqualsTheStageByStageLoopBitForBit) {
  const Layout lay{13};  // not a multiple of the lane count
  const auto blocks = make_blocks(lay);
  BatchFunction batch(lay.num_vars(), lay.num_outputs(), 6, blocks);
  const auto x = random_vector(lay.num_vars(), 5, 0.8);
  const auto p = st::prr_like_params();
  const auto w = random_vector(lay.num_outputs(), 6, 1.0);
  const std::size_t nv = lay.num_vars(), no = lay.num_outputs();

  std::vector<double> y(no), jv(batch.jacobian_pattern().nnz()), hv(batch.hessian_pattern().nnz());
  ASSERT_TRUE(batch.values(x, p, y).ok);
  ASSERT_TRUE(batch.jacobian(x, p, jv).ok);
  ASSERT_TRUE(batch.hessian(x, p, w, hv).ok);

  // Reference: every stage on its own, scattered in the same order.
  std::vector<double> y_ref(no, 0.0), j_ref(no * nv, 0.0), h_ref(nv * nv, 0.0);
  std::vector<char> j_mask(no * nv, 0), h_mask(nv * nv, 0);
  for (const auto& blk : blocks) {
    const Tape& t = *blk.tape;
    SparseJacobian jac(t);
    SparseHessian hes(t);
    auto wj = jac.make_workspace();
    auto wh = hes.make_workspace();
    std::vector<double> ps;
    for (auto j : blk.param_map) ps.push_back(p[j]);
    for (std::size_t s = 0; s < blk.num_stages; ++s) {
      std::vector<double> xs, ws, ys(t.num_outputs()), js(jac.pattern().nnz()),
          hs(hes.pattern().nnz());
      for (std::size_t i = 0; i < t.num_inputs(); ++i)
        xs.push_back(x[blk.input_map[s * t.num_inputs() + i]]);
      for (std::size_t k = 0; k < t.num_outputs(); ++k)
        ws.push_back(w[blk.output_map[s * t.num_outputs() + k]]);
      ASSERT_TRUE(t.evaluate(xs, ps, ys).ok);
      ASSERT_TRUE(jac.evaluate(xs, ps, js, wj).ok);
      ASSERT_TRUE(hes.evaluate(xs, ps, ws, hs, wh).ok);
      for (std::size_t k = 0; k < t.num_outputs(); ++k)
        y_ref[blk.output_map[s * t.num_outputs() + k]] += ys[k];
      std::size_t e = 0;
      for (const auto& [i, j] : jac.pattern().entries()) {
        const auto r = static_cast<std::size_t>(blk.output_map[s * t.num_outputs() + i]);
        const auto c = blk.input_map[s * t.num_inputs() + j];
        j_ref[r * nv + c] += js[e++];
        j_mask[r * nv + c] = 1;
      }
      e = 0;
      for (const auto& [i, j] : hes.pattern().entries()) {
        auto r = blk.input_map[s * t.num_inputs() + i], c = blk.input_map[s * t.num_inputs() + j];
        if (r < c) std::swap(r, c);
        h_ref[r * nv + c] += hs[e++];
        h_mask[r * nv + c] = 1;
      }
    }
  }
  for (std::size_t r = 0; r < no; ++r) EXPECT_EQ(y[r], y_ref[r]) << "output " << r;
  std::size_t e = 0, count = 0;
  for (const auto& [r, c] : batch.jacobian_pattern().entries()) {
    EXPECT_EQ(jv[e++], j_ref[r * nv + c]) << "J(" << r << "," << c << ")";
  }
  for (auto m : j_mask) count += m;
  EXPECT_EQ(count, batch.jacobian_pattern().nnz());
  e = count = 0;
  for (const auto& [r, c] : batch.hessian_pattern().entries()) {
    EXPECT_EQ(hv[e++], h_ref[r * nv + c]) << "H(" << r << "," << c << ")";
  }
  for (auto m : h_mask) count += m;
  EXPECT_EQ(count, batch.hessian_pattern().nnz());
  // Constraint rows touch only their stage's 16 variables.
  for (std::size_t r = 1; r < no; ++r) {
    EXPECT_LE(batch.jacobian_pattern().row_begin[r + 1] - batch.jacobian_pattern().row_begin[r],
              16u);
  }
}

TEST(Batch, EqualsTheMonolithicFunction) {
  const Layout lay{9};
  BatchFunction batch(lay.num_vars(), lay.num_outputs(), 6, make_blocks(lay));
  const auto x = random_vector(lay.num_vars(), 21, 0.8);
  const auto p = st::prr_like_params();
  std::vector<double> y(lay.num_outputs());
  ASSERT_TRUE(batch.values(x, p, y).ok);
  const auto ref = st::prr_like_transcription(lay, x, p);
  for (std::size_t r = 0; r < y.size(); ++r)
    EXPECT_NEAR(y[r], ref[r], 1e-12 * (1 + std::fabs(ref[r])));
}

TEST(Batch, ResultsAreBitIdenticalWhateverTheThreadCount) {
  const Layout lay{37};
  const auto x = random_vector(lay.num_vars(), 8, 0.8);
  const auto w = random_vector(lay.num_outputs(), 9, 1.0);
  const auto p = st::prr_like_params();
  std::vector<std::vector<double>> ys, js, hs;
  for (int threads : {1, 2, 3}) {
    BatchFunction batch(lay.num_vars(), lay.num_outputs(), 6, make_blocks(lay),
                        BatchOptions{threads, true, true});
    std::vector<double> y(lay.num_outputs()), j(batch.jacobian_pattern().nnz()),
        h(batch.hessian_pattern().nnz());
    for (int rep = 0; rep < 3; ++rep) {
      ASSERT_TRUE(batch.values(x, p, y).ok);
      ASSERT_TRUE(batch.jacobian(x, p, j).ok);
      ASSERT_TRUE(batch.hessian(x, p, w, h).ok);
    }
    ys.push_back(y);
    js.push_back(j);
    hs.push_back(h);
  }
  for (std::size_t t = 1; t < ys.size(); ++t) {
    EXPECT_EQ(0, std::memcmp(ys[0].data(), ys[t].data(), ys[0].size() * sizeof(double)));
    EXPECT_EQ(0, std::memcmp(js[0].data(), js[t].data(), js[0].size() * sizeof(double)));
    EXPECT_EQ(0, std::memcmp(hs[0].data(), hs[t].data(), hs[0].size() * sizeof(double)));
  }
}

TEST(Batch, NonFiniteValuesNameTheStageAndTheOperation) {
  auto tape =
      std::make_shared<Tape>(record(1, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
        return std::vector<Var>{log(x[0]) * x[0]};
      }));
  StageBlock b{tape, 10, {}, {}, {}};
  for (std::uint32_t s = 0; s < 10; ++s) {
    b.input_map.push_back(s);
    b.output_map.push_back(s);
  }
  BatchFunction batch(10, 10, 0, {b});
  std::vector<double> x(10, 2.0), y(10), h(batch.hessian_pattern().nnz()), w(10, 1.0);
  x[7] = -1.0;
  const EvalStatus st = batch.values(x, {}, y);
  EXPECT_FALSE(st.ok);
  EXPECT_EQ(st.stage, 7);
  EXPECT_EQ(st.op, Op::kLog);
  EXPECT_NE(st.message().find("stage 7"), std::string::npos);
  x[7] = 0.0;  // log(0) * 0: the value is NaN, and so are its derivatives
  EXPECT_FALSE(batch.hessian(x, {}, w, h).ok);
  x[7] = 3.0;
  EXPECT_TRUE(batch.values(x, {}, y).ok);
}

TEST(Batch, RejectsInconsistentLayoutsWithAClearMessage) {
  auto tape =
      std::make_shared<Tape>(record(2, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
        return std::vector<Var>{x[0] * x[1]};
      }));
  StageBlock repeated{tape, 1, {3, 3}, {0}, {}};
  try {
    BatchFunction bad(5, 1, 0, {repeated});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reads variable 3 twice"), std::string::npos) << e.what();
  }
  StageBlock short_map{tape, 2, {0, 1}, {0, 0}, {}};
  EXPECT_THROW(BatchFunction(5, 1, 0, {short_map}), std::invalid_argument);
  StageBlock bad_out{tape, 1, {0, 1}, {4}, {}};
  EXPECT_THROW(BatchFunction(5, 1, 0, {bad_out}), std::invalid_argument);
}

}  // namespace
}  // namespace stride::ad
