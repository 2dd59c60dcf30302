#include "stride/problem/key_table.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "stride/problem/near_miss.hpp"

namespace stride::problem {
namespace {

/// A bound as people write it: 1e6, 1e-12, 0.01, pi/2.
std::string bound_text(double x, bool integer) {
  if (std::fabs(x) == std::numbers::pi / 2) return x > 0 ? "pi/2" : "-pi/2";
  char buf[40];
  if (integer) {
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(x));
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%g", x);
  std::string s = buf;
  // %g's exponent is signed and two digits wide: 1e+06 -> 1e6, 1e-05 -> 1e-5.
  if (const auto e = s.find('e'); e != std::string::npos) {
    std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
    const bool negative = exponent[0] == '-';
    exponent.erase(0, 1);
    while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
    s = mantissa + "e" + (negative ? "-" : "") + exponent;
  }
  return s;
}

std::string with_unit(std::string text, const char* unit) {
  return *unit == 0 ? text : text + " (" + unit + ")";
}

std::string words_text(const std::vector<std::string>& words) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) s += i + 1 == words.size() ? " or " : ", ";
    s += words[i];
  }
  return s;
}

}  // namespace

bool Range::contains(double x) const {
  if (std::isnan(x)) return false;
  if (std::isinf(x)) return x > 0 ? hi == kInf && !hi_open : lo == -kInf && !lo_open;
  return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
}

std::string Range::text(bool integer) const {
  const std::string what = integer ? "an integer" : "a number";
  const bool no_lo = lo == -kInf, no_hi = hi == kInf;
  if (no_lo && no_hi) {
    if (!lo_open && !hi_open) return with_unit("a number, .inf or -.inf", unit);
    return with_unit(integer ? what : "a finite number", unit);
  }
  if (no_hi) {
    return with_unit(
        (integer ? what : "a finite number") + (lo_open ? " > " : " >= ") + bound_text(lo, integer),
        unit);
  }
  if (no_lo) {
    return with_unit(
        (integer ? what : "a finite number") + (hi_open ? " < " : " <= ") + bound_text(hi, integer),
        unit);
  }
  return with_unit(what + " in " + (lo_open ? "(" : "[") + bound_text(lo, integer) + ", " +
                       bound_text(hi, integer) + (hi_open ? ")" : "]"),
                   unit);
}

Range finite(const char* unit) { return {.unit = unit}; }
Range extended(const char* unit) { return {.lo_open = false, .hi_open = false, .unit = unit}; }
Range at_least(double lo, const char* unit) { return {.lo = lo, .lo_open = false, .unit = unit}; }
Range above(double lo, const char* unit) { return {.lo = lo, .unit = unit}; }
Range closed(double lo, double hi, const char* unit) {
  return {.lo = lo, .hi = hi, .lo_open = false, .hi_open = false, .unit = unit};
}
Range left_open(double lo, double hi, const char* unit) {
  return {.lo = lo, .hi = hi, .lo_open = true, .hi_open = false, .unit = unit};
}
Range open(double lo, double hi, const char* unit) { return {.lo = lo, .hi = hi, .unit = unit}; }

std::string KeySpec::allowed() const {
  std::string s;
  switch (kind) {
    case ValueKind::kInteger:
      s = range.text(true);
      break;
    case ValueKind::kNumber:
      s = range.text(false);
      break;
    case ValueKind::kNumbers: {
      const std::string each = range.text(false);
      switch (sizing) {
        case Sizing::kPair:
          s = "[x, y], each " + each;
          break;
        case Sizing::kPerCoordinate:
          s = "a list of numbers, one per coordinate, each " + each;
          break;
        case Sizing::kPerActuated:
          s = "a list of numbers, one per actuated joint, each " + each;
          break;
        case Sizing::kAny:
          s = "a list of numbers, each " + each;
          break;
      }
      break;
    }
    case ValueKind::kWord:
      s = words_text(words);
      break;
    case ValueKind::kFlag:
      s = "true or false";
      break;
    case ValueKind::kText:
      s = "text";
      break;
    case ValueKind::kPath:
      s = "a path";
      break;
  }
  return optional ? s + ", or ~ (the default)" : s;
}

bool KeySpec::accepts(const KeyValue& v) const {
  if (std::holds_alternative<std::monostate>(v)) return optional;
  switch (kind) {
    case ValueKind::kInteger: {
      const auto* i = std::get_if<std::int64_t>(&v);
      return i && range.contains(static_cast<double>(*i));
    }
    case ValueKind::kNumber: {
      const auto* x = std::get_if<double>(&v);
      return x && range.contains(*x);
    }
    case ValueKind::kNumbers: {
      const auto* list = std::get_if<std::vector<double>>(&v);
      if (!list || (sizing == Sizing::kPair && list->size() != 2)) return false;
      for (const double x : *list) {
        if (!range.contains(x)) return false;
      }
      return true;
    }
    case ValueKind::kWord: {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) return false;
      for (const auto& w : words) {
        if (w == *s) return true;
      }
      return false;
    }
    case ValueKind::kFlag:
      return std::holds_alternative<bool>(v);
    case ValueKind::kText:
    case ValueKind::kPath:
      return std::holds_alternative<std::string>(v);
  }
  return false;
}

ConfigError value_error(const KeySpec& k, const KeyValue& v, const std::string& full_name) {
  if (const auto* list = std::get_if<std::vector<double>>(&v);
      list && k.kind == ValueKind::kNumbers && !(k.sizing == Sizing::kPair && list->size() != 2)) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      if (!k.range.contains((*list)[i])) {
        return ConfigError(full_name + "[" + std::to_string(i) + "]", number_text((*list)[i]),
                           k.range.text(false));
      }
    }
  }
  std::string allowed = k.allowed();
  if (const auto* word = std::get_if<std::string>(&v); word && k.kind == ValueKind::kWord) {
    allowed += did_you_mean(*word, k.words);
  }
  return ConfigError(full_name, value_text(v), allowed);
}

std::string number_text(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string value_text(const KeyValue& v) {
  if (std::holds_alternative<std::monostate>(v)) return "~";
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* x = std::get_if<double>(&v)) return number_text(*x);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  std::string s = "[";
  for (const double x : std::get<std::vector<double>>(v)) {
    s += (s.size() > 1 ? ", " : "") + number_text(x);
  }
  return s + "]";
}

void from_key_value(const KeyValue& v, bool& out) { out = std::get<bool>(v); }
void from_key_value(const KeyValue& v, int& out) {
  out = static_cast<int>(std::get<std::int64_t>(v));
}
void from_key_value(const KeyValue& v, std::int64_t& out) { out = std::get<std::int64_t>(v); }
void from_key_value(const KeyValue& v, std::size_t& out) {
  out = static_cast<std::size_t>(std::get<std::int64_t>(v));
}
void from_key_value(const KeyValue& v, double& out) {
  // An integer where a number is asked for is that number (Ipopt's options are read so too).
  if (const auto* i = std::get_if<std::int64_t>(&v)) {
    out = static_cast<double>(*i);
  } else {
    out = std::get<double>(v);
  }
}
void from_key_value(const KeyValue& v, std::string& out) { out = std::get<std::string>(v); }
void from_key_value(const KeyValue& v, std::vector<double>& out) {
  out = std::get<std::vector<double>>(v);
}
void from_key_value(const KeyValue& v, std::optional<std::vector<double>>& out) {
  if (std::holds_alternative<std::monostate>(v)) {
    out.reset();
  } else {
    out = std::get<std::vector<double>>(v);
  }
}

}  // namespace stride::problem
