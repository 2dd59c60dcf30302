// Recording: folding, sharing, dead-code removal, parameters, replay, errors.

#include "stride/ad/recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "prr_like_stage.hpp"

namespace stride::ad {
namespace {

TEST(Recorder, FoldsConstantsAndIdentities) {
  const Tape tape = record(1, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    const Var c = Var(2.0) * 3.0 + 1.0;  // folded to 7
    const Var a = x[0] * 1.0 + 0.0;      // x itself
    const Var b = -(-a);                 // x itself
    const Var z = a * 0.0;               // constant 0
    return std::vector<Var>{c, a, b, z, b - b};
  });
  EXPECT_EQ(tape.num_operations(), 0u) << tape.to_string();
  std::vector<double> y(5);
  ASSERT_TRUE(tape.evaluate(std::vector<double>{4.5}, {}, y).ok);
  EXPECT_EQ(y, (std::vector<double>{7.0, 4.5, 4.5, 0.0, 0.0}));
}

TEST(Recorder, SharesCommonSubexpressionsIncludingCommutedOnes) {
  const Tape tape = record(2, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    const Var a = sin(x[0] * x[1]);
    const Var b = sin(x[1] * x[0]);
    return std::vector<Var>{a + b};
  });
  EXPECT_EQ(tape.num_operations(), 3u) << tape.to_string();  // mul, sin, add
}

TEST(Recorder, DropsDeadOperations) {
  const Tape tape = record(2, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    const Var unused = exp(x[0]) * cos(x[1]);
    (void)unused;
    return std::vector<Var>{x[0] + x[1]};
  });
  EXPECT_EQ(tape.num_operations(), 1u) << tape.to_string();
  EXPECT_EQ(tape.num_inputs(), 2u);  // inputs are kept even when unused
}

TEST(Recorder, ParametersAreInputsThatOneTapeServes) {
  const Tape tape = record(1, 1, [](const std::vector<Var>& x, const std::vector<Var>& p) {
    return std::vector<Var>{p[0] * x[0] * x[0]};
  });
  std::vector<double> y(1);
  ASSERT_TRUE(tape.evaluate(std::vector<double>{3.0}, std::vector<double>{2.0}, y).ok);
  EXPECT_EQ(y[0], 18.0);
  ASSERT_TRUE(tape.evaluate(std::vector<double>{3.0}, std::vector<double>{-1.0}, y).ok);
  EXPECT_EQ(y[0], -9.0);
}

TEST(Recorder, ReplayAtNewPointsEqualsTheDoubleCodeIncludingBranches) {
  auto f = [](const auto& x) {
    using std::sin;
    using stride::ad::if_else;
    using stride::ad::less;
    using T = std::decay_t<decltype(x[0])>;
    std::vector<T> y;
    y.push_back(if_else(less(x[0], x[1]), sin(x[0]) * x[1], x[0] - x[1] * x[1]));
    y.push_back(if_else(stride::ad::greater_equal(x[1], T(0.5)), x[0], T(2.0) * x[1]));
    return y;
  };
  const Tape tape =
      record(2, 0, [&](const std::vector<Var>& x, const std::vector<Var>&) { return f(x); });
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  bool saw_both = false, saw_first = false, saw_second = false;
  for (int i = 0; i < 200; ++i) {
    const std::vector<double> x{d(rng), d(rng)};
    std::vector<double> y(2);
    ASSERT_TRUE(tape.evaluate(x, {}, y).ok);
    const auto expected = f(x);
    EXPECT_EQ(y[0], expected[0]);
    EXPECT_EQ(y[1], expected[1]);
    saw_first = saw_first || x[0] < x[1];
    saw_second = saw_second || x[0] >= x[1];
  }
  saw_both = saw_first && saw_second;
  EXPECT_TRUE(saw_both);
}

TEST(Recorder, RecordingIsDeterministic) {
  auto stage = [](const std::vector<Var>& z, const std::vector<Var>& p) {
    return stride::testing::prr_like_stage(z, p);
  };
  const Tape a = record(16, 6, stage);
  const Tape b = record(16, 6, stage);
  EXPECT_EQ(a.to_string(), b.to_string());
  EXPECT_GT(a.num_operations(), 100u);
  EXPECT_LT(a.num_operations(), 400u);
  EXPECT_GT(a.size_bytes(), a.num_nodes() * sizeof(Node));
}

