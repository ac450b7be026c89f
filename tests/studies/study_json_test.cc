// Study files: grid expansion (product and zip, in order), overrides from the file and the
// command line, base scenarios by path and inline, the errors for bad paths and values, and
// the shipped studies.

#include "engine/io/study_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "engine/io/input_error.h"
#include "engine/io/json_path.h"
#include "engine/io/scenario_json.h"
#include "engine/scenario.h"

namespace mrcov::io {
namespace {

namespace fs = std::filesystem;
using engine::Algorithm;
using engine::Scenario;
using engine::Study;
using engine::Vec2;

// A fresh folder for the running test under the build tree's scratch directory.
fs::path TestDir() {
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(MRCOV_TEST_TMP) / "study_json" /
                       (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void WriteText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// Writes `text` as <test dir>/<name> and loads it.
Study LoadText(const std::string& text, const StudyChanges& changes = {},
               const std::string& name = "study.json") {
  const fs::path file = TestDir() / name;
  WriteText(file, text);
  return LoadStudy(file.string(), changes);
}

// Loading must fail with an InputError that names the file and the path; returns the error.
InputError Refused(const std::string& text, const std::string& path) {
  const fs::path file = TestDir() / "bad_study.json";
  WriteText(file, text);
  try {
    LoadStudy(file.string());
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.file(), file.string()) << message;
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find(path), std::string::npos) << "path " << path << " in " << message;
    return e;
  }
  ADD_FAILURE() << "accepted: " << text;
  return InputError("");
}

std::vector<double> SafetyMargins(const Study& s) {
  std::vector<double> v;
  for (const auto& p : s.points) v.push_back(p.scenario.avoidance.safety_margin);
  return v;
}

std::vector<int> Iterations(const Study& s) {
  std::vector<int> v;
  for (const auto& p : s.points) v.push_back(p.scenario.iterations);
  return v;
}

std::vector<double> Aggressiveness(const Study& s) {
  std::vector<double> v;
  for (const auto& p : s.points) v.push_back(p.scenario.obstacles.at(0).aggressiveness);
  return v;
}

std::vector<Vec2> ObstacleStarts(const Study& s) {
  std::vector<Vec2> v;
  for (const auto& p : s.points) v.push_back(p.scenario.obstacles.at(0).start);
  return v;
}

std::vector<std::vector<std::string>> AxisValues(const Study& s) {
  std::vector<std::vector<std::string>> v;
  for (const auto& p : s.points) v.push_back(p.axis_values);
  return v;
}

using Texts = std::vector<std::vector<std::string>>;

TEST(LoadStudyTest, PlainStudyIsTheReferenceScenarioOnce) {
  const Study s = LoadText(R"({"name": "plain"})");
  EXPECT_EQ(s.name, "plain");
  EXPECT_EQ(s.algorithms, std::vector<Algorithm>({Algorithm::kModified}));
  EXPECT_EQ(s.seed_count, 1000);
  EXPECT_EQ(s.base_seed, 0u);
  EXPECT_TRUE(s.axes.empty());
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_TRUE(s.points[0].axis_values.empty());
  EXPECT_EQ(ScenarioToJson(s.points[0].scenario), ScenarioToJson(Scenario{}));
  EXPECT_EQ(fs::path(s.file).filename(), "study.json");
  EXPECT_EQ(s.file_sha256.size(), 64u);
  EXPECT_EQ(s.file_sha256.find_first_not_of("0123456789abcdef"), std::string::npos);
}

TEST(LoadStudyTest, ReadsNameDescriptionAlgorithmsAndSeeds) {
  const Study s = LoadText(R"({"name": "my-study_2", "description": "two of each",
    "algorithms": ["modified", "existing"], "seeds": {"count": 7, "base": 42}})");
  EXPECT_EQ(s.name, "my-study_2");
  EXPECT_EQ(s.description, "two of each");
  EXPECT_EQ(s.algorithms, std::vector<Algorithm>({Algorithm::kModified, Algorithm::kExisting}));
  EXPECT_EQ(s.seed_count, 7);
  EXPECT_EQ(s.base_seed, 42u);
  EXPECT_EQ(engine::JobCount(s), 14u);
}

TEST(LoadStudyTest, ProductOfGroupsWithTheFirstGroupOutermost) {
  const Study s = LoadText(R"({"name": "product", "grid": [
    {"obstacles[0].aggressiveness": [1, 5, 9]},
    {"iterations": [50, 60]}]})");
  EXPECT_EQ(s.axes, std::vector<std::string>({"obstacles[0].aggressiveness", "iterations"}));
  EXPECT_EQ(AxisValues(s),
            Texts({{"1", "50"}, {"1", "60"}, {"5", "50"}, {"5", "60"}, {"9", "50"}, {"9", "60"}}));
  EXPECT_EQ(Aggressiveness(s), std::vector<double>({1, 1, 5, 5, 9, 9}));
  EXPECT_EQ(Iterations(s), std::vector<int>({50, 60, 50, 60, 50, 60}));
  // Nothing else moves.
  for (const auto& p : s.points) EXPECT_EQ(p.scenario.avoidance.safety_margin, 5.0);
}

