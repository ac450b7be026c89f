#include "engine/io/run_json.h"

#include <cmath>

#include "engine/io/scenario_json.h"
#include "engine/metrics.h"

namespace mrcov::io {
namespace {

// JSON has no infinity: a separation never measured (no obstacle in range) is null.
nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json FiniteAll(const std::vector<double>& values) {
  nlohmann::json list = nlohmann::json::array();
  for (double v : values) list.push_back(Finite(v));
  return list;
}

// Each per-robot metric of the scenario's runs by its statistics over the robots (those of
// summary.json's over-robots studies), so that a run of 1000 robots is read at a glance: null
// where no robot has a value.
nlohmann::json OverRobotsJson(const engine::RunSummary& s, const engine::Scenario& scenario) {
  nlohmann::json j = nlohmann::json::object();
  const auto metrics = engine::Metrics();
  for (size_t m = 0; m < engine::PerRobotMetricCount(); ++m) {
    if (!engine::MetricApplies(metrics[m], scenario)) continue;
    nlohmann::json statistics = nlohmann::json::object();
    for (int k = 0; k < engine::kOverRobotsStatistics; ++k) {
      const auto statistic = static_cast<engine::OverRobots>(k);
      statistics[engine::OverRobotsName(statistic)] =
          Finite(engine::StatisticOverRobots(s, m, statistic));
    }
    j[metrics[m].name] = std::move(statistics);
  }
  return j;
}

}  // namespace

nlohmann::json RunSummaryToJson(const engine::RunSummary& s, bool include_timing) {
  nlohmann::json j = {{"seed", s.seed},
                      {"collisions", s.collisions},
                      {"events", s.events},
                      {"robot_contacts", s.robot_contacts},
                      {"min_separation", FiniteAll(s.min_separation)},
                      {"path_length", s.path_length},
                      {"robot_min_gap", s.robot_min_gap},
                      {"swept_collisions", s.swept_collisions},
                      {"swept_robot_contacts", s.swept_robot_contacts},
                      {"heading_change", FiniteAll(s.heading_change)},
                      {"mean_squared_acceleration", s.mean_squared_acceleration},
                      {"total_collisions", s.total_collisions},
                      {"total_events", s.total_events},
                      {"robots_in_collision", s.robots_in_collision},
                      {"final_position_error", s.final_position_error},
                      {"obstacle_exit_iteration", s.obstacle_exit_iteration}};
  // Each task's own fields only: a navigation run has no coverage to complete.
  if (s.navigation) {
    j["arrival_iteration"] = s.arrival_iteration;
    j["all_arrived_iteration"] = s.all_arrived_iteration;
    j["path_ratio"] = FiniteAll(s.path_ratio);
  } else {
    j["final_objective"] = s.final_objective;
    j["coverage_complete"] = s.coverage_complete;
    j["completion_iteration"] = s.completion_iteration;
  }
  // The kinematics' own field: holonomic runs track exactly.
  if (!s.tracking_error.empty()) j["tracking_error"] = s.tracking_error;
  // The world limits' fields only where they were measured.
  if (!s.wall_contacts.empty()) {
    j["wall_contacts"] = s.wall_contacts;
    j["static_overlaps"] = s.static_overlaps;
    j["min_static_gap"] = FiniteAll(s.min_static_gap);
  }
  if (include_timing) {
    j["compute_seconds"] = s.compute_seconds;
    j["decision_seconds"] = s.decision_seconds;
  }
  return j;
}

nlohmann::json RunJson(const engine::RunSummary& summary, engine::Algorithm algorithm,
                       const engine::Scenario& scenario) {
  nlohmann::json j = RunSummaryToJson(summary, true);
  j["over_robots"] = OverRobotsJson(summary, scenario);
  j["algorithm"] = engine::AlgorithmName(algorithm);
  j["scenario"] = ScenarioToJson(scenario);
  return j;
}

}  // namespace mrcov::io
