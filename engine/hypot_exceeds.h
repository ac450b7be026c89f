#pragma once
// std::hypot(x, y) > limit, decided from the squares when they tell: a call to hypot costs
// about as much as the rest of a robot's preferred velocity, and most vectors a step tests are
// far below or far above their limit.

#include <cmath>

namespace mrcov::engine {

// Exactly std::hypot(x, y) > limit. When limit > 0 and 1e-290 <= limit^2 <= 1e290, a sum of
// squares x^2 + y^2 more than 1e-6 below or above it settles the comparison: its rounding
// (a few units in the last place, and no underflow that matters at that size) and hypot's
// (under one) are nine orders of magnitude smaller. A sum within that band, an overflowing
// or NaN one, and any other limit take hypot itself.
inline bool HypotExceeds(double x, double y, double limit) {
  const double limit2 = limit * limit;
  if (limit > 0.0 && limit2 >= 1e-290 && limit2 <= 1e290) {
    const double sum = x * x + y * y;
    if (sum < limit2 * (1.0 - 1e-6)) return false;
    if (sum > limit2 * (1.0 + 1e-6) && sum <= 1e300) return true;
  }
  return std::hypot(x, y) > limit;
}

}  // namespace mrcov::engine
