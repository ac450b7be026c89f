// The seed scheme of a study (docs/statistics.md): with common streams (the default) every
// algorithm and grid point of a study meets the same obstacle noise at a seed index, so their
// comparison is paired; with independent streams no two cells share a run seed. And the
// comparisons a study declares, accumulated seed by seed.

#include <gtest/gtest.h>

#include <set>

#include "engine/comparison.h"
#include "engine/io/input_error.h"
#include "engine/io/study_json.h"
#include "engine/run.h"
#include "engine/sweep.h"
#include "tests/cli/process.h"

namespace mrcov {
namespace {

namespace fs = std::filesystem;

engine::Study StudyFrom(const std::string& text) {
  const fs::path file = test::TestDirectory() / "study.json";
  test::WriteText(file, text);
  return io::LoadStudy(file.string());
}

constexpr const char* kTwoAlgorithms = R"({
  "name": "paired", "algorithms": ["existing", "modified"],
  "overrides": {"iterations": 60},
  "grid": {"obstacles[0].aggressiveness": [1, 9]},
  "seeds": {"count": 3, "base": 11%s}
})";

std::string WithStreams(const char* streams) {
  char text[512];
  std::snprintf(text, sizeof text, kTwoAlgorithms, streams);
  return text;
}

engine::Trace TraceOf(const engine::Study& study, const engine::JobIndex& job) {
  const engine::Model model =
      engine::Compile(study.points[job.point].scenario, study.algorithms[job.algorithm]);
  engine::Trace trace;
  engine::Run(model, engine::RunSeedOf(study, job), &trace);
  return trace;
}

TEST(Streams, CommonStreamsShareTheObstaclePathAcrossAlgorithms) {
  const engine::Study study = StudyFrom(WithStreams(""));
  ASSERT_EQ(study.streams, engine::Streams::kCommon);
  for (int seed = 0; seed < study.seed_count; ++seed) {
    const engine::Trace existing = TraceOf(study, {0, 0, seed});
    const engine::Trace modified = TraceOf(study, {0, 1, seed});
    // Bit for bit: the obstacle's noise does not depend on what the robots do.
    EXPECT_EQ(existing.obstacle_x, modified.obstacle_x) << "seed " << seed;
    EXPECT_EQ(existing.obstacle_y, modified.obstacle_y) << "seed " << seed;
    // The robots do differ: the test would notice a run that ignored its algorithm.
    EXPECT_NE(existing.robot_x, modified.robot_x);
  }
  // Grid points share the seed too: aggressiveness 9 scales aggressiveness 1's draws by 9.
  EXPECT_EQ(engine::RunSeedOf(study, {0, 0, 1}), engine::RunSeedOf(study, {1, 1, 1}));
  const engine::Trace calm = TraceOf(study, {0, 0, 1});
  const engine::Trace wild = TraceOf(study, {1, 0, 1});
  const engine::Model model = engine::Compile(study.points[0].scenario, study.algorithms[0]);
  ASSERT_EQ(calm.obstacle_x.size(), wild.obstacle_x.size());
  for (size_t k = 1; k < calm.obstacle_x.size(); ++k) {
    // Deviation from the nominal straight line, the same at both points.
    const double nominal = model.obstacle_start_x[0] + model.obstacle_velocity_x[0] * k * model.dt;
    if (!calm.obstacle_active[k] || !wild.obstacle_active[k]) break;
    EXPECT_NEAR(wild.obstacle_x[k] - nominal, 9.0 * (calm.obstacle_x[k] - nominal), 1e-9) << k;
  }
  EXPECT_NE(engine::RunSeedOf(study, {0, 0, 1}), engine::RunSeedOf(study, {0, 0, 2}));
}

TEST(Streams, IndependentStreamsShareNoRunSeed) {
  const engine::Study study = StudyFrom(WithStreams(", \"streams\": \"independent\""));
  ASSERT_EQ(study.streams, engine::Streams::kIndependent);
  std::set<uint64_t> seeds;
  for (size_t job = 0; job < engine::JobCount(study); ++job) {
    seeds.insert(engine::RunSeedOf(study, engine::JobAt(study, job)));
  }
  EXPECT_EQ(seeds.size(), engine::JobCount(study));
  const engine::Trace existing = TraceOf(study, {0, 0, 0});
  const engine::Trace modified = TraceOf(study, {0, 1, 0});
  EXPECT_NE(existing.obstacle_x, modified.obstacle_x);
}

TEST(Streams, BadStreamsIsRefusedWithItsPath) {
  try {
    StudyFrom(WithStreams(", \"streams\": \"shared\""));
    FAIL() << "accepted";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.path(), "seeds.streams");
  }
}

