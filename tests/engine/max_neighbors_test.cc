// avoidance.max_neighbors: vo, rvo, hrvo and apf keep only the nearest robots among their
// threats, as orca keeps its own max_neighbors.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "engine/avoidance.h"
#include "engine/io/scenario_json.h"
#include "engine/run.h"
#include "engine/step.h"
#include "tests/support/engine_rig.h"

namespace mrcov::engine {
namespace {

using Rig = test::EngineRig;

// A robot's robot threats as (relative x, relative y), in the order gathered.
std::vector<std::pair<double, double>> RobotThreats(const Scratch& scratch,
                                                    const ThreatCounts& counts) {
  std::vector<std::pair<double, double>> threats;
  for (Eigen::Index t = counts.obstacles; t < counts.obstacles + counts.robots; ++t) {
    threats.emplace_back(scratch.threat_rel_x[t], scratch.threat_rel_y[t]);
  }
  return threats;
}

// The `keep` nearest robots within `range` of robot i (ties in index order), in index order or
// nearest first, counted independently of the engine.
std::vector<std::pair<double, double>> NearestByHand(const Scenario& s, size_t i, double range,
                                                     size_t keep,
                                                     RobotOrder order = RobotOrder::kIndex) {
  std::vector<std::pair<double, size_t>> near;
  for (size_t j = 0; j < s.robots.starts.size(); ++j) {
    const double dx = s.robots.starts[j][0] - s.robots.starts[i][0];
    const double dy = s.robots.starts[j][1] - s.robots.starts[i][1];
    if (j != i && dx * dx + dy * dy < range * range) near.emplace_back(dx * dx + dy * dy, j);
  }
  std::sort(near.begin(), near.end());
  near.resize(std::min(near.size(), keep));
  if (order == RobotOrder::kIndex) {
    std::sort(near.begin(), near.end(),
              [](const auto& a, const auto& b) { return a.second < b.second; });
  }
  std::vector<std::pair<double, double>> threats;
  for (const auto& [d2, j] : near) {
    threats.emplace_back(s.robots.starts[j][0] - s.robots.starts[i][0],
                         s.robots.starts[j][1] - s.robots.starts[i][1]);
  }
  return threats;
}

// `robots` robots scattered over the report's square (a fixed linear congruential sequence), no
// obstacle: every robot has tens of robots within the safety margin.
Scenario Crowd(int robots = 60) {
  Scenario s;
  s.obstacles.clear();
  s.robots.starts.clear();
  uint64_t state = 12345;
  auto uniform = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < robots; ++i)
    s.robots.starts.push_back({0.5 + 9 * uniform(), 0.5 + 9 * uniform()});
  return s;
}

// In index order and nearest first; caps on both sides of the few that are kept by insertion
// (16), on the robots' loop (60 robots) and on their bucket grid (150).
TEST(MaxNeighbors, GatherKeepsTheNearestRobotsInEitherOrder) {
  for (const int robots : {60, 150}) {
    const Scenario s = Crowd(robots);
    Rig rig(s);
    ASSERT_EQ(rig.model.index_neighbours, robots >= kIndexNeighboursFrom);
    const double range = rig.model.safety_margin;
    IndexThreats(rig.model, rig.state, rig.scratch, range);
    for (const RobotOrder order : {RobotOrder::kIndex, RobotOrder::kNearestFirst}) {
      for (const Eigen::Index keep : {1, 3, 10, 16, 17, 59, 100}) {
        for (const Eigen::Index i : {0, 17, 59}) {
          const ThreatCounts counts =
              GatherThreats(rig.model, rig.state, rig.scratch, i, range, keep, order);
          EXPECT_EQ(
              RobotThreats(rig.scratch, counts),
              NearestByHand(s, static_cast<size_t>(i), range, static_cast<size_t>(keep), order))
              << robots << " robots, robot " << i << ", keep " << keep << ", nearest first "
              << (order == RobotOrder::kNearestFirst);
        }
      }
    }
  }
}

// Eight robots at distance 1 around robot 0 and two at distance 2: a cap of 3 keeps robots
// 1, 2, 3, the lowest indices among the nearest.
TEST(MaxNeighbors, TiesGoToTheLowerIndex) {
  Scenario s;
  s.obstacles.clear();
  s.robots.starts = {{5, 5}};
  for (int k = 0; k < 8; ++k) {
    const double a = k * 3.141592653589793 / 4;
    s.robots.starts.push_back({5 + std::cos(a), 5 + std::sin(a)});
  }
  s.robots.starts.push_back({7, 5});
  s.robots.starts.push_back({3, 5});
  Rig rig(s);
  for (const Eigen::Index keep : {3, 20}) {  // by insertion and by selection
    const ThreatCounts counts = GatherThreats(rig.model, rig.state, rig.scratch, 0, 5.0, keep);
    ASSERT_EQ(counts.robots, std::min<Eigen::Index>(keep, 10));
    EXPECT_EQ(RobotThreats(rig.scratch, counts), NearestByHand(s, 0, 5.0, keep));
    EXPECT_DOUBLE_EQ(rig.scratch.threat_rel_x[counts.obstacles], 1.0);  // robot 1, at angle 0
  }
  // Nearest first: the eight at distance 1, then of robots 9 and 10 (both at distance 2) the
  // lower index.
  const ThreatCounts first =
      GatherThreats(rig.model, rig.state, rig.scratch, 0, 5.0, 9, RobotOrder::kNearestFirst);
  ASSERT_EQ(first.robots, 9);
  EXPECT_EQ(RobotThreats(rig.scratch, first),
            NearestByHand(s, 0, 5.0, 9, RobotOrder::kNearestFirst));
  EXPECT_DOUBLE_EQ(rig.scratch.threat_rel_x[first.obstacles + 8], 2.0);  // robot 9, at (7, 5)
  // Without a cap every robot in range stays.
  EXPECT_EQ(GatherThreats(rig.model, rig.state, rig.scratch, 0, 5.0).robots, 10);
}

class MaxNeighborsRun : public testing::TestWithParam<AvoidanceMethod> {};

// A cap at or above the robots in range changes nothing, bit for bit; a cap of 1 changes the
// crowd's run: the cap is what the method uses.
TEST_P(MaxNeighborsRun, ACapAboveTheCrowdChangesNothingAndACapOfOneChangesTheRun) {
  Scenario s =
      io::LoadScenario(std::string(MRCOV_SOURCE_DIR) + "/studies/scenarios/circle_20.json");
  s.avoidance.method = GetParam();
  s.iterations = 120;
  auto positions = [](const Scenario& scenario) {
    Trace trace;
    engine::Run(Compile(scenario, Algorithm::kModified), 3, &trace);
    std::vector<double> xy = trace.robot_x;
    xy.insert(xy.end(), trace.robot_y.begin(), trace.robot_y.end());
    return xy;
  };
  const std::vector<double> all = positions(s);
  s.avoidance.max_neighbors = static_cast<int>(s.robots.starts.size()) - 1;
  EXPECT_EQ(positions(s), all);
  s.avoidance.max_neighbors = 1;
  EXPECT_NE(positions(s), all);
}

INSTANTIATE_TEST_SUITE_P(MaxNeighbors, MaxNeighborsRun,
                         testing::Values(AvoidanceMethod::kVelocityObstacle,
                                         AvoidanceMethod::kReciprocal,
                                         AvoidanceMethod::kHybridReciprocal,
                                         AvoidanceMethod::kArtificialPotentialField));

// orca keeps to its own avoidance.orca.max_neighbors: the shared cap leaves it unchanged.
TEST(MaxNeighbors, OrcaKeepsItsOwnCap) {
  Scenario s =
      io::LoadScenario(std::string(MRCOV_SOURCE_DIR) + "/studies/scenarios/circle_20.json");
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  s.iterations = 60;
  Trace a, b;
  engine::Run(Compile(s, Algorithm::kModified), 3, &a);
  s.avoidance.max_neighbors = 1;
  engine::Run(Compile(s, Algorithm::kModified), 3, &b);
  EXPECT_EQ(a.robot_x, b.robot_x);
  EXPECT_EQ(a.robot_y, b.robot_y);
}

// JSON: an integer >= 1 or "all", written back as read.
TEST(MaxNeighbors, JsonIsAnIntegerOrAll) {
  using nlohmann::json;
  EXPECT_EQ(
      io::ScenarioFromJson(json::parse(R"({"avoidance": {"max_neighbors": "all"}})"), "f.json")
          .avoidance.max_neighbors,
      0);
  const Scenario three =
      io::ScenarioFromJson(json::parse(R"({"avoidance": {"max_neighbors": 3}})"), "f.json");
  EXPECT_EQ(three.avoidance.max_neighbors, 3);
  EXPECT_EQ(io::ScenarioToJson(three)["avoidance"]["max_neighbors"], 3);
  EXPECT_EQ(io::ScenarioToJson(Scenario{})["avoidance"]["max_neighbors"], "all");
  for (const char* bad : {R"(0)", R"(-2)", R"(2.5)", R"("none")", R"(true)"}) {
    try {
      io::ScenarioFromJson(
          json::parse(std::string(R"({"avoidance": {"max_neighbors": )") + bad + "}}"), "f.json");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::exception& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("avoidance.max_neighbors"), std::string::npos) << what;
      EXPECT_NE(what.find("an integer >= 1 or \"all\""), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace mrcov::engine
