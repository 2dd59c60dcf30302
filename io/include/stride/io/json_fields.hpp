#pragma once
// One list of keys per type, walked both ways: a type's `fields(s, f)` calls f(key, member) for
// each of its JSON keys, and write_fields/read_fields walk it with a writer or a reader, so a key
// cannot be written under one name and read under another (summary.hpp's types, study's cell
// results). `fields` is found by argument-dependent lookup: declare it in the type's namespace.

#include <nlohmann/json.hpp>
#include <optional>
#include <type_traits>

namespace stride::io {

/// Writes each field under its key; an absent optional is left out.
struct JsonWriter {
  nlohmann::json& j;
  template <class T>
  void operator()(const char* key, const T& v) const {
    j[key] = v;
  }
  template <class T>
  void operator()(const char* key, const std::optional<T>& v) const {
    if (v) j[key] = *v;
  }
};

/// Reads each field that is there and not null; the others keep their defaults (a file written
/// by an earlier stride, without the newer keys, reads).
struct JsonReader {
  const nlohmann::json& j;
  template <class T>
  void operator()(const char* key, T& v) const {
    const auto it = j.find(key);
    if (it != j.end() && !it->is_null()) it->get_to(v);
  }
  template <class T>
  void operator()(const char* key, std::optional<T>& v) const {
    const auto it = j.find(key);
    if (it != j.end() && !it->is_null()) v = it->get<T>();
  }
};

/// Whether S is T, const or not: the constraint each `fields` overload is selected by.
template <class S, class T>
constexpr bool is_type = std::is_same_v<std::remove_const_t<S>, T>;

template <class T>
void write_fields(nlohmann::json& j, const T& s) {
  j = nlohmann::json::object();
  fields(s, JsonWriter{j});
}

template <class T>
void read_fields(const nlohmann::json& j, T& s) {
  s = {};
  fields(s, JsonReader{j});
}

/// An optional as JSON, null when absent (for keys that are always written).
template <class T>
nlohmann::json or_null(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace stride::io
