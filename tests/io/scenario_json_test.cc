// The JSON form of a scenario: round trips, defaults for absent keys, and the error message of
// every kind of bad input.

#include "engine/io/scenario_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "tests/cli/process.h"

namespace mrcov::io {
namespace {

using nlohmann::json;

json Default() { return ScenarioToJson(engine::Scenario{}); }

engine::Scenario FromText(const std::string& text, const std::string& path = "") {
  return ScenarioFromJson(ParseJson(text, "f.json"), "f.json", path);
}

// The message of the InputError that reading `text` throws.
std::string ErrorOf(const std::string& text, const std::string& path = "") {
  try {
    FromText(text, path);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "accepted";
}

// JSON pointers of the leaves where two documents differ.
std::set<std::string> Differences(const json& a, const json& b) {
  const json fa = a.flatten();
  const json fb = b.flatten();
  std::set<std::string> keys;
  for (auto it = fa.begin(); it != fa.end(); ++it) {
    if (!fb.contains(it.key()) || fb[it.key()] != it.value()) keys.insert(it.key());
  }
  for (auto it = fb.begin(); it != fb.end(); ++it) {
    if (!fa.contains(it.key())) keys.insert(it.key());
  }
  return keys;
}

TEST(ScenarioJson, DefaultRoundTrips) {
  const engine::Scenario s = ScenarioFromJson(Default(), "memory");
  EXPECT_EQ(ScenarioToJson(s), Default());
  EXPECT_EQ(s.robots.starts, engine::Scenario{}.robots.starts);
  EXPECT_EQ(s.bound, engine::Scenario{}.bound);
}

// Through text: doubles are written so that they read back exactly.
TEST(ScenarioJson, DefaultRoundTripsThroughText) {
  const engine::Scenario s = FromText(Default().dump(2));
  EXPECT_EQ(ScenarioToJson(s), Default());
  EXPECT_EQ(s.obstacles[0].velocity[0], 0.05);
  EXPECT_EQ(s.robots.starts[4][1], 0.65);
}

// Every field moved off its default, so that a key written but not read back (or read into
// the wrong field) breaks the round trip.
engine::Scenario EveryFieldChanged() {
  engine::Scenario s;
  s.bound = {{1, 1}, {19, 2}, {18, 16}, {2, 15}};
  s.dt = 0.5;
  s.iterations = 321;
  s.density = {{.weight = 0.7,
                .mean = {6, 7},
                .sigma = {1.5, 2.5},
                .rho = 0.3,
                .mean_velocity = {0.01, -0.02}},
               {.weight = 0.3, .mean = {12, 9}, .sigma = {3, 1}, .rho = -0.2}};
  s.samples = {.kind = engine::SampleKind::kUniform,
               .grid_cells = {50, 60},
               .uniform_count = 777,
               .partition = engine::PartitionRoute::kBruteForce};
  s.robots = {.radius = 0.4,
              .speed_max = 2,
              .gain = 0.3,
              .starts = {{3, 3}, {4, 5}, {6, 4}},
              .responsibility = 0.8,
              .responsibilities = {0.1, 0.5, 1.0},
              .kinematics = {.model = engine::KinematicsModel::kUnicycle,
                             .turn_rate_max = 0.6,
                             .acceleration_max = 0.9,
                             .headings = {0.5, -1, 3}}};
  s.obstacles = {{.radius = 0.7,
                  .start = {5, 9},
                  .velocity = {0.1, -0.03},
                  .aggressiveness = 3,
                  .noise_per_aggressiveness = 0.04,
                  .collides_after_exit = true,
                  .responsibility = 0.3,
                  .motion = engine::ObstacleMotion::kWaypoints,
                  .at_bound = engine::ObstacleAtBound::kLeave,
                  .random_walk = {.step_std = 0.02, .speed_max = 0.3},
                  .unicycle = {.turn_rate_max = 0.5},
                  .waypoints = {{5, 5}, {10, 5}, {10, 10}}}};
  s.sensing = {.position_noise = 0.02,
               .velocity_estimator = engine::VelocityEstimator::kLeastSquares,
               .window = 4,
               .robot_position_noise = 0.1,
               .robot_velocity_noise = 0.2};
  s.patrol = {.enabled = false, .radius = 0.6, .speed = 0.7, .settle_fraction = 0.2};
  s.sensing.range = 3.5;
  s.sensing.field_of_view = 120;
  s.sensing.obstacle_observation = engine::ObstacleObservation::kPerRobot;
  s.sensing.velocity_noise = 0.03;
  s.sensing.kalman_process_noise = 0.2;
  s.sensing.kalman_measurement_floor = 0.01;
  s.patrol.requires_sight = true;
  s.avoidance.method = engine::AvoidanceMethod::kHybridReciprocal;
  s.avoidance.safety_margin = 4;
  s.avoidance.clearance = 0.3;
  s.avoidance.horizon = 8;
  s.avoidance.robot_horizon = 3;
  s.avoidance.speeds = 6;
  s.avoidance.headings = 20;
  s.avoidance.robots_are_threats = false;
  s.avoidance.max_neighbors = 7;
  s.avoidance.orca = {.neighbor_dist = 9,
                      .max_neighbors = 4,
                      .time_horizon = 3,
                      .time_horizon_obst = 2,
                      .polygon_lines = engine::OrcaPolygonLines::kRvo2};
  s.avoidance.apf = {.influence = 1.5, .gain = 0.2};
  s.coverage.epsilon = 0.08;
  s.task = {.kind = engine::TaskKind::kNavigation,
            .goals = {{10, 10}, {12, 8}, {5, 12}},
            .preferred_speed = 0.9,
            .goal_tolerance = 0.2,
            .start_noise = 0.1,
            .goal_noise = 0.05,
            .preferred_jitter = 1e-3};
  s.robots.keep_body_inside = true;
  s.static_obstacles = {
      {.shape = engine::StaticShape::kDisc, .centre = {8, 2}, .radius = 0.5, .vertices = {}},
      {.shape = engine::StaticShape::kPolygon,
       .centre = {5, 5},
       .radius = 1.0,
       .vertices = {{8, 8}, {9, 8}, {9, 9}}}};
  return s;
}

TEST(ScenarioJson, EveryFieldRoundTrips) {
  const json j = ScenarioToJson(EveryFieldChanged());
  // Every leaf of the default differs.
  std::set<std::string> same;
  const json flat = Default().flatten();
  const std::set<std::string> differ = Differences(j, Default());
  for (auto it = flat.begin(); it != flat.end(); ++it) {
    if (!differ.count(it.key())) same.insert(it.key());
  }
  EXPECT_TRUE(same.empty());
  EXPECT_EQ(ScenarioToJson(ScenarioFromJson(j, "memory")), j);
  EXPECT_EQ(ScenarioToJson(FromText(j.dump())), j);
}

TEST(ScenarioJson, EmptyObjectIsTheReferenceScenario) {
  EXPECT_EQ(ScenarioToJson(FromText("{}")), Default());
  EXPECT_EQ(ScenarioToJson(FromText(R"({"robots": {}, "sensing": {}})")), Default());
}

// A partial file changes exactly the keys it names.
TEST(ScenarioJson, PartialFilesKeepDefaults) {
  EXPECT_EQ(Differences(ScenarioToJson(FromText(R"({"robots": {"radius": 0.5}})")), Default()),
            std::set<std::string>{"/robots/radius"});
  EXPECT_EQ(Differences(ScenarioToJson(FromText(R"({"iterations": 50})")), Default()),
            std::set<std::string>{"/iterations"});
  EXPECT_EQ(Differences(ScenarioToJson(FromText(R"({"samples": {"kind": "uniform"}})")), Default()),
            std::set<std::string>{"/samples/kind"});
  EXPECT_EQ(
      Differences(ScenarioToJson(FromText(R"({"avoidance": {"safety_margin": 20}})")), Default()),
      std::set<std::string>{"/avoidance/safety_margin"});
}

// Array elements start from the element's defaults; arrays replace, they do not merge.
TEST(ScenarioJson, ArrayElementsKeepTheirDefaults) {
  EXPECT_EQ(
      Differences(ScenarioToJson(FromText(R"({"obstacles": [{"aggressiveness": 5}]})")), Default()),
      std::set<std::string>{"/obstacles/0/aggressiveness"});
  EXPECT_EQ(Differences(ScenarioToJson(FromText(R"({"density": [{"rho": 0.5}]})")), Default()),
            std::set<std::string>{"/density/0/rho"});
  const engine::Scenario two = FromText(R"({"obstacles": [{}, {"start": [2, 3]}]})");
  ASSERT_EQ(two.obstacles.size(), 2u);
  EXPECT_EQ(two.obstacles[1].start, (engine::Vec2{2, 3}));
  EXPECT_EQ(two.obstacles[1].velocity, (engine::Vec2{0.05, 0}));
  EXPECT_EQ(FromText(R"({"robots": {"starts": [[5, 5]]}})").robots.starts.size(), 1u);
  EXPECT_TRUE(FromText(R"({"obstacles": []})").obstacles.empty());
}

TEST(ScenarioJson, NumbersAndIntegers) {
  EXPECT_EQ(FromText(R"({"dt": 2})").dt, 2.0);  // an integer where a number is expected
  EXPECT_EQ(FromText(R"({"iterations": 100.0})").iterations, 100);
  EXPECT_EQ(ErrorOf(R"({"iterations": 100.5})"),
            "f.json: iterations: expected an integer, found 100.5");
  EXPECT_EQ(ErrorOf(R"({"iterations": 1e10})"),
            "f.json: iterations: expected an integer from -2147483648 to 2147483647, found "
            "10000000000.0");
}

// Once "found -2147483648": the value was cast to int through a double, undefined beyond its
// range. Every integer field reports what was written.
TEST(ScenarioJson, IntegersBeyondIntAreReportedAsWritten) {
  const std::string range = "expected an integer from -2147483648 to 2147483647, found ";
  EXPECT_EQ(ErrorOf(R"({"iterations": 18446744073709551615})"),
            "f.json: iterations: " + range + "18446744073709551615");
  EXPECT_EQ(ErrorOf(R"({"iterations": -9223372036854775808})"),
            "f.json: iterations: " + range + "-9223372036854775808");
  EXPECT_EQ(ErrorOf(R"({"samples": {"grid_cells": [10, 4294967297]}})"),
            "f.json: samples.grid_cells[1]: " + range + "4294967297");
  EXPECT_EQ(ErrorOf(R"({"samples": {"uniform_count": 1e300}})"),
            "f.json: samples.uniform_count: " + range + "1e+300");
  EXPECT_EQ(ErrorOf(R"({"sensing": {"window": -3000000000}})"),
            "f.json: sensing.window: " + range + "-3000000000");
  EXPECT_EQ(ErrorOf(R"({"avoidance": {"speeds": 2147483648}})"),
            "f.json: avoidance.speeds: " + range + "2147483648");
}

TEST(ScenarioJson, RepeatedKeysAreRefused) {
  EXPECT_EQ(ErrorOf(R"({"iterations": 10, "iterations": 20})"),
            "f.json: iterations: expected each key at most once in an object, found the key "
            "\"iterations\" a second time");
  EXPECT_EQ(ErrorOf(R"({"avoidance": {"speeds": 4, "headings": 8, "speeds": 6}})"),
            "f.json: avoidance.speeds: expected each key at most once in an object, found the "
            "key \"speeds\" a second time");
}

// A circle of 1e5 vertices turns by 6e-5 radians at each: convex, though each corner is
// nearly flat. It was called "non-convex or degenerate" by a tolerance on the corner's area
// relative to the whole polygon's.
TEST(ScenarioJson, ConvexBoundsOfManyVerticesAreAccepted) {
  for (const int n : {1000, 100000}) {
    json j = json::object();
    j["bound"] = json::array();
    for (int k = 0; k < n; ++k) {
      const double angle = 2 * M_PI * k / n;
      j["bound"].push_back({5 + 5 * std::cos(angle), 5 + 5 * std::sin(angle)});
    }
    j["samples"] = {{"grid_cells", {10, 10}}};
    j["obstacles"] = json::array();
    j["robots"] = {{"starts", {{4, 5}, {6, 5}}}};
    const engine::Scenario s = ScenarioFromJson(j, "f.json");
    EXPECT_EQ(s.bound.size(), static_cast<size_t>(n));
  }
  // Flat corners are still refused, among many vertices too.
  json j = json::object();
  j["bound"] = json::array();
  for (int k = 0; k <= 1000; ++k) j["bound"].push_back({10.0 * k / 1000, 0.0});
  j["bound"].push_back({10, 10});
  j["bound"].push_back({0, 10});
  EXPECT_EQ(ErrorOf(j.dump()),
            "f.json: bound: expected the vertices of a convex polygon with non-zero area, in "
            "order, found a non-convex or degenerate polygon");
}

TEST(ScenarioJson, UnknownKeys) {
  EXPECT_EQ(ErrorOf(R"({"iteration": 10})"),
            "f.json: iteration: expected a known key, found an unknown key");
  EXPECT_EQ(ErrorOf(R"({"robots": {"radiuss": 1}})"),
            "f.json: robots.radiuss: expected a known key, found an unknown key");
  EXPECT_EQ(ErrorOf(R"({"obstacles": [{"radius": 0.5, "sped": 1}]})"),
            "f.json: obstacles[0].sped: expected a known key, found an unknown key");
  EXPECT_EQ(ErrorOf(R"({"density": [{}, {"sigma_x": 1}]})"),
            "f.json: density[1].sigma_x: expected a known key, found an unknown key");
}

TEST(ScenarioJson, WrongTypes) {
  EXPECT_EQ(ErrorOf(R"({"robots": {"radius": "1"}})"),
            "f.json: robots.radius: expected a finite number, found the string \"1\"");
  EXPECT_EQ(ErrorOf(R"({"robots": {"starts": {"x": 1}}})"),
            "f.json: robots.starts: expected an array of points [[x, y], ...], found an object");
  EXPECT_EQ(ErrorOf(R"({"density": {}})"),
            "f.json: density: expected an array of objects, found an object");
  EXPECT_EQ(ErrorOf(R"({"robots": []})"),
            "f.json: robots: expected an object, found an array "
            "of 0 elements");
  EXPECT_EQ(ErrorOf(R"({"obstacles": [{"start": [1, 2, 3]}]})"),
            "f.json: obstacles[0].start: expected a point [x, y], found an array of 3 elements");
  EXPECT_EQ(ErrorOf(R"({"robots": {"starts": [[1, 1], [null, 2]]}})"),
            "f.json: robots.starts[1][0]: expected a finite number, found null");
  EXPECT_EQ(ErrorOf(R"({"obstacles": [{"collides_after_exit": 1}]})"),
            "f.json: obstacles[0].collides_after_exit: expected true or false, found 1");
  EXPECT_EQ(ErrorOf(R"({"samples": {"kind": "grd"}})"),
            "f.json: samples.kind: expected one of \"grid\", \"uniform\", found the string "
            "\"grd\"");
  EXPECT_EQ(ErrorOf(R"({"samples": {"grid_cells": [10, "10"]}})"),
            "f.json: samples.grid_cells[1]: expected an integer, found the string \"10\"");
  EXPECT_EQ(ErrorOf("[1, 2]"),
            "f.json: (top level): expected an object, found an array of 2 "
            "elements");
}

// orca's polygon lines: "supporting" by default, "rvo2" read, anything else refused.
TEST(ScenarioJson, OrcaPolygonLinesAreOneOfTwo) {
  EXPECT_EQ(Default()["avoidance"]["orca"]["polygon_lines"], "supporting");
  EXPECT_EQ(FromText(R"({"avoidance": {"orca": {"polygon_lines": "rvo2"}}})")
                .avoidance.orca.polygon_lines,
            engine::OrcaPolygonLines::kRvo2);
  EXPECT_EQ(ErrorOf(R"({"avoidance": {"orca": {"polygon_lines": "legs"}}})"),
            "f.json: avoidance.orca.polygon_lines: expected one of \"supporting\", \"rvo2\", "
            "found the string \"legs\"");
}

// JSON has no infinity: the unlimited range is a string, any other range a number.
TEST(ScenarioJson, SensingRangeIsANumberOrUnlimited) {
  EXPECT_EQ(Default()["sensing"]["range"], "unlimited");
  EXPECT_TRUE(std::isinf(FromText(R"({"sensing": {"range": "unlimited"}})").sensing.range));
  EXPECT_EQ(FromText(R"({"sensing": {"range": 2.5}})").sensing.range, 2.5);
  EXPECT_EQ(ScenarioToJson(FromText(R"({"sensing": {"range": 2}})"))["sensing"]["range"], 2.0);
  EXPECT_EQ(ErrorOf(R"({"sensing": {"range": "far"}})"),
            "f.json: sensing.range: expected a number or \"unlimited\", found the string \"far\"");
  EXPECT_EQ(ErrorOf(R"({"sensing": {"range": 0}})"),
            "f.json: sensing.range: expected a number > 0 or \"unlimited\", found 0");
  EXPECT_EQ(ErrorOf(R"({"sensing": {"obstacle_observation": "each"}})"),
            "f.json: sensing.obstacle_observation: expected one of \"shared\", \"per_robot\", "
            "found the string \"each\"");
}

TEST(ScenarioJson, OutOfRangeValuesAreValidated) {
  EXPECT_EQ(ErrorOf(R"({"robots": {"radius": 0}})"),
            "f.json: robots.radius: expected a number > 0, found 0");
  EXPECT_EQ(ErrorOf(R"({"density": [{"rho": -1}]})"),
            "f.json: density[0].rho: expected a correlation with |rho| < 1, found -1");
}

// A scenario nested in a larger file (a study) reports the full path.
TEST(ScenarioJson, PathPrefixForNestedScenarios) {
  EXPECT_EQ(ErrorOf(R"({"robots": {"radiuss": 1}})", "points[2].scenario"),
            "f.json: points[2].scenario.robots.radiuss: expected a known key, found an unknown "
            "key");
  EXPECT_EQ(ErrorOf(R"({"robots": {"radius": -1}})", "points[2].scenario"),
            "f.json: points[2].scenario.robots.radius: expected a number > 0, found -1");
}

// JSON has no infinity; nlohmann refuses 1e999 as an overflow. That is bad input like any
// other: an InputError naming the file and the key, not an internal error.
TEST(ScenarioJson, NonFiniteNumber) {
  const std::string message = ErrorOf(R"({"robots": {"radius": 1e999}})");
  EXPECT_EQ(message.rfind("f.json: robots.radius: expected a finite number, found ", 0), 0u)
      << message;
}

TEST(ScenarioJson, SyntaxErrorNamesFileAndPosition) {
  const std::string message = ErrorOf(R"({"dt": 1,})");
  EXPECT_EQ(message.rfind("f.json: ", 0), 0u) << message;
  EXPECT_NE(message.find("byte 10"), std::string::npos) << message;
  // What the parser expected there (an object key), as for every other kind of bad input.
  EXPECT_NE(message.find("expected"), std::string::npos) << message;
}

TEST(LoadScenario, ReadsAFile) {
  const test::fs::path dir = test::TestDirectory();
  test::WriteText(dir / "s.json", R"({"iterations": 42})");
  EXPECT_EQ(LoadScenario((dir / "s.json").string()).iterations, 42);
}

TEST(LoadScenario, MissingFile) {
  const std::string file = (test::TestDirectory() / "absent.json").string();
  try {
    LoadScenario(file);
    FAIL() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file + ": cannot be read (no such file, or no permission)");
  }
}

TEST(LoadScenario, ErrorsNameTheFile) {
  const test::fs::path dir = test::TestDirectory();
  const std::string file = (dir / "bad.json").string();
  test::WriteText(file, R"({"coverage": {"epsilon": -1}})");
  try {
    LoadScenario(file);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file + ": coverage.epsilon: expected a number > 0, found -1");
  }
}

TEST(Describe, ValuesForMessages) {
  EXPECT_EQ(Describe(json(nullptr)), "null");
  EXPECT_EQ(Describe(json(true)), "true");
  EXPECT_EQ(Describe(json("abc")), "the string \"abc\"");
  EXPECT_EQ(Describe(json::array({1, 2, 3})), "an array of 3 elements");
  EXPECT_EQ(Describe(json::object()), "an object");
  EXPECT_EQ(Describe(json(-1.5)), "-1.5");
  EXPECT_EQ(Describe(json(7)), "7");
  // Long strings are cut, keeping the message to one readable line.
  EXPECT_LE(Describe(json(std::string(200, 'x'))).size(), 60u);
}

}  // namespace
}  // namespace mrcov::io
