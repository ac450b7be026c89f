#include "kernels/partition_f32.h"

#include <cstdint>

#include "kernels/partition_simd.h"

namespace mrcov::kernels {

static_assert(kF32PartialLength == simd::kPartialLength);

double AssignAndAccumulateF32(const Eigen::Ref<const Eigen::ArrayXf>& sample_x,
                              const Eigen::Ref<const Eigen::ArrayXf>& sample_y,
                              const Eigen::Ref<const Eigen::ArrayXf>& sample_weight,
                              const Eigen::Ref<const Eigen::ArrayXf>& robot_x,
                              const Eigen::Ref<const Eigen::ArrayXf>& robot_y,
                              CellMomentsRef cells) {
  cells.mass.setZero();
  cells.moment_x.setZero();
  cells.moment_y.setZero();
  if (robot_x.size() == 0) return 0.0;
  simd::Sums sums{cells.mass.data(), cells.moment_x.data(), cells.moment_y.data()};
  simd::Fused(simd::Problem<float>{sample_x.data(), sample_y.data(), sample_weight.data(),
                                   sample_x.size(), robot_x.data(), robot_y.data(), robot_x.size()},
              sums);
  return sums.objective;
}

void AssignNearestF32(const Eigen::Ref<const Eigen::ArrayXf>& sample_x,
                      const Eigen::Ref<const Eigen::ArrayXf>& sample_y,
                      const Eigen::Ref<const Eigen::ArrayXf>& robot_x,
                      const Eigen::Ref<const Eigen::ArrayXf>& robot_y,
                      Eigen::Ref<Eigen::ArrayXi> owner) {
  if (robot_x.size() == 0) return;
  simd::Nearest<float, false>(
      simd::Problem<float>{sample_x.data(), sample_y.data(), nullptr, sample_x.size(),
                           robot_x.data(), robot_y.data(), robot_x.size()},
      reinterpret_cast<int32_t*>(owner.data()));
}

}  // namespace mrcov::kernels
