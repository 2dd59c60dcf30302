#pragma once
// A fresh directory of the test's own under the system's temporary directory, removed with
// everything in it when the test ends. Unique per process and per call (mkdtemp), so tests can
// run in parallel under `ctest -j` without sharing a file.

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>

namespace stride::testing {

class TempDir {
 public:
  explicit TempDir(const std::string& tag = "test") {
    std::string pattern = (std::filesystem::temp_directory_path() / ("stride_" + tag + "_XXXXXX"));
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  /// Path as text, for command lines.
  std::string str(const std::string& name = "") const {
    return (name.empty() ? path_ : path_ / name).string();
  }

 private:
  std::filesystem::path path_;
};

/// One directory for the whole test process, removed at its exit. CTest runs every test in a
/// process of its own, so tests running at the same time never share it.
inline const TempDir& process_dir() {
  static const TempDir dir("process");
  return dir;
}

/// The whole of a file the test's command wrote, as text (empty when there is none).
inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace stride::testing
