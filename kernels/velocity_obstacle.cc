#include "kernels/velocity_obstacle.h"

#include <cmath>
#include <limits>

namespace mrcov::kernels {
namespace {

// Earliest t in [0, t_lim] with ||p + t w|| = radius, knowing that the closest approach is
// inside the radius: the smaller root of (w.w) t^2 + 2 (p.w) t + (p.p - radius^2) = 0.
double FirstContactTime(double px, double py, double wx, double wy, double radius) {
  const double pp = px * px + py * py;
  const double c = pp - radius * radius;
  if (c <= 0.0) return 0.0;
  const double ww = wx * wx + wy * wy;
  const double pw = px * wx + py * wy;
  const double discriminant = pw * pw - ww * c;
  return (-pw - std::sqrt(std::max(discriminant, 0.0))) / ww;
}

}  // namespace

void ScoreCandidates(const Eigen::Ref<const Eigen::ArrayXd>& candidate_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& candidate_y, const ThreatsRef& threats,
                     double t_lim, CandidateScoresRef scores) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < candidate_x.size(); ++c) {
    bool free = true;
    double gap = kInfinity;
    double first_contact = kInfinity;
    for (Eigen::Index b = 0; b < threats.rel_x.size(); ++b) {
      const double px = threats.rel_x[b];
      const double py = threats.rel_y[b];
      const double wx = threats.vel_x[b] - candidate_x[c];
      const double wy = threats.vel_y[b] - candidate_y[c];
      const double radius = threats.radius[b];
      const ClosestApproach approach = ClosestApproachOf(px, py, wx, wy, t_lim);
      gap = std::min(gap, approach.distance - radius);
      const bool overlapping = px * px + py * py < radius * radius;
      const bool clear = overlapping ? (px * wx + py * wy > 0.0) : approach.distance >= radius;
      if (!clear) {
        free = false;
        first_contact = std::min(first_contact, FirstContactTime(px, py, wx, wy, radius));
      }
    }
    scores.free[c] = free;
    scores.gap[c] = gap;
    scores.first_contact[c] = first_contact;
  }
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
