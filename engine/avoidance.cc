// Stage 5: Velocity Obstacle avoidance (MODEL.md §4 step 5, Appendix D).

#include <cmath>

#include "engine/step.h"
#include "kernels/polygon.h"
#include "kernels/robot_index.h"
#include "kernels/velocity_obstacle.h"

namespace mrcov::engine {
namespace {

struct ThreatCounts {
  Eigen::Index obstacles = 0;  // threats [0, obstacles) are obstacles
  Eigen::Index robots = 0;     // threats [obstacles, obstacles + robots) are robots
};

// Collects the threats of robot i within the safety margin into the scratch threat arrays,
// obstacles first.
ThreatCounts GatherThreats(const Model& model, const State& state, Scratch& scratch,
                           Eigen::Index i) {
  const double margin2 = model.safety_margin * model.safety_margin;
  Eigen::Index count = 0;
  auto add = [&](double rx, double ry, double vx, double vy, double radius) {
    if (rx * rx + ry * ry >= margin2) return;
    scratch.threat_rel_x[count] = rx;
    scratch.threat_rel_y[count] = ry;
    scratch.threat_vel_x[count] = vx;
    scratch.threat_vel_y[count] = vy;
    scratch.threat_radius[count] = radius;
    ++count;
  };
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    if (!state.obstacle_active[o]) continue;
    add(state.observed_x[o] - state.x[i], state.observed_y[o] - state.y[i],
        state.estimated_velocity_x[o], state.estimated_velocity_y[o],
        model.robot_radius[i] + model.obstacle_radius[o] + model.clearance);
  }
  ThreatCounts counts;
  counts.obstacles = count;
  auto add_robot = [&](Eigen::Index j) {
    add(state.x[j] - state.x[i], state.y[j] - state.y[i], state.velocity_x[j], state.velocity_y[j],
        model.robot_radius[i] + model.robot_radius[j] + model.clearance);
  };
  if (model.robots_are_threats && model.index_neighbours) {
    // The robots within the margin, in index order: the loop below's threats, found on the grid
    // Avoid built.
    const Eigen::Index near = kernels::Neighbours(scratch.robot_index, state.x[i], state.y[i],
                                                  model.safety_margin, i, scratch.neighbour);
    for (Eigen::Index k = 0; k < near; ++k) add_robot(scratch.neighbour[k]);
  } else if (model.robots_are_threats) {
    for (Eigen::Index j = 0; j < model.n_robots; ++j) {
      if (j != i) add_robot(j);
    }
  }
  counts.robots = count - counts.obstacles;
  return counts;
}

void Score(Scratch& scratch, Eigen::Index first, Eigen::Index count, double horizon,
           kernels::CandidateScoresRef scores) {
  const kernels::ThreatsRef threats{
      scratch.threat_rel_x.segment(first, count), scratch.threat_rel_y.segment(first, count),
      scratch.threat_vel_x.segment(first, count), scratch.threat_vel_y.segment(first, count),
      scratch.threat_radius.segment(first, count)};
  kernels::ScoreCandidates(scratch.candidate_x, scratch.candidate_y, threats, horizon, scores);
}

}  // namespace

void Avoid(const Model& model, State& state, Scratch& scratch) {
  scratch.next_velocity_x = scratch.preferred_x;
  scratch.next_velocity_y = scratch.preferred_y;
  if (!model.avoidance_enabled) return;
  if (model.robots_are_threats && model.index_neighbours) {
    scratch.robot_index.Build(state.x, state.y, model.safety_margin);
  }
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    const ThreatCounts threats = GatherThreats(model, state, scratch, i);
    if (threats.obstacles + threats.robots == 0) continue;
    // Candidate 0 is u*, candidate 1 is standing still, the rest is the fixed polar set.
    scratch.candidate_x[0] = scratch.preferred_x[i];
    scratch.candidate_y[0] = scratch.preferred_y[i];
    kernels::CandidateScoresRef scores{scratch.candidate_free, scratch.candidate_gap,
                                       scratch.candidate_first_contact};
    // Obstacles and robots are scored with their own horizons, then merged: free of both,
    // the smaller gap, the earlier contact.
    Score(scratch, 0, threats.obstacles, model.horizon, scores);
    if (threats.robots > 0) {
      Score(scratch, threats.obstacles, threats.robots, model.robot_horizon,
            {scratch.robot_free, scratch.robot_gap, scratch.robot_first_contact});
      scores.free = scores.free && scratch.robot_free;
      scores.gap = scores.gap.min(scratch.robot_gap);
      scores.first_contact = scores.first_contact.min(scratch.robot_first_contact);
    }
    // A candidate that leaves the bound within the step is not free.
    for (Eigen::Index c = 0; c < scratch.candidate_x.size(); ++c) {
      if (scores.free[c] &&
          !kernels::Contains(model.bound, state.x[i] + scratch.candidate_x[c] * model.dt,
                             state.y[i] + scratch.candidate_y[c] * model.dt)) {
        scores.free[c] = false;
      }
    }
    const Eigen::Index chosen =
        kernels::ChooseCandidate(scratch.candidate_x, scratch.candidate_y, scratch.preferred_x[i],
                                 scratch.preferred_y[i], scores);
    scratch.next_velocity_x[i] = scratch.candidate_x[chosen];
    scratch.next_velocity_y[i] = scratch.candidate_y[chosen];
  }
}

}  // namespace mrcov::engine
