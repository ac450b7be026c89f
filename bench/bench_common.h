#pragma once
// Shared by the benchmark programs: the benchmark sizes and the throughput counters.

#include <benchmark/benchmark.h>

#include <string>

namespace mrcov::bench {

// Samples S and robots n where a kernel depends on them.
inline void SamplesAndRobots(benchmark::internal::Benchmark* b) {
  for (long s : {1000L, 10000L, 100000L, 1000000L}) {
    for (long n : {5L, 50L, 500L}) b->Args({s, n});
  }
  b->ArgNames({"S", "n"});
}

// A per-second rate of `per_iteration` items, e.g. "pairs/s".
inline void Rate(benchmark::State& state, const std::string& name, double per_iteration) {
  state.counters[name] = benchmark::Counter(per_iteration * static_cast<double>(state.iterations()),
                                            benchmark::Counter::kIsRate);
}

}  // namespace mrcov::bench
