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

// The first problem found, or nothing when the scenario can be compiled and run.
std::optional<Problem> Validate(const Scenario& scenario);

}  // namespace mrcov::engine
