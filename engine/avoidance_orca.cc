// Stage 5 for orca: Optimal Reciprocal Collision Avoidance with the semantics of RVO2's
// computeNewVelocity (kernels/orca.h). Each robot builds one half-plane per moving obstacle
// and per robot among its max_neighbors nearest within neighbor_dist (horizon time_horizon for
// both: a moving obstacle is an agent with a velocity, as RVO2 would simulate it), robots nearest
// first as RVO2 orders them, one per static disc and per static polygon, or one per edge of a
// polygon facing it with polygon_lines "rvo2" (horizon time_horizon_obst, RVO2's obstacles),
// and takes the velocity of the linear program. The bound's edges come first and are held when
// the program is infeasible (RVO2's obstacle lines); the obstacles' lines are ordinary lines,
// relaxed with the robots' when they cannot all be met (an obstacle of responsibility above 0
// avoids back, by its own ORCA in engine/obstacle_avoidance.cc).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "engine/avoidance.h"
#include "kernels/orca.h"
#include "kernels/orca_obstacle.h"
#include "kernels/polygon.h"
#include "kernels/robot_index.h"

namespace mrcov::engine {
namespace {

// The robot's threats, as GatherThreats wrote them, for its agent lines.
kernels::AgentNeighbours Threats(const Scratch& scratch) {
  return {scratch.threat_rel_x.data(), scratch.threat_rel_y.data(),  scratch.threat_vel_x.data(),
          scratch.threat_vel_y.data(), scratch.threat_radius.data(), scratch.threat_share.data()};
}

// The bound's edges that robot i could cross within one step, as half-planes that keep its
// centre inside (n . (x + v dt) >= offset, n the inward normal): RVO2 users model walls as
// obstacle polygons; without them ORCA would steer through the wall, and the projection back
// into the bound would slide the robot along it into whatever it was avoiding.
void AddBoundLines(const Model& model, const State& state, Eigen::Index i, Scratch& scratch) {
  const kernels::ConvexPolygon& bound = model.bound;
  const double reach = model.speed_max * model.dt;
  for (Eigen::Index e = 0; e < bound.normal_x.size(); ++e) {
    const double nx = bound.normal_x[e];
    const double ny = bound.normal_y[e];
    const double distance = nx * state.x[i] + ny * state.y[i] - bound.offset[e];
    if (distance > reach) continue;  // no velocity within v_max gets there in one step
    const double limit = std::max(distance, 0.0) / model.dt;
    scratch.orca_lines.push_back({{-limit * nx, -limit * ny}, {ny, -nx}});
  }
}

// A convex polygon by its supporting line at the surface point nearest the robot: the polygon
// lies wholly beyond that line, so a velocity that keeps the robot r + clearance short of the
// line for time_horizon_obst (one step when it is nearer already) keeps it out of the polygon.
// The line is RVO2's obstacle line without its legs: it forbids more than the polygon's
// truncated cone near its corners, never less. Threats [polygons, end) are the polygons'.
void AddSupportingLines(const Model& model, Scratch& scratch, Eigen::Index polygons,
                        Eigen::Index end) {
  for (Eigen::Index t = polygons; t < end; ++t) {
    const double px = scratch.threat_rel_x[t];
    const double py = scratch.threat_rel_y[t];
    const double distance = std::hypot(px, py);
    if (!(distance > 0.0)) continue;  // on the surface: Move keeps the centre out
    // n, the unit normal out of the polygon towards the robot: n . v >= (R - d) / tau.
    const double nx = -px / distance;
    const double ny = -py / distance;
    const double reach = scratch.threat_radius[t];
    const double tau = distance > reach ? model.orca.time_horizon_obst : model.dt;
    const double limit = (reach - distance) / tau;
    scratch.orca_lines.push_back({{limit * nx, limit * ny}, {ny, -nx}});
  }
}

// Every convex polygon by RVO2's obstacle lines (kernels/orca_obstacle.h): one per edge that
// faces the robot within its obstacle range, unless the lines before it already cover the
// edge, so that together they forbid the polygon's truncated cone and no more. The range is
// RVO2's, time_horizon_obst v_max + r + clearance, within neighbor_dist of the robot as every
// threat is.
void AddPolygonObstacleLines(const Model& model, const State& state, Scratch& scratch,
                             Eigen::Index i) {
  const double reach = model.robot_radius[i] + model.clearance;
  const double range =
      std::min(model.orca.neighbor_dist, model.orca.time_horizon_obst * model.speed_max + reach);
  const kernels::ObstacleAgent agent{
      {state.x[i], state.y[i]}, {state.velocity_x[i], state.velocity_y[i]}, reach};
  const size_t first_line = scratch.orca_lines.size();
  for (const kernels::ConvexPolygon& polygon : model.static_obstacles.polygons) {
    kernels::AppendPolygonObstacleLines(polygon, agent, model.orca.time_horizon_obst, range,
                                        first_line, scratch.orca_lines);
  }
}

// The static obstacles' half-planes, held like the bound's: a disc as an agent at rest that
// does not avoid back (its threat's share is 1), and each convex polygon as
// model.orca.polygon_lines chooses.
void AddStaticLines(const Model& model, const State& state, Scratch& scratch, Eigen::Index i,
                    const ThreatCounts& threats) {
  const Eigen::Index first = threats.obstacles - threats.static_obstacles;
  const Eigen::Index polygons = threats.obstacles - threats.static_polygons;
  kernels::AppendAgentLines(Threats(scratch), first, polygons,
                            {state.velocity_x[i], state.velocity_y[i]},
                            model.orca.time_horizon_obst, model.dt, scratch.orca_lines);
  switch (model.orca.polygon_lines) {
    case OrcaPolygonLines::kSupporting:
      AddSupportingLines(model, scratch, polygons, threats.obstacles);
      return;
    case OrcaPolygonLines::kRvo2:
      AddPolygonObstacleLines(model, state, scratch, i);
      return;
  }
}

}  // namespace

void AvoidOrca(const Model& model, State& state, Scratch& scratch) {
  const OrcaDef& orca = model.orca;
  IndexThreats(model, state, scratch, orca.neighbor_dist);
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    const ThreatCounts threats = GatherThreats(model, state, scratch, i, orca.neighbor_dist,
                                               orca.max_neighbors, RobotOrder::kNearestFirst);
    scratch.orca_lines.clear();
    AddBoundLines(model, state, i, scratch);
    const int bound_lines = static_cast<int>(scratch.orca_lines.size());
    AddStaticLines(model, state, scratch, i, threats);
    const int fixed_lines = static_cast<int>(scratch.orca_lines.size());
    // The moving obstacles, then the max_neighbors nearest robots, nearest first (ties in index
    // order), each that avoids with a share above 0.
    const kernels::AgentNeighbours neighbours = Threats(scratch);
    const kernels::Vec2d velocity{state.velocity_x[i], state.velocity_y[i]};
    kernels::AppendAgentLines(neighbours, 0, threats.obstacles - threats.static_obstacles, velocity,
                              orca.time_horizon, model.dt, scratch.orca_lines);
    kernels::AppendAgentLines(neighbours, threats.obstacles, threats.obstacles + threats.robots,
                              velocity, orca.time_horizon, model.dt, scratch.orca_lines);
    if (scratch.orca_lines.size() == static_cast<size_t>(bound_lines)) continue;
    const kernels::Vec2d chosen = kernels::SolveOrca(
        scratch.orca_lines, fixed_lines, model.speed_max,
        {scratch.preferred_x[i], scratch.preferred_y[i]}, scratch.orca_projected);
    scratch.next_velocity_x[i] = chosen.x;
    scratch.next_velocity_y[i] = chosen.y;
  }
}

}  // namespace mrcov::engine
