// Aggregate, streamed run by run, against a two-pass computation over the same run summaries:
// every metric, per robot and for the whole run, with the runs each metric leaves out (no
// obstacle measured, coverage never complete, obstacle never out).

#include "engine/aggregate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "engine/rng.h"
#include "tests/stats/two_pass.h"

namespace mrcov::engine {
namespace {

constexpr int kRobots = 3;

using test::TwoPass;
using test::TwoPassReference;

void ExpectMatches(const RunningStats& s, const TwoPass& r, const std::string& what) {
  constexpr double kRelative = 1e-12;
  EXPECT_EQ(s.count(), r.count) << what;
  if (r.count == 0) return;
  EXPECT_NEAR(s.mean(), r.mean, kRelative * r.scale) << what;
  EXPECT_NEAR(s.standard_deviation(), r.sd, kRelative * r.sd) << what;
  EXPECT_EQ(s.min(), r.min) << what;
  EXPECT_EQ(s.max(), r.max) << what;
  EXPECT_EQ(s.nonzero(), r.nonzero) << what;
}

// Plausible run summaries: mostly-zero counts, a separation sometimes never measured, runs
// that do not complete, obstacles that never leave; `objective_offset` shifts the objective.
std::vector<RunSummary> MakeRuns(uint64_t seed, size_t n_runs, double objective_offset) {
  Rng rng(seed, Stream::kSamples);
  auto count = [&](double p_zero, int max) {
    const double u = rng.Uniform();
    return u < p_zero ? 0 : 1 + static_cast<int>((u - p_zero) / (1.0 - p_zero) * max);
  };
  std::vector<RunSummary> runs(n_runs);
  for (size_t r = 0; r < n_runs; ++r) {
    RunSummary& s = runs[r];
    s.seed = r;
    for (int i = 0; i < kRobots; ++i) {
      s.collisions.push_back(count(0.8, 30));
      s.events.push_back(s.collisions.back() == 0 ? 0 : 1 + count(0.5, 3));
      s.robot_contacts.push_back(count(0.95, 5));
      // Every tenth run measures nothing at all; otherwise a robot misses now and then.
      const bool measured = r % 10 != 0 && rng.Uniform() > 0.05;
      s.min_separation.push_back(measured ? 1.5 * rng.Normal() + 0.5
                                          : std::numeric_limits<double>::infinity());
      s.path_length.push_back(10.0 + 5.0 * rng.Uniform());
      s.robot_min_gap.push_back(0.5 * static_cast<double>(i) - 0.01 * static_cast<double>(r % 7));
      s.swept_collisions.push_back(s.collisions.back() + static_cast<int>(r % 2));
      s.swept_robot_contacts.push_back(static_cast<int>((r + i) % 3));
      // A robot that never moved has no heading.
      s.heading_change.push_back(r % 13 == 0 ? std::nan("") : 0.01 * static_cast<double>(r % 5));
      s.mean_squared_acceleration.push_back(0.1 + 0.001 * static_cast<double>(r % 11));
    }
    for (int i = 0; i < kRobots; ++i) {
      s.total_collisions += s.collisions[i];
      s.total_events += s.events[i];
      s.robots_in_collision += s.collisions[i] > 0 ? 1 : 0;
    }
    s.final_position_error = 0.2 * rng.Uniform();
    s.final_objective = objective_offset + 20.0 + rng.Normal();
    s.coverage_complete = rng.Uniform() < 0.7;
    s.completion_iteration = s.coverage_complete ? static_cast<int>(500 * rng.Uniform()) : -1;
    s.obstacle_exit_iteration =
        rng.Uniform() < 0.8 ? 200 + static_cast<int>(50 * rng.Uniform()) : -1;
    s.compute_seconds = 0.03 + 0.01 * rng.Uniform();
    SummariseOverRobots(s);  // as engine::Run does: the whole-run totals read it
  }
  return runs;
}

// The values each metric should have seen, straight from the rows.
std::vector<double> Column(const std::vector<RunSummary>& runs, const std::string& name,
                           int robot) {
  std::vector<double> values;
  for (const RunSummary& s : runs) {
    if (robot >= 0) {
      const auto i = static_cast<size_t>(robot);
      if (name == "collisions") values.push_back(s.collisions[i]);
      if (name == "events") values.push_back(s.events[i]);
      if (name == "robot_contacts") values.push_back(s.robot_contacts[i]);
      if (name == "min_separation" && std::isfinite(s.min_separation[i])) {
        values.push_back(s.min_separation[i]);
      }
      if (name == "path_length") values.push_back(s.path_length[i]);
      if (name == "robot_min_gap") values.push_back(s.robot_min_gap[i]);
      if (name == "swept_collisions") values.push_back(s.swept_collisions[i]);
      if (name == "swept_robot_contacts") values.push_back(s.swept_robot_contacts[i]);
      if (name == "heading_change" && !std::isnan(s.heading_change[i])) {
        values.push_back(s.heading_change[i]);
      }
      if (name == "mean_squared_acceleration") values.push_back(s.mean_squared_acceleration[i]);
      continue;
    }
    if (name == "total_collisions") values.push_back(s.total_collisions);
    if (name == "total_events") values.push_back(s.total_events);
    if (name == "robots_in_collision") values.push_back(s.robots_in_collision);
    auto sum = [](const std::vector<int>& v) { return std::accumulate(v.begin(), v.end(), 0); };
    if (name == "total_swept_collisions") values.push_back(sum(s.swept_collisions));
    if (name == "total_swept_robot_contacts") values.push_back(sum(s.swept_robot_contacts));
    if (name == "min_separation") {
      const double m = *std::min_element(s.min_separation.begin(), s.min_separation.end());
      if (std::isfinite(m)) values.push_back(m);
    }
    if (name == "path_length") {
      double sum = 0.0;
      for (double v : s.path_length) sum += v;
      values.push_back(sum);
    }
    if (name == "robot_min_gap") {
      values.push_back(*std::min_element(s.robot_min_gap.begin(), s.robot_min_gap.end()));
    }
    if (name == "final_position_error") values.push_back(s.final_position_error);
    if (name == "final_objective") values.push_back(s.final_objective);
    if (name == "coverage_complete") values.push_back(s.coverage_complete ? 1.0 : 0.0);
    if (name == "completion_iteration" && s.coverage_complete) {
      values.push_back(s.completion_iteration);
    }
    if (name == "obstacle_exit_iteration" && s.obstacle_exit_iteration >= 0) {
      values.push_back(s.obstacle_exit_iteration);
    }
  }
  return values;
}

// A coverage cell's metrics (the navigation ones are not in it).
const std::vector<std::string> kPerRobot = {"collisions",       "events",
                                            "robot_contacts",   "min_separation",
                                            "path_length",      "robot_min_gap",
                                            "swept_collisions", "swept_robot_contacts",
                                            "heading_change",   "mean_squared_acceleration"};
const std::vector<std::string> kWholeRun = {"total_collisions",
                                            "total_events",
                                            "total_swept_collisions",
                                            "total_swept_robot_contacts",
                                            "robots_in_collision",
                                            "min_separation",
                                            "path_length",
                                            "robot_min_gap",
                                            "final_position_error",
                                            "final_objective",
                                            "coverage_complete",
                                            "completion_iteration",
                                            "obstacle_exit_iteration"};
const std::vector<std::string> kCounts = {"collisions",
                                          "events",
                                          "robot_contacts",
                                          "swept_collisions",
                                          "swept_robot_contacts",
                                          "total_collisions",
                                          "total_events",
                                          "total_swept_collisions",
                                          "total_swept_robot_contacts",
                                          "robots_in_collision"};

void ExpectAggregateMatches(const std::vector<RunSummary>& runs) {
  Aggregate aggregate(kRobots);
  for (const RunSummary& s : runs) aggregate.Add(s);
  EXPECT_EQ(aggregate.runs(), static_cast<int64_t>(runs.size()));
  EXPECT_EQ(aggregate.n_robots(), kRobots);

  // Per-robot metrics first, robot by robot, then the whole-run ones.
  const std::vector<MetricStats>& metrics = aggregate.metrics();
  ASSERT_EQ(metrics.size(), kPerRobot.size() * kRobots + kWholeRun.size());
  size_t at = 0;
  for (const std::string& name : kPerRobot) {
    for (int i = 0; i < kRobots; ++i, ++at) {
      EXPECT_EQ(metrics[at].name, name);
      EXPECT_EQ(metrics[at].robot, i);
    }
  }
  for (const std::string& name : kWholeRun) {
    EXPECT_EQ(metrics[at].name, name);
    EXPECT_EQ(metrics[at].robot, -1);
    ++at;
  }

  for (const MetricStats& m : metrics) {
    const std::string what = m.name + " robot " + std::to_string(m.robot);
    const bool counts = std::find(kCounts.begin(), kCounts.end(), m.name) != kCounts.end();
    EXPECT_EQ(m.counts, counts) << what;
    ExpectMatches(m.stats, TwoPassReference(Column(runs, m.name, m.robot)), what);
    ASSERT_EQ(aggregate.Find(m.name, m.robot), &m) << what;
  }
  std::vector<double> compute;
  for (const RunSummary& s : runs) compute.push_back(s.compute_seconds);
  ExpectMatches(aggregate.compute_seconds(), TwoPassReference(compute), "compute_seconds");
  EXPECT_EQ(aggregate.Find("no_such_metric"), nullptr);
  EXPECT_EQ(aggregate.Find("collisions", kRobots), nullptr);
}

TEST(AggregateTest, MatchesTwoPassOverTheSameRuns) {
  const std::vector<RunSummary> runs = MakeRuns(11, 1000, 0.0);
  // The rows exercise every exclusion.
  ASSERT_LT(Column(runs, "min_separation", -1).size(), runs.size());
  ASSERT_LT(Column(runs, "min_separation", 0).size(), Column(runs, "min_separation", -1).size());
  ASSERT_LT(Column(runs, "completion_iteration", -1).size(), runs.size());
  ASSERT_LT(Column(runs, "obstacle_exit_iteration", -1).size(), runs.size());
  ExpectAggregateMatches(runs);
}

TEST(AggregateTest, MatchesTwoPassWithLargeOffset) {
  // An objective of 1e9 + N(0, 1): accurate streaming variance cannot rely on sum of squares.
  ExpectAggregateMatches(MakeRuns(12, 1000, 1e9));
}

TEST(AggregateTest, EmptyAndSingleRun) {
  Aggregate none(2);
  EXPECT_EQ(none.runs(), 0);
  for (const MetricStats& m : none.metrics()) EXPECT_EQ(m.stats.count(), 0) << m.name;

  std::vector<RunSummary> one = MakeRuns(13, 1, 0.0);
  ExpectAggregateMatches(one);
}

}  // namespace
}  // namespace mrcov::engine
