#pragma once
// The per-iteration trace as CSV: one row per iteration k = 0..K.
//
// Columns: k; per robot i (1-based): x_i, y_i, goal_x_i, goal_y_i, collision_i; per obstacle j:
// obstacle_x_j, obstacle_y_j, observed_x_j, observed_y_j, active_j; position_error, objective.

#include <string>

#include "engine/run.h"

namespace mrcov::io {

std::string TraceToCsv(const engine::Trace& trace);

}  // namespace mrcov::io
