#include "interruptible.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace py = pybind11;

namespace stride::python {

namespace {

bool on_main_thread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

/// How often the main thread looks at Python's signals while the work runs: Ctrl-C is
/// answered within this, and an idle main thread costs nothing measurable.
constexpr auto kSignalPoll = std::chrono::milliseconds(20);

}  // namespace

std::optional<py::error_already_set> run_interruptibly(const std::function<void()>& work,
                                                       std::atomic<bool>& stop) {
  if (!on_main_thread()) {
    py::gil_scoped_release nogil;
    work();
    return std::nullopt;
  }
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
    const std::lock_guard<std::mutex> hold(m);
    done = true;
    cv.notify_one();
  });
  std::optional<py::error_already_set> signalled;
  for (;;) {
    {
      py::gil_scoped_release nogil;
      std::unique_lock<std::mutex> lock(m);
      if (cv.wait_for(lock, kSignalPoll, [&] { return done; })) break;
    }
    if (!signalled && PyErr_CheckSignals() != 0) {
      signalled.emplace();  // takes the raised exception
      stop = true;
    }
  }
  worker.join();
  if (failure) std::rethrow_exception(failure);
  return signalled;
}

}  // namespace stride::python
