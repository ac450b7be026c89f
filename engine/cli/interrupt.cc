#include "engine/cli/interrupt.h"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace mrcov::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_abort{false};
std::atomic<bool> g_abortable{false};
std::atomic<int> g_signal{0};

// write(2) only: the handler may run at any point of the program.
void Say(const char* text) {
  const ssize_t ignored = ::write(2, text, std::strlen(text));
  (void)ignored;
}

extern "C" void OnInterrupt(int signal) {
  if (!g_stop.exchange(true)) {
    g_signal.store(signal);
    if (g_abortable.load()) {
      Say("\nmrcov: stopping: waiting for the runs in progress; interrupt again to end at once, "
          "keeping the finished runs\n");
    }
    return;
  }
  if (g_abortable.load() && !g_abort.exchange(true)) return;
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

const std::atomic<bool>* StopOnInterrupt() {
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  return &g_stop;
}

const std::atomic<bool>* AbortOnSecondInterrupt() { return &g_abort; }

int InterruptExitCode() {
  const int signal = g_signal.load();
  return 128 + (signal ? signal : SIGINT);
}

AbortScope::AbortScope() { g_abortable.store(true); }
AbortScope::~AbortScope() { g_abortable.store(false); }

}  // namespace mrcov::cli
