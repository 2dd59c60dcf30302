#include <memory>

#include "ad_demo.hpp"
#include "command_line.hpp"

namespace stride::apps {

Command add_ad_demo_command(CLI::App& app) {
  auto o = std::make_shared<AdDemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "ad-demo",
      "Derivatives of the PRR benchmark NLP: checked against finite differences and timed");
  cmd->add_option("--stages", o->stages, "number of stages N")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "threads across stages")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--repeat", o->repeat, "calls per timing batch")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the random evaluation point")->capture_default_str();
  add_out(cmd, o->out);
  return {cmd, [o] { return run_ad_demo(*o); }};
}

}  // namespace stride::apps
