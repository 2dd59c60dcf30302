#include "command_line.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

namespace stride::apps {

CLI::Validator number_check(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool parsed = end != text.c_str() && *end == '\0';
        if (parsed && std::isfinite(v) && (v > 0 || (zero_allowed && v == 0))) return std::string();
        return "value " + text + ": allowed: a finite number " + (zero_allowed ? ">= 0" : "> 0");
      },
      zero_allowed ? "NONNEGATIVE" : "POSITIVE");
}

}  // namespace stride::apps
