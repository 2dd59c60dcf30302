#pragma once
// The plotting scripts that travel inside the binary, run on an output directory with
// Debian's python3 and matplotlib, without a shell.

#include <filesystem>
#include <string>

namespace stride::io {

/// The pictures of an output directory. Each runs its embedded script on `dir` (STRIDE_PYTHON
/// overrides the interpreter) and returns empty on success, else why nothing was drawn (no
/// matplotlib, Ctrl-C, the script failed).
/// A solve's: trajectory.png, frames.png (and, for a strategy, its stages').
std::string plot_solution(const std::filesystem::path& dir);
/// A study's study.png.
std::string plot_study(const std::filesystem::path& dir);
/// A comparison's profile and tables.
std::string plot_compare(const std::filesystem::path& dir);
/// A closed loop's.
std::string plot_mpc(const std::filesystem::path& dir);

}  // namespace stride::io
