#include "engine/batch.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace mrcov::engine {

int DefaultThreadCount() { return tbb::info::default_concurrency(); }

int EffectiveThreadCount(int requested) {
  const int cores = DefaultThreadCount();
  return requested <= 0 || requested > cores ? cores : requested;
}

void ParallelFor(size_t begin, size_t end, int threads, const std::atomic<bool>* stop,
                 const std::function<void(size_t)>& job) {
  tbb::task_arena arena(EffectiveThreadCount(threads));
  arena.execute([&] {
    // Grain 1: runs take milliseconds each, far above the scheduling cost.
    tbb::parallel_for(tbb::blocked_range<size_t>(begin, end, 1),
                      [&](const tbb::blocked_range<size_t>& range) {
                        for (size_t i = range.begin(); i != range.end(); ++i) {
                          if (stop && stop->load(std::memory_order_relaxed)) return;
                          job(i);
                        }
                      });
  });
}

}  // namespace mrcov::engine
