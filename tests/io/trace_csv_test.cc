// The per-iteration trace as CSV.

#include "engine/io/trace_csv.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace mrcov::io {
namespace {

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  return parts;
}

// Two robots, one obstacle, rows k = 0, 1.
engine::Trace Example() {
  engine::Trace t;
  t.n_robots = 2;
  t.n_obstacles = 1;
  t.iteration = {0, 1};
  t.robot_x = {0.2, 0.4, 0.3, 0.5};
  t.robot_y = {1, 2, 3, 4};
  t.goal_x = {5, 6, 7, 8};
  t.goal_y = {9, 10, 11, 12};
  t.in_collision = {0, 0, 1, 0};
  t.obstacle_x = {1, 1.05};
  t.obstacle_y = {4, 4};
  t.observed_x = {1, 1.5};
  t.observed_y = {4, 4.5};
  t.obstacle_active = {1, 0};
  t.position_error = {0.125, 1e-15};
  t.objective = {3, 2.5};
  return t;
}

TEST(TraceToCsv, HeaderNamesEveryColumn) {
  const std::vector<std::string> lines = Split(TraceToCsv(Example()), '\n');
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "k,x_1,y_1,goal_x_1,goal_y_1,collision_1,x_2,y_2,goal_x_2,goal_y_2,collision_2,"
            "obstacle_x_1,obstacle_y_1,observed_x_1,observed_y_1,active_1,position_error,"
            "objective");
}

TEST(TraceToCsv, RowsInColumnOrder) {
  const std::vector<std::string> lines = Split(TraceToCsv(Example()), '\n');
  EXPECT_EQ(lines[1], "0,0.2,1,5,9,0,0.4,2,6,10,0,1,4,1,4,1,0.125,3");
  EXPECT_EQ(lines[2], "1,0.3,3,7,11,1,0.5,4,8,12,0,1.05,4,1.5,4.5,0,1e-15,2.5");
  for (const std::string& line : lines) EXPECT_EQ(Split(line, ',').size(), 18u);
}

TEST(TraceToCsv, EndsWithANewline) {
  const std::string csv = TraceToCsv(Example());
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
}

}  // namespace
}  // namespace mrcov::io
