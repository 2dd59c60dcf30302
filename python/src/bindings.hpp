#pragma once
// The pieces of stride._core, one file each: the configuration, the solve, the NLP. Every call
// that runs stride's numerics releases the GIL, so Python threads solve in parallel.

#include <pybind11/pybind11.h>

#include <string>

#include "stride/config/run_config.hpp"

namespace stride::python {

/// A run configuration as Python holds it: what load_run_config read, and the file it came from
/// (relative paths in later changes resolve beside it, as in the file itself).
struct Config {
  config::RunConfig rc;
  std::string path;  // the YAML file read (empty: built from data)
};

void bind_errors(pybind11::module_& m);
void bind_config(pybind11::module_& m);
void bind_solve(pybind11::module_& m);
void bind_nlp(pybind11::module_& m);
void bind_engines(pybind11::module_& m);  // study, compare, mpc

}  // namespace stride::python
