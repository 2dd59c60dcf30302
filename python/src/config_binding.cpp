// stride.Config: a run configuration from a YAML file, a dict or text, changed key by key with
// `.set`, written back with `.to_yaml()`. Every change goes through the configuration's own
// reader (the key table, its checks, its ConfigError naming the key), as `--set` does.

#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <optional>
#include <vector>

#include "bindings.hpp"
#include "python_values.hpp"

namespace py = pybind11;

namespace stride::python {

namespace {

Config from_text(const std::string& text, const std::string& name, const std::string& path,
                 const std::vector<std::string>& overrides = {}) {
  py::gil_scoped_release nogil;  // a model read from MJCF, a memory check: numerics, not Python
  return {config::parse_run_config_text(text, name, overrides, path), path};
}

std::vector<std::string> assignments(const py::dict& overrides) {
  std::vector<std::string> out;
  for (const auto& kv : overrides) {
    const std::string key = py::str(kv.first);
    out.push_back(key + "=" + yaml_flow(kv.second, key));
  }
  return out;
}

}  // namespace

void bind_config(py::module_& m) {
  m.def(
      "_yaml_flow", [](py::handle v, const std::string& key) { return yaml_flow(v, key); },
      py::arg("value"), py::arg("key") = "", "A Python value as the YAML --set takes.");
  py::class_<Config>(m, "Config", R"doc(
A run configuration: the problem, the solver and its options, the strategy, the mpc section.

Built from a YAML file (``Config.from_yaml``), a dict (``Config(dict)`` / ``Config.from_dict``)
or YAML text (``Config.from_text``); every value is checked by stride's key table, and a bad one
raises ``stride.ConfigError`` naming the key, the value and what is allowed (docs/config.md
lists every key). Configurations compare by their YAML and pickle as it.)doc")
      .def(py::init([](std::optional<py::dict> data) {
             if (!data) return from_text("", "config", "");
             return from_text(yaml_flow(*data, ""), "config (a dict)", "");
           }),
           py::arg("data") = py::none(),
           "The defaults (the paper's reference problem), or the configuration a dict gives, "
           "nested as the YAML file is ({'problem': {'N': 100}}).")
      .def_static(
          "from_yaml",
          [](const std::string& path, std::optional<py::dict> overrides) {
            const std::vector<std::string> o =
                overrides ? assignments(*overrides) : std::vector<std::string>{};
            py::gil_scoped_release nogil;
            return Config{config::load_run_config(path, o), path};
          },
          py::arg("path"), py::arg("overrides") = py::none(),
          "Reads a YAML file (relative paths in it resolve beside it), then applies `overrides` "
          "({'problem.N': 100}) as --set does.")
      .def_static(
          "from_dict",
          [](const py::dict& data) {
            return from_text(yaml_flow(data, ""), "config (a dict)", "");
          },
          py::arg("data"), "The configuration a nested dict gives ({'problem': {'N': 100}}).")
      .def_static(
          "from_text", [](const std::string& text) { return from_text(text, "config (text)", ""); },
          py::arg("text"), "The configuration YAML text gives.")
      .def(
          "set",
          [](Config& c, const std::string& key, py::handle value) -> Config& {
            const std::string assignment = key + "=" + yaml_flow(value, key);
            const std::string text = config::to_yaml(c.rc);
            c = from_text(text, c.path.empty() ? "config" : c.path, c.path, {assignment});
            return c;
          },
          py::arg("key"), py::arg("value"), py::return_value_policy::reference_internal,
          "Sets one key by its dotted name (`problem.N`, `solver.ipopt.tol`, "
          "`strategy.type`), checked as `--set key=value` is; returns the configuration, so "
          "calls chain. A bad key or value raises ConfigError and leaves it unchanged.")
      .def(
          "with_",
          [](const Config& c, const py::dict& overrides) {
            return from_text(config::to_yaml(c.rc), c.path.empty() ? "config" : c.path, c.path,
                             assignments(overrides));
          },
          py::arg("overrides"),
          "A copy with `overrides` ({'problem.N': 100, 'problem.slope': 0.1}) applied.")
      .def(
          "to_yaml", [](const Config& c) { return config::to_yaml(c.rc); },
          "The effective configuration as YAML: `stride solve` runs the same problem from it.")
      .def(
          "to_dict", [](const Config& c) { return from_yaml(YAML::Load(config::to_yaml(c.rc))); },
          "The effective configuration as nested dicts (the YAML's).")
      .def_property_readonly(
          "path", [](const Config& c) { return c.path; },
          "The file it was read from ('' when built from data).")
      .def_property_readonly("backend", [](const Config& c) { return c.rc.backend; })
      .def_property_readonly("strategy", [](const Config& c) { return c.rc.strategy.type; })
      .def(
          "__eq__",
          [](const Config& a, const Config& b) {
            return config::to_yaml(a.rc) == config::to_yaml(b.rc);
          },
          py::is_operator())  // another type: NotImplemented, so == says False
      .def("__copy__", [](const Config& c) { return c; })
      .def("__deepcopy__", [](const Config& c, py::dict) { return c; })
      .def("__repr__",
           [](const Config& c) {
             const auto& p = c.rc.problem;
             return "<stride.Config " + (c.path.empty() ? std::string("(data)") : c.path) +
                    ": N=" + std::to_string(p.N) + ", " + c.rc.strategy.type + " on " +
                    c.rc.backend + ">";
           })
      .def(py::pickle([](const Config& c) { return py::make_tuple(config::to_yaml(c.rc), c.path); },
                      [](const py::tuple& t) {
                        if (t.size() != 2)
                          throw std::runtime_error("stride.Config: a pickle of another shape");
                        return from_text(t[0].cast<std::string>(), "config (unpickled)",
                                         t[1].cast<std::string>());
                      }));
}

}  // namespace stride::python
