#pragma once
// An output directory that appears whole or not at all, and that never takes anything stride did
// not write. Files are written into a fresh temporary sibling (`<target>.tmp-XXXXXX`), which
// replaces the target only when everything succeeded. The target may be absent, an empty
// directory, or an earlier stride output holding nothing but what stride wrote there (each
// output lists its own files in `.stride-output`); anything else — a folder of the user's, a
// file, a symbolic link, the current directory — is refused with a ConfigError naming it, and
// left untouched. Why refuse rather than write beside the user's files: an output of ours is
// replaced whole (no stale file of an earlier run can pass for this one's), which is only safe
// where everything replaced is ours; `git clone` and `cargo new` refuse a non-empty directory
// the same way.

#include <filesystem>
#include <memory>
#include <string>

namespace stride::io {

class OutputDir {
 public:
  /// Name of the list of files an output holds, written at its top on commit.
  static constexpr const char* kManifest = ".stride-output";

  /// Throws problem::ConfigError (key `--out`) unless `target` may be written (above) and no
  /// other stride is writing it: the target is claimed for this process (a lock on
  /// `<target>.lock`, removed at exit) but not touched. Call it before any long work, so a
  /// refusal comes at once.
  static void check(const std::filesystem::path& target);

  /// check(target), then creates the temporary sibling (and the target's missing parents).
  explicit OutputDir(std::filesystem::path target);
  ~OutputDir();  // removes the temporary directory unless committed
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path of a file inside the (temporary) directory; std::invalid_argument for a name that
  /// would lead out of it (absolute, or climbing with ".."): names made of user input are
  /// checked before any solving, so this is the last guard, never the check.
  std::filesystem::path file(const std::string& name) const;
  /// The (temporary) directory itself.
  const std::filesystem::path& root() const { return temp_; }
  /// Lists what was written in the manifest and puts the directory in the target's place: an
  /// atomic exchange with an earlier output, which is then removed. Throws ConfigError when the
  /// target changed meanwhile into something stride may not replace; the results then stay in
  /// the temporary directory, which the message names.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

/// An OutputDir for `command`'s results, or null after telling the user why not (on stderr,
/// "stride <command>: ..."): the caller then exits with ExitCode::kBadInput.
std::unique_ptr<OutputDir> open_output_dir(const std::filesystem::path& target,
                                           const char* command);

}  // namespace stride::io
