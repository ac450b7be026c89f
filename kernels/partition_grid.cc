#include "kernels/partition_grid.h"

#include <cmath>
#include <limits>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace mrcov::kernels {
namespace {

using Index = Eigen::Index;

// The scalar brute force for one sample: strict comparison in index order, ties to the lowest.
Index NearestScalar(double qx, double qy, const double* rx, const double* ry, Index begin,
                    Index end, double& best_d2) {
  Index best = 0;
  best_d2 = std::numeric_limits<double>::infinity();
  for (Index j = begin; j < end; ++j) {
    const double dx = qx - rx[j];
    const double dy = qy - ry[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_d2) {
      best_d2 = d2;
      best = j;
    }
  }
  return best;
}

// The same owner as NearestScalar over all robots. With AVX-512, lanes run across robots: each
// lane keeps the strict running minimum of its robots (j = lane mod 8, in index order), then the
// smallest d2 across lanes wins, the lowest index among equal ones; the tail robots, all of
// higher index, must be strictly nearer.
Index Nearest(double qx, double qy, const double* rx, const double* ry, Index n) {
#if defined(__AVX512F__)
  const Index bulk = n - n % 8;
  if (bulk > 0) {
    const __m512d x = _mm512_set1_pd(qx);
    const __m512d y = _mm512_set1_pd(qy);
    __m512d best = _mm512_set1_pd(std::numeric_limits<double>::infinity());
    __m512d owner = _mm512_setzero_pd();
    __m512d index = _mm512_setr_pd(0, 1, 2, 3, 4, 5, 6, 7);
    const __m512d eight = _mm512_set1_pd(8.0);
    for (Index j = 0; j < bulk; j += 8) {
      const __m512d dx = _mm512_sub_pd(x, _mm512_loadu_pd(rx + j));
      const __m512d dy = _mm512_sub_pd(y, _mm512_loadu_pd(ry + j));
      const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
      const __mmask8 closer = _mm512_cmp_pd_mask(d2, best, _CMP_LT_OQ);
      best = _mm512_min_pd(d2, best);
      owner = _mm512_mask_blend_pd(closer, owner, index);
      index = _mm512_add_pd(index, eight);
    }
    const double best_d2 = _mm512_reduce_min_pd(best);
    const __mmask8 at_best = _mm512_cmp_pd_mask(best, _mm512_set1_pd(best_d2), _CMP_EQ_OQ);
    Index result = static_cast<Index>(_mm512_mask_reduce_min_pd(at_best, owner));
    if (best_d2 == std::numeric_limits<double>::infinity()) result = 0;
    double tail_d2 = 0.0;
    const Index tail = NearestScalar(qx, qy, rx, ry, bulk, n, tail_d2);
    return tail_d2 < best_d2 ? tail : result;
  }
#endif
  double best_d2 = 0.0;
  return NearestScalar(qx, qy, rx, ry, 0, n, best_d2);
}

// Calls visit(first, last, owner) for each interval [first, last] of sample indices of row r
// that one robot owns, left to right. Along the row's line, robot j overtakes the current owner
// o only if it lies to o's right, at x* where (x - x_j)^2 + dy_j^2 = (x - x_o)^2 + dy_o^2; the
// nearest such x* estimates the interval's end, and the exact comparison corrects it.
template <class Visit>
void WalkRow(const GridRows& rows, Index r, const double* sample_x, const double* rx,
             const double* ry, Index n, Visit&& visit) {
  const Index first = rows.begin[r];
  const Index m = rows.begin[r + 1] - first;
  const double y = rows.y[r];
  const double* x = sample_x + first;
  Index c = 0;
  Index o = Nearest(x[0], y, rx, ry, n);
  while (c < m) {
    const double dyo = y - ry[o];
    const double ko = rx[o] * rx[o] + dyo * dyo;
    double x_end = std::numeric_limits<double>::infinity();
    for (Index j = 0; j < n; ++j) {
      if (rx[j] <= rx[o]) continue;
      const double dyj = y - ry[j];
      x_end = std::min(x_end, (rx[j] * rx[j] + dyj * dyj - ko) / (2.0 * (rx[j] - rx[o])));
    }
    const double column = std::floor((x_end - rows.x0[r]) / rows.spacing);
    Index e = m - 1;
    if (column < static_cast<double>(c)) {
      e = c;
    } else if (column < static_cast<double>(m - 1)) {
      e = static_cast<Index>(column);
    }
    while (e > c && Nearest(x[e], y, rx, ry, n) != o) --e;
    while (e + 1 < m && Nearest(x[e + 1], y, rx, ry, n) == o) ++e;
    visit(first + c, first + e, o);
    c = e + 1;
    if (c < m) o = Nearest(x[c], y, rx, ry, n);
  }
}

}  // namespace

