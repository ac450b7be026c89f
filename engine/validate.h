#pragma once
// Range checks of a scenario, shared by every way a scenario arrives (file, study, command line).

#include <optional>
#include <string>

#include "engine/scenario.h"

namespace mrcov::engine {

struct Problem {
  std::string path;      // JSON-style path of the field, e.g. "obstacles[0].radius"
  std::string expected;  // e.g. "a number > 0"
  std::string found;     // e.g. "-1"
};

// The range of dt: below it the velocity gain (C - x) / dt overflows for ordinary bounds.
inline constexpr double kMinDt = 1e-9;
inline constexpr double kMaxDt = 1e9;
// The largest magnitude of a coordinate, length, speed or noise, and of a robot's step
// speed_max * dt and its preferred velocity before the clip: twice this, squared, is still a
// finite double, so distances, relative velocities and their squares cannot overflow.
inline constexpr double kMaxScale = 1e150;
// Grids of up to this many cells have their density's mass checked by Validate (a pass over
// the centres); larger ones when compiled.
inline constexpr double kMassCheckCells = 1 << 20;
// The least share of the density's weights that must fall in the bound (about a mean 30
// standard deviations away from it): the density's mass over the samples divided by the sum
// of its components' weights.
inline constexpr double kMinMassFraction = 1e-200;

// The sum of the density components' weights.
double DensityWeight(const Scenario& scenario);

// The first problem found, or nothing when the scenario can be compiled and run. From the
// fields alone: allocates nothing of the scenario's size (memory: engine/resources.h).
std::optional<Problem> Validate(const Scenario& scenario);

}  // namespace mrcov::engine
