// The key table: a range writes the text it checks, a key accepts exactly its kind and range,
// every registered default lies in its own key's range, and a bad value is named by its key
// (a list's entry by its index).

#include "stride/problem/key_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "stride/problem/config_keys.hpp"

namespace stride::problem {
namespace {

constexpr double kInf = Range::kInf;

TEST(KeyRange, ChecksWhatItsTextSays) {
  const Range t = left_open(0, 1e6, "s");
  EXPECT_EQ(t.text(false), "a number in (0, 1e6] (s)");
  EXPECT_FALSE(t.contains(0));
  EXPECT_TRUE(t.contains(1e-300));
  EXPECT_TRUE(t.contains(1e6));
  EXPECT_FALSE(t.contains(1e6 * (1 + 1e-15)));
  EXPECT_FALSE(t.contains(NAN));

  EXPECT_EQ(open(-std::numbers::pi / 2, std::numbers::pi / 2, "rad").text(false),
            "a number in (-pi/2, pi/2) (rad)");
  EXPECT_EQ(closed(1e-12, 1e6).text(false), "a number in [1e-12, 1e6]");
  EXPECT_EQ(closed(2, 1000000).text(true), "an integer in [2, 1000000]");

  // An open end at infinity means finite; a closed one lets a bound be .inf.
  EXPECT_EQ(at_least(0).text(false), "a finite number >= 0");
  EXPECT_FALSE(at_least(0).contains(kInf));
  EXPECT_EQ(finite().text(false), "a finite number");
  EXPECT_FALSE(finite().contains(-kInf));
  EXPECT_EQ(extended().text(false), "a number, .inf or -.inf");
  EXPECT_TRUE(extended().contains(kInf));
  EXPECT_TRUE(extended().contains(-kInf));
  EXPECT_FALSE(extended().contains(NAN));
  EXPECT_EQ(above(1).text(false), "a finite number > 1");
  EXPECT_FALSE(above(1).contains(1));
}

TEST(KeySpec, AcceptsItsKindAndRangeOnly) {
  const KeySpec n{.name = "N", .kind = ValueKind::kInteger, .range = closed(2, 10)};
  EXPECT_TRUE(n.accepts(std::int64_t{2}));
  EXPECT_FALSE(n.accepts(std::int64_t{11}));
  EXPECT_FALSE(n.accepts(3.0));  // a number is not an integer
  EXPECT_FALSE(n.accepts(KeyValue{}));

  const KeySpec w{.name = "mode", .kind = ValueKind::kWord, .words = {"a", "b", "c"}};
  EXPECT_EQ(w.allowed(), "a, b or c");
  EXPECT_TRUE(w.accepts(std::string("b")));
  EXPECT_FALSE(w.accepts(std::string("d")));

  const KeySpec pair{
      .name = "com", .kind = ValueKind::kNumbers, .range = finite(), .sizing = Sizing::kPair};
  EXPECT_TRUE(pair.accepts(std::vector<double>{1, 2}));
  EXPECT_FALSE(pair.accepts(std::vector<double>{1, 2, 3}));
  EXPECT_FALSE(pair.accepts(std::vector<double>{1, NAN}));

  const KeySpec optional{.name = "q_final", .kind = ValueKind::kNumbers, .optional = true};
  EXPECT_TRUE(optional.accepts(KeyValue{}));
  EXPECT_NE(optional.allowed().find("~"), std::string::npos);
}

TEST(KeySpec, ABadListEntryIsNamedByItsIndex) {
  ProblemConfig c;
  c.qd_max[1] = -3;
  try {
    c.validate();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "problem.qd_max[1]");
    EXPECT_EQ(e.value(), "-3.0");
    EXPECT_EQ(e.allowed(), "a finite number > 0");
  }
}

TEST(KeyValueText, IsWhatYamlReadsBack) {
  EXPECT_EQ(value_text(1.0), "1.0");
  EXPECT_EQ(value_text(1e-8), "1e-08");
  EXPECT_EQ(value_text(0.1), "0.1");
  EXPECT_EQ(value_text(-kInf), "-.inf");
  EXPECT_EQ(value_text(std::int64_t{7}), "7");
  EXPECT_EQ(value_text(std::vector<double>{0, 2.5}), "[0.0, 2.5]");
  EXPECT_EQ(value_text(true), "true");
  EXPECT_EQ(value_text(KeyValue{}), "~");
  EXPECT_EQ(std::stod(value_text(std::numbers::pi)), std::numbers::pi);
}

/// Every table: unique names, a meaning, a default its own key accepts, get and set agreeing.
template <class Owner>
void expect_sound(const std::vector<Key<Owner>>& keys, const Owner& defaults) {
  std::set<std::string> names;
  for (const Key<Owner>& k : keys) {
    EXPECT_TRUE(names.insert(k.name).second) << "registered twice: " << k.name;
    EXPECT_FALSE(k.meaning.empty()) << k.name;
    EXPECT_FALSE(k.allowed().empty()) << k.name;
    const KeyValue v = k.get(defaults);
    EXPECT_TRUE(k.accepts(v)) << k.name << " = " << value_text(v) << ": " << k.allowed();
    Owner copy = defaults;
    k.set(copy, v);
    EXPECT_TRUE(copy == defaults) << k.name;
  }
}

TEST(ConfigKeys, EveryTableIsSoundAndItsDefaultsAreInRange) {
  expect_sound(problem_keys(), ProblemConfig{});
  expect_sound(chain_keys(), prr_chain());
  for (const Joint& j : prr_chain().joints) expect_sound(joint_keys(), j);
  for (const Link& l : prr_chain().links) expect_sound(link_keys(), l);
  for (const ContactPoint& p : prr_chain().contacts) expect_sound(contact_point_keys(), p);
  expect_sound(joint_keys(), default_joint(0));
  expect_sound(link_keys(), default_link(0));
  expect_sound(contact_point_keys(), default_contact_point(0));
}

TEST(ConfigKeys, ValidationReadsTheTableRanges) {
  // Each scalar problem key, set just outside its range, is refused by name with the table's text.
  for (const Key<ProblemConfig>& k : problem_keys()) {
    if (k.kind != ValueKind::kNumber) continue;
    ProblemConfig c;
    k.set(c,
          k.range.lo_open || k.range.lo == -kInf ? k.range.lo : std::nextafter(k.range.lo, -kInf));
    try {
      c.validate();
      ADD_FAILURE() << "no error for " << k.name;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "problem." + k.name);
      EXPECT_EQ(e.allowed(), k.allowed());
    }
  }
}

}  // namespace
}  // namespace stride::problem
