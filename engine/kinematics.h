#pragma once
// The robots' motion model (robots.kinematics; docs/model.md, "Kinematics"): how the velocity
// the avoidance chose (scratch.next_velocity_*) becomes the velocity a robot applies over the
// step, and which velocities a robot can reach within one step.

#include <Eigen/Core>

#include "engine/model.h"
#include "engine/state.h"

namespace mrcov::engine {

// Stage 6's first part, the one switch on model.kinematics. Holonomic: the chosen velocity is
// applied unchanged. Unicycle: the controller of docs/model.md tracks it; scratch.next_velocity_*
// becomes the applied velocity, state.heading and state.speed the new heading and forward speed,
// and |applied - chosen| is added to state.tracking_error_sum.
void Track(const Model& model, State& state, Scratch& scratch);

// Whether a unicycle of `heading` and forward `speed` can apply (ux, uy) in the next step: its
// speed within [max(0, speed - a_max dt), min(v_max, speed + a_max dt)] (to 1e-12 v_max, the
// rounding of the candidates' cosines and sines), and its direction within r_max dt of `heading`
// (any direction at a speed of at most 1e-9 v_max). Track applies such a velocity exactly.
bool UnicycleReaches(const Model& model, double heading, double speed, double ux, double uy);

// scratch.candidate_reachable: UnicycleReaches for robot i and every candidate.
void MarkReachableCandidates(const Model& model, const State& state, Scratch& scratch,
                             Eigen::Index i);

}  // namespace mrcov::engine
