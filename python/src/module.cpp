// stride._core: the compiled half of `import stride` (the Python half, python/stride/, gives
// the Result and the friendly signatures). ConfigError crosses into Python as
// stride.ConfigError with the key, the value and what is allowed.

#include "bindings.hpp"
#include "stride/problem/config_error.hpp"

namespace py = pybind11;

namespace stride::python {

void bind_errors(py::module_& m) {
  (void)m;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const problem::ConfigError& e) {
      const py::object cls = py::module_::import("stride._errors").attr("ConfigError");
      const py::object error = cls(e.what(), e.key(), e.value(), e.allowed());
      PyErr_SetObject(cls.ptr(), error.ptr());
    }
  });
}

}  // namespace stride::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "stride's C++ core; import stride, not this.";
  m.attr("__version__") = STRIDE_VERSION;
  stride::python::bind_errors(m);
  stride::python::bind_config(m);
  stride::python::bind_solve(m);
  stride::python::bind_nlp(m);
  stride::python::bind_engines(m);
}
