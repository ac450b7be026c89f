// This machine's bounds, for the roofline of bench/run: the peak rate of fused multiply-adds on
// one core (independent accumulators, the widest vectors the build targets) and the memory
// bandwidth of a STREAM triad on one and on two cores. This file alone is compiled with FMA
// contraction allowed (see bench/CMakeLists.txt); nothing here touches the engine.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <memory>
#include <thread>
#include <vector>

#include "bench/bench_common.h"

namespace mrcov::bench {
namespace {

#if defined(__AVX512F__)
constexpr int kVectorBytes = 64;
#elif defined(__AVX__)
constexpr int kVectorBytes = 32;
#else
constexpr int kVectorBytes = 16;
#endif

// acc = acc * m + a on 16 independent vectors: enough chains to cover FMA latency (4 cycles)
// times the number of FMA pipes (2) with room to spare. Converges, so never overflows.
template <typename T>
void FmaPeak(benchmark::State& state) {
  typedef T Vec __attribute__((vector_size(kVectorBytes)));
  constexpr int kLanes = kVectorBytes / sizeof(T);
  constexpr int kChains = 16;
  constexpr long kRounds = 1 << 16;
  Vec acc[kChains];
  for (int c = 0; c < kChains; ++c) {
    for (int l = 0; l < kLanes; ++l) acc[c][l] = T(c + l);
  }
  Vec m;
  Vec a;
  for (int l = 0; l < kLanes; ++l) {
    m[l] = T(0.999);
    a[l] = T(0.001);
  }
  for (auto _ : state) {
    // The chains stay in registers: nothing escapes until the sum after the loop.
    for (long r = 0; r < kRounds; ++r) {
#pragma GCC unroll 16
      for (int c = 0; c < kChains; ++c) acc[c] = acc[c] * m + a;
    }
    Vec sum = acc[0];
    for (int c = 1; c < kChains; ++c) sum += acc[c];
    benchmark::DoNotOptimize(sum);
  }
  Rate(state, "flops/s", 2.0 * kLanes * kChains * kRounds);
}

// STREAM triad a = b + s c on arrays far larger than the caches: 24 bytes per element
// (STREAM's convention: the write-allocate read of `a` is not counted).
void Triad(benchmark::State& state) {
  const auto threads = static_cast<int>(state.range(0));
  const std::size_t n = std::size_t{1} << 24;  // 128 MiB per array
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  auto triad = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) a[i] = b[i] + s * c[i];
  };
  for (auto _ : state) {
    if (threads == 1) {
      triad(0, n);
    } else {
      std::vector<std::thread> pool;
      for (int t = 0; t < threads; ++t) {
        pool.emplace_back(triad, n * t / threads, n * (t + 1) / threads);
      }
      for (std::thread& t : pool) t.join();
    }
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.counters["bytes/s"] =
      benchmark::Counter(24.0 * static_cast<double>(n) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

BENCHMARK(FmaPeak<double>)->Name("FmaPeak/f64");
BENCHMARK(FmaPeak<float>)->Name("FmaPeak/f32");
BENCHMARK(Triad)->Name("Triad")->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime();

}  // namespace
}  // namespace mrcov::bench
