#pragma once
// The one place that owns oneTBB: a parallel map from job index to the caller's result slot.

#include <atomic>
#include <cstddef>
#include <functional>

namespace mrcov::engine {

// Calls job(i) for every i in [begin, end) on `threads` worker threads (0: all cores), the jobs
// started in index order. Once *stop becomes true no further job starts; the running ones
// finish. job(i) must only write state owned by index i.
void ParallelFor(size_t begin, size_t end, int threads, const std::atomic<bool>* stop,
                 const std::function<void(size_t)>& job);

// The number of worker threads "all cores" means on this machine.
int DefaultThreadCount();

// The threads a request gets: 0 means all cores, and oneTBB runs at most one per core.
int EffectiveThreadCount(int requested);

}  // namespace mrcov::engine
