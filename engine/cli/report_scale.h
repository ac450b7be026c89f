#pragma once
// The section of results/REPORT.md on the report's coverage scenario grown from 5 to 1000 robots
// (studies/scale.json): each size's declared comparisons tested, as one family of their own, and
// what the robots' number changes, from the references.

#include <string>

namespace mrcov::cli {

// The suite's studies, "robots_<n>", whose references are `folder`/scale/robots_<n>.json.
inline constexpr int kScaleRobots[] = {5, 10, 20, 50, 100, 200, 500, 1000};

// The section; empty when no reference is present. A missing reference leaves its size out.
std::string ScaleSection(const std::string& folder);

}  // namespace mrcov::cli
