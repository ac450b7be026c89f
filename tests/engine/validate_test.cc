// Range checks of a scenario: every rule names its path, what it expected and what it found.

#include "engine/validate.h"
#include "tests/support/static_shapes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <utility>
#include <vector>

namespace mrcov::engine {
namespace {

struct Case {
  const char* name;
  std::function<void(Scenario&)> change;
  const char* path;
  const char* expected;
  const char* found;
};

std::ostream& operator<<(std::ostream& out, const Case& c) { return out << c.name; }

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Case kCases[] = {
    {"BoundWithTwoVertices",
     [](Scenario& s) {
       s.bound = {{0, 0}, {10, 10}};
     },
     "bound", "at least 3 vertices", "2 vertices"},
    {"BoundNonConvex",
     [](Scenario& s) {
       s.bound = {{0, 0}, {10, 0}, {5, 2}, {10, 10}, {0, 10}};
     },
     "bound", "the vertices of a convex polygon with non-zero area, in order",
     "a non-convex or degenerate polygon"},
    {"BoundCollinear",
     [](Scenario& s) {
       s.bound = {{0, 0}, {5, 5}, {10, 10}};
     },
     "bound", "the vertices of a convex polygon with non-zero area, in order",
     "a non-convex or degenerate polygon"},
    {"BoundVertexNotFinite", [](Scenario& s) { s.bound[2][1] = kInf; }, "bound[2][1]",
     "a finite number", "inf"},
    // Squared differences of 1e300 overflowed: the convexity test called it degenerate.
    {"BoundVertexHuge", [](Scenario& s) { s.bound[2][0] = 1e300; }, "bound[2][0]",
     "a number of magnitude at most 1e+150", "1e+300"},
    {"DtZero", [](Scenario& s) { s.dt = 0; }, "dt", "a number in [1e-9, 1e9]", "0"},
    // A subnormal dt made (C - x) / dt infinite and every position NaN.
    {"DtSubnormal", [](Scenario& s) { s.dt = 1e-310; }, "dt", "a number in [1e-9, 1e9]", "1e-310"},
    {"DtHuge", [](Scenario& s) { s.dt = 1e10; }, "dt", "a number in [1e-9, 1e9]", "1e+10"},
    {"DtNaN", [](Scenario& s) { s.dt = kNaN; }, "dt", "a finite number", "nan"},
    // A speed or a gain near the largest double made the step or u* infinite: the run's
    // backstop caught it, naming no field.
    {"SpeedMaxHuge", [](Scenario& s) { s.robots.speed_max = 5e307; }, "robots.speed_max",
     "a number of magnitude at most 1e+150", "5e+307"},
    {"SpeedMaxStepHuge",
     [](Scenario& s) {
       s.robots.speed_max = 1e145;
       s.dt = 1e9;
     },
     "robots.speed_max", "a speed whose step, it times dt, is at most 1e+150",
     "1e+145 with dt 1e+09"},
    {"GainHuge", [](Scenario& s) { s.robots.gain = 1e150; }, "robots.gain",
     "a gain whose preferred velocity before the clip, gain * (the bound's diameter or "
     "patrol.radius, the larger) / dt, is at most 1e+150",
     "1e+150 with dt 1 and a length of 14.142135623730951"},
    {"GainTimesPatrolRadiusHuge",
     [](Scenario& s) {
       s.robots.gain = 1e10;
       s.patrol.radius = 1e145;
     },
     "robots.gain",
     "a gain whose preferred velocity before the clip, gain * (the bound's diameter or "
     "patrol.radius, the larger) / dt, is at most 1e+150",
     "1e+10 with dt 1 and a length of 1e+145"},
    {"ObstacleStepHuge",
     [](Scenario& s) {
       s.obstacles[0].velocity = {1e145, 0};
       s.dt = 1e9;
     },
     "obstacles[0].velocity[0]", "a speed whose step, it times dt, is at most 1e+150",
     "1e+145 with dt 1e+09"},
    {"DensityDriftHuge",
     [](Scenario& s) {
       s.density[0].mean_velocity = {0, 1e149};
     },
     "density[0].mean_velocity[1]",
     "a drift whose displacement over the run, it times dt times iterations, is at most 1e+150",
     "1e+149 with dt 1"},
    // The noise aggressiveness * noise_per_aggressiveness overflowed: an obstacle at infinity.
    {"ObstacleNoiseHuge",
     [](Scenario& s) {
       s.obstacles[0].aggressiveness = 1e300;
       s.obstacles[0].noise_per_aggressiveness = 1e150;
     },
     "obstacles[0].aggressiveness",
     "an aggressiveness whose noise, it times noise_per_aggressiveness, is at most 1e+150",
     "1e+300 with noise_per_aggressiveness 1e+150"},
    {"ObstacleVelocityHuge", [](Scenario& s) { s.obstacles[0].velocity[1] = -1e200; },
     "obstacles[0].velocity[1]", "a number of magnitude at most 1e+150", "-1e+200"},
    {"HorizonHuge", [](Scenario& s) { s.avoidance.horizon = 1e151; }, "avoidance.horizon",
     "a number of magnitude at most 1e+150", "1e+151"},
    {"IterationsZero", [](Scenario& s) { s.iterations = 0; }, "iterations", "an integer >= 1", "0"},
    {"NoDensity", [](Scenario& s) { s.density.clear(); }, "density", "at least one component",
     "none"},
    {"WeightZero", [](Scenario& s) { s.density[0].weight = 0; }, "density[0].weight",
     "a number > 0", "0"},
    {"SigmaXZero", [](Scenario& s) { s.density[0].sigma[0] = 0; }, "density[0].sigma[0]",
     "a number > 0", "0"},
    {"SigmaYNegative", [](Scenario& s) { s.density[0].sigma[1] = -2; }, "density[0].sigma[1]",
     "a number > 0", "-2"},
    {"RhoOne", [](Scenario& s) { s.density[0].rho = 1; }, "density[0].rho",
     "a correlation with |rho| < 1", "1"},
    {"RhoBelowMinusOne",
     [](Scenario& s) {
       s.density.push_back(DensityComponent{});
       s.density[1].rho = -1.5;
     },
     "density[1].rho", "a correlation with |rho| < 1", "-1.5"},
    {"GridCellsZero",
     [](Scenario& s) {
       s.samples.grid_cells = {0, 100};
     },
     "samples.grid_cells[0]", "an integer >= 1", "0"},
    {"UniformCountZero",
     [](Scenario& s) {
       s.samples.kind = SampleKind::kUniform;
       s.samples.uniform_count = 0;
     },
     "samples.uniform_count", "an integer >= 1", "0"},
    {"RadiusZero", [](Scenario& s) { s.robots.radius = 0; }, "robots.radius", "a number > 0", "0"},
    {"RadiusNegative", [](Scenario& s) { s.robots.radius = -0.5; }, "robots.radius", "a number > 0",
     "-0.5"},
    {"SpeedMaxZero", [](Scenario& s) { s.robots.speed_max = 0; }, "robots.speed_max",
     "a number > 0", "0"},
    {"SpeedMaxNegative", [](Scenario& s) { s.robots.speed_max = -1.5; }, "robots.speed_max",
     "a number > 0", "-1.5"},
    {"GainZero", [](Scenario& s) { s.robots.gain = 0; }, "robots.gain", "a number > 0", "0"},
    {"NoRobots", [](Scenario& s) { s.robots.starts.clear(); }, "robots.starts",
     "at least one robot", "none"},
    {"RobotStartOutside",
     [](Scenario& s) {
       s.robots.starts.push_back({11, 5});
     },
     "robots.starts[5]", "a point inside the bound", "[11, 5]"},
    {"RobotStartNotFinite", [](Scenario& s) { s.robots.starts[0][0] = kNaN; },
     "robots.starts[0][0]", "a finite number", "nan"},
    {"ObstacleRadiusZero", [](Scenario& s) { s.obstacles[0].radius = 0; }, "obstacles[0].radius",
     "a number > 0", "0"},
    {"ObstacleStartOutside",
     [](Scenario& s) {
       s.obstacles[0].start = {-1, 4};
     },
     "obstacles[0].start", "a point inside the bound", "[-1, 4]"},
    {"SecondObstacleStartOutside",
     [](Scenario& s) {
       s.obstacles.push_back(ObstacleDef{});
       s.obstacles[1].start = {5, 10.5};
     },
     "obstacles[1].start", "a point inside the bound", "[5, 10.5]"},
    {"ObstacleVelocityNotFinite", [](Scenario& s) { s.obstacles[0].velocity[1] = -kInf; },
     "obstacles[0].velocity[1]", "a finite number", "-inf"},
    {"AggressivenessNegative", [](Scenario& s) { s.obstacles[0].aggressiveness = -1; },
     "obstacles[0].aggressiveness", "a number >= 0", "-1"},
    {"PositionNoiseNegative", [](Scenario& s) { s.sensing.position_noise = -0.25; },
     "sensing.position_noise", "a number >= 0", "-0.25"},
    {"WindowOne", [](Scenario& s) { s.sensing.window = 1; }, "sensing.window", "an integer >= 2",
     "1"},
    {"PatrolRadiusZero", [](Scenario& s) { s.patrol.radius = 0; }, "patrol.radius", "a number > 0",
     "0"},
    {"SettleFractionAboveOne", [](Scenario& s) { s.patrol.settle_fraction = 1.5; },
     "patrol.settle_fraction", "a fraction in [0, 1]", "1.5"},
    {"SafetyMarginZero", [](Scenario& s) { s.avoidance.safety_margin = 0; },
     "avoidance.safety_margin", "a number > 0", "0"},
    {"HorizonZero", [](Scenario& s) { s.avoidance.horizon = 0; }, "avoidance.horizon",
     "a number > 0", "0"},
    {"HeadingsZero", [](Scenario& s) { s.avoidance.headings = 0; }, "avoidance.headings",
     "an integer >= 1", "0"},
    {"GridRowsOfUniformSamples",
     [](Scenario& s) {
       s.samples.kind = SampleKind::kUniform;
       s.samples.partition = PartitionRoute::kGridRows;
     },
     "samples.partition", "\"grid_rows\" only with samples.kind \"grid\"",
     "samples.kind \"uniform\""},
    {"GridRowsOfADriftingDensity",
     [](Scenario& s) {
       s.density.push_back(DensityComponent{.mean_velocity = {0.01, 0}});
       s.samples.partition = PartitionRoute::kGridRows;
     },
     "samples.partition",
     "\"grid_rows\" only with a static density (its prefix sums are built once)",
     "a drifting density[1]"},
    // The sum of the samples' weights overflowed: centroids inf / inf, positions NaN.
    {"DensityWeightOverflows", [](Scenario& s) { s.density[0].weight = 1e308; },
     "density[0].weight",
     "a component whose peak density weight / (2 pi sigma_x sigma_y sqrt(1 - rho^2)) times the "
     "bound's area and squared diameter stays finite",
     "1e+308"},
    {"DensitySigmaTooSmall",
     [](Scenario& s) {
       s.density[0].sigma = {1e-160, 1e-160};
     },
     "density[0].sigma",
     "a component whose peak density weight / (2 pi sigma_x sigma_y sqrt(1 - rho^2)) times the "
     "bound's area and squared diameter stays finite",
     "[1e-160, 1e-160]"},
    // The density underflowed to 0 on every sample: H = 0, "complete at iteration 0".
    {"DensityUnderflows",
     [](Scenario& s) {
       s.density[0].sigma = {1e300, 1e300};
     },
     "density",
     "a density with mass in the bound (its sum over the grid samples at least 1e-200 of its "
     "weights)",
     "a sum of 0"},
    {"DensityFarFromTheBound",
     [](Scenario& s) {
       s.density[0].mean = {1e4, 1e4};
     },
     "density",
     "a density with mass in the bound (its sum over the grid samples at least 1e-200 of its "
     "weights)",
     "a sum of 0"},
    {"EpsilonZero", [](Scenario& s) { s.coverage.epsilon = 0; }, "coverage.epsilon", "a number > 0",
     "0"},
    {"ResponsibilityAboveOne", [](Scenario& s) { s.robots.responsibility = 1.5; },
     "robots.responsibility", "a share in [0, 1]", "1.5"},
    {"ResponsibilitiesOnePerRobot",
     [](Scenario& s) {
       s.robots.responsibilities = {0.5, 0.5};
     },
     "robots.responsibilities", "none, or one per robot (5)", "2"},
    {"ResponsibilitiesInRange",
     [](Scenario& s) {
       s.robots.responsibilities.assign(5, 0.5);
       s.robots.responsibilities[2] = 2;
     },
     "robots.responsibilities[2]", "a share in [0, 1]", "2"},
    {"TurnRateZero", [](Scenario& s) { s.robots.kinematics.turn_rate_max = 0; },
     "robots.kinematics.turn_rate_max", "a number > 0", "0"},
    {"TurnRateInfinite", [](Scenario& s) { s.robots.kinematics.turn_rate_max = kInf; },
     "robots.kinematics.turn_rate_max", "a finite number", "inf"},
    {"AccelerationNegative", [](Scenario& s) { s.robots.kinematics.acceleration_max = -1; },
     "robots.kinematics.acceleration_max", "a number > 0", "-1"},
    {"HeadingsOnePerRobot",
     [](Scenario& s) {
       s.robots.kinematics.headings = {0.0, 1.0};
     },
     "robots.kinematics.headings", "none, or one per robot (5)", "2"},
    {"HeadingOutOfRange",
     [](Scenario& s) {
       s.robots.kinematics.headings.assign(5, 0.0);
       s.robots.kinematics.headings[3] = 4;
     },
     "robots.kinematics.headings[3]", "an angle in [-pi, pi] (radians)", "4"},
    {"ObstacleResponsibilityNegative", [](Scenario& s) { s.obstacles[0].responsibility = -0.1; },
     "obstacles[0].responsibility", "a share in [0, 1]", "-0.1"},
    {"RandomWalkStepNegative", [](Scenario& s) { s.obstacles[0].random_walk.step_std = -1; },
     "obstacles[0].random_walk.step_std", "a number >= 0", "-1"},
    {"RandomWalkSpeedZero", [](Scenario& s) { s.obstacles[0].random_walk.speed_max = 0; },
     "obstacles[0].random_walk.speed_max", "a number > 0", "0"},
    {"UnicycleTurnRateNaN", [](Scenario& s) { s.obstacles[0].unicycle.turn_rate_max = kNaN; },
     "obstacles[0].unicycle.turn_rate_max", "a finite number", "nan"},
    {"BounceMotionLeaving",
     [](Scenario& s) {
       s.obstacles[0].motion = ObstacleMotion::kBounce;
       s.obstacles[0].at_bound = ObstacleAtBound::kLeave;
     },
     "obstacles[0].at_bound", "\"stop\" or \"bounce\" with motion \"bounce\" (it always reflects)",
     "\"leave\""},
    {"WrapInATriangle",
     [](Scenario& s) {
       s.bound = {{0, 0}, {10, 0}, {0, 10}};
       s.robots.starts = {{1, 1}};
       s.obstacles[0].start = {1, 4};
       s.obstacles[0].at_bound = ObstacleAtBound::kWrap;
     },
     "obstacles[0].at_bound",
     "\"wrap\" only in a bound that is a rectangle with sides along the axes",
     "a bound of 3 vertices that is not one"},
    {"WaypointsWithoutTheMotion",
     [](Scenario& s) {
       s.obstacles[0].waypoints = {{1, 1}, {2, 2}};
     },
     "obstacles[0].waypoints", "no waypoints unless motion is \"waypoints\"", "2 waypoints"},
    {"WaypointsTooFew",
     [](Scenario& s) {
       s.obstacles[0].motion = ObstacleMotion::kWaypoints;
       s.obstacles[0].waypoints = {{1, 1}};
     },
     "obstacles[0].waypoints", "at least 2 waypoints with motion \"waypoints\"", "1 waypoints"},
    {"WaypointOutside",
     [](Scenario& s) {
       s.obstacles[0].motion = ObstacleMotion::kWaypoints;
       s.obstacles[0].waypoints = {{1, 1}, {12, 2}};
     },
     "obstacles[0].waypoints[1]", "a point inside the bound", "[12, 2]"},
    {"WaypointRepeated",
     [](Scenario& s) {
       s.obstacles[0].motion = ObstacleMotion::kWaypoints;
       s.obstacles[0].waypoints = {{1, 1}, {3, 2}, {3, 2}};
     },
     "obstacles[0].waypoints[1]", "a point other than the next one of the closed path", "[3, 2]"},
    {"OrcaNoNeighbours", [](Scenario& s) { s.avoidance.orca.max_neighbors = 0; },
     "avoidance.orca.max_neighbors", "an integer >= 1", "0"},
    {"OrcaHorizonZero", [](Scenario& s) { s.avoidance.orca.time_horizon = 0; },
     "avoidance.orca.time_horizon", "a number > 0", "0"},
    {"RobotNoiseNegative", [](Scenario& s) { s.sensing.robot_velocity_noise = -1; },
     "sensing.robot_velocity_noise", "a number >= 0", "-1"},
    {"SensingRangeZero", [](Scenario& s) { s.sensing.range = 0; }, "sensing.range",
     "a number > 0 or \"unlimited\"", "0"},
    {"SensingRangeNegative", [](Scenario& s) { s.sensing.range = -2; }, "sensing.range",
     "a number > 0 or \"unlimited\"", "-2"},
    {"FieldOfViewZero", [](Scenario& s) { s.sensing.field_of_view = 0; }, "sensing.field_of_view",
     "degrees in (0, 360]", "0"},
    {"FieldOfViewAboveFullCircle", [](Scenario& s) { s.sensing.field_of_view = 361; },
     "sensing.field_of_view", "degrees in (0, 360]", "361"},
    {"FieldOfViewNaN", [](Scenario& s) { s.sensing.field_of_view = kNaN; }, "sensing.field_of_view",
     "a finite number", "nan"},
    {"ObstacleVelocityNoiseNegative", [](Scenario& s) { s.sensing.velocity_noise = -0.1; },
     "sensing.velocity_noise", "a number >= 0", "-0.1"},
    {"KalmanProcessNoiseNegative", [](Scenario& s) { s.sensing.kalman_process_noise = -1; },
     "sensing.kalman_process_noise", "a number >= 0", "-1"},
    {"KalmanFloorZero", [](Scenario& s) { s.sensing.kalman_measurement_floor = 0; },
     "sensing.kalman_measurement_floor", "a number > 0", "0"},
    {"ApfInfluenceZero", [](Scenario& s) { s.avoidance.apf.influence = 0; },
     "avoidance.apf.influence", "a number > 0", "0"},
    {"NavigationWithoutGoals", [](Scenario& s) { s.task.kind = TaskKind::kNavigation; },
     "task.goals", "one goal per robot (5)", "0 goals"},
    {"CoverageWithGoals",
     [](Scenario& s) {
       s.task.goals = {{5, 5}};
     },
     "task.goals", "no goals with task.kind \"coverage\" (its goals are centroids)", "1 goal"},
    {"CoverageWithGoalNoise", [](Scenario& s) { s.task.goal_noise = 0.1; }, "task.goal_noise",
     "0 with task.kind \"coverage\" (its goals are centroids)", "0.1"},
    {"GoalOutsideTheBound",
     [](Scenario& s) {
       s.task.kind = TaskKind::kNavigation;
       s.task.goals.assign(5, {5, 5});
       s.task.goals[3] = {11, 5};
     },
     "task.goals[3]", "a point inside the bound", "[11, 5]"},
    {"PreferredSpeedZero",
     [](Scenario& s) {
       s.task.kind = TaskKind::kNavigation;
       s.task.goals.assign(5, {5, 5});
       s.task.preferred_speed = 0;
     },
     "task.preferred_speed", "a number > 0", "0"},
};

using test::Disc;
using test::Polygon;

const Case kStaticCases[] = {
    {"StaticDiscRadiusZero",
     [](Scenario& s) {
       s.static_obstacles = {Disc({5, 5}, 0)};
     },
     "static_obstacles[0].radius", "a number > 0", "0"},
    {"StaticDiscCentreNotFinite",
     [](Scenario& s) {
       s.static_obstacles = {Disc({5, 5}, 1), Disc({kNaN, 5}, 1)};
     },
     "static_obstacles[1].centre[0]", "a finite number", "nan"},
    {"StaticDiscWithVertices",
     [](Scenario& s) {
       s.static_obstacles = {Disc({5, 5}, 1)};
       s.static_obstacles[0].vertices = {{1, 1}};
     },
     "static_obstacles[0].vertices", "no vertices for a disc", "1 vertices"},
    {"StaticPolygonTwoVertices",
     [](Scenario& s) {
       s.static_obstacles = {Polygon({{4, 4}, {6, 4}})};
     },
     "static_obstacles[0].vertices", "at least 3 vertices", "2 vertices"},
    {"StaticPolygonVertexInfinite",
     [](Scenario& s) {
       s.static_obstacles = {Polygon({{4, 4}, {6, 4}, {5, kInf}})};
     },
     "static_obstacles[0].vertices[2][1]", "a finite number", "inf"},
    {"StaticPolygonNonConvex",
     [](Scenario& s) {
       s.static_obstacles = {Polygon({{4, 4}, {6, 4}, {5, 4.5}, {6, 6}, {4, 6}})};
     },
     "static_obstacles[0].vertices",
     "the vertices of a convex polygon with non-zero area, in order",
     "a non-convex or degenerate polygon"},
    {"StaticPolygonZeroArea",
     [](Scenario& s) {
       s.static_obstacles = {Polygon({{4, 4}, {5, 5}, {6, 6}})};
     },
     "static_obstacles[0].vertices",
     "the vertices of a convex polygon with non-zero area, in order",
     "a non-convex or degenerate polygon"},
    {"StartInsideStaticDisc",
     [](Scenario& s) {
       s.static_obstacles = {Disc({8, 8}, 1), Disc({0.4, 0.5}, 0.05)};
     },
     "robots.starts[1]", "a start outside every static obstacle",
     "[0.4, 0.5], inside static_obstacles[1]"},
    {"StartInsideStaticPolygon",
     [](Scenario& s) {
       s.static_obstacles = {Polygon({{0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}})};
     },
     "robots.starts[2]", "a start outside every static obstacle",
     "[0.8, 0.3], inside static_obstacles[0]"},
    {"GoalInsideStaticObstacle",
     [](Scenario& s) {
       s.task.kind = TaskKind::kNavigation;
       s.task.goals.assign(5, {9, 9});
       s.task.goals[4] = {5, 5};
       s.static_obstacles = {Disc({5, 5}, 1)};
     },
     "task.goals[4]", "a goal outside every static obstacle", "[5, 5], inside static_obstacles[0]"},
    {"BodyStartAcrossTheWall", [](Scenario& s) { s.robots.keep_body_inside = true; },
     "robots.starts[0]",
     "with robots.keep_body_inside, a start at least robots.radius inside the bound", "[0.2, 0.4]"},
    {"BodyStartOverStaticObstacle",
     [](Scenario& s) {
       s.robots.keep_body_inside = true;
       s.robots.starts = {{2, 2}};
       s.static_obstacles = {Disc({3.5, 2}, 0.6)};
     },
     "robots.starts[0]", "a start whose body is clear of every static obstacle",
     "[2, 2], inside static_obstacles[0]"},
    {"BodyRadiusLeavesNoBound",
     [](Scenario& s) {
       s.robots.keep_body_inside = true;
       s.robots.radius = 5;
     },
     "robots.radius",
     "with robots.keep_body_inside, a radius that leaves every edge of the bound shrunk by it",
     "5"},
};

class ValidateCase : public testing::TestWithParam<Case> {};

TEST_P(ValidateCase, NamesPathExpectedAndFound) {
  Scenario s;
  GetParam().change(s);
  const std::optional<Problem> p = Validate(s);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->path, GetParam().path);
  EXPECT_EQ(p->expected, GetParam().expected);
  EXPECT_EQ(p->found, GetParam().found);
}

INSTANTIATE_TEST_SUITE_P(Validate, ValidateCase, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(ValidateStatic, ValidateCase, testing::ValuesIn(kStaticCases),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

// Either orientation, overlapping the bound or partly outside it, the body option with starts
// clear: all valid.
TEST(Validate, StaticObstaclesInAnyOrientationAndPlace) {
  Scenario s;
  s.static_obstacles = {Polygon({{4, 4}, {6, 4}, {6, 6}, {4, 6}}),
                        Polygon({{4, 7}, {4, 9}, {6, 9}}), Disc({10, 5}, 2),
                        Polygon({{-1, 8}, {2, 8}, {2, 11}})};
  EXPECT_FALSE(Validate(s).has_value());
  s.robots.keep_body_inside = true;
  s.robots.starts = {{1.5, 1.5}, {3, 1.2}};
  EXPECT_FALSE(Validate(s).has_value());
}

TEST(Validate, ReferenceScenarioIsValid) { EXPECT_FALSE(Validate(Scenario{}).has_value()); }

// Every motion model with every rule at the bound it allows, wrap in the default square bound.
TEST(Validate, ObstacleMotionsAndBoundRulesAreValid) {
  for (ObstacleMotion motion :
       {ObstacleMotion::kLineJitter, ObstacleMotion::kRandomWalk, ObstacleMotion::kUnicycle,
        ObstacleMotion::kPursuer, ObstacleMotion::kWaypoints}) {
    for (ObstacleAtBound rule : {ObstacleAtBound::kStop, ObstacleAtBound::kBounce,
                                 ObstacleAtBound::kWrap, ObstacleAtBound::kLeave}) {
      Scenario s;
      s.obstacles[0].motion = motion;
      s.obstacles[0].at_bound = rule;
      if (motion == ObstacleMotion::kWaypoints) s.obstacles[0].waypoints = {{2, 2}, {8, 8}};
      EXPECT_FALSE(Validate(s).has_value());
    }
  }
  Scenario s;
  s.obstacles[0].motion = ObstacleMotion::kBounce;
  s.obstacles[0].at_bound = ObstacleAtBound::kBounce;
  EXPECT_FALSE(Validate(s).has_value());
}

TEST(Validate, EdgesOfTheRangesAreValid) {
  Scenario s;
  s.density[0].rho = 0.999;
  s.obstacles[0].aggressiveness = 0;
  s.obstacles[0].start = {10, 4};  // on the boundary counts as inside
  s.robots.starts = {{0, 0}};
  s.patrol.settle_fraction = 0;
  s.avoidance.clearance = 0;
  s.obstacles.push_back(ObstacleDef{});
  s.obstacles[1].velocity = {0, 0};
  EXPECT_FALSE(Validate(s).has_value());
  s.obstacles.clear();  // no obstacle at all is a valid scenario
  EXPECT_FALSE(Validate(s).has_value());
}

// A clockwise or counter-clockwise bound, and any convex polygon, not just the square.
TEST(Validate, AnyConvexBoundInEitherOrientation) {
  Scenario s;
  s.bound = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_FALSE(Validate(s).has_value());
  s.bound = {{0, 0}, {12, 0}, {0, 12}};
  s.obstacles[0].start = {1, 4};
  EXPECT_FALSE(Validate(s).has_value());
}

// Checks run in field order and the first failure is the one reported.
TEST(Validate, ReportsTheFirstProblemInFieldOrder) {
  Scenario s;
  s.robots.radius = -1;
  s.iterations = 0;
  s.coverage.epsilon = -1;
  const std::optional<Problem> p = Validate(s);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->path, "iterations");
}

// A grid whose cell centres all fall outside the bound leaves no sample to integrate over:
// the thin triangle between y = 0.98 x and y = x / 0.98 meets the 2 x 3 grid's centres nowhere.
// Compile() cannot run such a scenario, so Validate() must refuse it, under samples.grid_cells.
TEST(Validate, GridWithNoCellCentreInTheBound) {
  Scenario s;
  s.bound = {{0, 0}, {10, 9.8}, {9.8, 10}};
  s.samples.grid_cells = {2, 3};
  s.robots.starts = {{5, 5}};
  s.obstacles.clear();
  const std::optional<Problem> p = Validate(s);
  ASSERT_TRUE(p.has_value()) << "accepted, but Compile() throws on it";
  EXPECT_EQ(p->path, "samples.grid_cells");
}

// Validate reads the fields and allocates nothing of the scenario's size: a 2e4 x 2e4 grid
// (9.4 GB of samples) is checked at once, its memory left to engine/resources.h.
TEST(Validate, HugeGridIsCheckedFromItsFieldsAtOnce) {
  Scenario s;
  s.samples.grid_cells = {20000, 20000};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(Validate(s).has_value());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

}  // namespace
}  // namespace mrcov::engine
