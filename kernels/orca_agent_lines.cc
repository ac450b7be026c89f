// AppendAgentLines (kernels/orca.h): AgentLine over a robot's neighbours, four at a time with
// AVX2.

#include <cstddef>
#include <vector>

#include "kernels/orca.h"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace mrcov::kernels {

#if defined(__AVX2__)
namespace {

// AgentLine of kernels/orca.cc in four lanes. Each value is the scalar form's operation on the
// same operands: w = w_rel - inv * rel with inv the horizon's or, for an overlapping pair, the
// step's inverse; the cut-off circle's projection, which an overlapping pair always takes; and
// the leg's, left or right as the sign of det(rel, w) says. A lane's unused branch may hold
// NaN or infinity, and is never selected.
struct FourLines {
  __m256d point_x, point_y, direction_x, direction_y;
};

FourLines FourAgentLines(const AgentNeighbours& b, std::ptrdiff_t t, Vec2d velocity_a,
                         double inv_horizon, double inv_step) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d rx = _mm256_loadu_pd(b.rel_x + t);
  const __m256d ry = _mm256_loadu_pd(b.rel_y + t);
  const __m256d vax = _mm256_set1_pd(velocity_a.x);
  const __m256d vay = _mm256_set1_pd(velocity_a.y);
  const __m256d wrx = _mm256_sub_pd(vax, _mm256_loadu_pd(b.velocity_x + t));
  const __m256d wry = _mm256_sub_pd(vay, _mm256_loadu_pd(b.velocity_y + t));
  const __m256d radius = _mm256_loadu_pd(b.combined_radius + t);
  const __m256d dist_sq = _mm256_add_pd(_mm256_mul_pd(rx, rx), _mm256_mul_pd(ry, ry));
  const __m256d radius_sq = _mm256_mul_pd(radius, radius);
  const __m256d apart = _mm256_cmp_pd(dist_sq, radius_sq, _CMP_GT_OQ);
  const __m256d inv =
      _mm256_blendv_pd(_mm256_set1_pd(inv_step), _mm256_set1_pd(inv_horizon), apart);
  const __m256d wx = _mm256_sub_pd(wrx, _mm256_mul_pd(inv, rx));
  const __m256d wy = _mm256_sub_pd(wry, _mm256_mul_pd(inv, ry));
  const __m256d w_length_sq = _mm256_add_pd(_mm256_mul_pd(wx, wx), _mm256_mul_pd(wy, wy));
  const __m256d w_dot_rel = _mm256_add_pd(_mm256_mul_pd(wx, rx), _mm256_mul_pd(wy, ry));
  const __m256d behind =
      _mm256_and_pd(_mm256_cmp_pd(w_dot_rel, _mm256_setzero_pd(), _CMP_LT_OQ),
                    _mm256_cmp_pd(_mm256_mul_pd(w_dot_rel, w_dot_rel),
                                  _mm256_mul_pd(radius_sq, w_length_sq), _CMP_GT_OQ));
  // The cut-off circle: unit w turned clockwise, and u = (cutoff radius - |w|) unit w.
  const __m256d w_length = _mm256_sqrt_pd(w_length_sq);
  const __m256d unit_x = _mm256_div_pd(wx, w_length);
  const __m256d unit_y = _mm256_div_pd(wy, w_length);
  const __m256d to_rim = _mm256_sub_pd(_mm256_mul_pd(radius, inv), w_length);
  const __m256d circle_ux = _mm256_mul_pd(to_rim, unit_x);
  const __m256d circle_uy = _mm256_mul_pd(to_rim, unit_y);
  // The legs: (rel.x leg - rel.y r, rel.x r + rel.y leg) / |rel|^2 on the left, and
  // (-(rel.x leg + rel.y r), -(-rel.x r + rel.y leg)) / |rel|^2 on the right.
  const __m256d leg = _mm256_sqrt_pd(_mm256_sub_pd(dist_sq, radius_sq));
  const __m256d det = _mm256_sub_pd(_mm256_mul_pd(rx, wy), _mm256_mul_pd(ry, wx));
  const __m256d left = _mm256_cmp_pd(det, _mm256_setzero_pd(), _CMP_GT_OQ);
  const __m256d x_leg = _mm256_mul_pd(rx, leg);
  const __m256d y_radius = _mm256_mul_pd(ry, radius);
  const __m256d y_leg = _mm256_mul_pd(ry, leg);
  const __m256d left_x = _mm256_sub_pd(x_leg, y_radius);
  const __m256d left_y = _mm256_add_pd(_mm256_mul_pd(rx, radius), y_leg);
  const __m256d right_x = _mm256_xor_pd(_mm256_add_pd(x_leg, y_radius), sign);
  const __m256d right_y =
      _mm256_xor_pd(_mm256_add_pd(_mm256_mul_pd(_mm256_xor_pd(rx, sign), radius), y_leg), sign);
  const __m256d leg_dx = _mm256_div_pd(_mm256_blendv_pd(right_x, left_x, left), dist_sq);
  const __m256d leg_dy = _mm256_div_pd(_mm256_blendv_pd(right_y, left_y, left), dist_sq);
  // u: from w_rel to its foot on the leg.
  const __m256d along = _mm256_add_pd(_mm256_mul_pd(wrx, leg_dx), _mm256_mul_pd(wry, leg_dy));
  const __m256d leg_ux = _mm256_sub_pd(_mm256_mul_pd(along, leg_dx), wrx);
  const __m256d leg_uy = _mm256_sub_pd(_mm256_mul_pd(along, leg_dy), wry);
  // The circle where AgentLine takes it: the pair overlaps (not apart, NaN included), or w is
  // behind the cut-off centre within the legs' angle.
  const __m256d circle =
      _mm256_or_pd(_mm256_andnot_pd(apart, _mm256_castsi256_pd(_mm256_set1_epi64x(-1))), behind);
  const __m256d ux = _mm256_blendv_pd(leg_ux, circle_ux, circle);
  const __m256d uy = _mm256_blendv_pd(leg_uy, circle_uy, circle);
  const __m256d share = _mm256_loadu_pd(b.share + t);
  return {_mm256_add_pd(vax, _mm256_mul_pd(share, ux)),
          _mm256_add_pd(vay, _mm256_mul_pd(share, uy)), _mm256_blendv_pd(leg_dx, unit_y, circle),
          _mm256_blendv_pd(leg_dy, _mm256_xor_pd(unit_x, sign), circle)};
}

}  // namespace
#endif

