#pragma once
// The per-iteration trace as CSV: one row per iteration k = 0..K.
//
// Columns: k; per robot i (1-based): x_i, y_i, goal_x_i, goal_y_i, collision_i; per obstacle j:
// obstacle_x_j, obstacle_y_j, observed_x_j, observed_y_j, active_j; position_error, objective.

#include <string>

#include "engine/run.h"

namespace mrcov::io {

std::string TraceToCsv(const engine::Trace& trace);

// Reads the CSV text of TraceToCsv back. The header fixes the robot and obstacle counts and
// must be exactly the one TraceToCsv writes for them; every row needs every column, numbers
// that parse in full and are finite (the objective may be nan: not computed), 0 or 1 for flags,
// and k counting up by one from 0: what a run writes, and nothing a plot would silently drop.
// Throws InputError naming `file` and the line (and column) of the first problem.
engine::Trace TraceFromCsv(const std::string& text, const std::string& file);

}  // namespace mrcov::io
