#pragma once
// Long work without the GIL that Ctrl-C still reaches. On Python's main thread the work runs on
// a thread of its own while the main thread, every few milliseconds, takes the GIL and lets
// Python's signal handlers run: a KeyboardInterrupt (or any exception they raise) raises `stop`,
// which the work polls (a solver between iterations, a study between solves), and is kept to be
// raised when the work has ended. On any other thread (signals reach only the main one) the
// work runs right there, the GIL released.

#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>
#include <optional>

namespace stride::python {

/// Runs `work` (called with the GIL released) as above; an exception it throws is rethrown
/// here. Returns the exception a signal handler raised, if one did (the work then ended early,
/// by `stop`).
std::optional<pybind11::error_already_set> run_interruptibly(const std::function<void()>& work,
                                                             std::atomic<bool>& stop);

}  // namespace stride::python
