// Stage 5: avoidance (MODEL.md §4 step 5). The switch on the method, and the threat-gathering
// stage the methods share.

#include "engine/avoidance.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "engine/obstacle_grid.h"
#include "engine/rng.h"
#include "engine/robot_grid.h"
#include "engine/sensing.h"
#include "engine/step.h"
#include "kernels/robot_index.h"
#include "kernels/robot_index_rings.h"

namespace mrcov::engine {
namespace {

// The part of a pairwise avoidance a robot of responsibility `own` takes against a partner of
// responsibility `other`: own / (own + other), 0 when it takes none.
double Share(double own, double other) { return own > 0.0 ? own / (own + other) : 0.0; }

// Robot i's static threats, from scratch.threat_* entry `count` on, at rest and avoided by the
// robot alone: each disc as itself, each polygon as the nearest point of its surface (its
// nearest threat; the candidates' ends are tested against the whole polygon by the sampled
// methods, and orca bounds it by its supporting line), both when their surface is within
// `range`.
void AddStaticThreats(const Model& model, const State& state, Scratch& scratch, Eigen::Index i,
                      double range, Eigen::Index& count, ThreatCounts& counts) {
  const StaticObstacles& obstacles = model.static_obstacles;
  const double x = state.x[i];
  const double y = state.y[i];
  auto add = [&](double rx, double ry, double radius) {
    scratch.threat_rel_x[count] = rx;
    scratch.threat_rel_y[count] = ry;
    scratch.threat_vel_x[count] = 0.0;
    scratch.threat_vel_y[count] = 0.0;
    scratch.threat_radius[count] = radius;
    scratch.threat_share[count] = 1.0;
    ++count;
    ++counts.static_obstacles;
  };
  for (Eigen::Index d = 0; d < obstacles.disc_x.size(); ++d) {
    const double rx = obstacles.disc_x[d] - x;
    const double ry = obstacles.disc_y[d] - y;
    if (std::hypot(rx, ry) - obstacles.disc_radius[d] >= range) continue;
    add(rx, ry, model.robot_radius[i] + obstacles.disc_radius[d] + model.clearance);
  }
  for (const kernels::ConvexPolygon& polygon : obstacles.polygons) {
    const SurfacePoint p = NearestOnPolygon(polygon, x, y);
    if (p.distance >= range) continue;
    add(p.x - x, p.y - y, model.robot_radius[i] + model.clearance);
    ++counts.static_polygons;
  }
}

}  // namespace

ThreatCounts GatherThreats(const Model& model, const State& state, Scratch& scratch, Eigen::Index i,
                           double range, Eigen::Index max_robots, RobotOrder order) {
  const double range2 = range * range;
  const double own = model.robot_responsibility[i];
  Eigen::Index count = 0;
  auto add = [&](double rx, double ry, double vx, double vy, double radius, double share) {
    if (rx * rx + ry * ry >= range2) return;
    scratch.threat_rel_x[count] = rx;
    scratch.threat_rel_y[count] = ry;
    scratch.threat_vel_x[count] = vx;
    scratch.threat_vel_y[count] = vy;
    scratch.threat_radius[count] = radius;
    scratch.threat_share[count] = share;
    ++count;
  };
  // Sensing: what robot i cannot see is no threat to it (true centres decide, the noise is on
  // what it measures), and its own track of each obstacle when it observes them itself.
  const bool limited = model.limited_sight;
  const Sight sight = limited ? SightOf(model, state, i) : Sight{};
  const Eigen::Index first_track =
      model.obstacle_observation == ObstacleObservation::kPerRobot ? i * model.n_obstacles : 0;
  auto add_obstacle = [&](Eigen::Index o) {
    if (limited &&
        !sight.Sees(state.obstacle_x[o] - state.x[i], state.obstacle_y[o] - state.y[i])) {
      return;
    }
    const Eigen::Index t = first_track + o;
    add(state.observed_x[t] - state.x[i], state.observed_y[t] - state.y[i],
        state.estimated_velocity_x[t], state.estimated_velocity_y[t],
        model.robot_radius[i] + model.obstacle_radius[o] + model.clearance,
        Share(own, model.obstacle_responsibility[o]));
  };
  if (scratch.obstacle_grid_holds == ObstacleGridHolds::kObservations) {
    // The active obstacles observed within range, in index order: the loop's, by add's test.
    const Eigen::Index near = kernels::Neighbours(scratch.obstacle_index, state.x[i], state.y[i],
                                                  range, -1, scratch.near_obstacle);
    for (Eigen::Index k = 0; k < near; ++k) {
      add_obstacle(scratch.indexed_obstacle[scratch.near_obstacle[k]]);
    }
  } else {
    for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
      if (state.obstacle_active[o]) add_obstacle(o);
    }
  }
  ThreatCounts counts;
  if (!model.static_obstacles.empty())
    AddStaticThreats(model, state, scratch, i, range, count, counts);
  counts.obstacles = count;
  const bool noisy = model.robot_position_noise > 0.0 || model.robot_velocity_noise > 0.0;
  // Robot j as robot i observes it: position and velocity.
  struct Seen {
    double x, y, vx, vy;
  };
  auto observe = [&](Eigen::Index j) {
    Seen seen{state.x[j], state.y[j], state.velocity_x[j], state.velocity_y[j]};
    if (noisy) {
      // Robot i's own observation of robot j at this iteration.
      auto normal = [&](uint64_t component) {
        return CounterNormal(state.seed, Stream::kRobotObservation, static_cast<uint64_t>(state.k),
                             static_cast<uint64_t>(i), static_cast<uint64_t>(j), component);
      };
      seen.x += model.robot_position_noise * normal(0);
      seen.y += model.robot_position_noise * normal(1);
      seen.vx += model.robot_velocity_noise * normal(2);
      seen.vy += model.robot_velocity_noise * normal(3);
    }
    return seen;
  };
  auto add_robot = [&](Eigen::Index j) {
    const Seen seen = observe(j);
    add(seen.x - state.x[i], seen.y - state.y[i], seen.vx, seen.vy,
        model.robot_radius[i] + model.robot_radius[j] + model.clearance,
        Share(own, model.robot_responsibility[j]));
  };
  // Every robot that may be a threat: on the grid those within range, in index order or, when
  // the caller orders them itself, in any.
  auto visit_robots = [&](bool any_order, auto&& visit) {
    if (model.index_neighbours) {
      const Eigen::Index near =
          any_order ? kernels::NeighboursInAnyOrder(scratch.robot_index, state.x[i], state.y[i],
                                                    range, i, scratch.neighbour)
                    : kernels::Neighbours(scratch.robot_index, state.x[i], state.y[i], range, i,
                                          scratch.neighbour);
      for (Eigen::Index k = 0; k < near; ++k) visit(scratch.neighbour[k]);
    } else {
      for (Eigen::Index j = 0; j < model.n_robots; ++j) {
        if (j != i) visit(j);
      }
    }
  };
  auto sees = [&](Eigen::Index j) {
    return !limited || sight.Sees(state.x[j] - state.x[i], state.y[j] - state.y[i]);
  };
  if (model.robots_are_threats && max_robots <= 0) {
    visit_robots(false, [&](Eigen::Index j) {
      if (sees(j)) add_robot(j);
    });
  } else if (model.robots_are_threats) {
    // The nearest max_robots by observed distance, ties to the lower index, chosen before their
    // threats are written: what add_robot would keep, by add's own range test.
    NearestRobots nearest(scratch.nearest_robots, static_cast<size_t>(max_robots));
    auto offer = [&](Eigen::Index j) {
      if (!sees(j)) return;
      const Seen seen = observe(j);
      const double rx = seen.x - state.x[i];
      const double ry = seen.y - state.y[i];
      const double d2 = rx * rx + ry * ry;
      if (d2 < range2) nearest.Offer(d2, j);
    };
    if (model.index_neighbours && !noisy) {
      // Observed where they are, the robots nearest first on the grid, until none left could
      // be kept: beyond the range, or farther than the farthest of a full list. The grid's
      // copies of their positions are the state's, so the tests are offer's.
      const double xi = state.x[i];
      const double yi = state.y[i];
      // The scalars by value: a store into the list could alias them by type, and would make
      // the compiler load them again for every robot visited.
      kernels::VisitInRings(
          scratch.robot_index, xi, yi,
          [&nearest, &sight, i, xi, yi, range2, limited](Eigen::Index j, double xj, double yj) {
            const double rx = xj - xi;
            const double ry = yj - yi;
            if (j == i || (limited && !sight.Sees(rx, ry))) return;
            const double d2 = rx * rx + ry * ry;
            if (d2 < range2) nearest.Offer(d2, j);
          },
          [&](double lower2) { return lower2 >= range2 || nearest.TurnsAwayFrom(lower2); });
    } else {
      visit_robots(true, offer);
    }
    for (const auto& [d2, j] : nearest.Finish(order)) add_robot(j);
  }
  counts.robots = count - counts.obstacles;
  return counts;
}

