// "Did you mean" (near_miss.hpp): the edit distance against worked cases, and which name is
// offered: the one nearest within a third of the given length, none for a tie, a far miss or
// an exact match.

#include "stride/problem/near_miss.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace stride::problem {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // two substitutions and an insertion
  EXPECT_EQ(edit_distance("slop", "slope"), 1u);
  EXPECT_EQ(edit_distance("kapa", "kappa"), 1u);
  EXPECT_EQ(edit_distance("ab", "ba"), 1u);  // one swap of neighbours
  EXPECT_EQ(edit_distance("tpye", "type"), 1u);
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);  // optimal string alignment, not Damerau's 2
  EXPECT_EQ(edit_distance("slope", "slope"), 0u);
}

TEST(NearestName, OffersTheOneNearestWithinAThirdOfTheLength) {
  const std::vector<std::string> keys{"N",       "T",       "slope",   "distance",
                                      "gravity", "q_final", "qd_final"};
  EXPECT_EQ(nearest_name("slop", keys), "slope");
  EXPECT_EQ(nearest_name("distnace", keys), "distance");
  EXPECT_EQ(nearest_name("qd_finall", keys), "qd_final");
  EXPECT_EQ(nearest_name("colour", keys), "");  // nothing near
  EXPECT_EQ(nearest_name("slope", keys), "");   // not a miss
  EXPECT_EQ(nearest_name("q_finals", keys), "q_final");
  // One edit from both q_final and qd_final: a tie offers neither.
  EXPECT_EQ(nearest_name("qf_final", std::vector<std::string>{"q_final", "qd_final"}), "");
  EXPECT_EQ(nearest_name("M", keys), "");  // one edit from N and T alike
  EXPECT_EQ(did_you_mean("gravty", keys), " (did you mean gravity?)");
  EXPECT_EQ(did_you_mean("colour", keys), "");
}

}  // namespace
}  // namespace stride::problem
