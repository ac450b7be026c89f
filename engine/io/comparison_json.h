#pragma once
// The "comparisons" of a study file, read against the study's expanded grid:
//
//   "comparisons": [
//     {"metric": "total_collisions",
//      "a": {"algorithm": "existing"}, "b": {"algorithm": "modified"}},
//     {"metric": "total_collisions",
//      "a": {"at": {"obstacles[0].aggressiveness": 9}},
//      "b": {"at": {"obstacles[0].aggressiveness": 5}}},
//     {"metric": "collisions", "a": {"robot": 5}, "b": {"robot": 1}}
//   ]
//
// A side names its grid point by axis values ("at": every axis named must be one of the
// study's, and together they must pick exactly one point; may be left out when the study has
// one point), its algorithm (may be left out when the study has one) and, for a per-robot
// metric, its robot (1-based; its presence chooses the per-robot form of "min_separation" and
// "path_length"). Both sides use the same form of the metric.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/study.h"

namespace mrcov::io {

std::vector<engine::Comparison> ReadComparisons(const nlohmann::json& node, const std::string& file,
                                                const engine::Study& study);

}  // namespace mrcov::io
