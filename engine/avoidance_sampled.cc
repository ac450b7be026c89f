// Stage 5 for the sampled velocity obstacles: vo (MODEL.md §4 step 5, Appendix D), and rvo and
// hrvo, which move each threat's cone before the same scoring.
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

#include "engine/avoidance.h"
#include "engine/kinematics.h"
#include "kernels/polygon.h"
#include "kernels/velocity_obstacle.h"

namespace mrcov::engine {
namespace {

// A robot's threats as the sampled methods score them: GatherThreats's groups, each with its
// reachable threats first.
struct SampledThreats {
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

void SwapThreats(Scratch& scratch, Eigen::Index a, Eigen::Index b) {
  for (Eigen::ArrayXd* t : {&scratch.threat_rel_x, &scratch.threat_rel_y, &scratch.threat_vel_x,
                            &scratch.threat_vel_y, &scratch.threat_radius, &scratch.threat_share}) {
    std::swap((*t)[a], (*t)[b]);
  }
}

// Moves the reachable threats of [first, last) to its front; returns how many there are. The
// scores are minima and conjunctions over threats, so their order changes nothing.
Eigen::Index ReachableFirst(const Model& model, Scratch& scratch, Eigen::Index first,
                            Eigen::Index last, double t_lim) {
  // The fastest candidate: the polar set's outer ring (u* is clipped to v_max too), with room
  // for the rounding of its cosines and sines.
  const double u_max = model.speed_max * (1.0 + 1e-12);
  Eigen::Index front = first;
  for (Eigen::Index t = first; t < last; ++t) {
    if (!Reachable(scratch.threat_rel_x[t], scratch.threat_rel_y[t], scratch.threat_vel_x[t],
                   scratch.threat_vel_y[t], scratch.threat_radius[t], t_lim, u_max)) {
      continue;
    }
    if (t != front) SwapThreats(scratch, t, front);
    ++front;
  }
  return front - first;
}

// Keeps the threats of [first, last) that robot i takes a share of, in order; returns how many.
Eigen::Index KeepShared(Scratch& scratch, Eigen::Index first, Eigen::Index last, Eigen::Index to) {
  for (Eigen::Index t = first; t < last; ++t) {
    if (!(scratch.threat_share[t] > 0.0)) continue;
    if (t != to) SwapThreats(scratch, t, to);
    ++to;
  }
  return to;
}

// RVO with robot A's share s of the avoidance: a candidate u is blocked when
// v_A + (u - v_A) / s, the velocity A would need if it alone changed by (u - v_A) / s, is in
// the velocity obstacle of B. With the kernel's relative velocity w = v_B - u and position p,
// ||p + t (v_B - v_A - (u - v_A) / s)|| < R becomes ||s p + t (a - u)|| < s R with the apex
// a = (1 - s) v_A + s v_B: the same test on the threat (s p, a, s R). s = 1 is the VO itself.
//
// HRVO (Snape et al. 2011) keeps the VO's cone, moved to the apex where the RVO's leg on A's
// side of the centre line meets the VO's other leg: passing on the side A already heads for
// is as easy as under RVO, crossing over is as hard as under VO. A pair already in contact
// (no cone) is treated as RVO.
void ReciprocalApexes(const Model& model, const State& state, Scratch& scratch, Eigen::Index i,
                      Eigen::Index first, Eigen::Index last) {
  const double ax = state.velocity_x[i];
  const double ay = state.velocity_y[i];
  const bool hybrid = model.avoidance == AvoidanceMethod::kHybridReciprocal;
  for (Eigen::Index t = first; t < last; ++t) {
    const double s = scratch.threat_share[t];
    const double px = scratch.threat_rel_x[t];
    const double py = scratch.threat_rel_y[t];
    const double bx = scratch.threat_vel_x[t];
    const double by = scratch.threat_vel_y[t];
    const double radius = scratch.threat_radius[t];
    const double rvo_x = (1.0 - s) * ax + s * bx;
    const double rvo_y = (1.0 - s) * ay + s * by;
    const double d2 = px * px + py * py;
    if (!hybrid || s == 1.0 || !(d2 > radius * radius)) {
      scratch.threat_rel_x[t] = s * px;
      scratch.threat_rel_y[t] = s * py;
      scratch.threat_vel_x[t] = rvo_x;
      scratch.threat_vel_y[t] = rvo_y;
      scratch.threat_radius[t] = s * radius;
      continue;
    }
    // The legs: the centre line p rotated by -+ the half-angle asin(R / |p|).
    const double d = std::sqrt(d2);
    const double sin_half = radius / d;
    const double cos_half = std::sqrt(std::max(0.0, 1.0 - sin_half * sin_half));
    const double ux = px / d;
    const double uy = py / d;
    const double left_x = ux * cos_half - uy * sin_half;
    const double left_y = ux * sin_half + uy * cos_half;
    const double right_x = ux * cos_half + uy * sin_half;
    const double right_y = -ux * sin_half + uy * cos_half;
    // Which side of the centre line A's velocity relative to B lies on.
    const bool a_left = px * (ay - by) - py * (ax - bx) > 0.0;
    // The RVO's leg on A's side through rvo, the VO's other leg through v_B; their meeting
    // point solves rvo + m e_rvo = v_B + n e_vo.
    const double e_rvo_x = a_left ? left_x : right_x;
    const double e_rvo_y = a_left ? left_y : right_y;
    const double e_vo_x = a_left ? right_x : left_x;
    const double e_vo_y = a_left ? right_y : left_y;
    const double cross = e_rvo_x * e_vo_y - e_rvo_y * e_vo_x;
    const double m = ((bx - rvo_x) * e_vo_y - (by - rvo_y) * e_vo_x) / cross;
    scratch.threat_vel_x[t] = rvo_x + m * e_rvo_x;
    scratch.threat_vel_y[t] = rvo_y + m * e_rvo_y;
  }
}

// The threats of robot i within the safety margin as the method sees them, reachable first.
SampledThreats SampledThreatsOf(const Model& model, const State& state, Scratch& scratch,
                                Eigen::Index i) {
  const ThreatCounts gathered =
      GatherThreats(model, state, scratch, i, model.safety_margin, model.max_neighbors);
  SampledThreats threats{gathered.obstacles, gathered.robots, 0, 0};
  if (model.avoidance != AvoidanceMethod::kVelocityObstacle) {
    const Eigen::Index end = gathered.obstacles + gathered.robots;
    const Eigen::Index obstacles_end = KeepShared(scratch, 0, gathered.obstacles, 0);
    const Eigen::Index robots_end = KeepShared(scratch, gathered.obstacles, end, obstacles_end);
    threats.obstacles = obstacles_end;
    threats.robots = robots_end - obstacles_end;
    ReciprocalApexes(model, state, scratch, i, 0, robots_end);
  }
  threats.reachable_obstacles = ReachableFirst(model, scratch, 0, threats.obstacles, model.horizon);
  threats.reachable_robots = ReachableFirst(
      model, scratch, threats.obstacles, threats.obstacles + threats.robots, model.robot_horizon);
  return threats;
}

// Unicycle robots choose among the candidates they can reach in one step only
// (scratch.candidate_reachable, marked for the robot deciding).
bool ReachableOnly(const Model& model) { return model.kinematics == KinematicsModel::kUnicycle; }

// Clears the `free` flag of the candidates [first, first + count) out of reach.
void ExcludeUnreachable(const Model& model, Scratch& scratch, Eigen::Index first,
                        Eigen::Index count) {
  if (!ReachableOnly(model)) return;
  for (Eigen::Index c = first; c < first + count; ++c) {
    scratch.candidate_free[c] = scratch.candidate_free[c] && scratch.candidate_reachable[c];
  }
}

kernels::ThreatsRef ThreatSegment(const Scratch& scratch, Eigen::Index first, Eigen::Index count) {
  return {scratch.threat_rel_x.segment(first, count), scratch.threat_rel_y.segment(first, count),
          scratch.threat_vel_x.segment(first, count), scratch.threat_vel_y.segment(first, count),
          scratch.threat_radius.segment(first, count)};
}

// Whether candidate c takes robot i's body (its centre, without keep_body_inside) into a
// static obstacle within the step. A polygon's threat is only its nearest surface point, whose
// cone misses the rest of the polygon: this end-of-step test covers the polygon whole, though
// not a path that cuts a corner within the step and ends outside (Move's projection keeps the
// centre out all the same).
bool EndsInStatic(const Model& model, const State& state, const Scratch& scratch, Eigen::Index i,
                  Eigen::Index c) {
  if (model.static_obstacles.empty()) return false;
  const double body = model.keep_body_inside ? model.robot_radius[i] : 0.0;
  return SurfaceGap(model.static_obstacles, state.x[i] + scratch.candidate_x[c] * model.dt,
                    state.y[i] + scratch.candidate_y[c] * model.dt, body) < 0.0;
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
  ExcludeUnreachable(model, scratch, 0, scratch.candidate_x.size());
  for (Eigen::Index c = 0; c < scratch.candidate_x.size(); ++c) {
    if (scratch.candidate_free[c] && EndsInStatic(model, state, scratch, i, c)) {
      scratch.candidate_free[c] = false;
    }
  }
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
  ExcludeUnreachable(model, scratch, first, count);
  for (Eigen::Index c = first; c < first + count; ++c) {
    if (scratch.candidate_free[c] &&
        (!kernels::Contains(model.bound, state.x[i] + scratch.candidate_x[c] * model.dt,
                            state.y[i] + scratch.candidate_y[c] * model.dt) ||
         EndsInStatic(model, state, scratch, i, c))) {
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
                                  Eigen::Index i, const SampledThreats& threats) {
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

void AvoidSampled(const Model& model, State& state, Scratch& scratch) {
  IndexThreats(model, state, scratch, model.safety_margin);
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    const SampledThreats threats = SampledThreatsOf(model, state, scratch, i);
    if (threats.obstacles + threats.robots == 0) continue;
    // Candidate 0 is u*, candidate 1 is standing still, the rest is the fixed polar set.
    scratch.candidate_x[0] = scratch.preferred_x[i];
    scratch.candidate_y[0] = scratch.preferred_y[i];
    if (ReachableOnly(model)) MarkReachableCandidates(model, state, scratch, i);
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
      if (ReachableOnly(model)) {
        // Any reachable candidate before any other; among them the contacts and gaps decide.
        for (Eigen::Index c = 0; c < scratch.candidate_x.size(); ++c) {
          if (scratch.candidate_reachable[c]) continue;
          scratch.candidate_first_contact[c] = -std::numeric_limits<double>::infinity();
          scratch.candidate_gap[c] = -std::numeric_limits<double>::infinity();
        }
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
