#pragma once
// Synthetic inputs shared by the benchmarks, the peers' comparison and the tests: generic
// (random, no ties by construction) and deterministic in their seed.

#include <Eigen/Core>
#include <cstdint>

namespace mrcov::datasets {

// Samples and robots of one partition problem, as the kernels take them.
struct Partition {
  Eigen::ArrayXd sample_x;       // (n_samples) uniform in [0, 10]^2
  Eigen::ArrayXd sample_y;       // (n_samples)
  Eigen::ArrayXd sample_weight;  // (n_samples) reference density phi(q) * A / S
  Eigen::ArrayXd robot_x;        // (n_robots) uniform in [0, 10]^2
  Eigen::ArrayXd robot_y;        // (n_robots)
};

struct PartitionF32 {
  Eigen::ArrayXf sample_x;
  Eigen::ArrayXf sample_y;
  Eigen::ArrayXf sample_weight;
  Eigen::ArrayXf robot_x;
  Eigen::ArrayXf robot_y;
};

Partition MakePartition(Eigen::Index n_samples, Eigen::Index n_robots, uint64_t seed);

// Grid samples instead: the cell centres of a side x side grid over the reference square
// (kernels::GridSamples), weighted by the reference density; robots as above.
Partition MakeGridPartition(int side, Eigen::Index n_robots, uint64_t seed);
PartitionF32 ToF32(const Partition& p);

}  // namespace mrcov::datasets
