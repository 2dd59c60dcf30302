#pragma once
// A table of configuration keys, each registered once with its type, range, default and
// meaning; readers, range checks, writers and the reference (docs/config.md) are derived from
// the one registration, as Ipopt derives parsing, checking and documentation from
// RegisterOptions. Generic over the struct that holds the values (the problem, a chain's joint,
// a backend's options, the app's run configuration): a key reads and writes its field through
// get/set, and its default is the field's value in a default-constructed owner.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "stride/problem/config_error.hpp"

namespace stride::problem {

enum class ValueKind {
  kInteger,
  kNumber,
  kNumbers,  // a list of numbers (each in the key's range)
  kWord,     // one of a fixed set of words
  kFlag,     // true or false
  kText,     // any text (a name)
  kPath,     // a file's path
};

/// A key's value; std::monostate: absent (an optional key whose default is computed).
using KeyValue =
    std::variant<std::monostate, bool, std::int64_t, double, std::string, std::vector<double>>;

/// An interval of numbers that writes its own documentation ("a number in (0, 1e6] (s)"). An
/// open end at infinity excludes infinity (the number is finite), a closed one allows it (a
/// bound that may be .inf); NaN is never inside.
struct Range {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf, hi = kInf;
  bool lo_open = true, hi_open = true;
  const char* unit = "";  // e.g. "s", written after the interval (a literal)

  bool contains(double x) const;
  std::string text(bool integer) const;
};

/// Any finite number (an integer key: any integer).
Range finite(const char* unit = "");
/// Any number, .inf and -.inf included.
Range extended(const char* unit = "");
Range at_least(double lo, const char* unit = "");
Range above(double lo, const char* unit = "");
/// [lo, hi], and (lo, hi] for a quantity that must be positive.
Range closed(double lo, double hi, const char* unit = "");
Range left_open(double lo, double hi, const char* unit = "");
Range open(double lo, double hi, const char* unit = "");

/// How many entries a kNumbers key holds; the owner's validation checks the counts that depend
/// on other keys (one per coordinate of the model...), a reader the fixed ones.
enum class Sizing { kAny, kPerCoordinate, kPerActuated, kPair };

/// Everything about a key but how its owner stores it.
struct KeySpec {
  std::string name = {};  // dotted below the table's prefix ("contact.kappa"); `[]`-free
  ValueKind kind = ValueKind::kNumber;
  std::string meaning = {};             // one line, for the reference
  Range range = {};                     // kInteger, kNumber, each entry of kNumbers
  std::vector<std::string> words = {};  // kWord: the allowed words, in the order the docs list them
  Sizing sizing = Sizing::kAny;         // kNumbers
  bool optional = false;                // may be absent; the reader takes YAML null (`~`) for that
  /// An optional key absent is left out of a written configuration instead of written `~`: for
  /// a key most configurations never give (a joint's parent).
  bool hide_absent = false;
  std::string default_note = {};  // the reference's default when it is not a plain value

  /// What a value may be, for messages and the reference: "an integer in [2, 1000000]",
  /// "primal, primal-dual or ipopt", "[x, y]", "a list of numbers, one per coordinate".
  std::string allowed() const;
  /// Whether `v` has this key's type and lies in its range (each entry, for a list); an absent
  /// value is accepted when the key is optional. Sizes other than kPair are not judged here.
  bool accepts(const KeyValue& v) const;
};

template <class Owner>
struct Key : KeySpec {
  std::function<KeyValue(const Owner&)> get;
  std::function<void(Owner&, const KeyValue&)> set;  // the value has been accepted
};

/// A value as a user writes it in YAML: numbers by their shortest exact text, always with a
/// `.` or an exponent (1.0, 1e-08, -.inf), lists as [a, b], flags as true/false.
std::string value_text(const KeyValue& v);
/// A number as value_text writes it.
std::string number_text(double x);

// Conversions between a field's C++ type and a KeyValue, for key() below.
inline KeyValue to_key_value(bool b) { return b; }
inline KeyValue to_key_value(int i) { return std::int64_t{i}; }
inline KeyValue to_key_value(std::int64_t i) { return i; }
inline KeyValue to_key_value(std::size_t i) { return static_cast<std::int64_t>(i); }
inline KeyValue to_key_value(double x) { return x; }
inline KeyValue to_key_value(const std::string& s) { return s; }
inline KeyValue to_key_value(const std::vector<double>& v) { return v; }
inline KeyValue to_key_value(const std::optional<std::vector<double>>& v) {
  return v ? KeyValue{*v} : KeyValue{};
}
void from_key_value(const KeyValue& v, bool& out);
void from_key_value(const KeyValue& v, int& out);
void from_key_value(const KeyValue& v, std::int64_t& out);
void from_key_value(const KeyValue& v, std::size_t& out);
void from_key_value(const KeyValue& v, double& out);
void from_key_value(const KeyValue& v, std::string& out);
void from_key_value(const KeyValue& v, std::vector<double>& out);
void from_key_value(const KeyValue& v, std::optional<std::vector<double>>& out);

/// A key stored in one field, reached by `field`: a generic lambda such as
/// `[](auto& c) -> auto& { return c.contact.kappa; }` (called on const and non-const owners).
template <class Owner, class Field>
Key<Owner> key(KeySpec spec, Field field) {
  Key<Owner> k{std::move(spec), {}, {}};
  k.get = [field](const Owner& o) { return to_key_value(field(o)); };
  k.set = [field](Owner& o, const KeyValue& v) { from_key_value(v, field(o)); };
  return k;
}

/// A key whose value is not one field (a pair of members, an enum): get and set by hand.
template <class Owner>
Key<Owner> key(KeySpec spec, std::function<KeyValue(const Owner&)> get,
               std::function<void(Owner&, const KeyValue&)> set) {
  return Key<Owner>{std::move(spec), std::move(get), std::move(set)};
}

/// Key `k` of an Inner reached from an Outer by `member` (a generic lambda such as
/// `[](auto& r) -> auto& { return r.mpc; }`), named prefix + its name: how a layer's table joins
/// the table of the configuration that holds its options.
template <class Outer, class Inner, class Member>
Key<Outer> lifted(const Key<Inner>& k, const std::string& prefix, Member member) {
  Key<Outer> out{static_cast<const KeySpec&>(k), {}, {}};
  out.name = prefix + k.name;
  out.get = [get = k.get, member](const Outer& o) { return get(member(o)); };
  out.set = [set = k.set, member](Outer& o, const KeyValue& v) { set(member(o), v); };
  return out;
}

/// Throws ConfigError for the first key of `keys` whose value in `o` is out of its range (a list:
/// its first entry out of range, as `prefix name[i]`), naming prefix + name.
template <class Owner>
void check_ranges(const std::vector<Key<Owner>>& keys, const Owner& o, const std::string& prefix);

/// The ConfigError of a value `v` of key `k` that k.accepts() refused, naming the key (a list's
/// entry by its index) and what is allowed.
ConfigError value_error(const KeySpec& k, const KeyValue& v, const std::string& full_name);

template <class Owner>
void check_ranges(const std::vector<Key<Owner>>& keys, const Owner& o, const std::string& prefix) {
  for (const Key<Owner>& k : keys) {
    const KeyValue v = k.get(o);
    if (!k.accepts(v)) throw value_error(k, v, prefix + k.name);
  }
}

}  // namespace stride::problem
