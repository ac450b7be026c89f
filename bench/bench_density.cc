// Density layer: the Gaussian mixture of eq. 3.9 on S samples, the kernel (one vectorised Eigen
// expression per component) beside the scalar reference. Counters: samples/s and bytes/s (two
// coordinates read and one density written per sample, 24 bytes: the streaming view of the
// roofline).

#include <benchmark/benchmark.h>

#include "bench/bench_common.h"
#include "bench/datasets.h"
#include "bench/scalar_reference.h"
#include "kernels/density.h"

namespace mrcov::bench {
namespace {

// The reference mixture (one component) or a four-component one.
kernels::GaussianMixture Mixture(int components) {
  kernels::GaussianMixture m;
  m.weight = Eigen::ArrayXd::Constant(components, 1.0 / components);
  m.mean_x = Eigen::ArrayXd::LinSpaced(components, 5.0, 2.0);
  m.mean_y = Eigen::ArrayXd::LinSpaced(components, 5.0, 8.0);
  m.sigma_x = Eigen::ArrayXd::Constant(components, 2.0);
  m.sigma_y = Eigen::ArrayXd::Constant(components, 1.5);
  m.rho = Eigen::ArrayXd::LinSpaced(components, 0.0, 0.3);
  return m;
}

template <bool kFast>
void Density(benchmark::State& state) {
  const Eigen::Index s = state.range(0);
  const kernels::GaussianMixture mixture = Mixture(static_cast<int>(state.range(1)));
  const datasets::Partition p = datasets::MakePartition(s, 1, 3);
  Eigen::ArrayXd density(s);
  for (auto _ : state) {
    if (kFast) {
      kernels::EvaluateDensity(mixture, p.sample_x, p.sample_y, density);
    } else {
      scalar_reference::EvaluateDensity(mixture, p.sample_x, p.sample_y, density);
    }
    benchmark::DoNotOptimize(density.data());
    benchmark::ClobberMemory();
  }
  Rate(state, "samples/s", static_cast<double>(s));
  Rate(state, "bytes/s", 24.0 * static_cast<double>(s));
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (long s : {1000L, 10000L, 100000L, 1000000L}) {
    for (long c : {1L, 4L}) b->Args({s, c});
  }
  b->ArgNames({"S", "components"});
}

BENCHMARK(Density<true>)->Name("EvaluateDensity")->Apply(Sizes);
BENCHMARK(Density<false>)->Name("EvaluateDensity/scalar")->Apply(Sizes);

}  // namespace
}  // namespace mrcov::bench
