// Partition layer: the fused assignment + accumulation (eqs. 3.2-3.4, 3.10) in float64 and
// float32 and the objective on its own, each beside its scalar reference, for S samples and n
// robots. Counters: samples/s and sample-robot pairs/s.

#include <benchmark/benchmark.h>

#include "bench/bench_common.h"
#include "bench/datasets.h"
#include "bench/scalar_reference.h"
#include "kernels/partition.h"
#include "kernels/partition_f32.h"
#include "kernels/partition_grid.h"

namespace mrcov::bench {
namespace {

struct Cells {
  explicit Cells(Eigen::Index n)
      : mass(Eigen::ArrayXd::Zero(n)),
        moment_x(Eigen::ArrayXd::Zero(n)),
        moment_y(Eigen::ArrayXd::Zero(n)) {}
  kernels::CellMomentsRef Ref() { return {mass, moment_x, moment_y}; }
  Eigen::ArrayXd mass, moment_x, moment_y;
};

void Counters(benchmark::State& state) {
  const double s = static_cast<double>(state.range(0));
  const double n = static_cast<double>(state.range(1));
  Rate(state, "samples/s", s);
  Rate(state, "pairs/s", s * n);
}

template <bool kFast>
void AssignAndAccumulateF64(benchmark::State& state) {
  const datasets::Partition p = datasets::MakePartition(state.range(0), state.range(1), 1);
  Cells cells(state.range(1));
  for (auto _ : state) {
    const double h =
        kFast ? kernels::AssignAndAccumulate(p.sample_x, p.sample_y, p.sample_weight, p.robot_x,
                                             p.robot_y, cells.Ref())
              : scalar_reference::AssignAndAccumulate(p.sample_x, p.sample_y, p.sample_weight,
                                                      p.robot_x, p.robot_y, cells.Ref());
    benchmark::DoNotOptimize(h);
    benchmark::ClobberMemory();
  }
  Counters(state);
}

template <bool kFast>
void AssignAndAccumulateF32(benchmark::State& state) {
  const datasets::PartitionF32 p =
      datasets::ToF32(datasets::MakePartition(state.range(0), state.range(1), 1));
  Cells cells(state.range(1));
  for (auto _ : state) {
    const double h =
        kFast ? kernels::AssignAndAccumulateF32(p.sample_x, p.sample_y, p.sample_weight, p.robot_x,
                                                p.robot_y, cells.Ref())
              : scalar_reference::AssignAndAccumulateF32(p.sample_x, p.sample_y, p.sample_weight,
                                                         p.robot_x, p.robot_y, cells.Ref());
    benchmark::DoNotOptimize(h);
    benchmark::ClobberMemory();
  }
  Counters(state);
}

template <bool kFast>
void Objective(benchmark::State& state) {
  const datasets::Partition p = datasets::MakePartition(state.range(0), state.range(1), 1);
  for (auto _ : state) {
    const double h =
        kFast ? kernels::Objective(p.sample_x, p.sample_y, p.sample_weight, p.robot_x, p.robot_y)
              : scalar_reference::Objective(p.sample_x, p.sample_y, p.sample_weight, p.robot_x,
                                            p.robot_y);
    benchmark::DoNotOptimize(h);
  }
  Counters(state);
}

// Grid samples (side x side cell centres): the row walk of kernels/partition_grid.h beside the
// vectorised brute force on the same data, and the automatic choice between them.
enum class GridRoute { kWalk, kBrute, kAuto };

template <GridRoute kRoute>
void Grid(benchmark::State& state) {
  const datasets::Partition p =
      datasets::MakeGridPartition(static_cast<int>(state.range(0)), state.range(1), 1);
  kernels::GridRows rows;
  if (!kernels::MakeGridRows(p.sample_x, p.sample_y, p.sample_weight, rows)) {
    state.SkipWithError("not a grid");
    return;
  }
  Cells cells(state.range(1));
  for (auto _ : state) {
    double h = 0.0;
    switch (kRoute) {
      case GridRoute::kWalk:
        h = kernels::AssignAndAccumulateGrid(rows, p.sample_x, p.sample_y, p.robot_x, p.robot_y,
                                             cells.Ref());
        break;
      case GridRoute::kBrute:
        h = kernels::AssignAndAccumulate(p.sample_x, p.sample_y, p.sample_weight, p.robot_x,
                                         p.robot_y, cells.Ref());
        break;
      case GridRoute::kAuto:
        h = kernels::AssignAndAccumulateAuto(&rows, p.sample_x, p.sample_y, p.sample_weight,
                                             p.robot_x, p.robot_y, cells.Ref());
        break;
    }
    benchmark::DoNotOptimize(h);
    benchmark::ClobberMemory();
  }
  const double s = static_cast<double>(p.sample_x.size());
  Rate(state, "samples/s", s);
  Rate(state, "pairs/s", s * static_cast<double>(state.range(1)));
  if (kRoute == GridRoute::kAuto) {
    state.SetLabel(kernels::GridRouteWins(rows, state.range(1)) ? "walk" : "brute force");
  }
}

void GridSizes(benchmark::internal::Benchmark* b) {
  for (long side : {32L, 100L, 316L, 1000L}) {
    for (long n : {5L, 50L, 500L}) b->Args({side, n});
  }
  b->ArgNames({"side", "n"});
}

BENCHMARK(Grid<GridRoute::kWalk>)->Name("GridPartition/walk")->Apply(GridSizes);
BENCHMARK(Grid<GridRoute::kBrute>)->Name("GridPartition/brute")->Apply(GridSizes);
BENCHMARK(Grid<GridRoute::kAuto>)->Name("GridPartition/auto")->Apply(GridSizes);

BENCHMARK(AssignAndAccumulateF64<true>)->Name("AssignAndAccumulate/f64")->Apply(SamplesAndRobots);
BENCHMARK(AssignAndAccumulateF64<false>)
    ->Name("AssignAndAccumulate/f64/scalar")
    ->Apply(SamplesAndRobots);
BENCHMARK(AssignAndAccumulateF32<true>)->Name("AssignAndAccumulate/f32")->Apply(SamplesAndRobots);
BENCHMARK(AssignAndAccumulateF32<false>)
    ->Name("AssignAndAccumulate/f32/scalar")
    ->Apply(SamplesAndRobots);
BENCHMARK(Objective<true>)->Name("Objective/f64")->Apply(SamplesAndRobots);
BENCHMARK(Objective<false>)->Name("Objective/f64/scalar")->Apply(SamplesAndRobots);

}  // namespace
}  // namespace mrcov::bench
