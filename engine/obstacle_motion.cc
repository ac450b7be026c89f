// Stage 7: the obstacles' motion (docs/model.md, section 9). DecideObstacles computes every
// obstacle's position at k + 1 from the state at k, before the robots move, so that a model
// that reacts to the robots (the pursuer) sees x(k) as the robots' own decisions do;
// MoveObstacles commits the decisions after the robots' move. An obstacle of responsibility
// above 0 then takes ORCA's velocity against the robots instead (engine/obstacle_avoidance.h).

#include "engine/obstacle_motion.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "engine/model.h"
#include "engine/obstacle_avoidance.h"
#include "engine/robot_grid.h"
#include "engine/state.h"
#include "engine/step.h"
#include "kernels/polygon.h"

namespace mrcov::engine {
namespace {

// Where a model's step takes the obstacle, noise-free, and the velocity it moves at.
struct Proposal {
  double x = 0.0;
  double y = 0.0;
  double vx = 0.0;
  double vy = 0.0;
};

Proposal LineJitter(const ObstacleMotionState& s, Eigen::Index o, double t) {
  return {s.anchor_x[o] + s.velocity_x[o] * (t - s.anchor_time[o]),
          s.anchor_y[o] + s.velocity_y[o] * (t - s.anchor_time[o]), s.velocity_x[o],
          s.velocity_y[o]};
}

Proposal RandomWalk(const ObstacleMotionModel& m, ObstacleMotionState& s, Eigen::Index o,
                    double dt) {
  double vx = s.velocity_x[o];
  double vy = s.velocity_y[o];
  const double step = m.walk_step_std[o];
  if (step > 0.0) {
    vx += step * s.rng[static_cast<size_t>(o)].Normal();
    vy += step * s.rng[static_cast<size_t>(o)].Normal();
  }
  const double speed = std::hypot(vx, vy);
  if (speed > m.walk_speed_max[o]) {
    vx *= m.walk_speed_max[o] / speed;
    vy *= m.walk_speed_max[o] / speed;
  }
  return {s.reference_x[o] + vx * dt, s.reference_y[o] + vy * dt, vx, vy};
}

// Eqs. 3.16-3.18 with the turn rate r drawn uniform in [-r_max, r_max] each iteration.
Proposal Unicycle(const ObstacleMotionModel& m, ObstacleMotionState& s, Eigen::Index o, double dt) {
  const double rate = (2.0 * s.rng[static_cast<size_t>(o)].Uniform() - 1.0) * m.turn_rate_max[o];
  s.heading[o] += rate * dt;
  const double vx = m.speed[o] * std::cos(s.heading[o]);
  const double vy = m.speed[o] * std::sin(s.heading[o]);
  return {s.reference_x[o] + vx * dt, s.reference_y[o] + vy * dt, vx, vy};
}

Proposal Straight(const ObstacleMotionState& s, Eigen::Index o, double dt) {
  return {s.reference_x[o] + s.velocity_x[o] * dt, s.reference_y[o] + s.velocity_y[o] * dt,
          s.velocity_x[o], s.velocity_y[o]};
}

// Towards the robot of x(k) nearest to it (the lowest index among equals), at most onto it.
Proposal Pursuer(const ObstacleMotionModel& m, const Model& model, const State& state,
                 Eigen::Index o) {
  const double px = state.obstacle_motion.reference_x[o];
  const double py = state.obstacle_motion.reference_y[o];
  Eigen::Index nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    const double d2 = (state.x[i] - px) * (state.x[i] - px) + (state.y[i] - py) * (state.y[i] - py);
    if (d2 < best) {
      best = d2;
      nearest = i;
    }
  }
  const double dx = state.x[nearest] - px;
  const double dy = state.y[nearest] - py;
  const double distance = std::sqrt(best);
  const double step = std::min(m.speed[o] * model.dt, distance);
  const double scale = distance > 0.0 ? step / distance : 0.0;
  return {px + dx * scale, py + dy * scale, dx * scale / model.dt, dy * scale / model.dt};
}

// Along the closed path at its speed, through as many corners as the step reaches.
Proposal Waypoints(const ObstacleMotionModel& m, ObstacleMotionState& s, Eigen::Index o,
                   double dt) {
  const int begin = m.waypoint_begin[o];
  const int count = m.waypoint_begin[o + 1] - begin;
  double x = s.reference_x[o];
  double y = s.reference_y[o];
  double left = m.speed[o] * dt;
  bool lapped = false;
  // After the first corner at most one lap remains: count + 1 segments, and the first.
  for (int segment = 0; segment < count + 2 && left > 0.0; ++segment) {
    const double tx = m.waypoint_x[begin + s.waypoint[o]];
    const double ty = m.waypoint_y[begin + s.waypoint[o]];
    const double d = std::hypot(tx - x, ty - y);
    if (d > left) {
      x += (tx - x) * left / d;
      y += (ty - y) * left / d;
      break;
    }
    x = tx;
    y = ty;
    left -= d;
    s.waypoint[o] = (s.waypoint[o] + 1) % count;
    if (!lapped) {
      // Whole laps from a corner come back to it.
      lapped = true;
      left = std::fmod(left, m.loop_length[o]);
    }
  }
  return {x, y, (x - s.reference_x[o]) / dt, (y - s.reference_y[o]) / dt};
}

// Reflects the step from (ax, ay), inside the bound, to (p.x, p.y) off each edge it crosses,
// first crossed first, and its velocity with it.
void Reflect(const kernels::ConvexPolygon& bound, double ax, double ay, Proposal& p) {
  for (int pass = 0; pass < 4 && !kernels::Contains(bound, p.x, p.y); ++pass) {
    Eigen::Index edge = -1;
    double first = std::numeric_limits<double>::infinity();
    for (Eigen::Index e = 0; e < bound.offset.size(); ++e) {
      const double db = bound.normal_x[e] * p.x + bound.normal_y[e] * p.y - bound.offset[e];
      if (db >= 0.0) continue;
      const double da = bound.normal_x[e] * ax + bound.normal_y[e] * ay - bound.offset[e];
      const double s = da > 0.0 ? da / (da - db) : 0.0;
      if (s < first) {
        first = s;
        edge = e;
      }
    }
    if (edge < 0) break;
    const double nx = bound.normal_x[edge];
    const double ny = bound.normal_y[edge];
    const double cx = ax + first * (p.x - ax);
    const double cy = ay + first * (p.y - ay);
    const double depth = nx * p.x + ny * p.y - bound.offset[edge];
    p.x -= 2.0 * depth * nx;
    p.y -= 2.0 * depth * ny;
    const double along = nx * p.vx + ny * p.vy;
    p.vx -= 2.0 * along * nx;
    p.vy -= 2.0 * along * ny;
    ax = cx;
    ay = cy;
  }
  kernels::ProjectInto(bound, p.x, p.y);  // a corner's rounding, or a step longer than the bound
}

// A reactive obstacle's avoided step in place of its model's: only where it goes changes. Its
// model's own state (the walk's velocity, the unicycle's heading, the corner the waypoints head
// for) keeps the course the model set, and the model's next step starts from the avoided point;
// line_jitter's nominal line starts again there, as after a bounce.
void AvoidRobots(const Model& model, const State& state, Scratch& scratch,
                 const kernels::RobotIndex* robots, Eigen::Index o, ObstacleMotion motion, double t,
                 ObstacleMotionState& s, Proposal& p) {
  const kernels::Vec2d preferred{(p.x - s.reference_x[o]) / model.dt,
                                 (p.y - s.reference_y[o]) / model.dt};
  kernels::Vec2d chosen;
  if (!ObstacleAvoidsRobots(model, state, scratch, robots, o, preferred, chosen)) return;
  p.x = s.reference_x[o] + chosen.x * model.dt;
  p.y = s.reference_y[o] + chosen.y * model.dt;
  if (motion == ObstacleMotion::kLineJitter) {
    s.anchor_x[o] = p.x;
    s.anchor_y[o] = p.y;
    s.anchor_time[o] = t;
  }
}

// The rectangle is a torus: leaving one edge re-enters at the opposite one.
void Wrap(const ObstacleMotionModel& m, Proposal& p) {
  p.x = m.box_x0 + std::fmod(p.x - m.box_x0, m.box_width);
  if (p.x < m.box_x0) p.x += m.box_width;
  p.y = m.box_y0 + std::fmod(p.y - m.box_y0, m.box_height);
  if (p.y < m.box_y0) p.y += m.box_height;
}

}  // namespace

