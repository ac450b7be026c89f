#include "kernels/partition.h"

#include <cstdint>

#include "kernels/partition_simd.h"

namespace mrcov::kernels {
namespace {

simd::Problem<double> MakeProblem(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                                  const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                                  const double* sample_weight,
                                  const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                                  const Eigen::Ref<const Eigen::ArrayXd>& robot_y) {
  return {sample_x.data(), sample_y.data(), sample_weight, sample_x.size(),
          robot_x.data(),  robot_y.data(),  robot_x.size()};
}

}  // namespace

double AssignAndAccumulate(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                           const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                           const Eigen::Ref<const Eigen::ArrayXd>& sample_weight,
                           const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                           const Eigen::Ref<const Eigen::ArrayXd>& robot_y, CellMomentsRef cells) {
  cells.mass.setZero();
  cells.moment_x.setZero();
  cells.moment_y.setZero();
  if (robot_x.size() == 0) return 0.0;
  simd::Sums sums{cells.mass.data(), cells.moment_x.data(), cells.moment_y.data()};
  simd::Fused(MakeProblem(sample_x, sample_y, sample_weight.data(), robot_x, robot_y), sums);
  return sums.objective;
}

void AssignNearest(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                   const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                   const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                   const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                   Eigen::Ref<Eigen::ArrayXi> owner) {
  static_assert(sizeof(int) == sizeof(int32_t));
  if (robot_x.size() == 0) return;
  simd::Nearest<double, false>(MakeProblem(sample_x, sample_y, nullptr, robot_x, robot_y),
                               reinterpret_cast<int32_t*>(owner.data()));
}

void Centroids(const CellMomentsRef& cells, const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
               const Eigen::Ref<const Eigen::ArrayXd>& robot_y, Eigen::Ref<Eigen::ArrayXd> goal_x,
               Eigen::Ref<Eigen::ArrayXd> goal_y) {
  for (Eigen::Index i = 0; i < robot_x.size(); ++i) {
    const double mass = cells.mass[i];
    goal_x[i] = mass > 0.0 ? cells.moment_x[i] / mass : robot_x[i];
    goal_y[i] = mass > 0.0 ? cells.moment_y[i] / mass : robot_y[i];
  }
}

double Objective(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                 const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                 const Eigen::Ref<const Eigen::ArrayXd>& sample_weight,
                 const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                 const Eigen::Ref<const Eigen::ArrayXd>& robot_y) {
  if (robot_x.size() == 0) return 0.0;
  return simd::Nearest<double, true>(
      MakeProblem(sample_x, sample_y, sample_weight.data(), robot_x, robot_y), nullptr);
}

double PositionError(const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                     const Eigen::Ref<const Eigen::ArrayXd>& goal_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& goal_y) {
  return ((robot_x - goal_x).square() + (robot_y - goal_y).square()).sqrt().mean();
}

}  // namespace mrcov::kernels
