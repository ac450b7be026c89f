#include "engine/batch.h"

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
  const int workers = EffectiveThreadCount(threads);
  tbb::task_arena arena(workers);
  // Each worker takes the lowest job not yet taken, so the jobs start in index order: when a
  // sweep stops, what finished is a prefix of the range but for the runs in progress, and the
  // journal of finished runs (a prefix, engine/io/run_journal.h) loses nothing it could keep.
  std::atomic<size_t> next{begin};
  arena.execute([&] {
    tbb::parallel_for(0, workers, [&](int) {
      while (!(stop && stop->load(std::memory_order_relaxed))) {
        const size_t i = next.fetch_add(1, std::memory_order_relaxed);
        if (i >= end) return;
        job(i);
      }
    });
  });
}

}  // namespace mrcov::engine
