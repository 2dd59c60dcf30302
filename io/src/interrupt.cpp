#include "stride/io/interrupt.hpp"

namespace stride::io {

namespace {

std::atomic<bool> g_stop_requested{false};

extern "C" void on_sigint(int) { g_stop_requested = true; }

}  // namespace

std::atomic<bool>& StopOnSigint::flag() { return g_stop_requested; }

StopOnSigint::StopOnSigint() {
  g_stop_requested = false;
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &previous_);
  // SIGTERM is how batch schedulers (Slurm, systemd) stop a job: the same clean stop.
  sigaction(SIGTERM, &sa, &previous_term_);
}

StopOnSigint::~StopOnSigint() {
  sigaction(SIGTERM, &previous_term_, nullptr);
  sigaction(SIGINT, &previous_, nullptr);
}

}  // namespace stride::io
