#pragma once
// Scenarios the step and run benchmarks time: the reference (engine::Scenario{}) and the same
// world with more robots.

#include <cmath>

#include "engine/rng.h"
#include "engine/scenario.h"

namespace mrcov::bench {

// The reference scenario with n robots. n = 5 is the reference itself. Beyond, the starts are
// uniform in the bound (fixed seed) and the robot radius, safety margin, clearance and patrol
// radius shrink by sqrt(5 / n), so that the robots cover the same fraction of the bound and
// each sees a comparable number of neighbours.
inline engine::Scenario ReferenceWithRobots(int n) {
  engine::Scenario s;
  if (n == 5) return s;
  const double scale = std::sqrt(5.0 / n);
  s.robots.radius *= scale;
  s.avoidance.safety_margin *= scale;
  s.avoidance.clearance *= scale;
  s.patrol.radius *= scale;
  engine::Rng rng(2024, engine::Stream::kSamples);
  s.robots.starts.clear();
  for (int i = 0; i < n; ++i) {
    s.robots.starts.push_back({0.05 + 9.9 * rng.Uniform(), 0.05 + 9.9 * rng.Uniform()});
  }
  return s;
}

}  // namespace mrcov::bench
