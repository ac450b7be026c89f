#include "kernels/partition.h"

#include <limits>

namespace mrcov::kernels {
namespace {

// Samples are processed in blocks small enough to stay in registers and L1; the block arrays
// have a fixed capacity, so nothing is allocated.
constexpr Eigen::Index kBlock = 64;
using BlockArray = Eigen::Array<double, Eigen::Dynamic, 1, Eigen::ColMajor, kBlock, 1>;

// Nearest robot for one block: vectorised across samples, robots in index order with a strict
// comparison so that ties go to the lowest index.
void NearestInBlock(const Eigen::Ref<const Eigen::ArrayXd>& bx,
                    const Eigen::Ref<const Eigen::ArrayXd>& by,
                    const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                    const Eigen::Ref<const Eigen::ArrayXd>& robot_y, BlockArray& best_d2,
                    BlockArray& best_index) {
  const Eigen::Index len = bx.size();
  best_d2.setConstant(len, std::numeric_limits<double>::infinity());
  best_index.setZero(len);
  BlockArray d2(len);
  for (Eigen::Index j = 0; j < robot_x.size(); ++j) {
    d2 = (bx - robot_x[j]).square() + (by - robot_y[j]).square();
    best_index = (d2 < best_d2).select(static_cast<double>(j), best_index);
    best_d2 = best_d2.min(d2);
  }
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
  double objective = 0.0;
  BlockArray best_d2;
  BlockArray best_index;
  const Eigen::Index n_samples = sample_x.size();
  for (Eigen::Index start = 0; start < n_samples; start += kBlock) {
    const Eigen::Index len = std::min(kBlock, n_samples - start);
    NearestInBlock(sample_x.segment(start, len), sample_y.segment(start, len), robot_x, robot_y,
                   best_d2, best_index);
    // Scatter in sample order: the sums equal a scalar loop's bit for bit.
    for (Eigen::Index s = 0; s < len; ++s) {
      const auto owner = static_cast<Eigen::Index>(best_index[s]);
      const double w = sample_weight[start + s];
      cells.mass[owner] += w;
      cells.moment_x[owner] += w * sample_x[start + s];
      cells.moment_y[owner] += w * sample_y[start + s];
      objective += w * best_d2[s];
    }
  }
  return objective;
}

void AssignNearest(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                   const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                   const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                   const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                   Eigen::Ref<Eigen::ArrayXi> owner) {
  BlockArray best_d2;
  BlockArray best_index;
  const Eigen::Index n_samples = sample_x.size();
  for (Eigen::Index start = 0; start < n_samples; start += kBlock) {
    const Eigen::Index len = std::min(kBlock, n_samples - start);
    NearestInBlock(sample_x.segment(start, len), sample_y.segment(start, len), robot_x, robot_y,
                   best_d2, best_index);
    owner.segment(start, len) = best_index.cast<int>();
  }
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
  double objective = 0.0;
  BlockArray best_d2;
  BlockArray best_index;
  const Eigen::Index n_samples = sample_x.size();
  for (Eigen::Index start = 0; start < n_samples; start += kBlock) {
    const Eigen::Index len = std::min(kBlock, n_samples - start);
    NearestInBlock(sample_x.segment(start, len), sample_y.segment(start, len), robot_x, robot_y,
                   best_d2, best_index);
    objective += (sample_weight.segment(start, len) * best_d2).sum();
  }
  return objective;
}

double PositionError(const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                     const Eigen::Ref<const Eigen::ArrayXd>& goal_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& goal_y) {
  return ((robot_x - goal_x).square() + (robot_y - goal_y).square()).sqrt().mean();
}

}  // namespace mrcov::kernels
