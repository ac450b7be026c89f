// HypotExceeds (engine/hypot_exceeds.h) is std::hypot(x, y) > limit on every input: vectors
// near the limit (where the squares cannot tell), far from it, at the extremes of the doubles,
// and with infinities and NaNs; limits tiny, huge, zero and negative.

#include "engine/hypot_exceeds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/rng.h"

namespace mrcov::engine {
namespace {

TEST(HypotExceeds, DecidesAsHypotDoes) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Rng rng(5, Stream::kSamples);
  int checked = 0;
  int near_limit = 0;  // within the band the squares leave to hypot
  for (const double limit :
       {1.0, 0.3, 1e-9, 1e-140, 1e-150, 1e-170, 1e140, 1e150, 1e170, 0.0, -1.0, 5e-324}) {
    for (int t = 0; t < 4000; ++t) {
      const double angle = 6.283185307179586 * rng.Uniform();
      // Radii around the limit by relative offsets from 1e-17 to 10, either side.
      const double offset = std::pow(10.0, -17.0 + 18.0 * rng.Uniform());
      const double radius = std::abs(limit) * (rng.Uniform() < 0.5 ? 1.0 - offset : 1.0 + offset);
      const double x = radius * std::cos(angle);
      const double y = radius * std::sin(angle);
      ASSERT_EQ(HypotExceeds(x, y, limit), std::hypot(x, y) > limit)
          << x << ", " << y << " against " << limit;
      near_limit += offset < 1e-6 ? 1 : 0;
      ++checked;
    }
    for (const double x : {0.0, -0.0, 1e-300, 1e300, 1.7e308, kInf, -kInf, nan}) {
      for (const double y : {0.0, 3.0, -1e-200, 1e200, kInf, nan}) {
        ASSERT_EQ(HypotExceeds(x, y, limit), std::hypot(x, y) > limit)
            << x << ", " << y << " against " << limit;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 48000);
  EXPECT_GT(near_limit, 10000);
}

}  // namespace
}  // namespace mrcov::engine
