#pragma once
// Gaussian-mixture coverage density, the report's eq. 3.9 summed over components.

#include <Eigen/Core>

namespace mrcov::kernels {

// A mixture of bivariate Gaussians as structure of arrays, one entry per component.
struct GaussianMixture {
  Eigen::ArrayXd weight;   // (n_components) mixture weights, the density integrates to their sum
  Eigen::ArrayXd mean_x;   // (n_components)
  Eigen::ArrayXd mean_y;   // (n_components)
  Eigen::ArrayXd sigma_x;  // (n_components) standard deviation along x, > 0
  Eigen::ArrayXd sigma_y;  // (n_components) standard deviation along y, > 0
  Eigen::ArrayXd rho;      // (n_components) correlation, |rho| < 1
};

// density(s) = sum_c w_c / (2 pi sx sy sqrt(1 - rho^2))
//              * exp(-1 / (2 (1 - rho^2)) [dx^2 - 2 rho dx dy + dy^2]),  dx = (x - mx) / sx, ...
// (eq. 3.9). Overwrites `density`; allocates nothing.
void EvaluateDensity(const GaussianMixture& mixture, const Eigen::Ref<const Eigen::ArrayXd>& x,
                     const Eigen::Ref<const Eigen::ArrayXd>& y, Eigen::Ref<Eigen::ArrayXd> density);

}  // namespace mrcov::kernels
