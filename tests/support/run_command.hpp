#pragma once
// Runs the `stride` executable under test (STRIDE_EXE) with arguments, capturing its output.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace stride::testing {

/// Exit code of `sh -c script` (-1 if it did not exit normally); stdout and stderr in `output`.
inline int run_shell(const std::string& script, std::string* output = nullptr) {
  const std::string cmd = script + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = p ? pclose(p) : -1;
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Exit code of `stride <args>` (-1 if it did not exit normally); stdout and stderr in `output`.
/// `args` is shell text: quote paths with quote().
inline int run_stride(const std::string& args, std::string* output = nullptr) {
  return run_shell(std::string(STRIDE_EXE) + " " + args, output);
}

/// `text` as one shell word.
inline std::string quote(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace stride::testing
