#pragma once
// Sample sets on which the integrals of eqs. 3.3, 3.4 and 3.10 are estimated (§3.2.3).

#include <Eigen/Core>

#include "kernels/polygon.h"

namespace mrcov::kernels {

struct SamplePoints {
  Eigen::ArrayXd x;  // (n_samples)
  Eigen::ArrayXd y;  // (n_samples)
};

// Centres of a cells_x x cells_y grid over the polygon's bounding box, keeping those inside.
// Deterministic: identical for every run. Allocates (set-up only).
SamplePoints GridSamples(const ConvexPolygon& polygon, int cells_x, int cells_y);

// Maps three independent uniforms in [0, 1) per sample to a point uniformly distributed in the
// polygon: u_triangle picks a triangle of the fan from vertex 0 with probability proportional
// to its area, (u_a, u_b) a point in it (r = sqrt(u_a): (1 - r) A + r (1 - u_b) B + r u_b C).
// Pure: the random numbers come from the caller's stream. Overwrites x and y.
void UniformSamples(const ConvexPolygon& polygon,
                    const Eigen::Ref<const Eigen::ArrayXd>& u_triangle,
                    const Eigen::Ref<const Eigen::ArrayXd>& u_a,
                    const Eigen::Ref<const Eigen::ArrayXd>& u_b, Eigen::Ref<Eigen::ArrayXd> x,
                    Eigen::Ref<Eigen::ArrayXd> y);

}  // namespace mrcov::kernels