void AppendAgentLines(const AgentNeighbours& neighbours, std::ptrdiff_t begin, std::ptrdiff_t end,
                      Vec2d velocity_a, double time_horizon, double time_step,
                      std::vector<OrcaLine>& lines) {
  std::ptrdiff_t t = begin;
#if defined(__AVX2__)
  const double inv_horizon = 1.0 / time_horizon;
  const double inv_step = 1.0 / time_step;
  static_assert(kAgentLinesPadding >= 3, "the last vector's lanes past `end`");
  for (; t < end; t += 4) {
    const FourLines four = FourAgentLines(neighbours, t, velocity_a, inv_horizon, inv_step);
    alignas(32) double point_x[4], point_y[4], direction_x[4], direction_y[4];
    _mm256_store_pd(point_x, four.point_x);
    _mm256_store_pd(point_y, four.point_y);
    _mm256_store_pd(direction_x, four.direction_x);
    _mm256_store_pd(direction_y, four.direction_y);
    const int lanes = end - t < 4 ? static_cast<int>(end - t) : 4;
    for (int lane = 0; lane < lanes; ++lane) {
      if (neighbours.share[t + lane] > 0.0) {
        lines.push_back({{point_x[lane], point_y[lane]}, {direction_x[lane], direction_y[lane]}});
      }
    }
  }
#endif
  for (; t < end; ++t) {  // without AVX2
    if (!(neighbours.share[t] > 0.0)) continue;
    AgentPair pair;
    pair.rel_position = {neighbours.rel_x[t], neighbours.rel_y[t]};
    pair.velocity_a = velocity_a;
    pair.velocity_b = {neighbours.velocity_x[t], neighbours.velocity_y[t]};
    pair.combined_radius = neighbours.combined_radius[t];
    pair.share = neighbours.share[t];
    lines.push_back(AgentLine(pair, time_horizon, time_step));
  }
}

}  // namespace mrcov::kernels