TEST(LoadStudyTest, ObjectGridIsTheProductOfEveryAxis) {
  // Keys written in their sorted order, which is the order a JSON object keeps.
  const Study s = LoadText(R"({"name": "object", "grid": {
    "avoidance.safety_margin": [1, 2.5, 20.0],
    "obstacles[0].start": [[1, 4], [2, 3]]}})");
  EXPECT_EQ(s.axes, std::vector<std::string>({"avoidance.safety_margin", "obstacles[0].start"}));
  EXPECT_EQ(AxisValues(s), Texts({{"1", "[1,4]"},
                                  {"1", "[2,3]"},
                                  {"2.5", "[1,4]"},
                                  {"2.5", "[2,3]"},
                                  {"20.0", "[1,4]"},
                                  {"20.0", "[2,3]"}}));
  EXPECT_EQ(SafetyMargins(s), std::vector<double>({1, 1, 2.5, 2.5, 20, 20}));
  EXPECT_EQ(ObstacleStarts(s), std::vector<Vec2>({{1, 4}, {2, 3}, {1, 4}, {2, 3}, {1, 4}, {2, 3}}));
}

TEST(LoadStudyTest, ZippedAxesVaryTogether) {
  const Study s = LoadText(R"({"name": "zip", "grid": [
    {"avoidance.safety_margin": [1, 5, 20], "iterations": [50, 60, 70]}]})");
  EXPECT_EQ(s.axes, std::vector<std::string>({"avoidance.safety_margin", "iterations"}));
  EXPECT_EQ(AxisValues(s), Texts({{"1", "50"}, {"5", "60"}, {"20", "70"}}));
  EXPECT_EQ(SafetyMargins(s), std::vector<double>({1, 5, 20}));
  EXPECT_EQ(Iterations(s), std::vector<int>({50, 60, 70}));
}

TEST(LoadStudyTest, ProductOfAGroupAndAZippedGroup) {
  const Study s = LoadText(R"({"name": "mixed", "grid": [
    {"obstacles[0].start": [[1, 4], [0, 8]]},
    {"avoidance.safety_margin": [1, 20], "iterations": [50, 70]}]})");
  EXPECT_EQ(s.axes, std::vector<std::string>(
                        {"obstacles[0].start", "avoidance.safety_margin", "iterations"}));
  EXPECT_EQ(AxisValues(s), Texts({{"[1,4]", "1", "50"},
                                  {"[1,4]", "20", "70"},
                                  {"[0,8]", "1", "50"},
                                  {"[0,8]", "20", "70"}}));
  EXPECT_EQ(ObstacleStarts(s), std::vector<Vec2>({{1, 4}, {1, 4}, {0, 8}, {0, 8}}));
  EXPECT_EQ(SafetyMargins(s), std::vector<double>({1, 20, 1, 20}));
  EXPECT_EQ(Iterations(s), std::vector<int>({50, 70, 50, 70}));
}

TEST(LoadStudyTest, JobsAreNumberedPointAlgorithmSeed) {
  const Study s = LoadText(R"({"name": "jobs", "algorithms": ["existing", "modified"],
    "seeds": {"count": 3}, "grid": {"iterations": [50, 60]}})");
  ASSERT_EQ(engine::JobCount(s), 12u);
  size_t job = 0;
  for (size_t p = 0; p < 2; ++p) {
    for (size_t a = 0; a < 2; ++a) {
      for (int seed = 0; seed < 3; ++seed, ++job) {
        const engine::JobIndex index = engine::JobAt(s, job);
        EXPECT_EQ(index.point, p);
        EXPECT_EQ(index.algorithm, a);
        EXPECT_EQ(index.seed_index, seed);
      }
    }
  }
}

