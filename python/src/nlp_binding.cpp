// stride.Nlp: the transcribed problem itself, for a solver of the user's (scipy, cyipopt): the
// point, the bounds, f, its gradient, g, its Jacobian and the Hessian of the Lagrangian, exact
// and sparse, with fixed patterns given as (row, col) arrays once. Every evaluation checks the
// sizes it is given, releases the GIL, and raises stride.EvaluationError naming where a NaN or
// Inf appeared. One Nlp evaluates on one thread at a time (a lock); two Nlps run in parallel.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <sstream>

#include "arrays.hpp"
#include "bindings.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace py = pybind11;

namespace stride::python {

namespace {

struct Nlp {
  Config config;
  std::unique_ptr<problem::CollocationNlp> nlp;
  std::mutex lock;
  py::array_t<std::int64_t> jac_rows, jac_cols, hess_rows, hess_cols;
};

py::array_t<double> copy(std::span<const double> v) { return read_only(to_array(v)); }

/// The pattern's entries as (rows, cols) arrays, in the order of the values.
std::pair<py::array_t<std::int64_t>, py::array_t<std::int64_t>> triplets(
    const ad::SparsityPattern& p) {
  py::array_t<std::int64_t> rows(static_cast<py::ssize_t>(p.nnz()));
  py::array_t<std::int64_t> cols(static_cast<py::ssize_t>(p.nnz()));
  auto* r = rows.mutable_data();
  auto* c = cols.mutable_data();
  for (std::size_t i = 0; i < p.rows; ++i) {
    for (std::uint32_t k = p.row_begin[i]; k < p.row_begin[i + 1]; ++k) {
      r[k] = static_cast<std::int64_t>(i);
      c[k] = p.col[k];
    }
  }
  rows.attr("setflags")(py::arg("write") = false);
  cols.attr("setflags")(py::arg("write") = false);
  return {rows, cols};
}

std::span<const double> checked(const Array& a, std::size_t n, const char* what) {
  return python::checked(a, n, what, "this NLP");
}

[[noreturn]] void raise_evaluation_error(const std::string& message) {
  const py::object cls = py::module_::import("stride._errors").attr("EvaluationError");
  PyErr_SetObject(cls.ptr(), py::str(message).ptr());
  throw py::error_already_set();
}

/// A point with a NaN or Inf is named by its first such variable: whatever the evaluation would
/// say after it is only where the NaN reached first.
std::span<const double> finite_point(const Nlp& n, const Array& x) {
  const auto xs = checked(x, n.nlp->num_variables(), "x");
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!std::isfinite(xs[i])) {
      std::ostringstream os;
      os << "x[" << i << "] = " << xs[i] << " (" << n.nlp->variable_name(i) << "): not finite";
      raise_evaluation_error(os.str());
    }
  }
  return xs;
}

void raise_if_failed(const Nlp& n, const problem::EvalStatus& s, const char* what) {
  if (s.ok) return;
  // A derivative's status says which tape (its context); a value's, which row (describe).
  raise_evaluation_error(std::string(what) + ": " +
                         (s.context.empty() ? n.nlp->describe(s) : s.context));
}

/// Runs one evaluation without the GIL, this Nlp's lock held, and raises where it failed.
template <class Evaluation>
void evaluate(Nlp& n, const char* what, Evaluation&& evaluation) {
  problem::EvalStatus s;
  {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> hold(n.lock);
    s = evaluation();
  }
  raise_if_failed(n, s, what);
}

/// A fresh array of `size` values and the span it is written through.
std::pair<py::array_t<double>, std::span<double>> output(std::size_t size) {
  py::array_t<double> a(static_cast<py::ssize_t>(size));
  return {a, std::span<double>(a.mutable_data(), size)};
}

std::unique_ptr<Nlp> make(const Config& c) {
  auto n = std::make_unique<Nlp>();
  n->config = c;
  {
    py::gil_scoped_release nogil;  // recording and colouring: seconds for a big model
    n->nlp = std::make_unique<problem::CollocationNlp>(n->config.rc.problem);
  }
  std::tie(n->jac_rows, n->jac_cols) = triplets(n->nlp->jacobian_pattern());
  std::tie(n->hess_rows, n->hess_cols) = triplets(n->nlp->hessian_pattern());
  return n;
}

}  // namespace

