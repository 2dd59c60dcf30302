// Dolan-Moré profiles on a hand-made table whose every value is known.

#include "stride/compare/performance_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace stride::compare {
namespace {

constexpr double kNo = std::numeric_limits<double>::infinity();

TEST(PerformanceProfile, MatchesAHandMadeTable) {
  // Four problems, three solvers. Ratios to the best of each row:
  //   p0: a 1, b 2, c 4     p1: a 3, b 1, c -     p2: a -, b -, c 1 (c alone)
  //   p3: nobody solved it (counts against everyone)
  const std::vector<std::vector<double>> times{
      {1.0, 2.0, 4.0}, {3.0, 1.0, kNo}, {kNo, NAN, 0.5}, {kNo, kNo, kNo}};
  const PerformanceProfile p = performance_profile(times, {"a", "b", "c"});
  EXPECT_EQ(p.taus, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(p.fraction[0], (std::vector<double>{0.25, 0.25, 0.5, 0.5}));   // a: p0, then p1 at 3
  EXPECT_EQ(p.fraction[1], (std::vector<double>{0.25, 0.5, 0.5, 0.5}));    // b: p1, then p0 at 2
  EXPECT_EQ(p.fraction[2], (std::vector<double>{0.25, 0.25, 0.25, 0.5}));  // c: p2, then p0 at 4
  EXPECT_EQ(p.at(0, 2.5), 0.25);
  EXPECT_EQ(p.at(0, kNo), 0.5);
  EXPECT_EQ(p.at(2, 0.5), 0.0);  // below 1: nothing
}

TEST(PerformanceProfile, TimesBelowTheFloorTie) {
  // 0.1 ms and 0.5 ms are both below the timer floor: a tie, not a factor of 5.
  const PerformanceProfile p = performance_profile({{1e-4, 5e-4}}, {"a", "b"});
  EXPECT_EQ(p.at(0, 1), 1.0);
  EXPECT_EQ(p.at(1, 1), 1.0);
}

TEST(PerformanceProfile, ARowOfTheWrongWidthIsRefused) {
  EXPECT_THROW(performance_profile({{1.0, 2.0}, {1.0}}, {"a", "b"}), std::invalid_argument);
}

}  // namespace
}  // namespace stride::compare