constexpr const char* kCompared = R"({
  "name": "compared", "algorithms": ["existing", "modified"],
  "overrides": {"iterations": 80},
  "grid": {"obstacles[0].aggressiveness": [1, 9]},
  "seeds": {"count": 6, "base": 3},
  "comparisons": [
    {"metric": "total_collisions", "a": {"at": {"obstacles[0].aggressiveness": 9},
     "algorithm": "existing"}, "b": {"at": {"obstacles[0].aggressiveness": 1.0},
     "algorithm": "modified"}},
    {"metric": "collisions", "a": {"at": {"obstacles[0].aggressiveness": 1},
     "algorithm": "existing", "robot": 2}, "b": {"at": {"obstacles[0].aggressiveness": 1},
     "algorithm": "existing", "robot": 3}},
    {"metric": "path_length", "a": {"at": {"obstacles[0].aggressiveness": 9},
     "algorithm": "modified"}, "b": {"at": {"obstacles[0].aggressiveness": 9},
     "algorithm": "existing"}}
  ]
})";

TEST(Comparisons, DifferencesAreTakenSeedBySeed) {
  const engine::Study study = StudyFrom(kCompared);
  ASSERT_EQ(study.comparisons.size(), 3u);
  EXPECT_EQ(study.comparisons[0].a.point, 1u);
  EXPECT_EQ(study.comparisons[0].b.point, 0u);  // 1.0 and 1 are one value
  EXPECT_EQ(study.comparisons[1].a.robot, 1);
  const std::vector<engine::Model> models = engine::CompileStudy(study);
  engine::ComparisonAccumulator accumulator(study);
  std::vector<engine::JobResult> results;
  engine::SweepOptions options;
  options.on_result = [&](const engine::JobResult& r) {
    accumulator.Add(r);
    results.push_back(r);
  };
  engine::RunSweep(study, models, options);
  const std::vector<engine::ComparisonResult> compared = accumulator.Results();
  ASSERT_EQ(compared.size(), 3u);

  // The first comparison by hand from the runs.
  auto run = [&](size_t point, size_t algorithm, int seed) -> const engine::RunSummary& {
    for (const engine::JobResult& r : results) {
      if (r.index.point == point && r.index.algorithm == algorithm && r.index.seed_index == seed)
        return r.summary;
    }
    throw std::logic_error("no such run");
  };
  int64_t positive = 0, negative = 0, a_only = 0;
  double sum = 0;
  std::map<int64_t, int64_t> histogram;
  for (int s = 0; s < study.seed_count; ++s) {
    const int a = run(1, 0, s).total_collisions;
    const int b = run(0, 1, s).total_collisions;
    positive += a > b;
    negative += a < b;
    a_only += a > 0 && b == 0;
    sum += a - b;
    ++histogram[a - b];
  }
  const engine::ComparisonResult& first = compared[0];
  EXPECT_TRUE(first.paired);
  EXPECT_EQ(first.pairs, study.seed_count);
  EXPECT_EQ(first.positive, positive);
  EXPECT_EQ(first.negative, negative);
  EXPECT_EQ(first.a_only, a_only);
  EXPECT_DOUBLE_EQ(first.difference.mean(), sum / study.seed_count);
  EXPECT_EQ(first.differences, engine::Histogram(histogram.begin(), histogram.end()));
  EXPECT_GT(positive, 0);  // the existing algorithm at aggressiveness 9 collides

  // A continuous metric keeps no histogram.
  EXPECT_TRUE(compared[2].differences.empty());
  EXPECT_EQ(compared[2].pairs, study.seed_count);
}

