#include "stride/config/key_yaml.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "stride/problem/near_miss.hpp"

namespace stride::config {
namespace {

using problem::ConfigError;
using problem::ValueKind;

/// The node at a dotted name below `map`; undefined when any part is missing.
YAML::Node at(const YAML::Node& map, const std::string& dotted) {
  YAML::Node n = YAML::Clone(map);
  std::stringstream parts(dotted);
  // reset(), not assignment: assigning a yaml-cpp Node writes into the node it refers to.
  for (std::string part; std::getline(parts, part, '.');) {
    if (!n.IsMap() || !n[part]) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(n[part]);
  }
  return n;
}

[[noreturn]] void refuse(const std::string& key, const YAML::Node& n, const std::string& allowed) {
  throw ConfigError(key, n.IsDefined() ? yaml_text(n) : "(missing)", allowed);
}

KeyValue parse(const YAML::Node& n, const KeySpec& k, const std::string& key) {
  if (n.IsNull() && k.optional) return std::monostate{};
  if (k.kind == ValueKind::kNumbers) {
    if (!n.IsSequence()) refuse(key, n, k.allowed());
    std::vector<double> list;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string entry = key + "[" + std::to_string(i) + "]";
      if (!n[i].IsScalar()) refuse(entry, n[i], "a number");
      try {
        list.push_back(n[i].as<double>());
      } catch (const YAML::Exception&) {
        refuse(entry, n[i], "a number");
      }
    }
    return list;
  }
  if (!n.IsScalar()) refuse(key, n, k.allowed());
  try {
    switch (k.kind) {
      case ValueKind::kInteger:
        return std::int64_t{n.as<long long>()};
      case ValueKind::kNumber:
        return n.as<double>();
      case ValueKind::kFlag:
        return n.as<bool>();
      default:
        return n.Scalar();
    }
  } catch (const YAML::Exception&) {
    refuse(key, n, k.allowed());
  }
}

}  // namespace

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string read_yaml_file(const std::string& path, const std::string& key,
                           const std::string& allowed) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec)) throw ConfigError(key, path, allowed);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

YAML::Node parse_yaml_text(const std::string& text, const std::string& name,
                           const std::string& key) {
  // YAML's printable set excludes the C0 controls but tab, newline and carriage return (and
  // DEL): such a byte means a binary file, and yaml-cpp's message would stop at a NUL.
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      std::ostringstream byte;
      byte << "0x" << std::hex << (c < 16 ? "0" : "") << static_cast<int>(c);
      throw ConfigError(key, name + ": byte " + std::to_string(i + 1) + " is " + byte.str(),
                        "a YAML text file (a control character: is it a binary file?)");
    }
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(key, name + ":" + std::to_string(e.mark.line + 1),
                      "well-formed YAML (" + e.msg + ")");
  } catch (const YAML::Exception& e) {
    throw ConfigError(key, name, std::string("well-formed YAML (") + e.what() + ")");
  }
}

void check_known(const YAML::Node& map, const std::string& where,
                 const std::vector<std::string>& names) {
  if (!map.IsMap()) refuse(where, map, "a map");
  std::map<std::string, std::vector<std::string>> below;  // first segment -> the rest
  for (const std::string& name : names) {
    const auto dot = name.find('.');
    auto& rest = below[name.substr(0, dot)];
    if (dot != std::string::npos) rest.push_back(name.substr(dot + 1));
  }
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    const std::string key = where.empty() ? k : where + "." + k;
    // YAML allows a repeated key to be read as either value; yaml-cpp keeps the first silently.
    if (!seen.insert(k).second) {
      throw ConfigError(key, yaml_text(kv.second), "each key once (it is given twice in this map)");
    }
    if (!below.count(k)) {
      std::string list;
      std::vector<std::string> known;
      for (const auto& [s, rest] : below) {
        list += (list.empty() ? "" : ", ") + s;
        known.push_back(s);
      }
      throw ConfigError(key, yaml_text(kv.second),
                        "a known key; " + (where.empty() ? std::string("top level") : where) +
                            " has: " + list + problem::did_you_mean(k, known));
    }
  }
  for (const auto& [segment, rest] : below) {
    if (!rest.empty() && map[segment])
      check_known(map[segment], where.empty() ? segment : where + "." + segment, rest);
  }
}

std::optional<KeyValue> read_value(const YAML::Node& map, const KeySpec& k,
                                   const std::string& full_name) {
  const YAML::Node n = at(map, k.name);
  if (!n.IsDefined()) return std::nullopt;
  const KeyValue v = parse(n, k, full_name);
  if (!k.accepts(v)) throw problem::value_error(k, v, full_name);
  return v;
}

void write_value(YAML::Emitter& e, const KeySpec& k, const KeyValue& v) {
  if (std::holds_alternative<std::monostate>(v)) {
    e << YAML::Null;
    if (!k.default_note.empty()) e << YAML::Comment("default: " + k.default_note);
  } else if (const auto* list = std::get_if<std::vector<double>>(&v)) {
    e << YAML::Flow << YAML::BeginSeq;
    for (const double x : *list) e << problem::number_text(x);
    e << YAML::EndSeq;
  } else if (const auto* i = std::get_if<std::int64_t>(&v)) {
    e << *i;
  } else {
    e << problem::value_text(v);
  }
}

}  // namespace stride::config
