// runs.csv rows read back: every field, including infinities, NaN, negative zero and the empty
// columns of a point with fewer robots than the widest, returns as written; a row of another
// job, a damaged number or a missing field is refused naming the line and the column.

#include "engine/io/runs_csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "engine/aggregate.h"
#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/metrics.h"

namespace mrcov::io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Two points, the second with two robots fewer; a quoted axis value.
engine::Study TwoPointStudy() {
  engine::Study s;
  s.name = "csv";
  s.algorithms = {engine::Algorithm::kExisting, engine::Algorithm::kModified};
  s.seed_count = 2;
  s.base_seed = 11;
  s.axes = {"robots.starts"};
  s.points.resize(2);
  s.points[0].axis_values = {"\"five, the reference\""};
  s.points[1].axis_values = {"\"three\""};
  s.points[1].scenario.robots.starts.resize(3);
  return s;
}

engine::JobResult ResultOf(const engine::Study& study, size_t job) {
  engine::JobResult r;
  r.job = job;
  r.index = engine::JobAt(study, job);
  r.run_seed = engine::RunSeedOf(study, r.index);
  engine::RunSummary& s = r.summary;
  const size_t n = study.points[r.index.point].scenario.robots.starts.size();
  s.seed = r.run_seed;
  for (size_t i = 0; i < n; ++i) {
    s.collisions.push_back(static_cast<int>(i * job));
    s.events.push_back(static_cast<int>(i));
    s.robot_contacts.push_back(static_cast<int>(job % 3));
    s.min_separation.push_back(i == 0 ? kInf
                                      : (i == 1 ? -0.0 : -1.0 / 3.0 * static_cast<double>(i)));
    s.path_length.push_back(0.1 * static_cast<double>(i + job));
    s.robot_min_gap.push_back(i == 0 ? -0.25 : 2.0);
    s.swept_collisions.push_back(static_cast<int>(i * job + 1));
    s.swept_robot_contacts.push_back(static_cast<int>(job % 2));
    s.heading_change.push_back(i == 1 ? std::nan("") : 0.125 * static_cast<double>(i));
    s.mean_squared_acceleration.push_back(1e-3 * static_cast<double>(job));
  }
  s.total_collisions = 17;
  s.total_events = 4;
  s.robots_in_collision = 2;
  s.final_position_error = job % 2 ? std::nan("") : 1e-300;
  s.final_objective = job % 2 ? -kInf : 2.5e12;
  s.coverage_complete = job % 2 == 0;
  s.completion_iteration = job % 2 ? -1 : 31;
  s.obstacle_exit_iteration = -1;
  s.compute_seconds = 0.001 * static_cast<double>(job + 1);
  return r;
}

std::string WithoutNewline(const std::string& line) { return line.substr(0, line.size() - 1); }

TEST(RunsCsvTest, RowsReadBackAsWritten) {
  const engine::Study study = TwoPointStudy();
  const RunsCsv csv(study);
  for (size_t job = 0; job < engine::JobCount(study); ++job) {
    SCOPED_TRACE("job " + std::to_string(job));
    const engine::JobResult written = ResultOf(study, job);
    const std::string row = csv.Row(written);
    const engine::JobResult read =
        csv.Parse(job, WithoutNewline(row), "runs.csv:2", WithoutNewline(csv.TimingRow(written)),
                  "timing.csv:2");
    EXPECT_EQ(csv.Row(read), row);
    EXPECT_EQ(read.index.point, written.index.point);
    EXPECT_EQ(read.run_seed, written.run_seed);
    EXPECT_EQ(read.summary.collisions, written.summary.collisions);
    EXPECT_EQ(read.summary.min_separation.size(), written.summary.min_separation.size());
    EXPECT_TRUE(std::isinf(read.summary.min_separation[0]));
    EXPECT_TRUE(std::signbit(read.summary.min_separation[1]));  // -0 stays -0
    EXPECT_EQ(read.summary.path_length, written.summary.path_length);
    EXPECT_EQ(read.summary.robot_min_gap, written.summary.robot_min_gap);
    EXPECT_EQ(std::isnan(read.summary.final_position_error),
              std::isnan(written.summary.final_position_error));
    EXPECT_EQ(read.summary.final_objective, written.summary.final_objective);
    EXPECT_EQ(read.summary.compute_seconds, written.summary.compute_seconds);
    EXPECT_EQ(read.summary.coverage_complete, written.summary.coverage_complete);
  }
}

