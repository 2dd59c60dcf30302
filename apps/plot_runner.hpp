#pragma once
// The plotting scripts that travel inside the binary, run on an output directory with
// Debian's python3 and matplotlib, without a shell.

#include <filesystem>
#include <string>

namespace stride::apps {

/// Runs an embedded plotting script on `dir` (STRIDE_PYTHON overrides the interpreter). Empty on
/// success, else why nothing was drawn (no matplotlib, Ctrl-C, the script failed).
std::string run_plot_script(const char* script_text, const std::filesystem::path& dir);

}  // namespace stride::apps
