#pragma once
// The section of results/REPORT.md on the world beyond the report (static obstacles,
// kinematics, sensing, many moving obstacles): each study's declared comparisons tested, from
// its reference.

#include <string>

namespace mrcov::cli {

// The studies, in the section's order, whose references are `folder`/world/<study>.json.
inline constexpr const char* kWorldStudies[] = {"static_obstacles", "kinematics", "sensing"};

// The suite studies/many_obstacles.json, after those studies in the section: one study per
// obstacle motion model and count, models outer and counts inner as the suite lists them, whose
// references are `folder`/world/many_obstacles/<model>_<count>.json.
inline constexpr const char* kManyObstaclesSuite = "many_obstacles";
inline constexpr const char* kManyObstaclesModels[] = {"line_jitter", "random_walk", "unicycle",
                                                       "bounce",      "pursuer",     "waypoints"};
inline constexpr int kManyObstaclesCounts[] = {1, 2, 5, 10};

// The section, from those references; empty when none of them is present. A missing reference
// leaves its study out.
std::string WorldSection(const std::string& folder);

}  // namespace mrcov::cli
