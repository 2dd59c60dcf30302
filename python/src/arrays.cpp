#include "arrays.hpp"

#include <algorithm>
#include <string>

namespace py = pybind11;

namespace stride::python {

py::array_t<double> to_array(std::span<const double> values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> read_only(py::array_t<double> a) {
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

std::span<const double> checked(const Array& a, std::size_t n, const char* what,
                                const char* whose) {
  if (a.ndim() != 1 || static_cast<std::size_t>(a.size()) != n) {
    throw py::value_error(std::string(what) + ": " + std::to_string(a.size()) + " values (shape " +
                          std::string(py::str(py::tuple(a.attr("shape")))) + "); " + whose +
                          " has " + std::to_string(n));
  }
  return {a.data(), n};
}

}  // namespace stride::python
