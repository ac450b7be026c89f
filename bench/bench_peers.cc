// The mrcov side of the peers' comparison (bench/peers.py): writes each dataset
// (S in {1e4, 1e5, 1e6} samples, n in {5, 50} robots) to a binary file, runs one weighted Lloyd
// iteration on it (assignment + accumulation, then centroids, eqs. 3.2-3.4) and writes the
// centroids and the time beside the data, so that the peers run on exactly the same samples,
// weights and robot positions and are checked against exactly these centroids.
//
// The iteration timed is the engine's: the partition route `auto` chooses for the case
// (kernels/partition_route.h; the indexed route here), without the objective H, which a Lloyd
// iteration does not need. The route's set-up (the samples grouped in tiles) is done once per
// sample set before the timing, as a model does once for all its runs and steps; the peers'
// own set-up (scikit-learn's input validation) is likewise outside their per-iteration time.
// The vectorised brute force (every sample against every robot, with H) and its float32 form
// are timed too.
//
// File layout, little-endian: int64 S, int64 n, then float64 arrays sample_x (S),
// sample_y (S), sample_weight (S), robot_x (n), robot_y (n), goal_x (n), goal_y (n),
// then float64 seconds (the engine's route), seconds_f32 (float32 brute force),
// seconds_brute_force (float64), each the best of the repetitions.
//
// Usage: bench_peers OUTPUT_DIR

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <string>

#include "bench/datasets.h"
#include "kernels/partition.h"
#include "kernels/partition_f32.h"
#include "kernels/partition_route.h"

namespace {

using mrcov::datasets::Partition;

template <typename F>
double BestSeconds(F&& iteration, double budget_seconds) {
  double best = 1e30;
  double spent = 0.0;
  for (int r = 0; r < 1000 && (r < 5 || spent < budget_seconds); ++r) {
    const auto start = std::chrono::steady_clock::now();
    iteration();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, seconds);
    spent += seconds;
  }
  return best;
}

void Write(std::ofstream& out, const Eigen::ArrayXd& a) {
  out.write(reinterpret_cast<const char*>(a.data()),
            static_cast<std::streamsize>(a.size() * sizeof(double)));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench_peers OUTPUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  for (int64_t s : {10000, 100000, 1000000}) {
    for (int64_t n : {5, 50}) {
      const Partition p = mrcov::datasets::MakePartition(s, n, 20240501 + s + n);
      const mrcov::datasets::PartitionF32 q = mrcov::datasets::ToF32(p);
      Eigen::ArrayXd mass(n), moment_x(n), moment_y(n), goal_x(n), goal_y(n);
      const mrcov::kernels::CellMomentsRef cells{mass, moment_x, moment_y};
      // One Lloyd iteration: the partition of the robot positions and its centroids.
      const mrcov::kernels::Route route = mrcov::kernels::FastestRoute(nullptr, s, n);
      mrcov::kernels::SampleTiles tiles;
      mrcov::kernels::IndexedScratch scratch;
      if (route == mrcov::kernels::Route::kIndexed) {
        mrcov::kernels::MakeSampleTiles(p.sample_x, p.sample_y, p.sample_weight,
                                        mrcov::kernels::DefaultTileSize(s, n), tiles);
        scratch.Reserve(n, tiles);
      }
      auto lloyd = [&] {
        mrcov::kernels::AssignAndAccumulateBy(route, {nullptr, &tiles, &scratch}, p.sample_x,
                                              p.sample_y, p.sample_weight, p.robot_x, p.robot_y,
                                              cells, /*objective=*/false);
        mrcov::kernels::Centroids(cells, p.robot_x, p.robot_y, goal_x, goal_y);
      };
      auto lloyd_brute_force = [&] {
        mrcov::kernels::AssignAndAccumulate(p.sample_x, p.sample_y, p.sample_weight, p.robot_x,
                                            p.robot_y, cells);
        mrcov::kernels::Centroids(cells, p.robot_x, p.robot_y, goal_x, goal_y);
      };
      auto lloyd_f32 = [&] {
        mrcov::kernels::AssignAndAccumulateF32(q.sample_x, q.sample_y, q.sample_weight, q.robot_x,
                                               q.robot_y, cells);
        mrcov::kernels::Centroids(cells, p.robot_x, p.robot_y, goal_x, goal_y);
      };
      const double seconds_f32 = BestSeconds(lloyd_f32, 0.3);
      const double seconds_brute_force = BestSeconds(lloyd_brute_force, 0.3);
      const double seconds = BestSeconds(lloyd, 0.3);  // last: leaves the engine's goals
      const std::string path =
          dir + "/lloyd_S" + std::to_string(s) + "_n" + std::to_string(n) + ".bin";
      std::ofstream out(path, std::ios::binary);
      out.write(reinterpret_cast<const char*>(&s), sizeof s);
      out.write(reinterpret_cast<const char*>(&n), sizeof n);
      for (const Eigen::ArrayXd* a :
           std::initializer_list<const Eigen::ArrayXd*>{&p.sample_x, &p.sample_y, &p.sample_weight,
                                                        &p.robot_x, &p.robot_y, &goal_x, &goal_y}) {
        Write(out, *a);
      }
      out.write(reinterpret_cast<const char*>(&seconds), sizeof seconds);
      out.write(reinterpret_cast<const char*>(&seconds_f32), sizeof seconds_f32);
      out.write(reinterpret_cast<const char*>(&seconds_brute_force), sizeof seconds_brute_force);
      if (!out) {
        std::fprintf(stderr, "bench_peers: cannot write %s\n", path.c_str());
        return 1;
      }
      std::printf("%s\n", path.c_str());
    }
  }
  return 0;
}
