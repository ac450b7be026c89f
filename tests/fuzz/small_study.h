#pragma once
// The study the row and journal fuzz targets read against: two algorithms, three seeds and a
// grid of two points (iterations 20 and 30), so 12 jobs whose checks the inputs can reach.

#include <string>

#include "engine/study.h"

namespace mrcov::fuzz {

inline const engine::Study& SmallStudy() {
  static const engine::Study study = [] {
    engine::Study s;
    s.name = "fuzz";
    s.algorithms = {engine::Algorithm::kExisting, engine::Algorithm::kModified};
    s.seed_count = 3;
    s.axes = {"iterations"};
    for (int k : {20, 30}) {
      engine::StudyPoint point;
      point.axis_values = {std::to_string(k)};
      point.scenario.iterations = k;
      s.points.push_back(point);
    }
    return s;
  }();
  return study;
}

}  // namespace mrcov::fuzz
