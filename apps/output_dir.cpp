#include "output_dir.hpp"

#include <unistd.h>

#include <stdexcept>
#include <system_error>

namespace stride::apps {

namespace fs = std::filesystem;

OutputDir::OutputDir(fs::path target) : target_(std::move(target)) {
  if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
  temp_ = target_;
  temp_ += ".tmp-" + std::to_string(::getpid());
  fs::remove_all(temp_);
  fs::create_directories(temp_);
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

void OutputDir::commit() {
  std::error_code ec;
  fs::remove_all(target_, ec);
  fs::rename(temp_, target_);
  committed_ = true;
}

}  // namespace stride::apps
