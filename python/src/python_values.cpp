#include "python_values.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <sstream>

namespace py = pybind11;

namespace stride::python {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

std::string number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::ostringstream os;
  os << std::setprecision(17) << v;
  std::string s = os.str();
  // "1" would read back as an integer: a float stays a float.
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

bool is_integer_like(py::handle v) {
  // numpy's integers are not Python ints but have __index__; bools were taken before.
  return py::isinstance<py::int_>(v) || (!py::isinstance<py::float_>(v) &&
                                         py::hasattr(v, "__index__") && !py::hasattr(v, "shape"));
}

}  // namespace

std::string yaml_flow(py::handle value, const std::string& where) {
  if (value.is_none()) return "~";
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::hasattr(value, "dtype") && py::hasattr(value, "tolist")) {
    // A numpy array or scalar: as the Python values it holds (np.bool_ included).
    return yaml_flow(value.attr("tolist")(), where);
  }
  if (is_integer_like(value)) return py::str(py::int_(py::reinterpret_borrow<py::object>(value)));
  if (py::isinstance<py::float_>(value)) return number(value.cast<double>());
  if (py::isinstance<py::str>(value)) return quoted(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    std::string out = "{";
    bool first = true;
    for (const auto& kv : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(kv.first)) {
        throw py::type_error(where + ": a map's keys are strings, not " +
                             std::string(py::str(py::repr(kv.first))));
      }
      const std::string key = kv.first.cast<std::string>();
      out += (first ? "" : ", ") + quoted(key) + ": " +
             yaml_flow(kv.second, where.empty() ? key : where + "." + key);
      first = false;
    }
    return out + "}";
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string out = "[";
    bool first = true;
    for (const auto& item : value) {
      out += (first ? "" : ", ") + yaml_flow(item, where);
      first = false;
    }
    return out + "]";
  }
  throw py::type_error((where.empty() ? std::string("a configuration") : where) +
                       ": a value of type " +
                       std::string(py::str(value.get_type().attr("__name__"))) +
                       " (allowed: None, bool, int, float, str, list, tuple, dict, numpy arrays)");
}

namespace {

py::object scalar(const YAML::Node& node) {
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return py::str(s);  // quoted in the text: a string
  if (s == "~" || s == "null" || s == "Null" || s == "NULL" || s.empty()) return py::none();
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf") {
    return py::float_(std::numeric_limits<double>::infinity());
  }
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") {
    return py::float_(-std::numeric_limits<double>::infinity());
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    return py::float_(std::numeric_limits<double>::quiet_NaN());
  }
  {
    std::istringstream in(s);
    long long i = 0;
    if (in >> i && in.eof()) return py::int_(i);
  }
  {
    std::istringstream in(s);
    in.imbue(std::locale::classic());
    double d = 0;
    if (in >> d && in.eof()) return py::float_(d);
  }
  return py::str(s);
}

}  // namespace

py::object from_yaml(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : node) d[py::str(kv.first.as<std::string>())] = from_yaml(kv.second);
      return py::object(std::move(d));
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& item : node) l.append(from_yaml(item));
      return py::object(std::move(l));
    }
    case YAML::NodeType::Scalar:
      return scalar(node);
    default:
      return py::none();
  }
}

}  // namespace stride::python
