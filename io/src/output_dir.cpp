#include "stride/io/output_dir.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "stride/problem/config_error.hpp"

namespace stride::io {
namespace {

namespace fs = std::filesystem;
using problem::ConfigError;

const std::string kAllowed =
    "a new directory, an empty one, or an earlier stride output holding nothing else";

/// The target as given, without trailing separators ("out/" is "out").
fs::path normalised(const fs::path& p) {
  fs::path n = p.lexically_normal();
  if (!n.has_filename() && n.has_parent_path() && n != n.root_path()) n = n.parent_path();
  return n;
}

/// Every entry under `dir`, relative to it, symbolic links not followed; the manifest left out.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string rel = it->path().lexically_relative(dir).generic_string();
    if (rel != OutputDir::kManifest) out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The entries an earlier output says it wrote; empty when it has no (readable) manifest.
std::set<std::string> manifest_of(const fs::path& dir) {
  std::set<std::string> listed;
  std::ifstream in(dir / OutputDir::kManifest);
  std::string line;
  if (!std::getline(in, line) || line.rfind("stride output", 0) != 0) return listed;
  while (std::getline(in, line)) {
    if (!line.empty()) listed.insert(line);
  }
  return listed;
}

/// Why `target` may not be replaced, or empty when it may.
std::string refusal(const fs::path& target) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (ec || !fs::exists(st)) return {};
  if (fs::is_symlink(st)) return "it is a symbolic link";
  if (!fs::is_directory(st)) return "it is a file";
  const fs::path here = fs::weakly_canonical(fs::current_path());
  const fs::path there = fs::weakly_canonical(target);
  const auto [a, b] = std::mismatch(there.begin(), there.end(), here.begin(), here.end());
  if (a == there.end()) return "it is the current directory or holds it";
  const std::vector<std::string> held = entries(target);
  if (held.empty()) return {};
  const std::set<std::string> listed = manifest_of(target);
  for (const std::string& e : held) {
    if (!listed.count(e)) {
      return listed.empty() ? "it holds '" + e + "', and it is not a stride output"
                            : "it holds '" + e + "', which stride did not write";
    }
  }
  return {};
}

/// Removes an earlier output: only the entries its manifest lists (children before their
/// directories), then the directory if that left it empty. Whatever else appeared in it since
/// it was checked stays, and is reported.
void remove_earlier_output(const fs::path& dir) {
  const std::set<std::string> listed = manifest_of(dir);
  std::error_code ec;
  for (auto it = listed.rbegin(); it != listed.rend(); ++it) fs::remove(dir / *it, ec);
  fs::remove(dir / OutputDir::kManifest, ec);
  if (!fs::remove(dir, ec)) {
    std::fprintf(stderr, "stride: kept %s: it holds files stride did not write\n", dir.c_str());
  }
}

/// The outputs this process is writing, each claimed by an exclusive lock on `<target>.lock`
/// beside it, from OutputDir::check() until its OutputDir ends (or the process does): a second
/// stride aiming at the same directory is refused at its start instead of replacing the first
/// one's results when it ends. A lock file this process created is removed with the claim; one
/// it found (a stale lock of a killed run, or a file of the user's) is only locked, never
/// removed.
class OutputLocks {
 public:
  ~OutputLocks() {
    for (const auto& [path, held] : held_) drop(path, held);
  }

  /// Gives `target` up (its OutputDir is done with it).
  void release(const fs::path& target) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = held_.find(target.string() + ".lock");
    if (it == held_.end()) return;
    drop(it->first, it->second);
    held_.erase(it);
  }

