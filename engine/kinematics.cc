// Stage 6's kinematics: the unicycle's tracking controller and its one-step reachable set.

#include "engine/kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mrcov::engine {
namespace {

// Below this speed a velocity has no direction (the smoothness metrics' threshold too).
double StillSpeed(const Model& model) { return 1e-9 * model.speed_max; }

// The signed angle from `from` to `to`, in [-pi, pi].
double AngleBetween(double from, double to) {
  return std::remainder(to - from, 2.0 * std::numbers::pi);
}

// Turns `heading` toward `direction` by at most r_max dt.
double TurnToward(const Model& model, double heading, double direction) {
  const double turn =
      std::clamp(AngleBetween(heading, direction), -model.turn_step, model.turn_step);
  return AngleBetween(0.0, heading + turn);
}

// The unicycle's controller for robot i (docs/model.md, "Kinematics"): a reachable chosen
// velocity is applied exactly; any other is approached by turning toward its direction by at
// most r_max dt and taking its speed projected on the new heading, clamped to [0, v_max] and to
// a_max dt of the current speed. A chosen velocity without a direction (standing still) turns
// the robot toward its preferred velocity u* instead, so that a robot that stopped facing away
// from its goal turns in place rather than only along the arcs its forward candidates allow.
void TrackUnicycle(const Model& model, State& state, Scratch& scratch, Eigen::Index i) {
  const double ux = scratch.next_velocity_x[i];
  const double uy = scratch.next_velocity_y[i];
  const double heading = state.heading[i];
  const double speed = state.speed[i];
  const double wanted = std::hypot(ux, uy);
  const double still = StillSpeed(model);
  const bool directed = wanted > still;
  const double px = scratch.preferred_x[i];
  const double py = scratch.preferred_y[i];
  const double aim = directed                     ? std::atan2(uy, ux)
                     : std::hypot(px, py) > still ? std::atan2(py, px)
                                                  : heading;
  double vx = ux;
  double vy = uy;
  if (UnicycleReaches(model, heading, speed, ux, uy)) {
    state.heading[i] = directed ? aim : TurnToward(model, heading, aim);
    state.speed[i] = wanted;
  } else {
    const double next_heading = TurnToward(model, heading, aim);
    const double along = directed ? wanted * std::cos(aim - next_heading) : 0.0;
    const double next_speed = std::clamp(along, std::max(0.0, speed - model.speed_step),
                                         std::min(model.speed_max, speed + model.speed_step));
    vx = next_speed * std::cos(next_heading);
    vy = next_speed * std::sin(next_heading);
    state.heading[i] = next_heading;
    state.speed[i] = next_speed;
  }
  state.tracking_error_sum[i] += std::hypot(vx - ux, vy - uy);
  scratch.next_velocity_x[i] = vx;
  scratch.next_velocity_y[i] = vy;
}

}  // namespace

bool UnicycleReaches(const Model& model, double heading, double speed, double ux, double uy) {
  const double wanted = std::hypot(ux, uy);
  const double slack = 1e-12 * model.speed_max;
  const double lowest = std::max(0.0, speed - model.speed_step);
  const double highest = std::min(model.speed_max, speed + model.speed_step);
  // Written so that a NaN is out of reach.
  if (!(wanted >= lowest - slack && wanted <= highest + slack)) return false;
  if (wanted <= StillSpeed(model) || model.turn_step >= std::numbers::pi) return true;
  return std::abs(AngleBetween(heading, std::atan2(uy, ux))) <= model.turn_step;
}

void MarkReachableCandidates(const Model& model, const State& state, Scratch& scratch,
                             Eigen::Index i) {
  for (Eigen::Index c = 0; c < scratch.candidate_x.size(); ++c) {
    scratch.candidate_reachable[c] = UnicycleReaches(
        model, state.heading[i], state.speed[i], scratch.candidate_x[c], scratch.candidate_y[c]);
  }
}

void Track(const Model& model, State& state, Scratch& scratch) {
  switch (model.kinematics) {
    case KinematicsModel::kHolonomic:
      return;
    case KinematicsModel::kUnicycle:
      for (Eigen::Index i = 0; i < model.n_robots; ++i) TrackUnicycle(model, state, scratch, i);
      return;
  }
}

}  // namespace mrcov::engine
