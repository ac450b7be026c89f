#include "bench/datasets.h"

#include "engine/rng.h"
#include "kernels/density.h"
#include "kernels/polygon.h"
#include "kernels/samples.h"

namespace mrcov::datasets {

Partition MakePartition(Eigen::Index n_samples, Eigen::Index n_robots, uint64_t seed) {
  engine::Rng rng(seed, engine::Stream::kSamples);
  Partition p;
  p.sample_x.resize(n_samples);
  p.sample_y.resize(n_samples);
  for (Eigen::Index s = 0; s < n_samples; ++s) {
    p.sample_x[s] = 10.0 * rng.Uniform();
    p.sample_y[s] = 10.0 * rng.Uniform();
  }
  p.robot_x.resize(n_robots);
  p.robot_y.resize(n_robots);
  for (Eigen::Index i = 0; i < n_robots; ++i) {
    p.robot_x[i] = 10.0 * rng.Uniform();
    p.robot_y[i] = 10.0 * rng.Uniform();
  }
  // The reference mixture: one component at (5, 5), sigma 2 (MODEL.md §2).
  kernels::GaussianMixture mixture;
  mixture.weight = Eigen::ArrayXd::Constant(1, 1.0);
  mixture.mean_x = Eigen::ArrayXd::Constant(1, 5.0);
  mixture.mean_y = Eigen::ArrayXd::Constant(1, 5.0);
  mixture.sigma_x = Eigen::ArrayXd::Constant(1, 2.0);
  mixture.sigma_y = Eigen::ArrayXd::Constant(1, 2.0);
  mixture.rho = Eigen::ArrayXd::Zero(1);
  p.sample_weight.resize(n_samples);
  kernels::EvaluateDensity(mixture, p.sample_x, p.sample_y, p.sample_weight);
  p.sample_weight *= 100.0 / static_cast<double>(n_samples);
  return p;
}

Partition MakeGridPartition(int side, Eigen::Index n_robots, uint64_t seed) {
  Partition p = MakePartition(1, n_robots, seed);
  Eigen::ArrayXd x(4), y(4);
  x << 0.0, 10.0, 10.0, 0.0;
  y << 0.0, 0.0, 10.0, 10.0;
  kernels::SamplePoints grid = kernels::GridSamples(kernels::MakeConvexPolygon(x, y), side, side);
  p.sample_x = grid.x;
  p.sample_y = grid.y;
  p.sample_weight.resize(p.sample_x.size());
  kernels::GaussianMixture mixture;
  mixture.weight = Eigen::ArrayXd::Constant(1, 1.0);
  mixture.mean_x = Eigen::ArrayXd::Constant(1, 5.0);
  mixture.mean_y = Eigen::ArrayXd::Constant(1, 5.0);
  mixture.sigma_x = Eigen::ArrayXd::Constant(1, 2.0);
  mixture.sigma_y = Eigen::ArrayXd::Constant(1, 2.0);
  mixture.rho = Eigen::ArrayXd::Zero(1);
  kernels::EvaluateDensity(mixture, p.sample_x, p.sample_y, p.sample_weight);
  p.sample_weight *= 100.0 / static_cast<double>(p.sample_x.size());
  return p;
}

PartitionF32 ToF32(const Partition& p) {
  return {p.sample_x.cast<float>(), p.sample_y.cast<float>(), p.sample_weight.cast<float>(),
          p.robot_x.cast<float>(), p.robot_y.cast<float>()};
}

}  // namespace mrcov::datasets