void bind_nlp(py::module_& m) {
  py::class_<Nlp>(m, "Nlp", R"doc(
The problem of a configuration transcribed: minimise f(x) subject to g_lower <= g(x) <= g_upper
and x_lower <= x <= x_upper, with stride's exact sparse derivatives.

``jacobian(x)`` and ``hessian(x, sigma, lam)`` return the values in the order of the fixed
patterns ``jacobian_structure`` and ``hessian_structure`` ((rows, cols) arrays; the Hessian's is
its lower triangle, col <= row), so ``scipy.sparse.coo_matrix((values, structure), shape)``
builds them. An evaluation that meets a NaN or Inf raises stride.EvaluationError naming the
variable or constraint.)doc")
      .def(py::init(&make), py::arg("config"),
           "Records the configuration's problem (the GIL is released meanwhile).")
      .def_property_readonly(
          "n", [](const Nlp& n) { return n.nlp->num_variables(); }, "Number of variables.")
      .def_property_readonly(
          "m", [](const Nlp& n) { return n.nlp->num_constraints(); }, "Number of constraints.")
      .def_property_readonly("config", [](const Nlp& n) { return n.config; })
      .def_property_readonly(
          "x0", [](const Nlp& n) { return copy(n.nlp->initial_point()); },
          "The naive guess (the paper's, sec. 5.1).")
      .def_property_readonly("x_lower", [](const Nlp& n) { return copy(n.nlp->variable_lower()); })
      .def_property_readonly("x_upper", [](const Nlp& n) { return copy(n.nlp->variable_upper()); })
      .def_property_readonly("g_lower",
                             [](const Nlp& n) { return copy(n.nlp->constraint_lower()); })
      .def_property_readonly("g_upper",
                             [](const Nlp& n) { return copy(n.nlp->constraint_upper()); })
      .def_property_readonly(
          "jacobian_structure", [](const Nlp& n) { return py::make_tuple(n.jac_rows, n.jac_cols); },
          "(rows, cols) of the Jacobian's entries, in the order jacobian() gives values.")
      .def_property_readonly(
          "hessian_structure",
          [](const Nlp& n) { return py::make_tuple(n.hess_rows, n.hess_cols); },
          "(rows, cols) of the Hessian's lower triangle, in the order hessian() gives values.")
      .def("variable_name",
           [](const Nlp& n, std::size_t i) {
             if (i >= n.nlp->num_variables())
               throw py::index_error("variable " + std::to_string(i));
             return n.nlp->variable_name(i);
           })
      .def("constraint_name",
           [](const Nlp& n, std::size_t j) {
             if (j >= n.nlp->num_constraints()) {
               throw py::index_error("constraint " + std::to_string(j));
             }
             return n.nlp->constraint_name(j);
           })
      .def(
          "objective",
          [](Nlp& n, const Array& x) {
            const auto xs = finite_point(n, x);
            double f = 0;
            evaluate(n, "objective", [&] { return n.nlp->objective(xs, f); });
            return f;
          },
          py::arg("x"), "f(x).")
      .def(
          "gradient",
          [](Nlp& n, const Array& x) {
            const auto xs = finite_point(n, x);
            auto [out, o] = output(n.nlp->num_variables());
            evaluate(n, "gradient", [&, o = o] { return n.nlp->gradient(xs, o); });
            return out;
          },
          py::arg("x"), "The gradient of f at x.")
      .def(
          "constraints",
          [](Nlp& n, const Array& x) {
            const auto xs = finite_point(n, x);
            auto [out, o] = output(n.nlp->num_constraints());
            evaluate(n, "constraints", [&, o = o] { return n.nlp->constraints(xs, o); });
            return out;
          },
          py::arg("x"), "g(x).")
      .def(
          "jacobian_values",
          [](Nlp& n, const Array& x) {
            const auto xs = finite_point(n, x);
            const std::size_t nnz = n.nlp->jacobian_pattern().nnz();
            auto [out, o] = output(nnz);
            evaluate(n, "jacobian", [&, o = o] { return n.nlp->jacobian(xs, o); });
            return out;
          },
          py::arg("x"), "The Jacobian's values at x, in jacobian_structure's order.")
      .def(
          "hessian_values",
          [](Nlp& n, const Array& x, double sigma, const Array& lam) {
            const auto xs = finite_point(n, x);
            const auto ls = checked(lam, n.nlp->num_constraints(), "lam");
            const std::size_t nnz = n.nlp->hessian_pattern().nnz();
            auto [out, o] = output(nnz);
            evaluate(n, "hessian", [&, o = o] { return n.nlp->hessian(xs, sigma, ls, o); });
            return out;
          },
          py::arg("x"), py::arg("sigma"), py::arg("lam"),
          "The lower triangle of sigma * Hessian(f) + sum lam_j * Hessian(g_j) at x, in "
          "hessian_structure's order.")
      .def(py::pickle([](const Nlp& n) { return py::make_tuple(n.config); },
                      [](const py::tuple& t) {
                        if (t.size() != 1) {
                          throw std::runtime_error("stride.Nlp: a pickle of another shape");
                        }
                        return make(t[0].cast<Config>());
                      }));
}

}  // namespace stride::python
