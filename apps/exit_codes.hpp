// What `stride` returns, in one place: every subcommand runs inside `run_guarded`, so an
// exception becomes an exit code and a message, never an abort.
#pragma once

#include <functional>

namespace stride::apps {

// 0 done (converged), 1 a solver did not converge (results written), 2 bad input,
// 3 an internal error (a bug in stride), 130 interrupted.
enum ExitCode : int {
  kExitDone = 0,
  kExitNotConverged = 1,
  kExitBadInput = 2,
  kExitInternalError = 3,
  kExitInterrupted = 130,
};

// Runs `command` and returns its code; a ConfigError (bad input that reached past the
// command's own checks) exits 2 with its message, and any other exception exits 3 with a
// message that says it is a bug, so a user never mistakes one for "did not converge".
int run_guarded(const std::function<int()>& command);

}  // namespace stride::apps
