// Stage 5 for apf: an artificial potential field (Khatib 1986). The attraction is u* itself
// (towards the centroid, or the goal); each threat within the safety margin whose surface is
// nearer than the influence distance d_0 adds a repulsion of gain (1/d - 1/d_0) / d^2 directed
// away from it, d the surface gap (centre distance minus r_A + r_B + clearance). The sum is
// clipped to v_max.
//
// The field is static: it ignores the threats' velocities. Its known weaknesses hold here as
// in the report's literature review: where attraction and repulsions cancel a robot stops
// short of its goal (a local minimum), and in narrow passages it oscillates. The bound does not
// repel: walls as repulsors at the report's scale (robots start 0.2 from them) doubled the
// path length and the collisions on the reference scenario, so the field leaves the bound to
// the projection of the move, like the report's model.

#include <algorithm>
#include <cmath>

#include "engine/avoidance.h"

namespace mrcov::engine {
namespace {

// Below this surface gap the repulsion is evaluated at the gap itself: a robot already in
// contact is pushed out at the (clipped) full speed rather than by an infinite force.
constexpr double kMinGap = 1e-3;

// The push of gain (1/d - 1/d_0) / d^2 at gap d, zero beyond d_0.
double Push(const Model& model, double gap) {
  const double d0 = model.apf.influence;
  gap = std::max(gap, kMinGap);
  return gap >= d0 ? 0.0 : model.apf.gain * (1.0 / gap - 1.0 / d0) / (gap * gap);
}

}  // namespace

void AvoidPotentialField(const Model& model, State& state, Scratch& scratch) {
  IndexThreats(model, state, scratch, model.safety_margin);
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    const ThreatCounts threats =
        GatherThreats(model, state, scratch, i, model.safety_margin, model.max_neighbors);
    double vx = scratch.preferred_x[i];
    double vy = scratch.preferred_y[i];
    for (Eigen::Index t = 0; t < threats.obstacles + threats.robots; ++t) {
      const double px = scratch.threat_rel_x[t];
      const double py = scratch.threat_rel_y[t];
      const double distance = std::hypot(px, py);
      if (!(distance > 0.0)) continue;  // on top of it: no direction to push along
      const double push = Push(model, distance - scratch.threat_radius[t]);
      vx -= push * px / distance;
      vy -= push * py / distance;
    }
    const double speed = std::hypot(vx, vy);
    if (speed > model.speed_max) {
      vx *= model.speed_max / speed;
      vy *= model.speed_max / speed;
    }
    scratch.next_velocity_x[i] = vx;
    scratch.next_velocity_y[i] = vy;
  }
}

}  // namespace mrcov::engine
