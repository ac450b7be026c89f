// Stage 5: Velocity Obstacle avoidance (MODEL.md §4 step 5, Appendix D).
//
// The choice is Appendix D's over every candidate and every threat: the free candidate nearest
// to u*, ties to the lowest index, or with none free the latest first contact, then the widest
// gap. It is computed only as far as it must be, and each shortcut gives the candidate the
// full scoring gives, bit for bit:
// - candidates are scored in groups of kCandidateGroup, nearest groups to u* first, until no
//   unscored group can hold a nearer free candidate. u* is candidate 0, so when it is free its
//   group is the only one scored;
// - threats that no candidate can reach within the horizon leave every `free` flag unchanged:
//   they are scored only when no candidate is free and the gaps decide.

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

#include "engine/step.h"
#include "kernels/polygon.h"
#include "kernels/robot_index.h"
#include "kernels/velocity_obstacle.h"

namespace mrcov::engine {
namespace {

// The threats of one robot in the scratch threat arrays: obstacles in [0, obstacles), robots
// in [obstacles, obstacles + robots). Each group holds its reachable threats first.
struct ThreatCounts {
  Eigen::Index obstacles = 0;
  Eigen::Index robots = 0;
  Eigen::Index reachable_obstacles = 0;  // threats [0, reachable_obstacles)
  Eigen::Index reachable_robots = 0;     // threats [obstacles, obstacles + reachable_robots)
};

// Whether threat (p, v, radius) can come within `radius` of the robot within t_lim at some
// velocity of speed at most u_max: its closest approach is at least |p| - t_lim (|v| + u_max).
// The margin of 1e-9 relative is far above the rounding of the kernel's distances (a few
// 1e-16), so a threat called unreachable scores every candidate clear. Written so that a NaN
// counts as reachable.
bool Reachable(double px, double py, double vx, double vy, double radius, double t_lim,
               double u_max) {
  const double reach =
      (radius + t_lim * (std::sqrt(vx * vx + vy * vy) + u_max)) * (1.0 + 1e-9) + 1e-300;
  return !(px * px + py * py > reach * reach);
}

// Collects the threats of robot i within the safety margin into the scratch threat arrays.
ThreatCounts GatherThreats(const Model& model, const State& state, Scratch& scratch,
                           Eigen::Index i) {
  const double margin2 = model.safety_margin * model.safety_margin;
  // The fastest candidate: the polar set's outer ring (u* is clipped to v_max too), with room
  // for the rounding of its cosines and sines.
  const double u_max = model.speed_max * (1.0 + 1e-12);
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
  // Moves the reachable threats of [first, count) to its front; returns how many there are.
  // The scores are minima and conjunctions over threats, so their order changes nothing.
  auto reachable_first = [&](Eigen::Index first, double t_lim) {
    Eigen::Index front = first;
    for (Eigen::Index t = first; t < count; ++t) {
      if (!Reachable(scratch.threat_rel_x[t], scratch.threat_rel_y[t], scratch.threat_vel_x[t],
                     scratch.threat_vel_y[t], scratch.threat_radius[t], t_lim, u_max)) {
        continue;
      }
      if (t != front) {
        for (Eigen::ArrayXd* a :
             {&scratch.threat_rel_x, &scratch.threat_rel_y, &scratch.threat_vel_x,
              &scratch.threat_vel_y, &scratch.threat_radius}) {
          std::swap((*a)[t], (*a)[front]);
        }
      }
      ++front;
    }
    return front - first;
  };
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    if (!state.obstacle_active[o]) continue;
    add(state.observed_x[o] - state.x[i], state.observed_y[o] - state.y[i],
        state.estimated_velocity_x[o], state.estimated_velocity_y[o],
        model.robot_radius[i] + model.obstacle_radius[o] + model.clearance);
  }
  ThreatCounts counts;
  counts.obstacles = count;
  counts.reachable_obstacles = reachable_first(0, model.horizon);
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
  counts.reachable_robots = reachable_first(counts.obstacles, model.robot_horizon);
  return counts;
}

kernels::ThreatsRef ThreatSegment(const Scratch& scratch, Eigen::Index first, Eigen::Index count) {
  return {scratch.threat_rel_x.segment(first, count), scratch.threat_rel_y.segment(first, count),
          scratch.threat_vel_x.segment(first, count), scratch.threat_vel_y.segment(first, count),
          scratch.threat_radius.segment(first, count)};
}

// Every candidate against the obstacle threats [0, obstacles) with the obstacle horizon and the
// robot threats [robots_first, robots_first + robots) with the robot horizon, merged (free of
// both, the smaller gap, the earlier contact), and against the bound: a candidate that leaves
// the bound within the step is not free. Into scratch.candidate_*.
void ScoreAllCandidates(const Model& model, const State& state, Scratch& scratch, Eigen::Index i,
                        Eigen::Index obstacles, Eigen::Index robots_first, Eigen::Index robots) {
  kernels::ScoreCandidates(
      scratch.candidate_x, scratch.candidate_y, ThreatSegment(scratch, 0, obstacles), model.horizon,
      {scratch.candidate_free, scratch.candidate_gap, scratch.candidate_first_contact});
  if (robots > 0) {
    kernels::ScoreCandidates(scratch.candidate_x, scratch.candidate_y,
                             ThreatSegment(scratch, robots_first, robots), model.robot_horizon,
                             {scratch.robot_free, scratch.robot_gap, scratch.robot_first_contact});
    scratch.candidate_free = scratch.candidate_free && scratch.robot_free;
    scratch.candidate_gap = scratch.candidate_gap.min(scratch.robot_gap);
    scratch.candidate_first_contact =
        scratch.candidate_first_contact.min(scratch.robot_first_contact);
  }
  kernels::InsideAfterStep(model.bound, state.x[i], state.y[i], scratch.candidate_x,
                           scratch.candidate_y, model.dt, scratch.candidate_inside);
  scratch.candidate_free = scratch.candidate_free && scratch.candidate_inside;
}

// The same for the candidates of one group, [first, first + count): one pass over both sets of
// threats, and the bound tested for the free ones only (Contains, which InsideAfterStep equals).
void ScoreGroup(const Model& model, const State& state, Scratch& scratch, Eigen::Index i,
                Eigen::Index first, Eigen::Index count, Eigen::Index obstacles,
                Eigen::Index robots_first, Eigen::Index robots) {
  const kernels::CandidateScoresRef out{scratch.candidate_free.segment(first, count),
                                        scratch.candidate_gap.segment(first, count),
                                        scratch.candidate_first_contact.segment(first, count)};
  const kernels::ThreatsRef obstacle_threats = ThreatSegment(scratch, 0, obstacles);
  const kernels::ThreatsRef robot_threats = ThreatSegment(scratch, robots_first, robots);
  if (count == kernels::kCandidateGroup) {
    kernels::ScoreCandidateGroup(scratch.candidate_x.segment(first, count),
                                 scratch.candidate_y.segment(first, count), obstacle_threats,
                                 model.horizon, out, &robot_threats, model.robot_horizon);
  } else {
    // The short last group: the scalar tail of ScoreCandidates, as among all candidates.
    kernels::ScoreCandidates(scratch.candidate_x.segment(first, count),
                             scratch.candidate_y.segment(first, count), obstacle_threats,
                             model.horizon, out);
    kernels::ScoreCandidates(
        scratch.candidate_x.segment(first, count), scratch.candidate_y.segment(first, count),
        robot_threats, model.robot_horizon,
        {scratch.robot_free.segment(first, count), scratch.robot_gap.segment(first, count),
         scratch.robot_first_contact.segment(first, count)});
    for (Eigen::Index c = first; c < first + count; ++c) {
      scratch.candidate_free[c] = scratch.candidate_free[c] && scratch.robot_free[c];
      scratch.candidate_gap[c] = std::min(scratch.candidate_gap[c], scratch.robot_gap[c]);
      scratch.candidate_first_contact[c] =
          std::min(scratch.candidate_first_contact[c], scratch.robot_first_contact[c]);
    }
  }
  for (Eigen::Index c = first; c < first + count; ++c) {
    if (scratch.candidate_free[c] &&
        !kernels::Contains(model.bound, state.x[i] + scratch.candidate_x[c] * model.dt,
                           state.y[i] + scratch.candidate_y[c] * model.dt)) {
      scratch.candidate_free[c] = false;
    }
  }
}

// The free candidate nearest to u* (ties to the lowest index) against the reachable threats,
// or -1 when none is free, in which case every candidate has been scored.
//
// Groups are [g kCandidateGroup, (g + 1) kCandidateGroup), the last one shorter: scored alone,
// a group gets the scores it gets among all candidates (kernels::ScoreCandidateGroup). The
// group of u* (candidate 0, at distance 0) comes first; the others only when u* is not free.
Eigen::Index NearestFreeCandidate(const Model& model, const State& state, Scratch& scratch,
                                  Eigen::Index i, const ThreatCounts& threats) {
  constexpr Eigen::Index kGroup = kernels::kCandidateGroup;
  const Eigen::Index n = scratch.candidate_x.size();
  const Eigen::Index groups = (n + kGroup - 1) / kGroup;
  auto score_group = [&](Eigen::Index g) {
    ScoreGroup(model, state, scratch, i, g * kGroup, std::min(kGroup, n - g * kGroup),
               threats.reachable_obstacles, threats.obstacles, threats.reachable_robots);
  };
  score_group(0);
  if (scratch.candidate_free[0]) return 0;
  // The squared distances ChooseCandidate compares, and into a heap each other group with its
  // nearest candidate: nearest to u* first and the lowest on ties (group minima are never NaN:
  // NaN distances are skipped).
  const double ux = scratch.preferred_x[i];
  const double uy = scratch.preferred_y[i];
  std::pair<double, Eigen::Index>* heap = scratch.group_heap.data();
  size_t size = 0;
  for (Eigen::Index g = 0; g < groups; ++g) {
    double nearest = std::numeric_limits<double>::infinity();
    for (Eigen::Index c = g * kGroup; c < std::min(n, (g + 1) * kGroup); ++c) {
      const double dx = scratch.candidate_x[c] - ux;
      const double dy = scratch.candidate_y[c] - uy;
      scratch.candidate_d2[c] = dx * dx + dy * dy;
      nearest = std::min(nearest, scratch.candidate_d2[c]);
    }
    if (g > 0) heap[size++] = {nearest, g};
  }
  Eigen::Index best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  auto take_free = [&](Eigen::Index g) {
    for (Eigen::Index c = g * kGroup; c < std::min(n, (g + 1) * kGroup); ++c) {
      const double d2 = scratch.candidate_d2[c];
      if (scratch.candidate_free[c] && (d2 < best_d2 || (d2 == best_d2 && c < best))) {
        best = c;
        best_d2 = d2;
      }
    }
  };
  take_free(0);
  // The other groups from the heap until none can hold a nearer free candidate.
  const std::greater<std::pair<double, Eigen::Index>> later;
  std::make_heap(heap, heap + size, later);
  while (size > 0) {
    std::pop_heap(heap, heap + size, later);
    const auto [nearest, g] = heap[--size];
    const bool cannot_win = nearest > best_d2 || (nearest == best_d2 && g * kGroup > best);
    if (best >= 0 && cannot_win) break;  // nor can any group after it
    score_group(g);
    take_free(g);
  }
  return best;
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
    // The shortcuts assume a finite u* of speed at most v_max; any other is scored in full.
    const bool finite =
        std::isfinite(scratch.preferred_x[i]) && std::isfinite(scratch.preferred_y[i]);
    Eigen::Index chosen = finite ? NearestFreeCandidate(model, state, scratch, i, threats) : -1;
    if (chosen < 0) {
      // No candidate is free: the first contacts and gaps decide, and every threat counts.
      if (!finite || threats.reachable_obstacles < threats.obstacles ||
          threats.reachable_robots < threats.robots) {
        ScoreAllCandidates(model, state, scratch, i, threats.obstacles, threats.obstacles,
                           threats.robots);
      }
      chosen = kernels::ChooseCandidate(
          scratch.candidate_x, scratch.candidate_y, scratch.preferred_x[i], scratch.preferred_y[i],
          {scratch.candidate_free, scratch.candidate_gap, scratch.candidate_first_contact});
    }
    scratch.next_velocity_x[i] = scratch.candidate_x[chosen];
    scratch.next_velocity_y[i] = scratch.candidate_y[chosen];
  }
}

}  // namespace mrcov::engine
