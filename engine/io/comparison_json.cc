#include "engine/io/comparison_json.h"

#include "engine/comparison.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/metrics.h"

namespace mrcov::io {
namespace {

using nlohmann::json;

// The one point whose axis values match every entry of `at`.
size_t PointAt(const json& at, const std::string& file, const std::string& where,
               const engine::Study& study) {
  if (!at.is_object()) throw InputError(file, where, "an object of axis values", Describe(at));
  std::vector<std::pair<size_t, json>> wanted;  // (axis, value)
  for (auto it = at.begin(); it != at.end(); ++it) {
    size_t axis = 0;
    while (axis < study.axes.size() && study.axes[axis] != it.key()) ++axis;
    if (axis == study.axes.size()) {
      throw InputError(file, where + "[\"" + it.key() + "\"]", "an axis of the study's grid",
                       "\"" + it.key() + "\", which is not one");
    }
    wanted.emplace_back(axis, *it);
  }
  std::vector<size_t> matches;
  for (size_t p = 0; p < study.points.size(); ++p) {
    bool all = true;
    for (const auto& [axis, value] : wanted) {
      // Compared as JSON values, so that 9 and 9.0 are one value.
      all = all && json::parse(study.points[p].axis_values[axis]) == value;
    }
    if (all) matches.push_back(p);
  }
  if (matches.size() != 1) {
    throw InputError(file, where, "axis values that pick exactly one grid point",
                     std::to_string(matches.size()) + " points matching " + at.dump());
  }
  return matches[0];
}

engine::ComparisonSide ReadSide(JsonReader r, const std::string& where, bool per_robot,
                                const engine::Study& study) {
  engine::ComparisonSide side;
  const std::string& file = r.file();
  if (r.Has("at")) {
    side.point = PointAt(r.Raw("at"), file, where + ".at", study);
  } else if (study.points.size() != 1) {
    throw InputError(file, where + ".at",
                     "the grid point, by axis values (the study has " +
                         std::to_string(study.points.size()) + " points)",
                     "nothing");
  }
  if (r.Has("algorithm")) {
    std::string name;
    r.Read("algorithm", name);
    size_t a = 0;
    while (a < study.algorithms.size() && name != engine::AlgorithmName(study.algorithms[a])) ++a;
    if (a == study.algorithms.size()) {
      throw InputError(file, where + ".algorithm", "an algorithm of the study", "\"" + name + "\"");
    }
    side.algorithm = a;
  } else if (study.algorithms.size() != 1) {
    throw InputError(file, where + ".algorithm", "one of the study's algorithms", "nothing");
  }
  const int robots = static_cast<int>(study.points[side.point].scenario.robots.starts.size());
  if (per_robot) {
    int robot = 0;
    r.Read("robot", robot);
    if (robot < 1 || robot > robots) {
      throw InputError(file, where + ".robot",
                       "a robot from 1 to " + std::to_string(robots) + " (as the other side)",
                       r.Has("robot") ? std::to_string(robot) : "nothing");
    }
    side.robot = robot - 1;
  } else if (r.Has("robot")) {
    throw InputError(file, where + ".robot", "no robot (as the other side)",
                     Describe(r.Raw("robot")));
  }
  r.Finish();
  return side;
}

}  // namespace

std::vector<engine::Comparison> ReadComparisons(const json& node, const std::string& file,
                                                const engine::Study& study) {
  if (!node.is_array()) throw InputError(file, "comparisons", "an array", Describe(node));
  if (static_cast<int64_t>(node.size()) * study.seed_count > engine::kMaxComparisonPairs) {
    throw InputError(file, "comparisons",
                     "at most " + std::to_string(engine::kMaxComparisonPairs) +
                         " comparisons x seeds (two values of each are kept)",
                     std::to_string(node.size()) + " x " + std::to_string(study.seed_count));
  }
  std::vector<engine::Comparison> comparisons;
  for (size_t c = 0; c < node.size(); ++c) {
    const std::string where = "comparisons[" + std::to_string(c) + "]";
    JsonReader r(node[c], file, where);
    engine::Comparison comparison;
    r.Read("metric", comparison.metric);
    // The per-robot form when side a names a robot.
    const bool per_robot =
        node[c].contains("a") && node[c]["a"].is_object() && node[c]["a"].contains("robot");
    if (!engine::FindMetric(comparison.metric, per_robot)) {
      throw InputError(file, where + ".metric",
                       per_robot ? "a per-robot metric (side a names a robot)"
                                 : "a whole-run metric (side a names no robot)",
                       "\"" + comparison.metric + "\"");
    }
    comparison.a = ReadSide(r.Object("a"), where + ".a", per_robot, study);
    comparison.b = ReadSide(r.Object("b"), where + ".b", per_robot, study);
    r.Finish();
    comparisons.push_back(comparison);
  }
  return comparisons;
}

}  // namespace mrcov::io
