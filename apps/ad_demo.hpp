#pragma once
// `stride ad-demo`: the derivatives of the PRR benchmark NLP (problem/ over ad/'s batch
// evaluation), checked against finite differences and timed.

#include <string>

namespace stride::apps {

struct AdDemoOptions {
  int stages = 200;
  int threads = 1;
  int repeat = 300;
  unsigned seed = 1;
  std::string out = "out/ad-demo";
};

/// Returns the process exit code.
int run_ad_demo(const AdDemoOptions& options);

}  // namespace stride::apps
