// Ctrl-C as a request, not a kill: while a StopOnSigint exists, SIGINT (and SIGTERM, a batch
// scheduler's stop) only raises a flag that solvers poll (SolveOptions::stop) and commands check
// before they commit their output.
#pragma once

#include <signal.h>

#include <atomic>

namespace stride::io {

/// Installed from a command's start (a stop during set-up ends the solve at its first
/// iteration) until its output is committed (a stop while writing must not kill the process
/// and leave a temporary directory behind). No SA_RESTART: a blocking waitpid returns EINTR,
/// so a study passes the stop on to its solves at once. One at a time per process.
class StopOnSigint {
 public:
  StopOnSigint();
  ~StopOnSigint();
  StopOnSigint(const StopOnSigint&) = delete;
  StopOnSigint& operator=(const StopOnSigint&) = delete;

  /// The flag SIGINT or SIGTERM raises; a solver polls it between iterations.
  static std::atomic<bool>& flag();
  static bool requested() { return flag().load(); }

 private:
  struct sigaction previous_ {};
  struct sigaction previous_term_ {};
};

}  // namespace stride::io
