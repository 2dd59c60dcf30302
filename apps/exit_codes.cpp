#include "exit_codes.hpp"

#include <cstdio>
#include <exception>

#include "stride/problem/config_error.hpp"

namespace stride::apps {

int run_guarded(const std::function<int()>& command) {
  try {
    return command();
  } catch (const stride::problem::ConfigError& e) {
    std::fprintf(stderr, "stride: %s\n", e.what());
    return exit_status(ExitCode::kBadInput);
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "stride: internal error: %s\nThis is a bug in stride, not in your input: please "
                 "report it with the command line that led here.\n",
                 e.what());
    return exit_status(ExitCode::kInternalError);
  } catch (...) {
    std::fprintf(stderr, "stride: internal error (an unknown exception): a bug in stride\n");
    return exit_status(ExitCode::kInternalError);
  }
}

}  // namespace stride::apps
