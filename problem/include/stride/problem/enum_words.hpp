#pragma once
// One table per enum of the words the configuration spells its values with, read both ways: the
// key's allowed words, its reader and writer, and the name functions that summaries and messages
// use all come from it, so a value and its word are written once.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stride/problem/key_table.hpp"

namespace stride::problem {

template <class E>
struct EnumWord {
  E value;
  const char* word;
};

/// The word of `value` (every value of the enum has an entry; the first entry otherwise).
template <class E, std::size_t N>
constexpr const char* word_of(const std::array<EnumWord<E>, N>& table, E value) {
  for (const EnumWord<E>& w : table) {
    if (w.value == value) return w.word;
  }
  return table[0].word;
}

/// The value spelt `word`, or none.
template <class E, std::size_t N>
constexpr std::optional<E> value_of(const std::array<EnumWord<E>, N>& table,
                                    std::string_view word) {
  for (const EnumWord<E>& w : table) {
    if (word == w.word) return w.value;
  }
  return std::nullopt;
}

/// The words, in the table's order (a key's allowed words).
template <class E, std::size_t N>
std::vector<std::string> words_of(const std::array<EnumWord<E>, N>& table) {
  std::vector<std::string> words;
  for (const EnumWord<E>& w : table) words.emplace_back(w.word);
  return words;
}

/// A word key of an enum field reached by `field` (as key()'s): its words `table`'s, read and
/// written through it. `spec.kind` and `spec.words` are set here.
template <class Owner, class E, std::size_t N, class Field>
Key<Owner> enum_key(KeySpec spec, const std::array<EnumWord<E>, N>& table, Field field) {
  spec.kind = ValueKind::kWord;
  spec.words = words_of(table);
  return key<Owner>(
      std::move(spec),
      [&table, field](const Owner& o) -> KeyValue { return std::string(word_of(table, field(o))); },
      [&table, field](Owner& o, const KeyValue& v) {
        // The key accepts only its words, so the word has a value.
        field(o) = *value_of(table, std::get<std::string>(v));
      });
}

}  // namespace stride::problem