TEST(LoadStudyTest, OverridesLandWhereTheirPathSays) {
  const Study s = LoadText(R"({"name": "overrides", "overrides": {
    "avoidance.safety_margin": 3,
    "iterations": 80,
    "obstacles[0].start": [2, 3],
    "robots.starts[1]": [0.5, 0.55],
    "samples.kind": "uniform",
    "sensing.velocity_estimator": "least_squares",
    "density[0].mean": [4, 6]}})");
  ASSERT_EQ(s.points.size(), 1u);
  const Scenario& sc = s.points[0].scenario;
  const Scenario reference;
  EXPECT_EQ(sc.avoidance.safety_margin, 3.0);
  EXPECT_EQ(sc.iterations, 80);
  EXPECT_EQ(sc.obstacles.at(0).start, Vec2({2, 3}));
  EXPECT_EQ(sc.robots.starts.at(1), Vec2({0.5, 0.55}));
  EXPECT_EQ(sc.samples.kind, engine::SampleKind::kUniform);
  EXPECT_EQ(sc.sensing.velocity_estimator, engine::VelocityEstimator::kLeastSquares);
  EXPECT_EQ(sc.density.at(0).mean, Vec2({4, 6}));
  // Their neighbours keep the reference values.
  EXPECT_EQ(sc.robots.starts.at(0), reference.robots.starts.at(0));
  EXPECT_EQ(sc.robots.starts.at(2), reference.robots.starts.at(2));
  EXPECT_EQ(sc.obstacles.at(0).velocity, reference.obstacles.at(0).velocity);
  EXPECT_EQ(sc.avoidance.clearance, reference.avoidance.clearance);
  EXPECT_EQ(sc.density.at(0).sigma, reference.density.at(0).sigma);
}

TEST(LoadStudyTest, OverridesComeBeforeTheGridAndCanReplaceLists) {
  // A second obstacle added by an override can be an axis; the grid wins over an override.
  const Study s = LoadText(R"({"name": "layers", "overrides": {
      "iterations": 80,
      "obstacles": [{"start": [3, 3]}, {"start": [6, 6], "velocity": [0, 0.1]}]},
    "grid": {"iterations": [50, 60], "obstacles[1].aggressiveness": [2, 4]}})");
  ASSERT_EQ(s.points.size(), 4u);
  EXPECT_EQ(Iterations(s), std::vector<int>({50, 50, 60, 60}));
  for (size_t p = 0; p < 4; ++p) {
    const Scenario& sc = s.points[p].scenario;
    ASSERT_EQ(sc.obstacles.size(), 2u);
    EXPECT_EQ(sc.obstacles[0].start, Vec2({3, 3}));
    EXPECT_EQ(sc.obstacles[0].aggressiveness, 1.0);
    EXPECT_EQ(sc.obstacles[1].start, Vec2({6, 6}));
    EXPECT_EQ(sc.obstacles[1].velocity, Vec2({0, 0.1}));
    EXPECT_EQ(sc.obstacles[1].aggressiveness, p % 2 == 0 ? 2.0 : 4.0);
  }
}

TEST(LoadStudyTest, CommandLineValueOverridesAfterTheFile) {
  StudyChanges changes;
  changes.assignments = {"avoidance.safety_margin=3", "samples.kind=uniform",
                         "obstacles[0].start=[2,3]", "robots.speed_max=1.25"};
  changes.seed_count = 5;
  const Study s = LoadText(R"({"name": "cli", "seeds": {"count": 100},
    "overrides": {"avoidance.safety_margin": 7, "iterations": 90}})",
                           changes);
  EXPECT_TRUE(s.axes.empty());
  ASSERT_EQ(s.points.size(), 1u);
  const Scenario& sc = s.points[0].scenario;
  EXPECT_EQ(sc.avoidance.safety_margin, 3.0);
  EXPECT_EQ(sc.iterations, 90);
  EXPECT_EQ(sc.samples.kind, engine::SampleKind::kUniform);
  EXPECT_EQ(sc.obstacles.at(0).start, Vec2({2, 3}));
  EXPECT_EQ(sc.robots.speed_max, 1.25);
  EXPECT_EQ(s.seed_count, 5);
}

TEST(LoadStudyTest, CommandLineListAddsAnAxisAfterTheFilesGrid) {
  StudyChanges changes;
  changes.assignments = {"iterations=50,60", "obstacles[0].start=[1,4],[2,3]"};
  const Study s = LoadText(R"({"name": "cli_axes",
    "grid": {"obstacles[0].aggressiveness": [1, 9]}})",
                           changes);
  EXPECT_EQ(s.axes, std::vector<std::string>(
                        {"obstacles[0].aggressiveness", "iterations", "obstacles[0].start"}));
  ASSERT_EQ(s.points.size(), 8u);
  EXPECT_EQ(AxisValues(s), Texts({{"1", "50", "[1,4]"},
                                  {"1", "50", "[2,3]"},
                                  {"1", "60", "[1,4]"},
                                  {"1", "60", "[2,3]"},
                                  {"9", "50", "[1,4]"},
                                  {"9", "50", "[2,3]"},
                                  {"9", "60", "[1,4]"},
                                  {"9", "60", "[2,3]"}}));
  EXPECT_EQ(Aggressiveness(s), std::vector<double>({1, 1, 1, 1, 9, 9, 9, 9}));
  EXPECT_EQ(Iterations(s), std::vector<int>({50, 50, 60, 60, 50, 50, 60, 60}));
  EXPECT_EQ(ObstacleStarts(s),
            std::vector<Vec2>({{1, 4}, {2, 3}, {1, 4}, {2, 3}, {1, 4}, {2, 3}, {1, 4}, {2, 3}}));
}

