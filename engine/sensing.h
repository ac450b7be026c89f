#pragma once
// Stage 1's parts beyond the report's shared observation (docs/model.md, section 10): what a
// robot can sense (range and field of view), the observations each robot makes of its own,
// and the velocity estimators over an obstacle track.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "engine/model.h"
#include "engine/state.h"

namespace mrcov::engine {

// What robot i can sense now: a threat whose centre is d = p_B - x_i away is seen when
// |d| <= range and d is within half the field of view of the robot's heading. Built once per
// robot and decision; with unlimited sight (model.limited_sight false) nobody asks it.
struct Sight {
  double range2 = 0.0;
  bool limited_field_of_view = false;
  double heading_x = 1.0;  // unit vector along the heading
  double heading_y = 0.0;
  double cos_half = -1.0;

  bool Sees(double dx, double dy) const {
    const double d2 = dx * dx + dy * dy;
    if (!(d2 <= range2)) return false;
    // A threat at the robot's own centre has no direction: it is seen.
    return !limited_field_of_view || heading_x * dx + heading_y * dy >= cos_half * std::sqrt(d2);
  }
};

Sight SightOf(const Model& model, const State& state, Eigen::Index i);

// Whether robot i senses an active obstacle (patrol.requires_sight).
bool SeesActiveObstacle(const Model& model, const State& state, Eigen::Index i);

// The observer word of the shared observation in the kObstacleObservation stream: no robot's.
inline constexpr uint64_t kSharedObserver = ~uint64_t{0};

// Per-robot observation: robot i's observation of each obstacle o, its true position plus its
// own noise (observer model.observer_word[i]), into track column i * n_obstacles + o of the
// history row `newest`.
void ObservePerRobot(const Model& model, State& state, int newest);

// The velocity of track t estimated from its observations (sensing.velocity_estimator) after
// `observations` of them, the newest at history row `newest`; then the velocity noise of its
// observer at this iteration.
void EstimateVelocity(const Model& model, State& state, Eigen::Index t, int newest,
                      int observations);

}  // namespace mrcov::engine
