#pragma once
// Ctrl-C during a sweep: the first SIGINT asks the sweep to stop starting runs, a second one
// ends the process at once.

#include <atomic>

namespace mrcov::cli {

// Installs the handler and returns the flag it sets.
const std::atomic<bool>* StopOnInterrupt();

}  // namespace mrcov::cli
