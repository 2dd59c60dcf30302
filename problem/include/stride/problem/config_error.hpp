#pragma once

#include <stdexcept>
#include <string>

namespace stride::problem {

/// A configuration value that is not allowed: names the key, the value and what is allowed.
class ConfigError : public std::invalid_argument {
 public:
  ConfigError(std::string key, std::string value, std::string allowed);
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string key_, value_, allowed_;
};

}  // namespace stride::problem