TEST(LoadStudyTest, CommandLineStringAxis) {
  StudyChanges changes;
  changes.assignments = {"samples.kind=grid,uniform"};
  const Study s = LoadText(R"({"name": "kinds"})", changes);
  EXPECT_EQ(AxisValues(s), Texts({{"\"grid\""}, {"\"uniform\""}}));
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0].scenario.samples.kind, engine::SampleKind::kGrid);
  EXPECT_EQ(s.points[1].scenario.samples.kind, engine::SampleKind::kUniform);
}

TEST(LoadStudyTest, CommandLineErrorsNameTheCommandLineAndThePath) {
  const struct {
    const char* assignment;
    const char* path;
  } cases[] = {{"nonexistent=3", "nonexistent"},
               {"obstacles[3].start=[1,1]", "obstacles[3].start"},
               {"a..b=1", "a..b"},
               {"avoidance.safety_margin=-1", "avoidance.safety_margin"},
               {"iterations=many", "iterations"},
               {"iterations=50,x", "iterations[1]"},
               {"obstacles[0].start=[1,4],[50,50]", "obstacles[0].start[1]"},
               {"=3", "=3"}};
  for (const auto& c : cases) {
    StudyChanges changes;
    changes.assignments = {c.assignment};
    try {
      LoadText(R"({"name": "cli_errors"})", changes);
      ADD_FAILURE() << "accepted " << c.assignment;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "command line") << e.what();
      EXPECT_EQ(e.path(), c.path) << e.what();
    }
  }
  StudyChanges no_seeds;
  no_seeds.seed_count = 0;
  try {
    LoadText(R"({"name": "cli_errors"})", no_seeds);
    ADD_FAILURE() << "accepted --seeds 0";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "command line");
    EXPECT_EQ(e.path(), "--seeds");
  }
}

TEST(LoadStudyTest, BaseScenarioByPathRelativeToTheStudyFile) {
  const fs::path dir = TestDir();
  WriteText(dir / "scenarios" / "base.json",
            R"({"iterations": 70, "obstacles": [{"start": [2, 2], "aggressiveness": 3}]})");
  WriteText(dir / "study.json", R"({"name": "by_path", "scenario": "scenarios/base.json",
    "overrides": {"avoidance.safety_margin": 2},
    "grid": {"obstacles[0].aggressiveness": [3, 6]}})");
  // The working directory is elsewhere: the path must be resolved against the study's folder.
  ASSERT_FALSE(fs::exists("scenarios/base.json"));
  const Study s = LoadStudy((dir / "study.json").string());
  ASSERT_EQ(s.points.size(), 2u);
  for (const auto& p : s.points) {
    EXPECT_EQ(p.scenario.iterations, 70);
    EXPECT_EQ(p.scenario.obstacles.at(0).start, Vec2({2, 2}));
    EXPECT_EQ(p.scenario.avoidance.safety_margin, 2.0);
    EXPECT_EQ(p.scenario.robots.starts, Scenario{}.robots.starts);
  }
  EXPECT_EQ(Aggressiveness(s), std::vector<double>({3, 6}));
}

