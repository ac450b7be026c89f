// The vectorised density (eq. 3.9) agrees with the scalar reference.

#include <gtest/gtest.h>

#include <cmath>

#include "bench/datasets.h"
#include "bench/scalar_reference.h"
#include "kernels/density.h"

namespace mrcov {
namespace {

TEST(DensityKernel, EqualsScalarReference) {
  kernels::GaussianMixture mixture;
  mixture.weight = Eigen::Array3d(1.0, 0.5, 2.0);
  mixture.mean_x = Eigen::Array3d(5.0, 2.0, 8.0);
  mixture.mean_y = Eigen::Array3d(5.0, 7.0, 1.0);
  mixture.sigma_x = Eigen::Array3d(2.0, 0.7, 3.0);
  mixture.sigma_y = Eigen::Array3d(2.0, 1.5, 0.9);
  mixture.rho = Eigen::Array3d(0.0, 0.6, -0.3);
  for (Eigen::Index s : {1, 7, 64, 1001, 100000}) {
    const datasets::Partition p = datasets::MakePartition(s, 1, 5 + s);
    Eigen::ArrayXd fast(s), reference(s);
    kernels::EvaluateDensity(mixture, p.sample_x, p.sample_y, fast);
    scalar_reference::EvaluateDensity(mixture, p.sample_x, p.sample_y, reference);
    for (Eigen::Index i = 0; i < s; ++i) {
      // Eigen's vectorised exp is within a few units in the last place of std::exp.
      ASSERT_NEAR(fast[i], reference[i], 1e-13 * reference[i]) << "S = " << s << ", i = " << i;
    }
  }
}

}  // namespace
}  // namespace mrcov
