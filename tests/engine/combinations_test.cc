// Every avoidance method x kinematics x obstacle motion model x sensing, with the obstacles
// passive or reactive, in one world with static obstacles: each combination validates, runs a
// short run with nothing non-finite, and keeps every robot inside the bound and out of the
// static obstacles at every iteration.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/run.h"
#include "engine/validate.h"
#include "kernels/polygon.h"

namespace mrcov::engine {
namespace {

constexpr ObstacleMotion kMotions[] = {ObstacleMotion::kLineJitter, ObstacleMotion::kRandomWalk,
                                       ObstacleMotion::kUnicycle,   ObstacleMotion::kBounce,
                                       ObstacleMotion::kPursuer,    ObstacleMotion::kWaypoints};

Scenario Combination(AvoidanceMethod method, KinematicsModel kinematics, ObstacleMotion motion,
                     bool limited_sensing, bool reactive = false) {
  Scenario s;
  s.iterations = 40;
  s.samples.grid_cells = {24, 24};
  s.avoidance.method = method;
  s.robots.kinematics.model = kinematics;
  s.obstacles.clear();
  for (int o = 0; o < 2; ++o) {
    ObstacleDef obstacle;
    obstacle.motion = motion;
    obstacle.start = {1.0 + 6.0 * o, 4.0 + 1.5 * o};
    obstacle.velocity = {0.3, 0.1 * (o + 1)};
    obstacle.aggressiveness = 5.0;
    if (motion == ObstacleMotion::kWaypoints) obstacle.waypoints = {{1, 4}, {8, 4}, {8, 8}};
    // Reactive obstacles avoid the robots themselves, one taking all of it, one half.
    if (reactive) obstacle.responsibility = o == 0 ? 1.0 : 0.5;
    s.obstacles.push_back(obstacle);
  }
  StaticObstacleDef disc;
  disc.centre = {5.0, 7.5};
  disc.radius = 0.6;
  StaticObstacleDef square;
  square.shape = StaticShape::kPolygon;
  square.vertices = {{7.0, 1.5}, {8.0, 1.5}, {8.0, 2.5}, {7.0, 2.5}};
  s.static_obstacles = {disc, square};
  if (limited_sensing) {
    s.sensing.range = 3.0;
    s.sensing.field_of_view = 180.0;
    s.sensing.obstacle_observation = ObstacleObservation::kPerRobot;
    s.sensing.position_noise = 0.1;
    s.sensing.velocity_noise = 0.05;
    s.sensing.velocity_estimator = VelocityEstimator::kKalman;
    s.sensing.robot_position_noise = 0.05;
  }
  return s;
}

TEST(CombinationsTest, EveryMethodKinematicsMotionAndSensingRunsFiniteAndInside) {
  int runs = 0;
  for (AvoidanceMethod method : kEveryAvoidanceMethod) {
    for (KinematicsModel kinematics : {KinematicsModel::kHolonomic, KinematicsModel::kUnicycle}) {
      for (ObstacleMotion motion : kMotions) {
        for (int variant = 0; variant < 4; ++variant) {
          const bool limited = variant % 2 == 1;
          const bool reactive = variant >= 2;
          const Scenario s = Combination(method, kinematics, motion, limited, reactive);
          const std::string name = "method " + std::to_string(static_cast<int>(method)) +
                                   ", kinematics " + std::to_string(static_cast<int>(kinematics)) +
                                   ", motion " + std::to_string(static_cast<int>(motion)) +
                                   (limited ? ", limited sensing" : "") +
                                   (reactive ? ", reactive obstacles" : "");
          const std::optional<Problem> problem = Validate(s);
          ASSERT_FALSE(problem) << name << ": " << problem->path << " " << problem->found;
          const Model model = Compile(s, Algorithm::kModified);
          Trace trace;
          const RunSummary summary = engine::Run(model, 7, &trace);
          ++runs;
          EXPECT_TRUE(std::isfinite(summary.final_position_error)) << name;
          for (double length : summary.path_length) EXPECT_TRUE(std::isfinite(length)) << name;
          for (size_t e = 0; e < trace.robot_x.size(); ++e) {
            const double x = trace.robot_x[e];
            const double y = trace.robot_y[e];
            ASSERT_TRUE(std::isfinite(x) && std::isfinite(y)) << name << ", entry " << e;
            double px = x;
            double py = y;
            kernels::ProjectInto(model.bound, px, py);
            ASSERT_LT(std::hypot(px - x, py - y), 1e-9) << name << ": outside the bound";
            // Neither the disc nor the square holds a robot centre.
            EXPECT_GE(std::hypot(x - 5.0, y - 7.5), 0.6 - 1e-9) << name << ": inside the disc";
            EXPECT_FALSE(x > 7.0 + 1e-9 && x < 8.0 - 1e-9 && y > 1.5 + 1e-9 && y < 2.5 - 1e-9)
                << name << ": inside the square";
          }
          for (size_t e = 0; e < trace.obstacle_x.size(); ++e) {
            ASSERT_TRUE(std::isfinite(trace.obstacle_x[e]) && std::isfinite(trace.obstacle_y[e]) &&
                        std::isfinite(trace.observed_x[e]) && std::isfinite(trace.observed_y[e]))
                << name << ", obstacle entry " << e;
          }
        }
      }
    }
  }
  EXPECT_EQ(runs, 6 * 2 * 6 * 4);
}

}  // namespace
}  // namespace mrcov::engine
