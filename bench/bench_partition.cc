// Partition layer: the fused assignment + accumulation (eqs. 3.2-3.4, 3.10) in float64 and
// float32 and the objective on its own, each beside its scalar reference, for S samples and n
// robots, the grid and indexed routes beside brute force, and the robots' neighbour search.
// Counters: samples/s and sample-robot pairs/s (S x n, whatever the route visits).

#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/bench_common.h"
#include "bench/datasets.h"
#include "bench/scalar_reference.h"
#include "kernels/partition.h"
#include "kernels/partition_f32.h"
#include "kernels/partition_grid.h"
#include "kernels/partition_indexed.h"
#include "kernels/partition_route.h"
#include "kernels/robot_index.h"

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

// Grid samples (side x side cell centres): the row walk of kernels/partition_grid.h and the
// indexed route of kernels/partition_indexed.h beside the vectorised brute force on the same
// data, and the automatic choice among the three (kernels::FastestRoute).
enum class GridRoute { kWalk, kIndexed, kBrute, kAuto };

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
  kernels::SampleTiles tiles;
  kernels::IndexedScratch scratch;
  const kernels::Route route = kernels::FastestRoute(&rows, p.sample_x.size(), state.range(1));
  if (kRoute == GridRoute::kIndexed || kRoute == GridRoute::kAuto) {
    kernels::MakeSampleTiles(p.sample_x, p.sample_y, p.sample_weight,
                             kernels::DefaultTileSize(p.sample_x.size(), state.range(1)), tiles);
    scratch.Reserve(state.range(1), tiles);
  }
  for (auto _ : state) {
    double h = 0.0;
    switch (kRoute) {
      case GridRoute::kWalk:
        h = kernels::AssignAndAccumulateGrid(rows, p.sample_x, p.sample_y, p.robot_x, p.robot_y,
                                             cells.Ref());
        break;
      case GridRoute::kIndexed:
        scratch.robots.Build(p.robot_x, p.robot_y);
        h = kernels::AssignAndAccumulateIndexed(tiles, scratch.robots, p.robot_x, p.robot_y,
                                                scratch, cells.Ref());
        break;
      case GridRoute::kBrute:
        h = kernels::AssignAndAccumulate(p.sample_x, p.sample_y, p.sample_weight, p.robot_x,
                                         p.robot_y, cells.Ref());
        break;
      case GridRoute::kAuto:
        h = kernels::AssignAndAccumulateBy(route, {&rows, &tiles, &scratch}, p.sample_x, p.sample_y,
                                           p.sample_weight, p.robot_x, p.robot_y, cells.Ref());
        break;
    }
    benchmark::DoNotOptimize(h);
    benchmark::ClobberMemory();
  }
  const double s = static_cast<double>(p.sample_x.size());
  Rate(state, "samples/s", s);
  Rate(state, "pairs/s", s * static_cast<double>(state.range(1)));
  if (kRoute == GridRoute::kAuto) {
    state.SetLabel(route == kernels::Route::kGridRows  ? "walk"
                   : route == kernels::Route::kIndexed ? "indexed"
                                                       : "brute force");
  }
}

void GridSizes(benchmark::internal::Benchmark* b) {
  for (long side : {32L, 100L, 316L, 1000L}) {
    for (long n : {5L, 50L, 500L}) b->Args({side, n});
  }
  b->ArgNames({"side", "n"});
}

BENCHMARK(Grid<GridRoute::kWalk>)->Name("GridPartition/walk")->Apply(GridSizes);
BENCHMARK(Grid<GridRoute::kIndexed>)->Name("GridPartition/indexed")->Apply(GridSizes);
BENCHMARK(Grid<GridRoute::kBrute>)->Name("GridPartition/brute")->Apply(GridSizes);
BENCHMARK(Grid<GridRoute::kAuto>)->Name("GridPartition/auto")->Apply(GridSizes);

// Random samples: the indexed route of kernels/partition_indexed.h (robot grid rebuilt every
// iteration, as a step would) beside the vectorised brute force on the same data, and the
// automatic choice. pairs/s counts S x n for all three, so the speed-up reads directly.
enum class IndexedRoute { kIndexed, kBrute, kAuto };

template <IndexedRoute kRoute>
void Indexed(benchmark::State& state) {
  const Eigen::Index n = state.range(1);
  const datasets::Partition p = datasets::MakePartition(state.range(0), n, 1);
  kernels::SampleTiles tiles;
  kernels::MakeSampleTiles(p.sample_x, p.sample_y, p.sample_weight,
                           kernels::DefaultTileSize(state.range(0), n), tiles);
  kernels::IndexedScratch scratch;
  scratch.Reserve(n, tiles);
  Cells cells(n);
  for (auto _ : state) {
    double h = 0.0;
    switch (kRoute) {
      case IndexedRoute::kIndexed:
        scratch.robots.Build(p.robot_x, p.robot_y);
        h = kernels::AssignAndAccumulateIndexed(tiles, scratch.robots, p.robot_x, p.robot_y,
                                                scratch, cells.Ref());
        break;
      case IndexedRoute::kBrute:
        h = kernels::AssignAndAccumulate(p.sample_x, p.sample_y, p.sample_weight, p.robot_x,
                                         p.robot_y, cells.Ref());
        break;
      case IndexedRoute::kAuto:
        h = kernels::AssignAndAccumulateBy(kernels::FastestRoute(nullptr, tiles.n_samples, n),
                                           {nullptr, &tiles, &scratch}, p.sample_x, p.sample_y,
                                           p.sample_weight, p.robot_x, p.robot_y, cells.Ref());
        break;
    }
    benchmark::DoNotOptimize(h);
    benchmark::ClobberMemory();
  }
  Counters(state);
  if (kRoute == IndexedRoute::kAuto) {
    state.SetLabel(kernels::FastestRoute(nullptr, tiles.n_samples, n) == kernels::Route::kIndexed
                       ? "indexed"
                       : "brute force");
  }
}