TEST(LoadStudyTest, BaseScenarioFileErrorsNameThatFile) {
  const fs::path dir = TestDir();
  WriteText(dir / "study.json", R"({"name": "missing_base", "scenario": "nowhere.json"})");
  // A missing file is the study's error, at its key `scenario`, naming the file looked for.
  try {
    LoadStudy((dir / "study.json").string());
    ADD_FAILURE() << "accepted a missing base scenario";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "study.json").string() +
                  ": scenario: expected the name of a scenario file (beside the study), found "
                  "the string \"nowhere.json\", but " +
                  (dir / "nowhere.json").string() + " does not exist");
  }
  fs::create_directories(dir / "folder.json");
  WriteText(dir / "study3.json", R"({"name": "folder_base", "scenario": "folder.json"})");
  try {
    LoadStudy((dir / "study3.json").string());
    ADD_FAILURE() << "accepted a directory as the base scenario";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "study3.json").string()) << e.what();
    EXPECT_EQ(e.path(), "scenario") << e.what();
    EXPECT_NE(std::string(e.what()).find("folder.json is a directory"), std::string::npos)
        << e.what();
  }
  WriteText(dir / "bad_base.json", R"({"iterations": -4})");
  WriteText(dir / "study2.json", R"({"name": "bad_base", "scenario": "bad_base.json"})");
  try {
    LoadStudy((dir / "study2.json").string());
    ADD_FAILURE() << "accepted a bad base scenario";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_base.json"), std::string::npos) << e.what();
    EXPECT_EQ(e.path(), "iterations") << e.what();
  }
}

TEST(LoadStudyTest, InlineBaseScenario) {
  const Study s = LoadText(R"({"name": "inline", "scenario": {
      "iterations": 70,
      "robots": {"starts": [[1, 1], [2, 2]], "radius": 0.5},
      "obstacles": []},
    "grid": {"robots.starts[1]": [[2, 2], [3, 3]]}})");
  ASSERT_EQ(s.points.size(), 2u);
  for (const auto& p : s.points) {
    EXPECT_EQ(p.scenario.iterations, 70);
    EXPECT_EQ(p.scenario.robots.radius, 0.5);
    EXPECT_TRUE(p.scenario.obstacles.empty());
    ASSERT_EQ(p.scenario.robots.starts.size(), 2u);
    EXPECT_EQ(p.scenario.robots.starts[0], Vec2({1, 1}));
  }
  EXPECT_EQ(s.points[0].scenario.robots.starts[1], Vec2({2, 2}));
  EXPECT_EQ(s.points[1].scenario.robots.starts[1], Vec2({3, 3}));

  Refused(R"({"name": "inline", "scenario": {"iterations": 0}})", "scenario.iterations");
  Refused(R"({"name": "inline", "scenario": {"iteration": 70}})", "scenario.iteration");
  // The inline scenario has no second obstacle to vary.
  Refused(R"({"name": "inline", "scenario": {"obstacles": [{}]},
    "grid": {"obstacles[1].radius": [1]}})",
          "grid[\"obstacles[1].radius\"]");
}

TEST(LoadStudyTest, BadPathsAreRefusedWithTheFileAndThePath) {
  InputError e = Refused(R"({"name": "t", "overrides": {"avoidance.nonexistent": 1}})",
                         "overrides[\"avoidance.nonexistent\"]");
  EXPECT_EQ(e.path(), "overrides[\"avoidance.nonexistent\"]");
  EXPECT_NE(e.found().find("\"avoidance.nonexistent\""), std::string::npos) << e.what();

  e = Refused(R"({"name": "t", "grid": {"obstacles[3].start": [[1, 1]]}})",
              "grid[\"obstacles[3].start\"]");
  EXPECT_EQ(e.path(), "grid[\"obstacles[3].start\"]");
  EXPECT_NE(e.found().find("\"obstacles[3].start\""), std::string::npos) << e.what();

  e = Refused(R"({"name": "t", "grid": {"a..b": [1]}})", "grid[\"a..b\"]");
  EXPECT_EQ(e.path(), "grid[\"a..b\"]");
  Refused(R"({"name": "t", "grid": {"iterations.": [1]}})", "grid[\"iterations.\"]");
  Refused(R"({"name": "t", "grid": {"obstacles[0]start": [[1, 1]]}})",
          "grid[\"obstacles[0]start\"]");
  Refused(R"({"name": "t", "grid": [{"iterations": [50]}, {"obstacles[1].radius": [1]}]})",
          "grid[1][\"obstacles[1].radius\"]");
  Refused(R"({"name": "t", "overrides": {"robots.starts[5]": [1, 1]}})",
          "overrides[\"robots.starts[5]\"]");
}

