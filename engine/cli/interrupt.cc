#include "engine/cli/interrupt.h"

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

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

std::function<void(size_t)> SignalHookFromEnvironment() {
  const char* text = std::getenv("MRCOV_SIGNAL_AFTER_RUNS");
  if (text == nullptr || *text == '\0') return {};
  const auto malformed = [&] {
    return std::invalid_argument(std::string("MRCOV_SIGNAL_AFTER_RUNS: expected N:SIGNALS, e.g. "
                                             "\"40:INT,INT\" (signals INT or TERM), found \"") +
                                 text + "\"");
  };
  char* end = nullptr;
  const unsigned long long after = std::strtoull(text, &end, 10);
  if (end == text || *end != ':' || after == 0) throw malformed();
  std::vector<int> signals;
  for (const char* name = end + 1;;) {
    const char* comma = std::strchr(name, ',');
    const std::string one = comma ? std::string(name, comma) : std::string(name);
    if (one == "INT") {
      signals.push_back(SIGINT);
    } else if (one == "TERM") {
      signals.push_back(SIGTERM);
    } else {
      throw malformed();
    }
    if (!comma) break;
    name = comma + 1;
  }
  return [after, signals](size_t finished) {
    if (finished != after) return;
    for (const int signal : signals) std::raise(signal);
  };
}

AbortScope::AbortScope() { g_abortable.store(true); }
AbortScope::~AbortScope() { g_abortable.store(false); }

}  // namespace mrcov::cli
