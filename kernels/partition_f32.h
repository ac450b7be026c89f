#pragma once
// Single-precision Voronoi partition (eqs. 3.2-3.4, 3.10): the float32 variant of
// kernels/partition.h, twice as many lanes per instruction, for callers that can afford float32
// coordinates (about 7 significant digits).

#include <Eigen/Core>

#include "kernels/partition.h"

namespace mrcov::kernels {

// AssignAndAccumulate on float32 samples, weights and robot positions. Squared distances
// dx*dx + dy*dy are computed and compared in float32 (ties to the lowest index), so the owners
// are those of a scalar float32 loop. The sums go to float64 cells: each lane adds at most
// kF32PartialLength products in float32 before they are carried into float64, so every cell sum
// is within kF32SumTolerance * (sum of |terms|) of the exact sum of the float32 inputs' products.
// Overwrites `cells`; allocates nothing.
double AssignAndAccumulateF32(const Eigen::Ref<const Eigen::ArrayXf>& sample_x,
                              const Eigen::Ref<const Eigen::ArrayXf>& sample_y,
                              const Eigen::Ref<const Eigen::ArrayXf>& sample_weight,
                              const Eigen::Ref<const Eigen::ArrayXf>& robot_x,
                              const Eigen::Ref<const Eigen::ArrayXf>& robot_y,
                              CellMomentsRef cells);

// The float32 nearest robot of every sample (ties to the lowest index).
void AssignNearestF32(const Eigen::Ref<const Eigen::ArrayXf>& sample_x,
                      const Eigen::Ref<const Eigen::ArrayXf>& sample_y,
                      const Eigen::Ref<const Eigen::ArrayXf>& robot_x,
                      const Eigen::Ref<const Eigen::ArrayXf>& robot_y,
                      Eigen::Ref<Eigen::ArrayXi> owner);

// Float32 products added per lane before carrying into float64, and the resulting bound on the
// relative error of each cell sum: (kF32PartialLength + 1) units of float32 rounding (2^-24)
// for the partial sums and products, rounded up.
inline constexpr int kF32PartialLength = 64;
inline constexpr double kF32SumTolerance = 4e-6;

}  // namespace mrcov::kernels