TEST(LoadStudyTest, BadValuesInTheGridAreRefusedWithTheFileAndThePath) {
  InputError e = Refused(R"({"name": "t", "grid": {"avoidance.safety_margin": [1, -5]}})",
                         "grid[\"avoidance.safety_margin\"][1]");
  EXPECT_EQ(e.path(), "grid[\"avoidance.safety_margin\"][1]");
  EXPECT_EQ(e.found(), "-5");

  e = Refused(R"({"name": "t", "grid": {"iterations": [50, "many"]}})", "grid[\"iterations\"][1]");
  EXPECT_EQ(e.path(), "grid[\"iterations\"][1]");
  Refused(R"({"name": "t", "grid": {"iterations": [50, 60.5]}})", "grid[\"iterations\"][1]");
  Refused(R"({"name": "t", "grid": {"obstacles[0].start": [[1, 4], [1, 4, 5]]}})",
          "grid[\"obstacles[0].start\"][1]");
  Refused(R"({"name": "t", "grid": {"obstacles[0].start": [[1, 4], [20, 20]]}})",
          "grid[\"obstacles[0].start\"][1]");
  Refused(R"({"name": "t", "grid": {"samples.kind": ["grid", "hexagonal"]}})",
          "grid[\"samples.kind\"][1]");
  // A whole object as the value: the message also names the scenario field it broke.
  e = Refused(R"({"name": "t", "grid": {"avoidance": [{"safety_margin": -1}]}})",
              "grid[\"avoidance\"][0]");
  EXPECT_NE(e.path().find("avoidance.safety_margin"), std::string::npos) << e.what();

  Refused(R"({"name": "t", "grid": {"iterations": []}})", "grid[\"iterations\"]");
  Refused(R"({"name": "t", "grid": {"iterations": 50}})", "grid[\"iterations\"]");
  Refused(R"({"name": "t", "grid": "iterations"})", "grid");
  Refused(R"({"name": "t", "grid": [5]})", "grid[0]");
  // Zipped axes of unequal length.
  e = Refused(R"({"name": "t", "grid": [{"avoidance.safety_margin": [1, 5, 20],
    "iterations": [50, 60]}]})",
              "grid[0][\"iterations\"]");
  EXPECT_NE(e.expected().find('3'), std::string::npos) << e.what();
  EXPECT_EQ(e.found(), "2");
}

TEST(LoadStudyTest, ValuesValidAloneThatClashAreRefusedAtTheirPoint) {
  // A smaller bound is fine with the reference start, a far start fine with the reference
  // bound; together the obstacle starts outside: point 3 of the product.
  const InputError e = Refused(R"({"name": "t", "grid": [
    {"bound": [[[0, 0], [0, 10], [10, 10], [10, 0]], [[0, 0], [0, 6], [6, 6], [6, 0]]]},
    {"obstacles[0].start": [[1, 1], [8, 8]]}]})",
                               "grid point 3");
  EXPECT_NE(e.path().find("obstacles[0].start=[8,8]"), std::string::npos) << e.what();
  EXPECT_NE(e.path().find("scenario field obstacles[0].start"), std::string::npos) << e.what();
}

TEST(LoadStudyTest, BadTopLevelValuesAreRefusedWithTheFileAndThePath) {
  Refused(R"({"name": "t", "seedz": {"count": 3}})", "seedz");
  Refused(R"({"name": "t", "seeds": {"count": 3, "bse": 1}})", "seeds.bse");
  Refused(R"({"name": "t", "seeds": {"count": 0}})", "seeds.count");
  Refused(R"({"name": "t", "seeds": {"count": 2.5}})", "seeds.count");
  Refused(R"({"name": "t", "seeds": {"base": -1}})", "seeds.base");
  Refused(R"({"name": "t", "seeds": 10})", "seeds");
  InputError e = Refused(R"({"name": "t", "algorithms": ["modifed"]})", "algorithms[0]");
  EXPECT_EQ(e.path(), "algorithms[0]");
  EXPECT_NE(e.found().find("modifed"), std::string::npos) << e.what();
  Refused(R"({"name": "t", "algorithms": ["existing", "existing"]})", "algorithms[1]");
  Refused(R"({"name": "t", "algorithms": []})", "algorithms");
  Refused(R"({"name": "t", "algorithms": "modified"})", "algorithms");
  Refused(R"({"name": "t", "algorithms": [1]})", "algorithms[0]");
  Refused(R"({"name": "two words"})", "name");
  Refused(R"({"name": "../escape"})", "name");
  Refused(R"({"description": "no name"})", "name");
  Refused(R"({"name": "t", "scenario": 5})", "scenario");
  Refused(R"({"name": "t", "overrides": [1]})", "overrides");
  Refused(R"({"name": "t", "overrides": {"iterations": "x"}})", "overrides[\"iterations\"]");
  Refused(R"({"name": "t", "overrides": {"avoidance.safety_margin": 0}})",
          "overrides[\"avoidance.safety_margin\"]");
  Refused(R"({"name": "t", "studies": ["a.json"]})", "studies");

  // Not JSON at all: the message names the file and where the syntax broke.
  const fs::path file = TestDir() / "not_json.json";
  WriteText(file, R"({"name": "t", )");
  try {
    LoadStudy(file.string());
    ADD_FAILURE() << "accepted a truncated file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("byte"), std::string::npos) << e.what();
  }
}