// The InputError of parsing `row` as job `job`.
std::string ErrorOf(const engine::Study& study, size_t job, const std::string& row) {
  const RunsCsv csv(study);
  try {
    csv.Parse(job, row, "runs.csv:9", WithoutNewline(csv.TimingRow(ResultOf(study, job))),
              "timing.csv:9");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RunsCsvTest, RefusesRowsThatAreNotTheJobs) {
  const engine::Study study = TwoPointStudy();
  const RunsCsv csv(study);
  const std::string row = WithoutNewline(csv.Row(ResultOf(study, 5)));
  // Another job's row: named by the first field that differs.
  EXPECT_NE(
      ErrorOf(study, 6, row).find("runs.csv:9: algorithm: expected \"modified\" (the row of job 6"),
      std::string::npos)
      << ErrorOf(study, 6, row);
  // A field that is not a number, named by its column.
  const std::string damaged = row.substr(0, row.rfind(',')) + ",x";
  EXPECT_NE(ErrorOf(study, 5, damaged)
                .find("runs.csv:9: obstacle_exit_iteration: expected an integer, found \"x\""),
            std::string::npos)
      << ErrorOf(study, 5, damaged);
  // A field fewer.
  const std::string short_row = row.substr(0, row.rfind(','));
  EXPECT_NE(ErrorOf(study, 5, short_row).find("runs.csv:9: (row): expected"), std::string::npos)
      << ErrorOf(study, 5, short_row);
  // A value where the narrower point has an empty column.
  std::string extra = row;
  const size_t empty = extra.find(",,");
  ASSERT_NE(empty, std::string::npos);
  extra.insert(empty + 1, "0");
  EXPECT_NE(
      ErrorOf(study, 5, extra).find("runs.csv:9: collisions_4: expected \"\" (the row of job 5"),
      std::string::npos)
      << ErrorOf(study, 5, extra);
}

// Values no run writes: a negative count, an iteration below -1, a negative or non-finite time.
TEST(RunsCsvTest, RefusesCountsAndTimesNoRunWrites) {
  const engine::Study study = TwoPointStudy();
  const RunsCsv csv(study);
  const std::string row = WithoutNewline(csv.Row(ResultOf(study, 5)));
  std::vector<std::string> fields = SplitCsvLine(row);
  auto with = [&](const std::string& column, const std::string& value) {
    std::vector<std::string> changed = fields;
    std::vector<std::string> header = SplitCsvLine(WithoutNewline(csv.Header()));
    const auto at = std::find(header.begin(), header.end(), column) - header.begin();
    changed[static_cast<size_t>(at)] = value;
    std::string line;
    for (size_t f = 0; f < changed.size(); ++f) line += (f ? "," : "") + CsvField(changed[f]);
    return line;
  };
  EXPECT_NE(ErrorOf(study, 5, with("collisions_2", "-5"))
                .find("runs.csv:9: collisions_2: expected a count >= 0, found -5"),
            std::string::npos)
      << ErrorOf(study, 5, with("collisions_2", "-5"));
  EXPECT_NE(ErrorOf(study, 5, with("obstacle_exit_iteration", "-2"))
                .find("runs.csv:9: obstacle_exit_iteration: expected an iteration >= 0, or -1 for "
                      "never, found -2"),
            std::string::npos);
  // -1, never, is what the row holds there: read back.
  EXPECT_EQ(ErrorOf(study, 5, with("obstacle_exit_iteration", "-1")), "no error");
  const engine::JobResult written = ResultOf(study, 5);
  std::string timing = WithoutNewline(csv.TimingRow(written));
  for (const char* bad : {"-1", "inf", "nan"}) {
    const std::string damaged = timing.substr(0, timing.rfind(',')) + "," + bad;
    try {
      csv.Parse(5, row, "runs.csv:9", damaged, "timing.csv:9");
      ADD_FAILURE() << "accepted decision_seconds " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                "timing.csv:9: decision_seconds: expected a time in "
                "seconds >= 0, found \"" +
                    std::string(bad) + "\"");
    }
  }
}

}  // namespace
}  // namespace mrcov::io

namespace mrcov::io {
namespace {

// A holonomic coverage point, a unicycle navigation point and a unicycle coverage point: the
// tracking errors are columns of their own, after the navigation columns, empty for the
// holonomic point; and they read back.
TEST(RunsCsvTest, TrackingErrorColumnsOfUnicyclePointsReadBack) {
  engine::Study study = TwoPointStudy();
  study.points.resize(3);
  study.points[1].scenario.task.kind = engine::TaskKind::kNavigation;
  study.points[1].scenario.robots.kinematics.model = engine::KinematicsModel::kUnicycle;
  study.points[2].axis_values = {"\"unicycle\""};
  study.points[2].scenario.robots.kinematics.model = engine::KinematicsModel::kUnicycle;
  const RunsCsv csv(study);
  EXPECT_NE(csv.Header().find(",path_ratio_5,tracking_error_1,"), std::string::npos);
  EXPECT_EQ(csv.Header().substr(csv.Header().size() - 18), ",tracking_error_5\n");
  for (size_t job = 0; job < engine::JobCount(study); ++job) {
    SCOPED_TRACE("job " + std::to_string(job));
    engine::JobResult written = ResultOf(study, job);
    const engine::StudyPoint& point = study.points[written.index.point];
    const size_t n = point.scenario.robots.starts.size();
    if (point.scenario.task.kind == engine::TaskKind::kNavigation) {
      written.summary.navigation = true;
      written.summary.arrival_iteration.assign(n, 7);
      written.summary.all_arrived_iteration = 9;
      written.summary.path_ratio.assign(n, 1.25);
    }
    if (point.scenario.robots.kinematics.model == engine::KinematicsModel::kUnicycle) {
      for (size_t i = 0; i < n; ++i) written.summary.tracking_error.push_back(0.5 + i);
    }
    const std::string row = csv.Row(written);
    const engine::JobResult read =
        csv.Parse(job, WithoutNewline(row), "runs.csv:2", WithoutNewline(csv.TimingRow(written)),
                  "timing.csv:2");
    EXPECT_EQ(csv.Row(read), row);
    EXPECT_EQ(read.summary.tracking_error, written.summary.tracking_error);
  }
}

}  // namespace
}  // namespace mrcov::io

