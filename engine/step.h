#pragma once
// One iteration k -> k + 1 of MODEL.md §4, as its named stages.

#include <array>

#include "engine/model.h"
#include "engine/state.h"

namespace mrcov::engine {

enum class Stage { kSense, kPartition, kPreferred, kPatrol, kAvoid, kMove, kObstacle, kMeasure };
inline constexpr int kStageCount = 8;

// Seconds spent in each stage, summed over the steps that were given this profile.
struct StageProfile {
  std::array<double, kStageCount> seconds{};
  long steps = 0;
};

// 1. Robots observe each obstacle and estimate its velocity.
void Sense(const Model& model, State& state);
// 2. Voronoi partition of x(k) and the goals C_i (eqs. 3.2-3.4), with H and the position error;
// navigation: the fixed goals, the mean distance to them and who has arrived.
void PartitionAndGoals(const Model& model, State& state, Scratch& scratch);
// 3. u* = gain (C_i - x_i) / dt, clipped to v_max; navigation: the vector to the goal clipped
// to the preferred speed.
void PreferredVelocity(const Model& model, State& state, Scratch& scratch);
// 4. Robots near their goals circle them while an obstacle is active (patrol.enabled).
void Patrol(const Model& model, State& state, Scratch& scratch);
// 5. The avoidance method (avoidance.method; engine/avoidance.h) turns u* into the velocity.
void Avoid(const Model& model, State& state, Scratch& scratch);
// 6. The kinematics (robots.kinematics; engine/kinematics.h) turn the chosen velocity into the
// applied u, then x(k + 1) = x(k) + u dt, projected into the bound.
void Move(const Model& model, State& state, Scratch& scratch);

// With model.world_limits: moves (x, y), a robot's new position already inside the bound, back
// inside the world's limits (the bound, shrunk by the robot's radius with keep_body_inside, and
// out of every static obstacle, grown by it): projected into the bound and pushed out of each
// obstacle, twice over, then stopped where the move from (from_x, from_y) first enters an
// obstacle it would pass through. Where that still leaves it outside (a pocket between obstacles),
// the robot stays at (from_x, from_y), which is inside.
void ConfineMove(const Model& model, double from_x, double from_y, double& x, double& y);
// 7. Obstacles move by their motion models (engine/obstacle_motion.cc): each one's step is
// decided from the state at k, the robots' x(k) among it, before the robots move (an obstacle
// of responsibility above 0 avoids the robots, with scratch's orca buffers) ...
void DecideObstacles(const Model& model, State& state, Scratch& scratch);
// ... and committed after them, with the exits it decided.
void MoveObstacles(const Model& model, State& state);
// 8. Collisions, separations and path lengths at k + 1.
void Measure(const Model& model, State& state, Scratch& scratch);

// The whole iteration: preferred velocity, patrol, avoid, move, obstacles, then sense, measure
// and partition at k + 1. The observations and partition of x(k + 1) are what the next step
// starts from, so each step senses once and partitions once; a run senses and partitions once
// before its first step.
void Step(const Model& model, State& state, Scratch& scratch, StageProfile* profile = nullptr);

}  // namespace mrcov::engine