// The shipped studies (MODEL.md §5): each loads, and differs from the reference scenario only
// along its axis.
TEST(ShippedStudiesTest, EveryReportStudyLoads) {
  const fs::path dir = fs::path(MRCOV_SOURCE_DIR) / "studies";
  const struct {
    const char* name;
    size_t algorithms;
    std::vector<std::string> axes;
    std::vector<std::string> values;
  } studies[] = {{"existing_vs_modified", 2, {}, {}},
                 {"aggressiveness", 1, {"obstacles[0].aggressiveness"}, {"1", "5", "9"}},
                 {"start_position", 1, {"obstacles[0].start"}, {"[1,4]", "[2,3]", "[0,8]"}},
                 {"iterations", 1, {"iterations"}, {"50", "500", "1000"}},
                 {"safety_margin", 1, {"avoidance.safety_margin"}, {"1", "5", "20"}}};
  size_t total = 0;
  for (const auto& expected : studies) {
    SCOPED_TRACE(expected.name);
    const Study s = LoadStudy((dir / (std::string(expected.name) + ".json")).string());
    EXPECT_EQ(s.name, expected.name);
    EXPECT_FALSE(s.description.empty());
    EXPECT_EQ(s.seed_count, 1000);
    EXPECT_EQ(s.algorithms.size(), expected.algorithms);
    EXPECT_EQ(s.axes, expected.axes);
    ASSERT_EQ(s.points.size(), std::max<size_t>(1, expected.values.size()));
    for (size_t p = 0; p < s.points.size(); ++p) {
      nlohmann::json reference = ScenarioToJson(Scenario{});
      if (!expected.axes.empty()) {
        EXPECT_EQ(s.points[p].axis_values, std::vector<std::string>({expected.values[p]}));
        *FindAtPath(reference, expected.axes[0]) = nlohmann::json::parse(expected.values[p]);
      }
      EXPECT_EQ(ScenarioToJson(s.points[p].scenario),
                ScenarioToJson(ScenarioFromJson(reference, "reference")));
    }
    total += engine::JobCount(s);
  }
  EXPECT_EQ(total, 14000u);
}

TEST(ShippedStudiesTest, ReportIsASuiteOfTheFiveStudies) {
  const fs::path dir = fs::path(MRCOV_SOURCE_DIR) / "studies";
  const std::vector<std::string> files = StudyFilesOf((dir / "report.json").string());
  ASSERT_EQ(files.size(), 5u);
  std::set<std::string> names;
  for (const std::string& file : files) {
    EXPECT_TRUE(fs::exists(file)) << file;
    EXPECT_EQ(fs::path(file).parent_path(), dir) << file;
    names.insert(fs::path(file).stem().string());
  }
  EXPECT_EQ(names, std::set<std::string>({"existing_vs_modified", "aggressiveness",
                                          "start_position", "iterations", "safety_margin"}));
  // A suite is not a study, and a plain study is a suite of itself.
  EXPECT_THROW(LoadStudy((dir / "report.json").string()), InputError);
  const std::string plain = (dir / "iterations.json").string();
  EXPECT_EQ(StudyFilesOf(plain), std::vector<std::string>({plain}));
}

TEST(ShippedStudiesTest, BadSuitesAreRefused) {
  const fs::path dir = TestDir();
  const struct {
    const char* text;
    const char* path;
  } cases[] = {{R"({"name": "s", "studies": []})", "studies"},
               {R"({"name": "s", "studies": [3]})", "studies[0]"},
               {R"({"name": "s", "studies": ["a.json"], "extra": 1})", "extra"}};
  for (const auto& c : cases) {
    WriteText(dir / "suite.json", c.text);
    try {
      StudyFilesOf((dir / "suite.json").string());
      ADD_FAILURE() << "accepted " << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.path(), c.path) << e.what();
      EXPECT_NE(std::string(e.what()).find("suite.json"), std::string::npos) << e.what();
    }
  }
}

// Nested 150 000 deep, a value in `overrides` or `grid` once overflowed the stack when the
// study copied it (SIGSEGV); refused as the file is parsed, at its path.
TEST(LoadStudyTest, DeeplyNestedValuesAreRefusedNotCopied) {
  const std::string deep = std::string(150000, '[') + std::string(150000, ']');
  const InputError overrides = Refused(
      R"({"name": "x", "overrides": {"iterations": )" + deep + "}}", "overrides.iterations[0][0]");
  EXPECT_EQ(overrides.expected(), "JSON nested at most 64 objects and arrays deep");
  const InputError grid = Refused(R"({"name": "x", "grid": {"iterations": [1, )" + deep + "]}}",
                                  "grid.iterations[1][0]");
  EXPECT_EQ(grid.found(), "an array nested deeper");
  // And a command-line value.
  StudyChanges changes;
  changes.assignments = {"iterations=" + deep};
  try {
    LoadText(R"({"name": "x"})", changes);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "command line");
    EXPECT_EQ(e.path().rfind("iterations (in its value, at [0][0]", 0), 0u) << e.what();
  }
}