namespace mrcov::io {
namespace {

// A study that keeps its per-robot metrics only over robots: six columns per per-robot field
// whatever the robots, every row read back as written, and the read-back runs aggregate to the
// same cells as the runs themselves.
TEST(RunsCsvTest, OverRobotsColumnsReadBackAndAggregateAlike) {
  engine::Study study = TwoPointStudy();
  study.robot_metrics = engine::RobotMetrics::kOverRobots;
  study.points.resize(3);
  study.points[2].axis_values = {"\"navigating unicycles\""};
  study.points[2].scenario.task.kind = engine::TaskKind::kNavigation;
  study.points[2].scenario.robots.kinematics.model = engine::KinematicsModel::kUnicycle;
  const RunsCsv csv(study);
  const std::string& header = csv.Header();
  EXPECT_EQ(header.find("collisions_1"), std::string::npos);
  EXPECT_NE(header.find(",collisions_robots_sum,collisions_robots_mean,collisions_robots_min,"
                        "collisions_robots_median,collisions_robots_p90,collisions_robots_max,"),
            std::string::npos);
  EXPECT_NE(header.find(",tracking_error_robots_max\n"), std::string::npos);
  // As wide at 500 robots as at 5.
  engine::Study wide = study;
  wide.points[0].scenario.robots.starts.resize(500);
  EXPECT_EQ(RunsCsv(wide).Header(), header);

  for (size_t point = 0; point < study.points.size(); ++point) {
    const engine::Scenario& scenario = study.points[point].scenario;
    const int robots = static_cast<int>(scenario.robots.starts.size());
    engine::Aggregate from_runs(robots, scenario, engine::RobotMetrics::kOverRobots);
    engine::Aggregate read_back(robots, scenario, engine::RobotMetrics::kOverRobots);
    for (size_t job = 0; job < engine::JobCount(study); ++job) {
      engine::JobResult written = ResultOf(study, job);
      if (written.index.point != point) continue;
      SCOPED_TRACE("job " + std::to_string(job));
      engine::RunSummary& s = written.summary;
      if (scenario.task.kind == engine::TaskKind::kNavigation) {
        s.navigation = true;
        s.arrival_iteration.assign(static_cast<size_t>(robots), 7);
        s.arrival_iteration[0] = -1;
        s.all_arrived_iteration = -1;
        s.path_ratio.assign(static_cast<size_t>(robots), 1.25);
        for (int i = 0; i < robots; ++i) s.tracking_error.push_back(0.5 + i);
      }
      engine::SummariseOverRobots(s);
      const std::string row = csv.Row(written);
      const engine::JobResult read =
          csv.Parse(job, WithoutNewline(row), "runs.csv:2", WithoutNewline(csv.TimingRow(written)),
                    "timing.csv:2");
      EXPECT_EQ(csv.Row(read), row);
      EXPECT_TRUE(read.summary.collisions.empty());  // each robot's values are not kept
      from_runs.Add(s);
      read_back.Add(read.summary);
    }
    ASSERT_EQ(from_runs.metrics().size(), read_back.metrics().size());
    for (size_t m = 0; m < from_runs.metrics().size(); ++m) {
      const engine::MetricStats& a = from_runs.metrics()[m];
      const engine::MetricStats& b = read_back.metrics()[m];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.stats.count(), b.stats.count()) << a.name;
      if (a.stats.count() > 0) {
        // The same bits (a mean of infinities is NaN in both).
        EXPECT_EQ(FormatDouble(a.stats.mean()), FormatDouble(b.stats.mean())) << a.name;
        EXPECT_EQ(FormatDouble(a.stats.min()), FormatDouble(b.stats.min())) << a.name;
      }
    }
    EXPECT_NE(from_runs.Find("total_swept_collisions"), nullptr);
  }
}

}  // namespace
}  // namespace mrcov::io