TEST(Comparisons, BadComparisonsAreRefusedWithTheirPath) {
  struct Case {
    const char* comparison;
    const char* path;
  };
  const Case cases[] = {
      {R"({"metric": "speed", "a": {}, "b": {}})", "comparisons[0].metric"},
      {R"({"metric": "total_collisions", "a": {"algorithm": "modified"}, "b": {}})",
       "comparisons[0].b.algorithm"},
      {R"({"metric": "total_collisions", "a": {"algorithm": "modified", "at": {"iterations": 5}},
           "b": {"algorithm": "modified"}})",
       "comparisons[0].a.at[\"iterations\"]"},
      {R"({"metric": "total_collisions", "a": {"algorithm": "vo", "at": {}}, "b": {}})",
       "comparisons[0].a.algorithm"},
      {R"({"metric": "collisions", "a": {"algorithm": "modified", "robot": 6},
           "b": {"algorithm": "modified", "robot": 1}})",
       "comparisons[0].a.robot"},
      {R"({"metric": "collisions", "a": {"algorithm": "modified", "robot": "x"}, "b": {}})",
       "comparisons[0].a.robot"},
      {R"({"metric": "collisions", "a": {"algorithm": "modified", "robot": 2},
           "b": {"algorithm": "modified", "robot": 2}})",
       "comparisons[0].b"},
      {R"({"metric": "collisions", "a": {"algorithm": "modified", "robot": 1},
           "b": {"algorithm": "modified"}})",
       "comparisons[0].b.robot"},
  };
  for (const Case& c : cases) {
    const std::string text = std::string(R"({"name": "x", "algorithms": ["existing", "modified"],
      "comparisons": [)") + c.comparison +
                             "]}";
    try {
      StudyFrom(text);
      ADD_FAILURE() << "accepted " << c.comparison;
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.path(), c.path) << c.comparison << ": " << e.what();
    }
  }
  // An axis named by one side only leaves the other side's cell open.
  try {
    StudyFrom(
        R"({"name": "x", "grid": {"iterations": [5, 6]}, "algorithms": ["existing", "modified"],
      "comparisons": [{"metric": "total_collisions", "a": {"algorithm": "existing",
      "at": {"iterations": 5}}, "b": {"algorithm": "modified"}}]})");
    ADD_FAILURE() << "accepted a side without its point";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.path(), "comparisons[0].b.at");
  }
  // Values no point has.
  try {
    StudyFrom(
        R"({"name": "x", "grid": {"iterations": [5, 6]}, "algorithms": ["existing", "modified"],
      "comparisons": [{"metric": "total_collisions", "a": {"algorithm": "existing",
      "at": {"iterations": 7}}, "b": {"algorithm": "modified", "at": {"iterations": 5}}}]})");
    ADD_FAILURE() << "accepted a point that does not exist";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.path(), "comparisons[0].a.at");
  }
}

// A study that keeps its per-robot metrics only over robots compares their statistics, and
// refuses a comparison of one robot's values, which its outputs do not keep.
TEST(Comparisons, OverRobotsComparesStatisticsNotRobots) {
  const engine::Study study = StudyFrom(R"({"name": "x", "robot_metrics": "over_robots",
    "algorithms": ["existing", "modified"],
    "comparisons": [{"metric": "collisions_robots_max", "a": {"algorithm": "existing"},
                     "b": {"algorithm": "modified"}}]})");
  EXPECT_EQ(study.robot_metrics, engine::RobotMetrics::kOverRobots);
  ASSERT_EQ(study.comparisons.size(), 1u);
  EXPECT_EQ(study.comparisons[0].a.robot, -1);
  try {
    StudyFrom(R"({"name": "x", "robot_metrics": "over_robots",
      "algorithms": ["existing", "modified"],
      "comparisons": [{"metric": "collisions", "a": {"algorithm": "existing", "robot": 1},
                       "b": {"algorithm": "modified", "robot": 1}}]})");
    ADD_FAILURE() << "accepted a per-robot comparison";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.path(), "comparisons[0].a.robot");
    EXPECT_NE(std::string(e.what()).find("collisions_robots_max"), std::string::npos) << e.what();
  }
  try {
    StudyFrom(R"({"name": "x", "robot_metrics": "each"})");
    ADD_FAILURE() << "accepted robot_metrics \"each\"";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.path(), "robot_metrics");
  }
  EXPECT_EQ(StudyFrom(R"({"name": "x"})").robot_metrics, engine::RobotMetrics::kPerRobot);
}

// A comparison stands for one per combination of the axes neither side names: the shipped
// existing-against-modified comparison holds at every point of an axis added on the command
// line, and a comparison across one axis at every value of another.
TEST(Comparisons, AxesNeitherSideNamesRepeatTheComparison) {
  io::StudyChanges changes;
  changes.assignments = {"iterations=20,30"};
  const engine::Study study =
      io::LoadStudy(std::string(MRCOV_SOURCE_DIR) + "/studies/existing_vs_modified.json", changes);
  ASSERT_EQ(study.points.size(), 2u);
  ASSERT_EQ(study.comparisons.size(), 2u);
  for (size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(study.comparisons[p].a.point, p);
    EXPECT_EQ(study.comparisons[p].b.point, p);
    EXPECT_NE(study.comparisons[p].a.algorithm, study.comparisons[p].b.algorithm);
  }
  const engine::Study across = StudyFrom(R"({"name": "x",
    "grid": {"iterations": [5, 6], "obstacles[0].aggressiveness": [1, 9]},
    "comparisons": [{"metric": "total_collisions",
      "a": {"at": {"obstacles[0].aggressiveness": 9}},
      "b": {"at": {"obstacles[0].aggressiveness": 1}}}]})");
  ASSERT_EQ(across.comparisons.size(), 2u);
  for (const engine::Comparison& c : across.comparisons) {
    // Same iterations on both sides, aggressiveness 9 against 1.
    EXPECT_EQ(across.points[c.a.point].axis_values[0], across.points[c.b.point].axis_values[0]);
    EXPECT_EQ(across.points[c.a.point].axis_values[1], "9");
    EXPECT_EQ(across.points[c.b.point].axis_values[1], "1");
  }
}

}  // namespace
}  // namespace mrcov
