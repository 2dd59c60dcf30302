// One word table per enum (enum_words.hpp): both directions, the words in the table's order, and
// a key built on it that reads and writes the field through it and refuses other words.

#include "stride/problem/enum_words.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

namespace stride::problem {
namespace {

enum class Colour { kRed, kGreen, kBlue };

constexpr std::array<EnumWord<Colour>, 3> kColourWords{{
    {Colour::kGreen, "green"},
    {Colour::kRed, "red"},
    {Colour::kBlue, "blue"},
}};

struct Paint {
  Colour colour = Colour::kRed;
};

TEST(EnumWords, ReadBothWaysInTheTablesOrder) {
  static_assert(std::string_view(word_of(kColourWords, Colour::kBlue)) == "blue");
  static_assert(*value_of(kColourWords, "red") == Colour::kRed);
  EXPECT_FALSE(value_of(kColourWords, "purple"));
  EXPECT_EQ(words_of(kColourWords), (std::vector<std::string>{"green", "red", "blue"}));
  for (const EnumWord<Colour>& w : kColourWords) {
    EXPECT_EQ(value_of(kColourWords, word_of(kColourWords, w.value)), w.value);
  }
}

TEST(EnumWords, MakeAWordKeyOfTheField) {
  const Key<Paint> k = enum_key<Paint>(
      {.name = "colour", .meaning = "the paint's"}, kColourWords,
      [](auto& p) -> auto& { return p.colour; });
  EXPECT_EQ(k.kind, ValueKind::kWord);
  EXPECT_EQ(k.words, words_of(kColourWords));
  Paint p;
  EXPECT_EQ(std::get<std::string>(k.get(p)), "red");  // the default: the field's
  k.set(p, KeyValue{std::string("blue")});
  EXPECT_EQ(p.colour, Colour::kBlue);
  EXPECT_TRUE(k.accepts(KeyValue{std::string("green")}));
  EXPECT_FALSE(k.accepts(KeyValue{std::string("purple")}));
  const ConfigError e = value_error(k, KeyValue{std::string("gren")}, "paint.colour");
  EXPECT_EQ(e.key(), "paint.colour");
  EXPECT_EQ(e.allowed(), k.allowed() + " (did you mean green?)");
}

}  // namespace
}  // namespace stride::problem
