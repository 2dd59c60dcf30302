// What `stride` returns, in one place: every subcommand runs inside `run_guarded`, so an
// exception becomes an exit code and a message, never an abort.
#pragma once

#include <functional>

namespace stride::apps {

/// What a command returns to the shell.
enum class ExitCode : int {
  kDone = 0,           // done (converged, checked)
  kFailed = 1,         // the work ran and did not succeed: a solve did not converge, a check
                       // failed (results written)
  kBadInput = 2,       // bad input: a message names the key, the file or the directory
  kInternalError = 3,  // a bug in stride
  kInterrupted = 130,  // Ctrl-C or SIGTERM: what was done is written whole
};

/// `code` as the process's exit status.
constexpr int exit_status(ExitCode code) { return static_cast<int>(code); }

// Runs `command` and returns its code; a ConfigError (bad input that reached past the
// command's own checks) exits 2 with its message, and any other exception exits 3 with a
// message that says it is a bug, so a user never mistakes one for "did not converge".
int run_guarded(const std::function<int()>& command);

}  // namespace stride::apps