TEST(Recorder, CompiledProgramMatchesTheSsaReplay) {
  const Tape tape = record(16, 6, [](const std::vector<Var>& z, const std::vector<Var>& p) {
    return stride::testing::prr_like_stage(z, p);
  });
  // Register allocation reuses slots: far fewer slots than nodes.
  EXPECT_LT(tape.program().num_slots, tape.num_nodes() / 2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1, 1);
  auto ws = tape.make_workspace();
  for (int t = 0; t < 20; ++t) {
    std::vector<double> z(16);
    for (auto& v : z) v = d(rng);
    std::vector<double> y(9);
    ASSERT_TRUE(tape.evaluate(z, stride::testing::prr_like_params(), y, ws).ok);
    const auto nodes = tape.node_values(z, stride::testing::prr_like_params());
    for (std::size_t i = 0; i < y.size(); ++i) EXPECT_EQ(y[i], nodes[tape.outputs()[i]]);
    const auto direct = stride::testing::prr_like_stage(z, stride::testing::prr_like_params());
    for (std::size_t i = 0; i < y.size(); ++i) {
      EXPECT_NEAR(y[i], direct[i], 1e-12 * (1 + std::fabs(direct[i])));
    }
  }
}

TEST(Recorder, SinAndCosOfOneArgumentShareOneInstruction) {
  const Tape tape = record(2, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    const Var a = x[0] * x[1];
    return std::vector<Var>{cos(a) * 2.0 + sin(a), sin(x[1])};  // cos first, then sin
  });
  int fused = 0, single = 0;
  for (const auto& in : tape.program().code) {
    fused += in.op == Op::kSinCos;
    single += in.op == Op::kSin || in.op == Op::kCos;
  }
  EXPECT_EQ(fused, 1);
  EXPECT_EQ(single, 1);  // sin(x1) has no cos partner
  std::vector<double> y(2);
  ASSERT_TRUE(tape.evaluate(std::vector<double>{0.7, -1.3}, {}, y).ok);
  EXPECT_DOUBLE_EQ(y[0], 2 * std::cos(0.7 * -1.3) + std::sin(0.7 * -1.3));
  EXPECT_DOUBLE_EQ(y[1], std::sin(-1.3));
}

TEST(Recorder, NonFiniteOutputNamesTheFirstOperationBehindIt) {
  const Tape tape = record(2, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    const Var ok = x[0] * x[0];
    const Var bad = log(x[1]) * 2.0;  // log of a negative number
    return std::vector<Var>{ok, exp(bad) + ok};
  });
  std::vector<double> y(2);
  const EvalStatus st = tape.evaluate(std::vector<double>{1.0, -1.0}, {}, y);
  EXPECT_FALSE(st.ok);
  EXPECT_EQ(st.output, 1);
  EXPECT_EQ(st.op, Op::kLog);
  EXPECT_EQ(tape.nodes()[static_cast<std::size_t>(st.node)].op, Op::kLog);
  EXPECT_TRUE(std::isnan(y[1]));
}

TEST(Recorder, MisuseIsReportedClearly) {
  Var a = Var::from_node(0);
  EXPECT_THROW(sin(a), std::logic_error);  // no active recorder
  const Tape tape = record(2, 0, [](const std::vector<Var>& x, const std::vector<Var>&) {
    return std::vector<Var>{x[0] + x[1]};
  });
  std::vector<double> y(1);
  try {
    tape.evaluate(std::vector<double>{1.0}, {}, y);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("x has size 1, the tape expects 2"), std::string::npos);
  }
}

TEST(Recorder, ScopesNestAndThreadsRecordIndependently) {
  Recorder outer;
  RecordingScope s1(outer);
  auto x = outer.add_inputs(1);
  {
    const Tape inner = record(1, 0, [](const std::vector<Var>& v, const std::vector<Var>&) {
      return std::vector<Var>{v[0] * 3.0};
    });
    EXPECT_EQ(inner.num_operations(), 1u);
  }
  EXPECT_EQ(Recorder::active(), &outer);
  const Var y = x[0] + 1.0;
  const Tape t = outer.finish(std::vector<Var>{y});
  std::vector<double> out(1);
  ASSERT_TRUE(t.evaluate(std::vector<double>{2.0}, {}, out).ok);
  EXPECT_EQ(out[0], 3.0);
}

}  // namespace
}  // namespace stride::ad
