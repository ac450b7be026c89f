// A run's summary as JSON.

#include "engine/io/run_json.h"

#include <gtest/gtest.h>

#include <limits>

#include "engine/metrics.h"

namespace mrcov::io {
namespace {

engine::RunSummary Example() {
  engine::RunSummary s;
  s.seed = 12;
  s.collisions = {0, 3};
  s.events = {0, 1};
  s.robot_contacts = {2, 2};
  s.min_separation = {std::numeric_limits<double>::infinity(), -0.25};
  s.path_length = {10.5, 11};
  s.total_collisions = 3;
  s.total_events = 1;
  s.robots_in_collision = 1;
  s.final_position_error = 0.01;
  s.final_objective = 2.5;
  s.coverage_complete = true;
  s.completion_iteration = 31;
  s.obstacle_exit_iteration = 181;
  s.compute_seconds = 0.04;
  return s;
}

TEST(RunSummaryToJson, EveryField) {
  const nlohmann::json j = RunSummaryToJson(Example(), false);
  EXPECT_EQ(j["seed"], 12);
  EXPECT_EQ(j["collisions"], nlohmann::json({0, 3}));
  EXPECT_EQ(j["events"], nlohmann::json({0, 1}));
  EXPECT_EQ(j["robot_contacts"], nlohmann::json({2, 2}));
  EXPECT_EQ(j["path_length"], nlohmann::json({10.5, 11.0}));
  EXPECT_EQ(j["total_collisions"], 3);
  EXPECT_EQ(j["total_events"], 1);
  EXPECT_EQ(j["robots_in_collision"], 1);
  EXPECT_EQ(j["final_position_error"], 0.01);
  EXPECT_EQ(j["final_objective"], 2.5);
  EXPECT_EQ(j["coverage_complete"], true);
  EXPECT_EQ(j["completion_iteration"], 31);
  EXPECT_EQ(j["obstacle_exit_iteration"], 181);
  EXPECT_FALSE(j.contains("compute_seconds"));  // timing is not a result
  EXPECT_EQ(RunSummaryToJson(Example(), true)["compute_seconds"], 0.04);
}

// JSON has no infinity: a separation never measured is null, and the document stays valid.
TEST(RunSummaryToJson, InfiniteSeparationIsNull) {
  const nlohmann::json j = RunSummaryToJson(Example(), false);
  EXPECT_TRUE(j["min_separation"][0].is_null());
  EXPECT_EQ(j["min_separation"][1], -0.25);
  EXPECT_EQ(nlohmann::json::parse(j.dump()), j);
}

// run --json's statistics over robots: by hand for two robots, one of them never near the
// obstacle (so the separation has one value), and only the metrics of the scenario's task.
TEST(RunJson, StatisticsOverRobots) {
  engine::RunSummary s = Example();
  s.robot_min_gap = {0.5, 1.5};
  s.swept_collisions = {0, 3};
  s.swept_robot_contacts = {2, 2};
  s.heading_change = {0.0, 0.0};
  s.mean_squared_acceleration = {0.0, 0.0};
  engine::SummariseOverRobots(s);
  const nlohmann::json over =
      RunJson(s, engine::Algorithm::kModified, engine::Scenario{})["over_robots"];
  EXPECT_EQ(over["collisions"]["sum"], 3.0);
  EXPECT_EQ(over["collisions"]["mean"], 1.5);
  EXPECT_EQ(over["collisions"]["min"], 0.0);
  EXPECT_EQ(over["collisions"]["median"], 1.5);
  EXPECT_DOUBLE_EQ(over["collisions"]["p90"].get<double>(), 2.7);
  EXPECT_EQ(over["collisions"]["max"], 3.0);
  EXPECT_EQ(over["min_separation"]["min"], -0.25);
  EXPECT_EQ(over["min_separation"]["max"], -0.25);
  EXPECT_EQ(over["path_length"]["sum"], 21.5);
  EXPECT_FALSE(over.contains("path_ratio"));      // a navigation metric
  EXPECT_FALSE(over.contains("tracking_error"));  // unicycles only
  EXPECT_EQ(nlohmann::json::parse(over.dump()), over);
}

}  // namespace
}  // namespace mrcov::io
