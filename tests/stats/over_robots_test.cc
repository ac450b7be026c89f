// The statistics over a run's robots (engine/metrics.h, OverRobots): each one by hand on small
// runs, robots without a value left out, and a study that keeps only them aggregating the same
// whole-run metrics as one that keeps every robot's values.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/aggregate.h"
#include "engine/metrics.h"
#include "engine/model.h"
#include "engine/run.h"

namespace mrcov::engine {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Four robots with every coverage field set.
RunSummary FourRobots() {
  RunSummary s;
  s.collisions = {3, 0, 5, 1};
  s.events = {1, 0, 1, 1};
  s.robot_contacts = {0, 0, 0, 0};
  s.min_separation = {kInf, 0.5, -0.2, kInf};  // two robots never measured one
  s.path_length = {1.0, 2.0, 4.0, 8.0};
  s.robot_min_gap = {0.25, 0.25, 0.5, 0.75};
  s.swept_collisions = {4, 0, 6, 1};
  s.swept_robot_contacts = {0, 1, 0, 0};
  s.heading_change = {std::nan(""), std::nan(""), std::nan(""), std::nan("")};
  s.mean_squared_acceleration = {0.1, 0.2, 0.3, 0.4};
  SummariseOverRobots(s);
  return s;
}

double Value(const RunSummary& run, const std::string& name) {
  const MetricDefinition* m = FindMetric(name, false);
  EXPECT_NE(m, nullptr) << name;
  return m ? m->value(run, -1) : std::nan("");
}

TEST(OverRobots, StatisticsByHand) {
  const RunSummary s = FourRobots();
  // Sorted 0, 1, 3, 5: the median halfway between 1 and 3; the 90th percentile at rank
  // 0.9 x 3 = 2.7, 70% of the way from 3 to 5.
  EXPECT_EQ(Value(s, "collisions_robots_sum"), 9.0);
  EXPECT_EQ(Value(s, "collisions_robots_mean"), 2.25);
  EXPECT_EQ(Value(s, "collisions_robots_min"), 0.0);
  EXPECT_EQ(Value(s, "collisions_robots_median"), 2.0);
  EXPECT_DOUBLE_EQ(Value(s, "collisions_robots_p90"), 4.4);
  EXPECT_EQ(Value(s, "collisions_robots_max"), 5.0);
  // Only the two robots that measured a separation: -0.2 and 0.5.
  EXPECT_DOUBLE_EQ(Value(s, "min_separation_robots_mean"), 0.15);
  EXPECT_EQ(Value(s, "min_separation_robots_min"), -0.2);
  EXPECT_DOUBLE_EQ(Value(s, "min_separation_robots_median"), 0.15);
  EXPECT_DOUBLE_EQ(Value(s, "min_separation_robots_p90"), -0.2 + 0.9 * 0.7);
  EXPECT_EQ(Value(s, "min_separation_robots_max"), 0.5);
  // An even count's median is halfway between the two middle values: 0.25, 0.25, 0.5, 0.75.
  EXPECT_EQ(Value(s, "robot_min_gap_robots_median"), 0.375);
  // No robot with a value: none of them.
  EXPECT_TRUE(std::isnan(Value(s, "heading_change_robots_mean")));
  EXPECT_TRUE(std::isnan(Value(s, "heading_change_robots_max")));
  // A coverage run keeps no arrivals.
  EXPECT_TRUE(std::isnan(Value(s, "arrival_iteration_robots_median")));
}

TEST(OverRobots, OddCountAndUnreachedGoals) {
  RunSummary s = FourRobots();
  s.navigation = true;
  s.arrival_iteration = {12, -1, 30, 7};  // the second never arrived: left out
  SummariseOverRobots(s);
  EXPECT_EQ(Value(s, "arrival_iteration_robots_median"), 12.0);
  EXPECT_EQ(Value(s, "arrival_iteration_robots_min"), 7.0);
  EXPECT_EQ(Value(s, "arrival_iteration_robots_max"), 30.0);
  EXPECT_DOUBLE_EQ(Value(s, "arrival_iteration_robots_p90"), 12.0 + 0.8 * 18.0);
  EXPECT_EQ(Value(s, "arrival_iteration_robots_sum"), 49.0);
}

// The whole-run metrics built from per-robot ones, straight from the vectors.
TEST(OverRobots, WholeRunMetricsFromTheRobots) {
  const RunSummary s = FourRobots();
  EXPECT_EQ(Value(s, "total_swept_collisions"), 11.0);
  EXPECT_EQ(Value(s, "total_swept_robot_contacts"), 1.0);
  EXPECT_EQ(Value(s, "min_separation"), -0.2);
  EXPECT_EQ(Value(s, "path_length"), 15.0);
  EXPECT_EQ(Value(s, "robot_min_gap"), 0.25);
  RunSummary none = FourRobots();
  none.min_separation.assign(4, kInf);  // no obstacle ever measured
  SummariseOverRobots(none);
  EXPECT_TRUE(std::isnan(Value(none, "min_separation")));
}

TEST(OverRobots, ASummaryNeverSummarisedFailsLoudly) {
  RunSummary s = FourRobots();
  s.over_robots.clear();
  EXPECT_THROW(Value(s, "path_length"), std::out_of_range);
  EXPECT_THROW(Value(s, "collisions_robots_max"), std::out_of_range);
}

// Every whole-run metric the same in both forms; the statistics in place of the robots.
TEST(OverRobots, AggregateKeepsTheStatisticsInPlaceOfTheRobots) {
  const Scenario scenario;
  Aggregate each(4, scenario, RobotMetrics::kPerRobot);
  Aggregate over(4, scenario, RobotMetrics::kOverRobots);
  RunSummary a = FourRobots();
  RunSummary b = FourRobots();
  b.collisions = {0, 0, 0, 9};
  b.total_collisions = 9;
  SummariseOverRobots(b);
  for (const RunSummary* run : {&a, &b}) {
    each.Add(*run);
    over.Add(*run);
  }
  for (const MetricStats& m : over.metrics()) {
    EXPECT_EQ(m.robot, -1) << m.name;
    EXPECT_FALSE(m.definition->per_robot) << m.name;
  }
  size_t whole = 0;
  for (const MetricStats& m : each.metrics()) {
    EXPECT_FALSE(m.definition->over_robots) << m.name;
    if (m.robot >= 0) continue;
    ++whole;
    const MetricStats* same = over.Find(m.name);
    ASSERT_NE(same, nullptr) << m.name;
    EXPECT_EQ(same->stats.count(), m.stats.count()) << m.name;
    if (m.stats.count() > 0) EXPECT_EQ(same->stats.mean(), m.stats.mean()) << m.name;
  }
  EXPECT_GT(whole, 10u);
  EXPECT_EQ(over.Find("collisions", 0), nullptr);
  const MetricStats* most = over.Find("collisions_robots_max");
  ASSERT_NE(most, nullptr);
  EXPECT_EQ(most->stats.count(), 2);
  EXPECT_EQ(most->stats.mean(), 7.0);  // (5 + 9) / 2
  // A coverage scenario's cells list no navigation statistics.
  EXPECT_EQ(over.Find("arrival_iteration_robots_mean"), nullptr);
}

// engine::Run fills the statistics: a short reference run's agree with its own vectors.
TEST(OverRobots, EveryRunCarriesThem) {
  Scenario s;
  s.iterations = 30;
  const RunSummary run = engine::Run(Compile(s, Algorithm::kModified), 3);
  RunSummary again = run;
  SummariseOverRobots(again);
  ASSERT_EQ(run.over_robots.size(), again.over_robots.size());
  for (size_t k = 0; k < run.over_robots.size(); ++k) {
    if (std::isnan(again.over_robots[k])) {
      EXPECT_TRUE(std::isnan(run.over_robots[k])) << k;
    } else {
      EXPECT_EQ(run.over_robots[k], again.over_robots[k]) << k;
    }
  }
  double total = 0.0;
  for (double length : run.path_length) total += length;
  EXPECT_EQ(Value(run, "path_length_robots_sum"), total);
}

}  // namespace
}  // namespace mrcov::engine
