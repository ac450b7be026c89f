#pragma once
// The section of results/REPORT.md on the world beyond the report (static obstacles,
// kinematics, sensing): each study's declared comparisons tested, from its reference.

#include <string>

namespace mrcov::cli {

// The studies, in the section's order, whose references are `folder`/world/<study>.json.
inline constexpr const char* kWorldStudies[] = {"static_obstacles", "kinematics", "sensing"};

// The section, from those references; empty when none of them is present.
std::string WorldSection(const std::string& folder);

}  // namespace mrcov::cli
