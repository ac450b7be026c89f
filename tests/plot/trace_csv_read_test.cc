// io::TraceFromCsv, the reader `mrcov plot` draws from (it lives in engine/io beside the
// writer; its tests are here with the plot command's).

#include <gtest/gtest.h>

#include <string>

#include "engine/io/input_error.h"
#include "engine/io/trace_csv.h"
#include "engine/model.h"
#include "engine/run.h"

namespace mrcov::io {
namespace {

void ExpectSame(const engine::Trace& a, const engine::Trace& b) {
  EXPECT_EQ(a.n_robots, b.n_robots);
  EXPECT_EQ(a.n_obstacles, b.n_obstacles);
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.robot_x, b.robot_x);
  EXPECT_EQ(a.robot_y, b.robot_y);
  EXPECT_EQ(a.goal_x, b.goal_x);
  EXPECT_EQ(a.goal_y, b.goal_y);
  EXPECT_EQ(a.in_collision, b.in_collision);
  EXPECT_EQ(a.obstacle_x, b.obstacle_x);
  EXPECT_EQ(a.obstacle_y, b.obstacle_y);
  EXPECT_EQ(a.observed_x, b.observed_x);
  EXPECT_EQ(a.observed_y, b.observed_y);
  EXPECT_EQ(a.obstacle_active, b.obstacle_active);
  EXPECT_EQ(a.position_error, b.position_error);
  EXPECT_EQ(a.objective, b.objective);
}

const std::string kHeader =
    "k,x_1,y_1,goal_x_1,goal_y_1,collision_1,obstacle_x_1,obstacle_y_1,observed_x_1,"
    "observed_y_1,active_1,position_error,objective\n";

std::string ErrorOf(const std::string& text) {
  try {
    TraceFromCsv(text, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TraceFromCsv, RoundTripsARunExactly) {
  for (const engine::Algorithm a : {engine::Algorithm::kExisting, engine::Algorithm::kModified}) {
    const engine::Model model = engine::Compile(engine::Scenario{}, a);
    engine::Trace trace;
    engine::Run(model, 7, &trace);
    ExpectSame(TraceFromCsv(TraceToCsv(trace), "t.csv"), trace);
  }
}

TEST(TraceFromCsv, NoObstaclesAndCrLfLineEnds) {
  const std::string text =
      "k,x_1,y_1,goal_x_1,goal_y_1,collision_1,position_error,objective\r\n"
      "0,1,2,3,4,0,0.5,2\r\n1,1.5,2,3,4,1,0.25,1.5\r\n";
  const engine::Trace t = TraceFromCsv(text, "t.csv");
  EXPECT_EQ(t.n_robots, 1);
  EXPECT_EQ(t.n_obstacles, 0);
  EXPECT_EQ(t.iteration, (std::vector<int>{0, 1}));
  EXPECT_EQ(t.in_collision, (std::vector<unsigned char>{0, 1}));
  EXPECT_EQ(t.objective, (std::vector<double>{2, 1.5}));
}

// A run writes nan for an objective it did not compute, and no other non-finite number: a
// position that is not finite would leave a point out of the plot without a word.
TEST(TraceFromCsv, OnlyTheObjectiveMayBeNaN) {
  const engine::Trace t = TraceFromCsv(kHeader + "0,1,2,3,4,0,1,4,1,4,1,0.5,nan\n", "t.csv");
  EXPECT_TRUE(std::isnan(t.objective[0]));
  EXPECT_EQ(ErrorOf(kHeader + "0,nan,2,3,4,0,1,4,1,4,1,0.5,2\n"),
            "t.csv: line 2, column x_1: expected a finite number, found \"nan\"");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,0,inf,4,1,4,1,0.5,2\n"),
            "t.csv: line 2, column obstacle_x_1: expected a finite number, found \"inf\"");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,0,1,4,-inf,4,1,0.5,2\n"),
            "t.csv: line 2, column observed_x_1: expected a finite number, found \"-inf\"");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,0,1,4,1,4,1,nan,2\n"),
            "t.csv: line 2, column position_error: expected a finite number, found \"nan\"");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,0,1,4,1,4,1,0.5,inf\n"),
            "t.csv: line 2, column objective: expected a finite number or nan (not computed), "
            "found \"inf\"");
}

TEST(TraceFromCsv, ErrorsNameTheFileLineAndColumn) {
  EXPECT_EQ(ErrorOf(""),
            "t.csv: line 1: expected the trace header (k,x_1,y_1,...), found an "
            "empty file");
  EXPECT_NE(ErrorOf("k,x_1,y_1\n0,1,2\n").find("t.csv: line 1: expected the header"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(kHeader),
            "t.csv: line 2: expected at least one row after the header, "
            "found none");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,0,1,4,1,4,1,0.5,2\n0,1,2\n"),
            "t.csv: line 3: expected 13 comma-separated fields, found 3");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,0,1,4,1,4,1,0.5,2\n1,1,2,3,abc,0,1,4,1,4,1,0.5,2\n"),
            "t.csv: line 3, column goal_y_1: expected a finite number, found \"abc\"");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,2,1,4,1,4,1,0.5,2\n"),
            "t.csv: line 2, column collision_1: expected 0 or 1, found \"2\"");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,0,1,4,1,4,1,0.5,\n"),
            "t.csv: line 2, column objective: expected a finite number or nan (not computed), "
            "found \"\"");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,0,1,4,1,4,1,0.5,2\n5,1,2,3,4,0,1,4,1,4,1,0.5,2\n"),
            "t.csv: line 3, column k: expected iteration 1, found 5");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,0,1,4,1,4,1,0.5,2\n\n1,1,2,3,4,0,1,4,1,4,1,0.5,2\n"),
            "t.csv: line 3: expected a row of the trace, found an empty line");
  EXPECT_EQ(ErrorOf(kHeader + "0,1,2,3,4,0,1,4,1,4,1,0.5,2 \n"),
            "t.csv: line 2, column objective: expected a finite number or nan (not computed), "
            "found \"2 \"");
}

}  // namespace
}  // namespace mrcov::io
