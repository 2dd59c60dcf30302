#pragma once
// Python values to the YAML text stride's configuration reader takes, and YAML back to Python:
// a configuration given as a dict, a `.set(key, value)`, and `.to_dict()` go through the same
// reader and key table as a file and `--set`, so they meet the same checks and errors.

#include <pybind11/pybind11.h>

#include <string>

namespace YAML {
class Node;
}

namespace stride::python {

/// `value` as one YAML flow value: None ~, bools, integers, floats (.inf, -.inf, .nan; 17
/// significant digits), strings (double-quoted), lists, tuples and numpy arrays as sequences,
/// dicts as maps. A value of another type is a TypeError naming `where` (the key it was for).
std::string yaml_flow(pybind11::handle value, const std::string& where);

/// A YAML node as Python: maps as dicts, sequences as lists, plain scalars as None, bool, int or
/// float where they read as one (as the configuration's reader reads them), else str.
pybind11::object from_yaml(const YAML::Node& node);

}  // namespace stride::python
