#pragma once
// Voronoi partition of a weighted sample set among robots (eqs. 3.2-3.4, 3.10).

#include <Eigen/Core>

namespace mrcov::kernels {

// Per-robot integrals over the robot's Voronoi cell, estimated on the samples.
struct CellMomentsRef {
  Eigen::Ref<Eigen::ArrayXd> mass;      // (n_robots) M_i = sum of weights in V_i (eq. 3.3)
  Eigen::Ref<Eigen::ArrayXd> moment_x;  // (n_robots) sum of weight * x in V_i
  Eigen::Ref<Eigen::ArrayXd> moment_y;  // (n_robots) sum of weight * y in V_i
};

// Fused assignment and accumulation in one pass over the samples: every sample goes to its
// nearest robot (squared Euclidean distance, ties to the lowest index, eq. 3.2) and adds its
// weight and first moments to that robot's cell. Returns the objective
// H = sum_s w_s ||q_s - x_{i(s)}||^2 (eq. 3.10) computed from the same distances.
// Overwrites `cells`; allocates nothing.
double AssignAndAccumulate(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                           const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                           const Eigen::Ref<const Eigen::ArrayXd>& sample_weight,
                           const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                           const Eigen::Ref<const Eigen::ArrayXd>& robot_y, CellMomentsRef cells);

// The nearest robot of every sample (ties to the lowest index), for drawing cells and tests.
void AssignNearest(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                   const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                   const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                   const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                   Eigen::Ref<Eigen::ArrayXi> owner);

// Weighted centroids C_i = moment_i / mass_i (eq. 3.4); a cell of zero mass keeps C_i = x_i.
void Centroids(const CellMomentsRef& cells, const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
               const Eigen::Ref<const Eigen::ArrayXd>& robot_y, Eigen::Ref<Eigen::ArrayXd> goal_x,
               Eigen::Ref<Eigen::ArrayXd> goal_y);

// Objective H (eq. 3.10) on its own, by brute force over all sample-robot pairs.
double Objective(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                 const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                 const Eigen::Ref<const Eigen::ArrayXd>& sample_weight,
                 const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                 const Eigen::Ref<const Eigen::ArrayXd>& robot_y);

// Position error: mean over robots of ||x_i - C_i|| (the report's Fig. 4.3).
double PositionError(const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                     const Eigen::Ref<const Eigen::ArrayXd>& goal_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& goal_y);

}  // namespace mrcov::kernels
