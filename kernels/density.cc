#include "kernels/density.h"

#include <cmath>
#include <numbers>

namespace mrcov::kernels {

void EvaluateDensity(const GaussianMixture& mixture, const Eigen::Ref<const Eigen::ArrayXd>& x,
                     const Eigen::Ref<const Eigen::ArrayXd>& y,
                     Eigen::Ref<Eigen::ArrayXd> density) {
  density.setZero();
  for (Eigen::Index c = 0; c < mixture.weight.size(); ++c) {
    const double one_minus_rho2 = 1.0 - mixture.rho[c] * mixture.rho[c];
    const double scale = mixture.weight[c] / (2.0 * std::numbers::pi * mixture.sigma_x[c] *
                                              mixture.sigma_y[c] * std::sqrt(one_minus_rho2));
    const double exponent_scale = -0.5 / one_minus_rho2;
    const double inv_sx = 1.0 / mixture.sigma_x[c];
    const double inv_sy = 1.0 / mixture.sigma_y[c];
    const double two_rho = 2.0 * mixture.rho[c];
    // One lazy Eigen expression: vectorised, no temporaries.
    density += scale * (exponent_scale * (((x - mixture.mean_x[c]) * inv_sx).square() -
                                          two_rho * ((x - mixture.mean_x[c]) * inv_sx) *
                                              ((y - mixture.mean_y[c]) * inv_sy) +
                                          ((y - mixture.mean_y[c]) * inv_sy).square()))
                           .exp();
  }
}

}  // namespace mrcov::kernels
