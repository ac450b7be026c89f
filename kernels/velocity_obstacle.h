#pragma once
// Velocity Obstacle candidate scoring (eqs. 3.19-3.21, Appendix D) in closed form for
// constant velocities.

#include <Eigen/Core>
#include <cmath>

namespace mrcov::kernels {

struct ClosestApproach {
  double time;      // t_min in [0, t_lim]
  double distance;  // ||p + t_min w||
};

// Relative position p = p_B - x_A and relative velocity w = v_B - u: the distance
// ||p + t w|| is smallest at t = -(p.w)/(w.w), clamped to [0, t_lim] (eq. 3.21).
inline ClosestApproach ClosestApproachOf(double px, double py, double wx, double wy, double t_lim) {
  const double ww = wx * wx + wy * wy;
  double t = ww > 0.0 ? -(px * wx + py * wy) / ww : 0.0;
  t = t < 0.0 ? 0.0 : (t > t_lim ? t_lim : t);
  const double dx = px + t * wx;
  const double dy = py + t * wy;
  return {t, std::sqrt(dx * dx + dy * dy)};
}

// The threats seen by one robot, relative to it.
struct ThreatsRef {
  Eigen::Ref<const Eigen::ArrayXd> rel_x;   // (n_threats) p_B - x_A
  Eigen::Ref<const Eigen::ArrayXd> rel_y;   // (n_threats)
  Eigen::Ref<const Eigen::ArrayXd> vel_x;   // (n_threats) estimated velocity of B
  Eigen::Ref<const Eigen::ArrayXd> vel_y;   // (n_threats)
  Eigen::Ref<const Eigen::ArrayXd> radius;  // (n_threats) r_A + r_B + clearance
};

// Per candidate velocity, against every threat:
// - free: ||p + t_min w|| >= radius for every threat; a threat already within `radius` at t = 0
//   leaves the candidate free only if the separation grows (p.w > 0);
// - gap: min over threats of (closest-approach distance - radius);
// - first_contact: earliest time in [0, t_lim] at which some threat comes within `radius`
//   (+infinity when free).
struct CandidateScoresRef {
  Eigen::Ref<Eigen::Array<bool, Eigen::Dynamic, 1>> free;  // (n_candidates)
  Eigen::Ref<Eigen::ArrayXd> gap;                          // (n_candidates)
  Eigen::Ref<Eigen::ArrayXd> first_contact;                // (n_candidates)
};

void ScoreCandidates(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& candidate_y, const ThreatsRef& threats,
                     double t_lim, CandidateScoresRef scores);

// Candidates in the groups that ScoreCandidateGroup scores: a whole number of vectors of doubles
// for AVX-512, AVX2 and SSE alike.
inline constexpr Eigen::Index kCandidateGroup = 8;

// ScoreCandidates for kCandidateGroup candidates, without its loop over blocks. Equal to
// ScoreCandidates on the same candidates bit for bit, and so to ScoreCandidates on any longer
// array holding them at an offset that is a multiple of kCandidateGroup, outside the array's
// last (n mod kCandidateGroup) entries: those are the only ones ScoreCandidates computes with
// scalar operations, and its blocks (64 candidates) are whole groups. With `more`, a second
// set of threats with a horizon of its own counts too, as two ScoreCandidates merged would
// (free of both, the smaller gap, the earlier contact).
void ScoreCandidateGroup(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                         const Eigen::Ref<const Eigen::ArrayXd>& candidate_y,
                         const ThreatsRef& threats, double t_lim, CandidateScoresRef scores,
                         const ThreatsRef* more = nullptr, double more_t_lim = 0.0);

// Appendix D with its `free` flag honoured: the free candidate nearest the preferred velocity
// (ties to the lowest index); with none free, the latest first contact, then the largest gap.
Eigen::Index ChooseCandidate(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                             const Eigen::Ref<const Eigen::ArrayXd>& candidate_y,
                             double preferred_x, double preferred_y,
                             const CandidateScoresRef& scores);

}  // namespace mrcov::kernels
