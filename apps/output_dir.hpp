#pragma once
// An output directory that appears whole or not at all: files are written into a temporary
// sibling directory, which is renamed onto the target only when everything succeeded.

#include <filesystem>
#include <string>

namespace stride::apps {

class OutputDir {
 public:
  /// Creates `<target>.tmp-<pid>` beside `target`.
  explicit OutputDir(std::filesystem::path target);
  ~OutputDir();  // removes the temporary directory unless committed
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path of a file inside the (temporary) directory.
  std::filesystem::path file(const std::string& name) const { return temp_ / name; }
  /// Replaces `target` (if it exists) by the temporary directory.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

}  // namespace stride::apps
