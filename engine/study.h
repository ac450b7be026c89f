#pragma once
// A study: a base scenario, the algorithms to compare, a grid of scenario variations and a
// number of seeds. Typed and expanded; the JSON form lives in engine/io/study_json.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/scenario.h"

namespace mrcov::engine {

struct StudyPoint {
  std::vector<std::string> axis_values;  // (n_axes) the value of each axis, as JSON text
  Scenario scenario;                     // the fully expanded scenario of this point
};

// How the random streams of a study's runs are seeded (docs/statistics.md).
enum class Streams {
  // The run seed is a function of (study seed, seed index) alone: at seed index s every
  // algorithm and every grid point faces the same obstacle noise and sensing noise (common
  // random numbers), and comparisons between them are paired.
  kCommon,
  // The run seed also hashes the point and the algorithm: every cell's runs are independent.
  kIndependent,
};
inline const char* StreamsName(Streams streams) {
  return streams == Streams::kCommon ? "common" : "independent";
}

// What a study's outputs keep of the per-robot metrics (docs/studies.md): each robot's values
// (runs.csv columns "<metric>_<robot>", a row per robot in the tables), or only their statistics
// over the robots of each run (OverRobots, columns "<metric>_robots_<statistic>"), which stay
// readable at a thousand robots. The whole-run metrics are the same either way.
enum class RobotMetrics { kPerRobot, kOverRobots };

// One side of a comparison: a cell of the study (point, algorithm) and, for a per-robot
// metric, the robot.
struct ComparisonSide {
  size_t point = 0;
  size_t algorithm = 0;
  int robot = -1;  // 0-based; -1 for a whole-run metric
};

// A comparison the sweep keeps the per-seed differences of: metric(a) - metric(b), seed by
// seed. Paired when both sides' runs share their streams (common streams, or one cell).
struct Comparison {
  std::string metric;
  ComparisonSide a, b;
};

// The most seeds a study runs per point and algorithm (seeds.count, --seeds), and the most points
// its grid expands to: beyond, a sweep's journal and outputs outgrow any disk, and its points
// alone (about 1.4 KB each) any memory.
inline constexpr int kMaxSeedCount = 100000000;
inline constexpr double kMaxGridPoints = 100000;

struct Study {
  std::string name;
  std::string description;
  std::string file;           // where it was read from
  std::string scenario_file;  // the base scenario's file, when the study names one
  std::string file_sha256;    // of the file's bytes
  std::vector<Algorithm> algorithms;
  uint64_t base_seed = 0;
  int seed_count = 0;
  Streams streams = Streams::kCommon;
  RobotMetrics robot_metrics = RobotMetrics::kPerRobot;
  std::vector<std::string> axes;   // (n_axes) scenario paths that vary, e.g. "iterations"
  std::vector<StudyPoint> points;  // the product of the axis groups, first group outermost
  std::vector<Comparison> comparisons;
};

// Jobs are numbered (point, algorithm, seed index) in that order: the order of runs.csv.
struct JobIndex {
  size_t point = 0;
  size_t algorithm = 0;
  int seed_index = 0;
};

inline size_t JobCount(const Study& study) {
  return study.points.size() * study.algorithms.size() * static_cast<size_t>(study.seed_count);
}

inline JobIndex JobAt(const Study& study, size_t job) {
  const auto seeds = static_cast<size_t>(study.seed_count);
  const size_t per_point = study.algorithms.size() * seeds;
  return {job / per_point, (job % per_point) / seeds, static_cast<int>(job % seeds)};
}

}  // namespace mrcov::engine