TEST(LoadStudyTest, RepeatedKeysAreRefused) {
  Refused(R"({"name": "x", "name": "y"})", "name");
  Refused(R"({"name": "x", "overrides": {"iterations": 10, "iterations": 20}})",
          "overrides.iterations");
  Refused(R"({"name": "x", "grid": [{"iterations": [1, 2]}, {"iterations": [3]}], )"
          R"("grid": {"dt": [1]}})",
          "grid");
  Refused(R"({"name": "x", "seeds": {"count": 3, "count": 4}})", "seeds.count");
  Refused(R"({"name": "x", "scenario": {"robots": {"radius": 1, "radius": 2}}})",
          "scenario.robots.radius");
}

// `iterations=10 iterations=20` once ran with 20, silently.
TEST(LoadStudyTest, AFieldSetTwiceOnTheCommandLineIsRefused) {
  const struct {
    std::vector<std::string> assignments;
    const char* path;
    const char* found;
  } cases[] = {
      {{"iterations=10", "iterations=20"}, "iterations", "a second assignment to it"},
      {{"iterations=10", "dt=2", "iterations=10"}, "iterations", "a second assignment to it"},
      {{"robots.starts=[[1,1]]", "robots.starts[0]=[2,2]"},
       "robots.starts[0]",
       "a field that overlaps \"robots.starts\", set before"},
      {{"avoidance.speeds=4", "avoidance={\"speeds\":5}"},
       "avoidance",
       "a field that overlaps \"avoidance.speeds\", set before"},
      {{"avoidance={\"speeds\":4,\"speeds\":5}"},
       "avoidance (in its value, at speeds)",
       "the key \"speeds\" a second time"},
  };
  for (const auto& c : cases) {
    StudyChanges changes;
    changes.assignments = c.assignments;
    try {
      LoadText(R"({"name": "twice"})", changes);
      ADD_FAILURE() << "accepted " << c.assignments.back();
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "command line") << e.what();
      EXPECT_EQ(e.path(), c.path) << e.what();
      EXPECT_EQ(e.found(), c.found) << e.what();
    }
  }
  // Different fields, and a value then an axis of another field, are fine.
  StudyChanges fine;
  fine.assignments = {"iterations=10", "dt=2", "avoidance.speeds=4,6"};
  EXPECT_EQ(LoadText(R"({"name": "twice"})", fine).points.size(), 2u);
}

// Each study writes the folder of its name: a second study of one name replaced the first.
TEST(LoadSuiteTest, TwoStudiesOfOneNameAreRefused) {
  const fs::path dir = TestDir();
  WriteText(dir / "a.json", R"({"name": "same", "grid": {"iterations": [10]}})");
  WriteText(dir / "b.json", R"({"name": "same", "grid": {"iterations": [20]}})");
  WriteText(dir / "c.json", R"({"name": "other"})");
  WriteText(dir / "suite.json", R"({"name": "s", "studies": ["a.json", "c.json", "b.json"]})");
  const std::string suite = (dir / "suite.json").string();
  try {
    LoadSuite(suite);
    ADD_FAILURE() << "accepted two studies named \"same\"";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              suite +
                  ": studies[2]: expected studies of different names (each writes the folder of "
                  "its name), found \"" +
                  (dir / "b.json").string() + "\", named \"same\" as \"" +
                  (dir / "a.json").string() + "\" is");
  }
  WriteText(dir / "suite.json", R"({"name": "s", "studies": ["a.json", "a.json"]})");
  try {
    LoadSuite(suite);
    ADD_FAILURE() << "accepted a study listed twice";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "studies[1]") << e.what();
    EXPECT_EQ(e.found(), "\"" + (dir / "a.json").string() + "\" a second time") << e.what();
  }
  WriteText(dir / "suite.json", R"({"name": "s", "studies": ["a.json", "c.json"]})");
  EXPECT_EQ(LoadSuite(suite).size(), 2u);
  EXPECT_EQ(LoadSuite((dir / "c.json").string()).size(), 1u);
}

}  // namespace
}  // namespace mrcov::io
