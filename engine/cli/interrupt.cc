#include "engine/cli/interrupt.h"

#include <csignal>

namespace mrcov::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnInterrupt(int) {
  g_stop.store(true);
  std::signal(SIGINT, SIG_DFL);
}

}  // namespace

const std::atomic<bool>* StopOnInterrupt() {
  std::signal(SIGINT, OnInterrupt);
  return &g_stop;
}

}  // namespace mrcov::cli
