// The `stride` command. Until the transcription and the solver backends land (issues B, C) its
// one job is the AD demonstration; `stride solve` follows.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "ad_demo.hpp"

int main(int argc, char** argv) {
  CLI::App app{"stride: trajectory optimisation of multibody systems through contact"};
  app.set_version_flag("--version", std::string("stride ") + STRIDE_VERSION);
  app.require_subcommand(1);

  stride::apps::AdDemoOptions demo;
  CLI::App* ad_demo = app.add_subcommand(
      "ad-demo",
      "Derivatives of the PRR benchmark NLP: checked against finite differences and timed");
  ad_demo->add_option("--stages", demo.stages, "number of stages N")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  ad_demo->add_option("--threads", demo.threads, "threads across stages")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  ad_demo->add_option("--repeat", demo.repeat, "calls per timing batch")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  ad_demo->add_option("--seed", demo.seed, "seed of the random evaluation point")
      ->capture_default_str();
  ad_demo->add_option("--out", demo.out, "output directory")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*ad_demo) return stride::apps::run_ad_demo(demo);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stride: %s\n", e.what());
    return 1;
  }
  return 0;
}
