#pragma once
// numpy arrays in and out of the bindings: a copy of stride's values as a fresh array, and a
// caller's array checked for its size before anything reads it.

#include <pybind11/numpy.h>

#include <cstddef>
#include <span>

namespace stride::python {

/// What the bindings take: any array-like of numbers, as contiguous doubles (copied only when
/// it is not that already).
using Array = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

/// A fresh array holding `values`.
pybind11::array_t<double> to_array(std::span<const double> values);

/// `a` flagged read-only: a view of the problem, not to be changed.
pybind11::array_t<double> read_only(pybind11::array_t<double> a);

/// `a`'s values, when it is one-dimensional and holds `n` of them; otherwise ValueError naming
/// `what`, its size and shape, and `whose` size it must be ("this NLP", "the model").
std::span<const double> checked(const Array& a, std::size_t n, const char* what, const char* whose);

}  // namespace stride::python