  /// Claims `target`; throws ConfigError while another process holds it. Nothing happens when
  /// its parent does not exist yet (the OutputDir that creates it claims it then).
  void claim(const fs::path& target) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const std::string path = target.string() + ".lock";
    if (held_.count(path)) return;
    for (int attempt = 0; attempt < 16; ++attempt) {
      bool created = true;
      int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      if (fd < 0 && errno == EEXIST) {
        created = false;
        fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
      }
      if (fd < 0) {
        if (errno == ENOENT) continue;  // removed between the two opens: try again
        return;  // a parent to be created, or no permission: nothing to lock against
      }
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd);
        throw ConfigError("--out", target.string(),
                          "a directory no other stride is writing now (" + path +
                              " is locked by a run in progress)");
      }
      // The file we locked must still be the one at the path (its owner may have removed it).
      struct stat locked {
      }, named{};
      if (::fstat(fd, &locked) == 0 && ::stat(path.c_str(), &named) == 0 &&
          locked.st_ino == named.st_ino && locked.st_dev == named.st_dev) {
        held_[path] = {fd, created};
        return;
      }
      ::close(fd);
    }
  }

 private:
  struct Held {
    int fd;
    bool created;
  };
  static void drop(const std::string& path, const Held& held) {
    if (held.created) ::unlink(path.c_str());  // before the unlock: no one can lock it meanwhile
    ::close(held.fd);
  }
  std::mutex mutex_;  // a study's in-process solves claim their outputs from several threads
  std::map<std::string, Held> held_;
};

OutputLocks& output_locks() {
  static OutputLocks locks;
  return locks;
}

}  // namespace

void OutputDir::check(const fs::path& target) {
  const fs::path t = normalised(target);
  if (t.empty()) throw ConfigError("--out", "''", "a directory name");
  const std::string why = refusal(t);
  if (!why.empty()) {
    throw ConfigError("--out", t.string() + " (" + why + ")",
                      kAllowed + "; choose another --out, or empty or move that one yourself");
  }
  output_locks().claim(t);
}

OutputDir::OutputDir(fs::path target) : target_(normalised(target)) {
  check(target_);
  if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
  output_locks().claim(target_);  // now that its parent exists
  // mkdtemp makes a directory of a new name, so nothing already there is ever taken over.
  std::string pattern = target_.string() + ".tmp-XXXXXX";
  if (!mkdtemp(pattern.data())) {
    throw ConfigError("--out", target_.string(),
                      "a directory stride can create (" + std::string(std::strerror(errno)) + ")");
  }
  temp_ = pattern;
  // mkdtemp's directory is private (0700); an output is as readable as any file the user makes.
  // Read once: umask can only be read by setting it, which no two threads may do at once.
  static const mode_t mask = [] {
    const mode_t m = ::umask(0);
    ::umask(m);
    return m;
  }();
  fs::permissions(temp_, static_cast<fs::perms>(0777 & ~mask), fs::perm_options::replace);
}

std::filesystem::path OutputDir::file(const std::string& name) const {
  const std::filesystem::path relative = std::filesystem::path(name).lexically_normal();
  if (relative.has_root_path() || (!relative.empty() && *relative.begin() == "..")) {
    throw std::invalid_argument("OutputDir::file: '" + name +
                                "' leads out of the output directory");
  }
  return temp_ / name;
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
  output_locks().release(target_);
}

void OutputDir::commit() {
  {
    std::ofstream m(temp_ / kManifest);
    m << "stride output: the files stride wrote here; it replaces this directory only while it "
         "holds nothing else\n";
    for (const std::string& e : entries(temp_)) m << e << "\n";
  }
  const std::string why = refusal(target_);
  if (!why.empty()) {
    committed_ = true;  // keep the results where the message says they are
    throw ConfigError("--out", target_.string() + " (" + why + ", since the run began)",
                      kAllowed + "; the results are in " + temp_.string());
  }
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    fs::rename(temp_, target_);
  } else if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) ==
             0) {
    // The earlier output now sits at the temporary name.
    remove_earlier_output(temp_);
  } else {
    // A file system without atomic exchange: move the old output aside, then ours in.
    std::string aside = target_.string() + ".old-XXXXXX";
    if (!mkdtemp(aside.data())) throw std::system_error(errno, std::generic_category(), aside);
    fs::rename(target_, fs::path(aside) / "old");
    fs::rename(temp_, target_);
    remove_earlier_output(fs::path(aside) / "old");
    fs::remove(aside, ec);
  }
  committed_ = true;
}

std::unique_ptr<OutputDir> open_output_dir(const std::filesystem::path& target,
                                           const char* command) {
  try {
    return std::make_unique<OutputDir>(target);
  } catch (const problem::ConfigError& e) {
    std::fprintf(stderr, "stride %s: %s\n", command, e.what());
    return nullptr;
  }
}

}  // namespace stride::io