void DecideObstacles(const Model& model, State& state, Scratch& scratch) {
  const ObstacleMotionModel& m = model.obstacle_motion;
  ObstacleMotionState& s = state.obstacle_motion;
  const double t = (state.k + 1) * model.dt;
  // The robots' grid over x(k) for the reactive obstacles' search, built at their first need.
  const kernels::RobotIndex* robots = nullptr;
  auto robots_at_k = [&]() -> const kernels::RobotIndex* {
    if (robots == nullptr && model.index_neighbours) robots = &IndexRobots(model, state, scratch);
    return robots;
  };
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    s.next_x[o] = state.obstacle_x[o];
    s.next_y[o] = state.obstacle_y[o];
    s.next_reference_x[o] = s.reference_x[o];
    s.next_reference_y[o] = s.reference_y[o];
    s.next_active[o] = state.obstacle_active[o];
    s.next_applied_velocity_x[o] = s.applied_velocity_x[o];
    s.next_applied_velocity_y[o] = s.applied_velocity_y[o];
    if (!state.obstacle_active[o]) continue;
    const ObstacleMotion motion = m.motion[static_cast<size_t>(o)];
    Proposal p;
    switch (motion) {
      case ObstacleMotion::kLineJitter:
        p = LineJitter(s, o, t);
        break;
      case ObstacleMotion::kRandomWalk:
        p = RandomWalk(m, s, o, model.dt);
        break;
      case ObstacleMotion::kUnicycle:
        p = Unicycle(m, s, o, model.dt);
        break;
      case ObstacleMotion::kBounce:
        p = Straight(s, o, model.dt);
        break;
      case ObstacleMotion::kPursuer:
        p = Pursuer(m, model, state, o);
        break;
      case ObstacleMotion::kWaypoints:
        p = Waypoints(m, s, o, model.dt);
        break;
    }
    if (model.obstacle_responsibility[o] > 0.0) {
      AvoidRobots(model, state, scratch, robots_at_k(), o, motion, t, s, p);
    }
    // The step as taken, before a wrap carries it across the torus.
    double taken_x = p.x;
    double taken_y = p.y;
    if (!kernels::Contains(model.bound, p.x, p.y)) {
      switch (m.at_bound[static_cast<size_t>(o)]) {
        case ObstacleAtBound::kStop:
          // It stays where it is, at p(k), and is no longer a threat.
          s.next_active[o] = false;
          continue;
        case ObstacleAtBound::kLeave:
          s.next_active[o] = false;
          break;
        case ObstacleAtBound::kBounce:
          Reflect(model.bound, s.reference_x[o], s.reference_y[o], p);
          taken_x = p.x;
          taken_y = p.y;
          break;
        case ObstacleAtBound::kWrap:
          Wrap(m, p);
          break;
      }
      if (motion == ObstacleMotion::kLineJitter && s.next_active[o]) {
        // The nominal line starts again from where the bound sent it.
        s.anchor_x[o] = p.x;
        s.anchor_y[o] = p.y;
        s.anchor_time[o] = t;
      }
      if (motion == ObstacleMotion::kUnicycle) s.heading[o] = std::atan2(p.vy, p.vx);
    }
    s.velocity_x[o] = p.vx;
    s.velocity_y[o] = p.vy;
    s.next_applied_velocity_x[o] = (taken_x - s.reference_x[o]) / model.dt;
    s.next_applied_velocity_y[o] = (taken_y - s.reference_y[o]) / model.dt;
    s.next_reference_x[o] = p.x;
    s.next_reference_y[o] = p.y;
    double nx = 0.0;
    double ny = 0.0;
    const double noise = model.obstacle_noise[o];
    if (motion == ObstacleMotion::kLineJitter && noise > 0.0) {
      nx = noise * s.rng[static_cast<size_t>(o)].Normal();
      ny = noise * s.rng[static_cast<size_t>(o)].Normal();
    }
    s.next_x[o] = p.x + nx;
    s.next_y[o] = p.y + ny;
  }
}

