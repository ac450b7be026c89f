#pragma once
// Scalar, obviously-correct implementations of the fast kernels: one plain loop per equation,
// no blocking, no lanes, sums in sample order. The benchmarks time them beside the kernels so
// that the speed-up is visible, and the tests check the kernels against them.

#include <Eigen/Core>

#include "kernels/density.h"
#include "kernels/partition.h"
#include "kernels/velocity_obstacle.h"

namespace mrcov::scalar_reference {

// eq. 3.9, sample by sample and component by component with std::exp.
void EvaluateDensity(const kernels::GaussianMixture& mixture,
                     const Eigen::Ref<const Eigen::ArrayXd>& x,
                     const Eigen::Ref<const Eigen::ArrayXd>& y, Eigen::Ref<Eigen::ArrayXd> density);

// Nearest robot by squared distance dx*dx + dy*dy, robots in index order with a strict
// comparison (ties to the lowest index), eq. 3.2.
void AssignNearest(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                   const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                   const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                   const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                   Eigen::Ref<Eigen::ArrayXi> owner);

// The same in float32 arithmetic: the owners the float32 kernel must reproduce.
void AssignNearestF32(const Eigen::Ref<const Eigen::ArrayXf>& sample_x,
                      const Eigen::Ref<const Eigen::ArrayXf>& sample_y,
                      const Eigen::Ref<const Eigen::ArrayXf>& robot_x,
                      const Eigen::Ref<const Eigen::ArrayXf>& robot_y,
                      Eigen::Ref<Eigen::ArrayXi> owner);

// Assignment, then eqs. 3.3, 3.4 and 3.10 summed in sample order in float64.
double AssignAndAccumulate(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                           const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                           const Eigen::Ref<const Eigen::ArrayXd>& sample_weight,
                           const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                           const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                           kernels::CellMomentsRef cells);

// Float32 assignment (AssignNearestF32), then the sums of the float32 inputs in float64: every
// product of two float32 numbers is exact in float64, so this is the float32 kernel's exact
// target. The objective uses the float32 squared distance, widened.
double AssignAndAccumulateF32(const Eigen::Ref<const Eigen::ArrayXf>& sample_x,
                              const Eigen::Ref<const Eigen::ArrayXf>& sample_y,
                              const Eigen::Ref<const Eigen::ArrayXf>& sample_weight,
                              const Eigen::Ref<const Eigen::ArrayXf>& robot_x,
                              const Eigen::Ref<const Eigen::ArrayXf>& robot_y,
                              kernels::CellMomentsRef cells);

// H = sum_s w_s min_i ||q_s - x_i||^2 (eq. 3.10).
double Objective(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                 const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                 const Eigen::Ref<const Eigen::ArrayXd>& sample_weight,
                 const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                 const Eigen::Ref<const Eigen::ArrayXd>& robot_y);

// eqs. 3.19-3.21 as MODEL.md §4 step 5 words them, candidate by candidate, threat by threat.
void ScoreCandidates(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& candidate_y,
                     const kernels::ThreatsRef& threats, double t_lim,
                     kernels::CandidateScoresRef scores);

// Appendix D: the free candidate nearest u*, else the latest first contact, then the widest gap.
Eigen::Index ChooseCandidate(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                             const Eigen::Ref<const Eigen::ArrayXd>& candidate_y,
                             double preferred_x, double preferred_y,
                             const kernels::CandidateScoresRef& scores);

}  // namespace mrcov::scalar_reference
