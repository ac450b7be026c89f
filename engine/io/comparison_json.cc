#include "engine/io/comparison_json.h"

#include <map>

#include "engine/comparison.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/metrics.h"

namespace mrcov::io {
namespace {

using nlohmann::json;

// A side as written: the axis values it names (axis index -> value), its algorithm and robot.
struct SideSpec {
  std::map<size_t, json> at;
  size_t algorithm = 0;
  int robot = -1;
  std::string where;
};

std::map<size_t, json> ReadAt(const json& at, const std::string& file, const std::string& where,
                              const engine::Study& study) {
  if (!at.is_object()) throw InputError(file, where, "an object of axis values", Describe(at));
  std::map<size_t, json> named;
  for (auto it = at.begin(); it != at.end(); ++it) {
    size_t axis = 0;
    while (axis < study.axes.size() && study.axes[axis] != it.key()) ++axis;
    if (axis == study.axes.size()) {
      throw InputError(file, where + "[\"" + it.key() + "\"]", "an axis of the study's grid",
                       "\"" + it.key() + "\", which is not one");
    }
    named[axis] = *it;
  }
  return named;
}

SideSpec ReadSide(JsonReader r, const std::string& where, bool per_robot,
                  const engine::Study& study) {
  SideSpec side;
  side.where = where;
  const std::string& file = r.file();
  if (r.Has("at")) side.at = ReadAt(r.Raw("at"), file, where + ".at", study);
  if (r.Has("algorithm")) {
    const json& node = r.Raw("algorithm");
    size_t a = 0;
    while (a < study.algorithms.size() &&
           !(node.is_string() &&
             node.get<std::string>() == engine::AlgorithmName(study.algorithms[a]))) {
      ++a;
    }
    if (a == study.algorithms.size()) {
      throw InputError(file, where + ".algorithm", "an algorithm of the study", Describe(node));
    }
    side.algorithm = a;
  } else if (study.algorithms.size() != 1) {
    throw InputError(file, where + ".algorithm", "one of the study's algorithms", "nothing");
  }
  if (per_robot) {
    // Its upper bound is checked against each point the side stands for (Expand).
    if (!r.Has("robot") || !r.Raw("robot").is_number_integer() ||
        r.Raw("robot").get<int64_t>() < 1 || r.Raw("robot").get<int64_t>() > (1 << 30)) {
      throw InputError(file, where + ".robot", "a robot number from 1 (a per-robot metric)",
                       r.Has("robot") ? Describe(r.Raw("robot")) : "nothing");
    }
    side.robot = static_cast<int>(r.Raw("robot").get<int64_t>() - 1);
  } else if (r.Has("robot")) {
    throw InputError(file, where + ".robot", "no robot (a whole-run metric: side a names none)",
                     Describe(r.Raw("robot")));
  }
  r.Finish();
  return side;
}

bool Matches(const engine::StudyPoint& point, const std::map<size_t, json>& values) {
  for (const auto& [axis, value] : values) {
    // Compared as JSON values, so that 9 and 9.0 are one value.
    if (json::parse(point.axis_values[axis]) != value) return false;
  }
  return true;
}

// The one point with `values` on the axes they name; InputError at `where` otherwise.
size_t PointWith(const std::map<size_t, json>& values, const engine::Study& study,
                 const std::string& file, const std::string& where) {
  size_t found = study.points.size();
  for (size_t p = 0; p < study.points.size(); ++p) {
    if (!Matches(study.points[p], values)) continue;
    if (found != study.points.size()) {
      throw InputError(file, where, "axis values that pick one grid point", "several points");
    }
    found = p;
  }
  if (found == study.points.size()) {
    throw InputError(file, where, "axis values of a grid point", "no point with them");
  }
  return found;
}

// The comparisons one declared comparison stands for: one per combination of values of the
// axes neither side names (none when both sides name every axis), each side's named values
// picking its cell within that combination.
void Expand(const SideSpec& a, const SideSpec& b, const std::string& metric,
            const engine::Study& study, const std::string& file,
            std::vector<engine::Comparison>& out) {
  for (size_t axis = 0; axis < study.axes.size(); ++axis) {
    if (a.at.count(axis) != b.at.count(axis)) {
      const SideSpec& silent = a.at.count(axis) ? b : a;
      throw InputError(file, silent.where + ".at",
                       "a value of \"" + study.axes[axis] + "\" too (the other side names it)",
                       "none");
    }
  }
  auto check_robot = [&](const SideSpec& side, size_t point) {
    const int robots = static_cast<int>(study.points[point].scenario.robots.starts.size());
    if (side.robot >= robots) {
      throw InputError(
          file, side.where + ".robot",
          "a robot from 1 to " + std::to_string(robots) + " (the robots of " +
              (study.axes.empty() ? "the study" : "grid point " + std::to_string(point)) + ")",
          std::to_string(side.robot + 1));
    }
  };
  size_t added = 0;
  for (size_t p = 0; p < study.points.size(); ++p) {
    if (!Matches(study.points[p], a.at)) continue;
    std::map<size_t, json> at_b = b.at;
    for (size_t axis = 0; axis < study.axes.size(); ++axis) {
      if (!b.at.count(axis)) at_b[axis] = json::parse(study.points[p].axis_values[axis]);
    }
    const engine::ComparisonSide side_a{p, a.algorithm, a.robot};
    const engine::ComparisonSide side_b{PointWith(at_b, study, file, b.where + ".at"), b.algorithm,
                                        b.robot};
    if (side_a.point == side_b.point && side_a.algorithm == side_b.algorithm &&
        side_a.robot == side_b.robot) {
      throw InputError(file, b.where, "a cell or robot other than side a's", "the same one");
    }
    check_robot(a, side_a.point);
    check_robot(b, side_b.point);
    out.push_back({metric, side_a, side_b});
    ++added;
  }
  if (added == 0) {
    throw InputError(file, a.where + ".at", "axis values of a grid point", "no point with them");
  }
}

}  // namespace

std::vector<engine::Comparison> ReadComparisons(const json& node, const std::string& file,
                                                const engine::Study& study) {
  if (!node.is_array()) throw InputError(file, "comparisons", "an array", Describe(node));
  std::vector<engine::Comparison> comparisons;
  for (size_t c = 0; c < node.size(); ++c) {
    const std::string where = "comparisons[" + std::to_string(c) + "]";
    JsonReader r(node[c], file, where);
    std::string metric;
    r.Read("metric", metric);
    // The per-robot form when side a names a robot.
    const bool per_robot =
        node[c].contains("a") && node[c]["a"].is_object() && node[c]["a"].contains("robot");
    if (per_robot && study.robot_metrics == engine::RobotMetrics::kOverRobots) {
      throw InputError(file, where + ".a.robot",
                       "no robot: the study keeps its per-robot metrics only over robots "
                       "(robot_metrics \"over_robots\"), compare e.g. \"" +
                           metric + "_robots_max\"",
                       Describe(node[c]["a"]["robot"]));
    }
    if (!engine::FindMetric(metric, per_robot)) {
      throw InputError(file, where + ".metric",
                       per_robot ? "a per-robot metric (side a names a robot)"
                                 : "a whole-run metric (side a names no robot)",
                       "\"" + metric + "\"");
    }
    const SideSpec a = ReadSide(r.Object("a"), where + ".a", per_robot, study);
    const SideSpec b = ReadSide(r.Object("b"), where + ".b", per_robot, study);
    r.Finish();
    const size_t before = comparisons.size();
    Expand(a, b, metric, study, file, comparisons);
    const auto pairs = static_cast<int64_t>(comparisons.size()) * study.seed_count;
    if (pairs > engine::kMaxComparisonPairs) {
      throw InputError(file, where,
                       "at most " + std::to_string(engine::kMaxComparisonPairs) +
                           " comparisons x seeds in the study (two values of each are kept)",
                       std::to_string(comparisons.size()) + " comparisons (" +
                           std::to_string(comparisons.size() - before) + " from this one) x " +
                           std::to_string(study.seed_count) + " seeds");
    }
  }
  return comparisons;
}

}  // namespace mrcov::io
