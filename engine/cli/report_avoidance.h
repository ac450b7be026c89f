#pragma once
// The section of results/REPORT.md that compares the avoidance methods with the report's
// literature review (Fig. 2.33, Douthwaite, Zhao and Mihaylova 2019), from the references of
// studies/avoidance_comparison.json.

#include <string>

namespace mrcov::cli {

// The section, from `folder`/avoidance/<study>.json; empty when those references are absent.
std::string AvoidanceSection(const std::string& folder);

}  // namespace mrcov::cli