void IndexedSizes(benchmark::internal::Benchmark* b) {
  for (long s : {10000L, 100000L, 1000000L}) {
    for (long n : {50L, 500L, 5000L}) b->Args({s, n});
  }
  b->ArgNames({"S", "n"});
}

// Around the predicate's break-even (kernels::IndexedRouteWins).
void BreakEvenSizes(benchmark::internal::Benchmark* b) {
  for (long s : {1000L, 10000L, 100000L, 1000000L}) {
    for (long n : {2L, 3L, 4L, 6L, 8L, 12L}) b->Args({s, n});
  }
  b->ArgNames({"S", "n"});
}

BENCHMARK(Indexed<IndexedRoute::kIndexed>)->Name("IndexedPartition/indexed")->Apply(IndexedSizes);
BENCHMARK(Indexed<IndexedRoute::kBrute>)->Name("IndexedPartition/brute")->Apply(IndexedSizes);
BENCHMARK(Indexed<IndexedRoute::kAuto>)->Name("IndexedPartition/auto")->Apply(IndexedSizes);
BENCHMARK(Indexed<IndexedRoute::kIndexed>)->Name("IndexedBreakEven/indexed")->Apply(BreakEvenSizes);
BENCHMARK(Indexed<IndexedRoute::kBrute>)->Name("IndexedBreakEven/brute")->Apply(BreakEvenSizes);

// The threat search of every robot (engine/avoidance.cc's GatherThreats: all robots nearer than
// the safety margin) on the robot grid, rebuilt every iteration with the automatic cell size or
// with cells of the margin's size, beside the brute-force double loop.
// Robots uniform in [0, 10]^2 and the margin of bench/scenarios.h, 5 sqrt(5 / n), so each
// robot has about four neighbours at every n. Counters: robots/s (queries) and pairs/s (n^2).
enum class NeighbourRoute { kIndexed, kBrute, kIndexedRadiusCells };

template <NeighbourRoute kRoute>
void Neighbours(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const datasets::Partition p = datasets::MakePartition(1, n, 1);
  const double margin = 5.0 * std::sqrt(5.0 / static_cast<double>(n));
  kernels::RobotIndex index;
  index.Reserve(n);
  Eigen::ArrayXi found(n);
  long total = 0;
  for (auto _ : state) {
    if (kRoute != NeighbourRoute::kBrute) {
      index.Build(p.robot_x, p.robot_y, kRoute == NeighbourRoute::kIndexed ? 0.0 : margin);
      for (Eigen::Index i = 0; i < n; ++i) {
        total += kernels::Neighbours(index, p.robot_x[i], p.robot_y[i], margin, i, found);
      }
    } else {
      const double margin2 = margin * margin;
      for (Eigen::Index i = 0; i < n; ++i) {
        Eigen::Index count = 0;
        for (Eigen::Index j = 0; j < n; ++j) {
          if (j == i) continue;
          const double dx = p.robot_x[j] - p.robot_x[i];
          const double dy = p.robot_y[j] - p.robot_y[i];
          if (dx * dx + dy * dy < margin2) found[count++] = static_cast<int>(j);
        }
        total += count;
      }
    }
    benchmark::DoNotOptimize(total);
    benchmark::ClobberMemory();
  }
  const double robots = static_cast<double>(n);
  Rate(state, "robots/s", robots);
  Rate(state, "pairs/s", robots * robots);
  state.counters["neighbours"] =
      static_cast<double>(total) / (robots * static_cast<double>(state.iterations()));
}

BENCHMARK(Neighbours<NeighbourRoute::kIndexed>)
    ->Name("RobotNeighbours/indexed")
    ->ArgNames({"n"})
    ->Arg(50)
    ->Arg(500)
    ->Arg(5000);
BENCHMARK(Neighbours<NeighbourRoute::kIndexedRadiusCells>)
    ->Name("RobotNeighbours/indexed_radius_cells")
    ->ArgNames({"n"})
    ->Arg(50)
    ->Arg(500)
    ->Arg(5000);
BENCHMARK(Neighbours<NeighbourRoute::kBrute>)
    ->Name("RobotNeighbours/brute")
    ->ArgNames({"n"})
    ->Arg(50)
    ->Arg(500)
    ->Arg(5000);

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
