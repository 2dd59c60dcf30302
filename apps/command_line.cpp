#include "command_line.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

namespace stride::apps {

CLI::Option* add_config_file(CLI::App* cmd, std::string& config) {
  return cmd->add_option("config", config, "YAML configuration file")->check(CLI::ExistingFile);
}

CLI::Option* add_sets(CLI::App* cmd, std::vector<std::string>& sets, const std::string& what) {
  return cmd
      ->add_option("--set", sets, "override a key" + what + " (keys: stride config-reference)")
      ->type_name("KEY=VALUE");
}

CLI::Option* add_out(CLI::App* cmd, std::string& out) {
  return cmd->add_option("--out", out, "output directory")->capture_default_str();
}

CLI::Option* add_no_pictures(CLI::App* cmd, bool& pictures, const std::string& help) {
  return cmd->add_flag_callback(
      "--no-pictures", [&pictures] { pictures = false; }, help);
}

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
