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

#ifdef EIGEN_VECTORIZE
namespace {

// ScoreBlock's operations on one group, written with Eigen's own vector functions so that every
// lane gets exactly what ScoreBlock's vector path computes (the same psqrt; the other operations
// are correctly rounded, or exact, in either path). Where ScoreBlock evaluates a `select`
// coefficient by coefficient (Eigen does not vectorise it), this blends vectors: the same
// choices of the same values.
void ScoreGroupInVectors(const double* candidate_x, const double* candidate_y,
                         const ThreatsRef* const* sets, const double* limits, int n_sets,
                         bool* free_out, double* gap_out, double* first_contact_out) {
  namespace ei = Eigen::internal;
  using Packet = ei::packet_traits<double>::type;
  constexpr int kLanes = ei::unpacket_traits<Packet>::size;
  constexpr int kPackets = static_cast<int>(kCandidateGroup) / kLanes;
  static_assert(kPackets * kLanes == kCandidateGroup);
  const Packet zero = ei::pset1<Packet>(0.0);
  const Packet all = ei::ptrue(zero);
  Packet cx[kPackets], cy[kPackets], free[kPackets], gap[kPackets], first_contact[kPackets];
  for (int v = 0; v < kPackets; ++v) {
    cx[v] = ei::ploadu<Packet>(candidate_x + v * kLanes);
    cy[v] = ei::ploadu<Packet>(candidate_y + v * kLanes);
    free[v] = all;
    gap[v] = first_contact[v] = ei::pset1<Packet>(kInfinity);
  }
  for (int set = 0; set < n_sets; ++set) {
    const ThreatsRef& threats = *sets[set];
    const Packet limit = ei::pset1<Packet>(limits[set]);
    for (Eigen::Index b = 0; b < threats.rel_x.size(); ++b) {
      const double px = threats.rel_x[b];
      const double py = threats.rel_y[b];
      const double radius = threats.radius[b];
      const double pp = px * px + py * py;
      const bool overlapping = pp < radius * radius;
      const double c = pp - radius * radius;
      const Packet vpx = ei::pset1<Packet>(px), vpy = ei::pset1<Packet>(py);
      const Packet vradius = ei::pset1<Packet>(radius);
      Packet wx[kPackets], wy[kPackets], ww[kPackets], pw[kPackets], clear[kPackets];
      bool any_blocked = false;
      for (int v = 0; v < kPackets; ++v) {
        wx[v] = ei::psub(ei::pset1<Packet>(threats.vel_x[b]), cx[v]);
        wy[v] = ei::psub(ei::pset1<Packet>(threats.vel_y[b]), cy[v]);
        ww[v] = ei::padd(ei::pmul(wx[v], wx[v]), ei::pmul(wy[v], wy[v]));
        pw[v] = ei::padd(ei::pmul(vpx, wx[v]), ei::pmul(vpy, wy[v]));
        Packet t = ei::pselect(ei::pcmp_lt(zero, ww[v]), ei::pdiv(ei::pnegate(pw[v]), ww[v]), zero);
        t = ei::pmin(ei::pmax(t, zero), limit);
        const Packet dx = ei::padd(vpx, ei::pmul(t, wx[v]));
        const Packet dy = ei::padd(vpy, ei::pmul(t, wy[v]));
        const Packet distance = ei::psqrt(ei::padd(ei::pmul(dx, dx), ei::pmul(dy, dy)));
        gap[v] = ei::pmin(gap[v], ei::psub(distance, vradius));
        clear[v] = overlapping ? ei::pcmp_lt(zero, pw[v]) : ei::pcmp_le(vradius, distance);
        alignas(64) double lanes[kLanes];
        ei::pstore(lanes, ei::pandnot(all, clear[v]));
        for (int l = 0; l < kLanes; ++l) any_blocked = any_blocked || lanes[l] != 0.0;
      }
      if (!any_blocked) continue;
      for (int v = 0; v < kPackets; ++v) {
        free[v] = ei::pand(free[v], clear[v]);
        Packet contact = zero;
        if (c > 0.0) {
          // First contact: the smaller root of ww t^2 + 2 pw t + (pp - radius^2) = 0.
          const Packet root_of = ei::pmax(
              ei::psub(ei::pmul(pw[v], pw[v]), ei::pmul(ww[v], ei::pset1<Packet>(c))), zero);
          contact = ei::pdiv(ei::psub(ei::pnegate(pw[v]), ei::psqrt(root_of)), ww[v]);
          contact = ei::pmin(first_contact[v], contact);
        }
        first_contact[v] = ei::pselect(clear[v], first_contact[v], contact);
      }
    }
  }
  for (int v = 0; v < kPackets; ++v) {
    alignas(64) double lanes[kLanes];
    ei::pstore(lanes, free[v]);
    for (int l = 0; l < kLanes; ++l) free_out[v * kLanes + l] = lanes[l] != 0.0;
    ei::pstoreu(gap_out + v * kLanes, gap[v]);
    ei::pstoreu(first_contact_out + v * kLanes, first_contact[v]);
  }
}

}  // namespace
#endif

void ScoreCandidateGroup(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                         const Eigen::Ref<const Eigen::ArrayXd>& candidate_y,
                         const ThreatsRef& threats, double t_lim, CandidateScoresRef scores,
                         const ThreatsRef* more, double more_t_lim) {
  eigen_assert(candidate_x.size() == kCandidateGroup);
#ifdef EIGEN_VECTORIZE
  bool free[kCandidateGroup];
  double gap[kCandidateGroup];
  double first_contact[kCandidateGroup];
  const ThreatsRef* sets[2] = {&threats, more};
  const double limits[2] = {t_lim, more_t_lim};
  ScoreGroupInVectors(candidate_x.data(), candidate_y.data(), sets, limits, more ? 2 : 1, free, gap,
                      first_contact);
  for (Eigen::Index c = 0; c < kCandidateGroup; ++c) {
    scores.free[c] = free[c];
    scores.gap[c] = gap[c];
    scores.first_contact[c] = first_contact[c];
  }
#else
  using Block = Eigen::Array<double, kCandidateGroup, 1>;
  using Mask = Eigen::Array<bool, Eigen::Dynamic, 1, Eigen::ColMajor, kCandidateGroup, 1>;
  const Block x = candidate_x;
  const Block y = candidate_y;
  Mask free;
  Block gap;
  Block first_contact;
  ScoreBlock(x, y, threats, t_lim, free, gap, first_contact);
  if (more) {
    Mask more_free;
    Block more_gap;
    Block more_first_contact;
    ScoreBlock(x, y, *more, more_t_lim, more_free, more_gap, more_first_contact);
    free = free && more_free;
    gap = gap.min(more_gap);
    first_contact = first_contact.min(more_first_contact);
  }
  scores.free = free;
  scores.gap = gap;
  scores.first_contact = first_contact;
#endif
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