void MoveObstacles(const Model& model, State& state) {
  ObstacleMotionState& s = state.obstacle_motion;
  state.previous_obstacle_x = state.obstacle_x;
  state.previous_obstacle_y = state.obstacle_y;
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    if (!state.obstacle_active[o]) continue;
    state.obstacle_x[o] = s.next_x[o];
    state.obstacle_y[o] = s.next_y[o];
    s.reference_x[o] = s.next_reference_x[o];
    s.reference_y[o] = s.next_reference_y[o];
    s.applied_velocity_x[o] = s.next_applied_velocity_x[o];
    s.applied_velocity_y[o] = s.next_applied_velocity_y[o];
    if (!s.next_active[o]) {
      state.obstacle_active[o] = false;
      state.obstacle_exit_iteration[o] = state.k + 1;
    }
  }
}

ObstacleMotionModel CompileObstacleMotion(const Scenario& scenario) {
  ObstacleMotionModel m;
  const auto n = static_cast<Eigen::Index>(scenario.obstacles.size());
  for (Eigen::ArrayXd* a :
       {&m.speed, &m.walk_step_std, &m.walk_speed_max, &m.turn_rate_max, &m.loop_length}) {
    a->resize(n);
  }
  m.waypoint_begin.resize(n + 1);
  Eigen::Index total = 0;
  for (const ObstacleDef& d : scenario.obstacles)
    total += static_cast<Eigen::Index>(d.waypoints.size());
  m.waypoint_x.resize(total);
  m.waypoint_y.resize(total);
  Eigen::Index at = 0;
  for (Eigen::Index o = 0; o < n; ++o) {
    const ObstacleDef& d = scenario.obstacles[static_cast<size_t>(o)];
    m.motion.push_back(d.motion);
    // The bounce motion is the straight line that always reflects.
    m.at_bound.push_back(d.motion == ObstacleMotion::kBounce ? ObstacleAtBound::kBounce
                                                             : d.at_bound);
    m.speed[o] = std::hypot(d.velocity[0], d.velocity[1]);
    m.walk_step_std[o] = d.random_walk.step_std;
    m.walk_speed_max[o] = d.random_walk.speed_max;
    m.turn_rate_max[o] = d.unicycle.turn_rate_max;
    m.waypoint_begin[o] = static_cast<int>(at);
    double length = 0.0;
    const size_t count = d.waypoints.size();
    for (size_t w = 0; w < count; ++w) {
      m.waypoint_x[at] = d.waypoints[w][0];
      m.waypoint_y[at] = d.waypoints[w][1];
      ++at;
      const Vec2& next = d.waypoints[(w + 1) % count];
      length += std::hypot(next[0] - d.waypoints[w][0], next[1] - d.waypoints[w][1]);
    }
    m.loop_length[o] = length;
  }
  m.waypoint_begin[n] = static_cast<int>(at);
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = x0;
  double x1 = -x0;
  double y1 = -x0;
  for (const Vec2& v : scenario.bound) {
    x0 = std::min(x0, v[0]);
    y0 = std::min(y0, v[1]);
    x1 = std::max(x1, v[0]);
    y1 = std::max(y1, v[1]);
  }
  m.box_x0 = x0;
  m.box_y0 = y0;
  m.box_width = x1 - x0;
  m.box_height = y1 - y0;
  return m;
}