void IndexThreats(const Model& model, const State& state, Scratch& scratch, double range) {
  if (model.robots_are_threats && model.index_neighbours) IndexRobots(model, state, scratch);
  if (!model.index_obstacles) {
    scratch.obstacle_grid_holds = ObstacleGridHolds::kNothing;
    return;
  }
  // The grid needs finite coordinates; add's test would keep a NaN, so then the loop takes
  // every obstacle.
  IndexObstacles(
      model, scratch, state.observed_x, state.observed_y,
      [&](Eigen::Index o) { return state.obstacle_active[o]; }, range,
      ObstacleGridHolds::kObservations);
}

void Avoid(const Model& model, State& state, Scratch& scratch) {
  scratch.next_velocity_x = scratch.preferred_x;
  scratch.next_velocity_y = scratch.preferred_y;
  switch (model.avoidance) {
    case AvoidanceMethod::kNone:
      return;
    case AvoidanceMethod::kVelocityObstacle:
    case AvoidanceMethod::kReciprocal:
    case AvoidanceMethod::kHybridReciprocal:
      AvoidSampled(model, state, scratch);
      return;
    case AvoidanceMethod::kOptimalReciprocal:
      AvoidOrca(model, state, scratch);
      return;
    case AvoidanceMethod::kArtificialPotentialField:
      AvoidPotentialField(model, state, scratch);
      return;
  }
}

}  // namespace mrcov::engine
