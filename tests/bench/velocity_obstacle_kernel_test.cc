// The Velocity Obstacle kernel (eqs. 3.19-3.21, Appendix D) agrees with the scalar reference
// written from MODEL.md §4 step 5: the same free flags and choices, scores to 1e-12.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bench/scalar_reference.h"
#include "engine/rng.h"
#include "kernels/velocity_obstacle.h"

namespace mrcov {
namespace {

struct Scores {
  explicit Scores(Eigen::Index n)
      : free(Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(n, false)),
        gap(Eigen::ArrayXd::Zero(n)),
        first_contact(Eigen::ArrayXd::Zero(n)) {}
  kernels::CandidateScoresRef Ref() { return {free, gap, first_contact}; }
  Eigen::Array<bool, Eigen::Dynamic, 1> free;
  Eigen::ArrayXd gap, first_contact;
};

// Within 1e-12 relative, or both infinite. Not bit for bit: with AVX-512, Eigen's vectorised
// sqrt of doubles (EIGEN_FAST_MATH, on by default) is rsqrt14 and two Newton steps, a few units
// in the last place from std::sqrt.
void ExpectClose(double fast, double reference, int trial, Eigen::Index c) {
  if (std::isinf(reference)) {
    EXPECT_EQ(fast, reference) << "trial " << trial << ", c " << c;
  } else {
    EXPECT_NEAR(fast, reference, 1e-12 * std::max(1.0, std::abs(reference)))
        << "trial " << trial << ", c " << c;
  }
}

TEST(VelocityObstacleKernel, EqualsScalarReference) {
  engine::Rng rng(42, engine::Stream::kSamples);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Index n_candidates = 2 + 8 * 32;
    const Eigen::Index n_threats = 1 + trial % 9;
    Eigen::ArrayXd cx(n_candidates), cy(n_candidates);
    for (Eigen::Index c = 0; c < n_candidates; ++c) {
      const double speed = 1.5 * rng.Uniform();
      const double angle = 6.283185307179586 * rng.Uniform();
      cx[c] = speed * std::cos(angle);
      cy[c] = speed * std::sin(angle);
    }
    Eigen::ArrayXd rel_x(n_threats), rel_y(n_threats), vel_x(n_threats), vel_y(n_threats),
        radius(n_threats);
    for (Eigen::Index b = 0; b < n_threats; ++b) {
      rel_x[b] = 10.0 * rng.Uniform() - 5.0;
      rel_y[b] = 10.0 * rng.Uniform() - 5.0;
      vel_x[b] = 2.0 * rng.Uniform() - 1.0;
      vel_y[b] = 2.0 * rng.Uniform() - 1.0;
      radius[b] = 1.0 + 2.0 * rng.Uniform();  // some threats already overlap
    }
    const kernels::ThreatsRef threats{rel_x, rel_y, vel_x, vel_y, radius};
    Scores fast(n_candidates), reference(n_candidates);
    kernels::ScoreCandidates(cx, cy, threats, 10.0, fast.Ref());
    scalar_reference::ScoreCandidates(cx, cy, threats, 10.0, reference.Ref());
    ASSERT_TRUE((fast.free == reference.free).all()) << "trial " << trial;
    for (Eigen::Index c = 0; c < n_candidates; ++c) {
      ExpectClose(fast.gap[c], reference.gap[c], trial, c);
      ExpectClose(fast.first_contact[c], reference.first_contact[c], trial, c);
    }
    const double ux = cx[0], uy = cy[0];
    EXPECT_EQ(kernels::ChooseCandidate(cx, cy, ux, uy, fast.Ref()),
              scalar_reference::ChooseCandidate(cx, cy, ux, uy, reference.Ref()))
        << "trial " << trial;
  }
}

}  // namespace
}  // namespace mrcov
