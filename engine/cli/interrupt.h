#pragma once
// Ctrl-C (SIGINT) or SIGTERM during a sweep: the first asks the sweep to stop starting runs; it
// waits for the runs in progress and keeps every finished one. A second signal, while a sweep
// is running, asks it to stop waiting: the finished runs are kept and the process ends without
// the runs still in progress. Elsewhere (or a third signal) it ends the process at once. The
// exit code of an interrupted sweep is 128 + the first signal: 130 for SIGINT, 143 for SIGTERM.

#include <atomic>
#include <cstddef>
#include <functional>

namespace mrcov::cli {

// Installs the handler for SIGINT and SIGTERM and returns the flag the first signal sets.
const std::atomic<bool>* StopOnInterrupt();
// The flag a second signal sets while an AbortScope exists.
const std::atomic<bool>* AbortOnSecondInterrupt();
// 128 + the first signal received (130 when none was).
int InterruptExitCode();

// For tests of interruption, the environment variable MRCOV_SIGNAL_AFTER_RUNS=N:SIGNALS makes
// a sweep raise SIGNALS (INT or TERM, comma-separated, in that order) at itself when the N-th
// run of the sweep finishes, e.g. "40:INT,INT": an interruption at an exact point, with no
// timing involved. Returns the sweep's on_finished callback, empty when the variable is unset;
// a malformed value is an error naming it.
std::function<void(size_t finished)> SignalHookFromEnvironment();

// While one exists, a second signal sets the abort flag instead of ending the process.
class AbortScope {
 public:
  AbortScope();
  ~AbortScope();
  AbortScope(const AbortScope&) = delete;
  AbortScope& operator=(const AbortScope&) = delete;
};

}  // namespace mrcov::cli