bool MakeGridRows(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                  const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                  const Eigen::Ref<const Eigen::ArrayXd>& sample_weight, GridRows& rows) {
  const Index s = sample_x.size();
  if (s == 0) return false;
  // Rows: maximal runs of equal y. The spacing: the first step inside a row.
  Index n_rows = 1;
  double spacing = 0.0;
  for (Index i = 1; i < s; ++i) {
    if (sample_y[i] != sample_y[i - 1]) {
      ++n_rows;
    } else if (spacing == 0.0) {
      spacing = sample_x[i] - sample_x[i - 1];
    }
  }
  if (!(spacing > 0.0)) return false;
  rows.spacing = spacing;
  rows.y.resize(n_rows);
  rows.x0.resize(n_rows);
  rows.begin.resize(n_rows + 1);
  for (Eigen::ArrayXd* p : {&rows.prefix_w, &rows.prefix_wx, &rows.prefix_wy, &rows.prefix_wxx}) {
    p->resize(s + n_rows);
  }
  Index r = -1;
  for (Index i = 0; i < s; ++i) {
    const bool new_row = i == 0 || sample_y[i] != sample_y[i - 1];
    if (new_row) {
      ++r;
      rows.y[r] = sample_y[i];
      rows.x0[r] = sample_x[i];
      rows.begin[r] = static_cast<int>(i);
      rows.prefix_w[i + r] = rows.prefix_wx[i + r] = rows.prefix_wy[i + r] =
          rows.prefix_wxx[i + r] = 0.0;
    } else {
      // Equally spaced, left to right: the walk's estimate relies on it (not its exactness).
      const double step = sample_x[i] - sample_x[i - 1];
      if (!(std::abs(step - spacing) <= 1e-6 * spacing)) return false;
    }
    const double w = sample_weight[i];
    const double x = sample_x[i];
    rows.prefix_w[i + r + 1] = rows.prefix_w[i + r] + w;
    rows.prefix_wx[i + r + 1] = rows.prefix_wx[i + r] + w * x;
    rows.prefix_wy[i + r + 1] = rows.prefix_wy[i + r] + w * sample_y[i];
    rows.prefix_wxx[i + r + 1] = rows.prefix_wxx[i + r] + w * x * x;
  }
  rows.begin[n_rows] = static_cast<int>(s);
  return true;
}

double AssignAndAccumulateGrid(const GridRows& rows,
                               const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                               const Eigen::Ref<const Eigen::ArrayXd>& /*sample_y*/,
                               const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                               const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                               CellMomentsRef cells) {
  cells.mass.setZero();
  cells.moment_x.setZero();
  cells.moment_y.setZero();
  const Index n = robot_x.size();
  if (n == 0) return 0.0;
  double objective = 0.0;
  for (Index r = 0; r + 1 < rows.begin.size(); ++r) {
    const double y = rows.y[r];
    WalkRow(rows, r, sample_x.data(), robot_x.data(), robot_y.data(), n,
            [&](Index first, Index last, Index o) {
              const Index lo = first + r;
              const Index hi = last + r + 1;
              const double w = rows.prefix_w[hi] - rows.prefix_w[lo];
              const double wx = rows.prefix_wx[hi] - rows.prefix_wx[lo];
              const double wxx = rows.prefix_wxx[hi] - rows.prefix_wxx[lo];
              cells.mass[o] += w;
              cells.moment_x[o] += wx;
              cells.moment_y[o] += rows.prefix_wy[hi] - rows.prefix_wy[lo];
              // sum w ((x - x_o)^2 + (y - y_o)^2), expanded over the interval (eq. 3.10).
              const double dy = y - robot_y[o];
              objective += wxx - 2.0 * robot_x[o] * wx + (robot_x[o] * robot_x[o] + dy * dy) * w;
            });
  }
  return objective;
}

void AssignNearestGrid(const GridRows& rows, const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                       const Eigen::Ref<const Eigen::ArrayXd>& /*sample_y*/,
                       const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                       const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                       Eigen::Ref<Eigen::ArrayXi> owner) {
  const Index n = robot_x.size();
  if (n == 0) return;
  for (Index r = 0; r + 1 < rows.begin.size(); ++r) {
    WalkRow(rows, r, sample_x.data(), robot_x.data(), robot_y.data(), n,
            [&](Index first, Index last, Index o) {
              owner.segment(first, last - first + 1).setConstant(static_cast<int>(o));
            });
  }
}

double MeanRowLength(const GridRows& rows) {
  const double n_rows = static_cast<double>(rows.begin.size() - 1);
  return static_cast<double>(rows.begin[rows.begin.size() - 1]) / n_rows;
}

bool GridRouteWins(const GridRows& rows, Eigen::Index n_robots) {
  return MeanRowLength(rows) >=
         kGridRowLengthFactor * std::pow(static_cast<double>(n_robots), 0.25);
}

}  // namespace mrcov::kernels
