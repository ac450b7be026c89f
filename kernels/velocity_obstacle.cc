#include "kernels/velocity_obstacle.h"

#include <cmath>
#include <limits>

namespace mrcov::kernels {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Scores one block of candidates against every threat: the body of ScoreCandidates and
// ScoreCandidateGroup, over a dynamic block of at most 64 or a fixed block of kCandidateGroup.
// The operations are those of ClosestApproachOf, in the same order, on each candidate; a
// candidate computed in a whole vector gets the same vector operations in either block, so
// only Eigen's vectorised square root (against std::sqrt in a block's scalar tail) can differ,
// in the last bit.
template <typename Block, typename Mask, typename CandidateRef>
void ScoreBlock(const CandidateRef& candidate_x, const CandidateRef& candidate_y,
                const ThreatsRef& threats, double t_lim, Mask& free, Block& gap,
                Block& first_contact) {
  const Eigen::Index len = candidate_x.size();
  free.setConstant(len, true);
  gap.setConstant(len, kInfinity);
  first_contact.setConstant(len, kInfinity);
  Block wx(len), wy(len), ww(len), pw(len), t(len), dx(len), dy(len), distance(len);
  for (Eigen::Index b = 0; b < threats.rel_x.size(); ++b) {
    const double px = threats.rel_x[b];
    const double py = threats.rel_y[b];
    const double radius = threats.radius[b];
    wx = threats.vel_x[b] - candidate_x;
    wy = threats.vel_y[b] - candidate_y;
    ww = wx * wx + wy * wy;
    pw = px * wx + py * wy;
    t = (ww > 0.0).select(-pw / ww, 0.0).max(0.0).min(t_lim);
    dx = px + t * wx;
    dy = py + t * wy;
    distance = (dx * dx + dy * dy).sqrt();
    gap = gap.min(distance - radius);
    const double pp = px * px + py * py;
    const bool overlapping = pp < radius * radius;
    const Mask clear = overlapping ? Mask(pw > 0.0) : Mask(distance >= radius);
    if (clear.all()) continue;
    free = free && clear;
    // First contact: the smaller root of ww t^2 + 2 pw t + (pp - radius^2) = 0.
    const double c = pp - radius * radius;
    if (c <= 0.0) {
      first_contact = clear.select(first_contact, 0.0);
    } else {
      const Block root = (-pw - (pw * pw - ww * c).max(0.0).sqrt()) / ww;
      first_contact = clear.select(first_contact, first_contact.min(root));
    }
  }
}

}  // namespace

void ScoreCandidates(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& candidate_y, const ThreatsRef& threats,
                     double t_lim, CandidateScoresRef scores) {
  // Vectorised across a block of candidates, threat by threat; the block arrays have a fixed
  // capacity, so nothing is allocated.
  constexpr Eigen::Index kBlock = 64;
  using Block = Eigen::Array<double, Eigen::Dynamic, 1, Eigen::ColMajor, kBlock, 1>;
  using Mask = Eigen::Array<bool, Eigen::Dynamic, 1, Eigen::ColMajor, kBlock, 1>;
  const Eigen::Index n = candidate_x.size();
  for (Eigen::Index start = 0; start < n; start += kBlock) {
    const Eigen::Index len = std::min(kBlock, n - start);
    Mask free;
    Block gap;
    Block first_contact;
    ScoreBlock(candidate_x.segment(start, len), candidate_y.segment(start, len), threats, t_lim,
               free, gap, first_contact);
    scores.free.segment(start, len) = free;
    scores.gap.segment(start, len) = gap;
    scores.first_contact.segment(start, len) = first_contact;
  }
}

void ScoreCandidateGroup(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                         const Eigen::Ref<const Eigen::ArrayXd>& candidate_y,
                         const ThreatsRef& threats, double t_lim, CandidateScoresRef scores) {
  eigen_assert(candidate_x.size() == kCandidateGroup);
  using Block = Eigen::Array<double, kCandidateGroup, 1>;
  // Dynamic size: Eigen's 16-byte vectors of bools must not touch a fixed array of 8.
  using Mask = Eigen::Array<bool, Eigen::Dynamic, 1, Eigen::ColMajor, kCandidateGroup, 1>;
  const Block x = candidate_x;
  const Block y = candidate_y;
  Mask free;
  Block gap;
  Block first_contact;
  ScoreBlock(x, y, threats, t_lim, free, gap, first_contact);
  scores.free = free;
  scores.gap = gap;
  scores.first_contact = first_contact;
}

Eigen::Index ChooseCandidate(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                             const Eigen::Ref<const Eigen::ArrayXd>& candidate_y,
                             double preferred_x, double preferred_y,
                             const CandidateScoresRef& scores) {
  Eigen::Index best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < candidate_x.size(); ++c) {
    if (!scores.free[c]) continue;
    const double dx = candidate_x[c] - preferred_x;
    const double dy = candidate_y[c] - preferred_y;
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  if (best >= 0) return best;
  best = 0;
  for (Eigen::Index c = 1; c < candidate_x.size(); ++c) {
    const bool later = scores.first_contact[c] > scores.first_contact[best];
    const bool as_late_wider =
        scores.first_contact[c] == scores.first_contact[best] && scores.gap[c] > scores.gap[best];
    if (later || as_late_wider) best = c;
  }
  return best;
}

}  // namespace mrcov::kernels