ObstacleMotionState MakeObstacleMotionState(const Model& model, uint64_t seed) {
  ObstacleMotionState s;
  const Eigen::Index n = model.n_obstacles;
  for (Eigen::ArrayXd* a : {&s.reference_x, &s.reference_y, &s.anchor_x, &s.anchor_y,
                            &s.anchor_time, &s.velocity_x, &s.velocity_y, &s.heading, &s.next_x,
                            &s.next_y, &s.next_reference_x, &s.next_reference_y}) {
    a->resize(n);
  }
  for (Eigen::ArrayXd* a : {&s.applied_velocity_x, &s.applied_velocity_y,
                            &s.next_applied_velocity_x, &s.next_applied_velocity_y}) {
    a->resize(n);
  }
  s.waypoint.setZero(n);
  s.next_active.setConstant(n, true);
  s.rng.reserve(static_cast<size_t>(n));
  for (Eigen::Index o = 0; o < n; ++o) {
    s.rng.push_back(ObstacleRng(seed, static_cast<uint64_t>(o)));
    const double x = model.obstacle_start_x[o];
    const double y = model.obstacle_start_y[o];
    s.reference_x[o] = s.anchor_x[o] = s.next_x[o] = s.next_reference_x[o] = x;
    s.reference_y[o] = s.anchor_y[o] = s.next_y[o] = s.next_reference_y[o] = y;
    s.anchor_time[o] = 0.0;
    s.velocity_x[o] = model.obstacle_velocity_x[o];
    s.velocity_y[o] = model.obstacle_velocity_y[o];
    s.heading[o] = std::atan2(s.velocity_y[o], s.velocity_x[o]);
    s.applied_velocity_x[o] = s.next_applied_velocity_x[o] = s.velocity_x[o];
    s.applied_velocity_y[o] = s.next_applied_velocity_y[o] = s.velocity_y[o];
  }
  return s;
}

}  // namespace mrcov::engine
