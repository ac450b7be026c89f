#include "kernels/partition_indexed.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include "kernels/partition_simd.h"  // and <immintrin.h> with AVX2

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace mrcov::kernels {
namespace {

using Index = Eigen::Index;

// Tiles are cut and padded to multiples of the kernel's group of vectors (4 vectors of lanes),
// the unit below which it falls back to scalar lanes.
constexpr Index kGroup = 4 * simd::BestLanes<double>::kWidth;
static_assert(kFewRobots <= simd::kRegisterRobots, "see kFewRobots in the header");

// The candidate bound's safety margin, relative and absolute (see the header comment: rounding
// moves the chain of inequalities by about 2e-15 relative; the absolute term keeps the bound a
// normal number, so that the relative argument also holds near underflow).
constexpr double kRelativeMargin = 1e-9;
constexpr double kAbsoluteMargin = 1e-300;

double Bound(double u) { return u * (1.0 + kRelativeMargin) + kAbsoluteMargin; }

// Sorts the k distinct indices in [lowest, highest] of `index`: by a bitmap over the range when
// it is short against k log k (many candidates among few robots), else by std::sort. `mark`
// (one bit per robot) is all zero before and after.
void SortIndices(int* index, Index k, int lowest, int highest, uint64_t* mark) {
  const int first_word = lowest >> 6;
  const int last_word = highest >> 6;
  if (k < 16 || last_word - first_word >= 4 * k) {
    std::sort(index, index + k);
    return;
  }
  for (Index c = 0; c < k; ++c) mark[index[c] >> 6] |= uint64_t{1} << (index[c] & 63);
  Index out = 0;
  for (int w = first_word; w <= last_word; ++w) {
    for (uint64_t bits = mark[w]; bits != 0; bits &= bits - 1) {
      index[out++] = w * 64 + std::countr_zero(bits);
    }
    mark[w] = 0;
  }
}

// The squared distances from a robot to the nearest and to the farthest point of a box:
// ex * ex + ey * ey with ex = max(max(x0 - rx, rx - x1), 0) (likewise ey), and fx * fx + fy * fy
// with fx = max(|rx - x0|, |rx - x1|). Where SSE2 holds x and y in one vector's two lanes, the
// same values without branches: a branch on the robot's side of the box mispredicts about as
// often as not, and compilers branch on the scalar form's max with 0. The vector max may return
// the other of two equal arguments, which differ at most in the sign of a zero, and every
// result is squared. Robots' coordinates are finite (the grid's too): the forms differ only
// with a NaN coordinate, whose max with 0 is 0 here, and such a robot fails the corner test.
struct BoxDistances {
  double min_d2;
  double max_d2;
};

#if defined(__SSE2__)
class Box {
 public:
  Box(double x0, double x1, double y0, double y1)
      : low_(_mm_set_pd(y0, x0)), high_(_mm_set_pd(y1, x1)) {}
  BoxDistances To(double rx, double ry) const {
    const __m128d r = _mm_set_pd(ry, rx);
    const __m128d below = _mm_sub_pd(low_, r);   // x0 - rx, y0 - ry
    const __m128d above = _mm_sub_pd(r, high_);  // rx - x1, ry - y1
    const __m128d gap = _mm_max_pd(_mm_max_pd(below, above), _mm_setzero_pd());
    const __m128d sign = _mm_set1_pd(-0.0);
    const __m128d far = _mm_max_pd(_mm_andnot_pd(sign, below), _mm_andnot_pd(sign, above));
    return {SumOfLanes(_mm_mul_pd(gap, gap)), SumOfLanes(_mm_mul_pd(far, far))};
  }

 private:
  static double SumOfLanes(__m128d v) {
    return _mm_cvtsd_f64(_mm_add_sd(v, _mm_unpackhi_pd(v, v)));
  }
  __m128d low_;
  __m128d high_;
};
#else
class Box {
 public:
  Box(double x0, double x1, double y0, double y1) : x0_(x0), x1_(x1), y0_(y0), y1_(y1) {}
  BoxDistances To(double rx, double ry) const {
    const double ex = std::max(std::max(x0_ - rx, rx - x1_), 0.0);
    const double ey = std::max(std::max(y0_ - ry, ry - y1_), 0.0);
    const double fx = std::max(std::abs(rx - x0_), std::abs(rx - x1_));
    const double fy = std::max(std::abs(ry - y0_), std::abs(ry - y1_));
    return {ex * ex + ey * ey, fx * fx + fy * fy};
  }

 private:
  double x0_, x1_, y0_, y1_;
};
#endif

// The squared distances from a robot to the four corners of a box, one lane per corner where
// AVX2 holds them: the same operations in the same order as the scalar form, so the same values.
struct CornerDistances {
#if defined(__AVX2__)
  __m256d d2;
  void Measure(const double (&corner_x)[4], const double (&corner_y)[4], double rx, double ry) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(corner_x), _mm256_set1_pd(rx));
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(corner_y), _mm256_set1_pd(ry));
    d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
  }
  // Whether at some corner this robot is within `tolerance` of `other`'s squared distance.
  bool SomeCornerWithin(const CornerDistances& other, double tolerance) const {
    const __m256d limit = _mm256_add_pd(other.d2, _mm256_set1_pd(tolerance));
    return _mm256_movemask_pd(_mm256_cmp_pd(d2, limit, _CMP_LE_OQ)) != 0;
  }
#else
  double d2[4];
  void Measure(const double (&corner_x)[4], const double (&corner_y)[4], double rx, double ry) {
    for (int c = 0; c < 4; ++c) {
      const double dx = corner_x[c] - rx;
      const double dy = corner_y[c] - ry;
      d2[c] = dx * dx + dy * dy;
    }
  }
  bool SomeCornerWithin(const CornerDistances& other, double tolerance) const {
    bool within = false;  // all four corners, without branches
    for (int c = 0; c < 4; ++c) within = within | (d2[c] <= other.d2[c] + tolerance);
    return within;
  }
#endif
};

// The robots that can own a point of tile t, in increasing index order, with their coordinates,
// into scratch.candidate*; returns their count. `seed` is a robot near the previous tile (tiles
// come in k-d order, so neighbours follow each other); on return, the robot achieving U here.
//
// The gathering is conservative: a robot with min_j <= bound has a rounded distance to B along
// x, e = fl(x_j - max_x) say, with fl(e * e) <= bound, so e < reach = fl(sqrt(bound))
// (1 + 1e-9) rounded (else fl(e * e) >= fl(reach^2) > bound, the bound being normal), so
// x_j - max_x < reach exactly (reach is a double) and x_j <= fl(max_x + reach) by monotone
// rounding; CellX is monotone, so the gathered columns include x_j's. Likewise on every side.
Index FindCandidates(const SampleTiles& tiles, Index t, const RobotIndex& grid,
                     const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& robot_y, IndexedScratch& scratch,
                     int& seed) {
  const double bx0 = tiles.min_x[t];
  const double bx1 = tiles.max_x[t];
  const double by0 = tiles.min_y[t];
  const double by1 = tiles.max_y[t];
  const Box box(bx0, bx1, by0, by1);
  const int* start = grid.cell_start.data();
  const int stride = grid.cells_x;

  int* candidate = scratch.candidate.data();
  double* gathered_min = scratch.gathered_min_d2.data();
  double* gathered_max = scratch.gathered_max_d2.data();
  // per_robot(e) for the grid's entries in cells c0 ... c1 of one row: one contiguous range.
  auto visit = [&](int row, int c0, int c1, auto&& per_robot) {
    const int end = start[row * stride + c1 + 1];
    for (int e = start[row * stride + c0]; e < end; ++e) per_robot(e);
  };

  // A first U: the seed and the robots in the cells the box covers, whose distances are kept
  // for the gathering below. Without branches, as there: the first strictly smaller wins.
  double u = box.To(grid.x[seed], grid.y[seed]).max_d2;
  int best = seed;
  const int box_x0 = grid.CellX(bx0);
  const int box_x1 = grid.CellX(bx1);
  const int box_y0 = grid.CellY(by0);
  const int box_y1 = grid.CellY(by1);
  Index in_box = 0;
  for (int cy = box_y0; cy <= box_y1; ++cy) {
    visit(cy, box_x0, box_x1, [&](int e) {
      const auto [m, d] = box.To(grid.sorted_x[e], grid.sorted_y[e]);
      candidate[in_box] = grid.id[e];
      gathered_min[in_box] = m;
      gathered_max[in_box] = d;
      ++in_box;
      best = d < u ? grid.id[e] : best;
      u = d < u ? d : u;
    });
  }

  // Every robot with min_j <= Bound(u) lies in the box widened by `reach`: gather those, the
  // box's cells' from above and the rest of the widened rectangle's, and tighten U on the way.
  // The box's cells, visited a second time, could not tighten U (none is below it), and the
  // candidates are sorted by index below, so the result is a visit of the whole rectangle's.
  const double first_bound = Bound(u);
  Index gathered = 0;
  for (Index g = 0; g < in_box; ++g) {
    const bool near = gathered_min[g] <= first_bound;
    candidate[gathered] = candidate[g];
    gathered_min[gathered] = gathered_min[g];
    gathered_max[gathered] = gathered_max[g];
    gathered += near ? 1 : 0;
  }
  const double reach = std::sqrt(first_bound) * (1.0 + 1e-9);
  const int cx0 = grid.CellX(bx0 - reach);
  const int cx1 = grid.CellX(bx1 + reach);
  const int cy0 = grid.CellY(by0 - reach);
  const int cy1 = grid.CellY(by1 + reach);
  // Branch-free: most robots of the rectangle fail the test, unpredictably.
  auto gather = [&](int e) {
    const auto [m, d] = box.To(grid.sorted_x[e], grid.sorted_y[e]);
    candidate[gathered] = grid.id[e];
    gathered_min[gathered] = m;
    gathered_max[gathered] = d;
    gathered += m <= first_bound ? 1 : 0;
    best = d < u ? grid.id[e] : best;
    u = std::min(d, u);
  };
  for (int cy = cy0; cy <= cy1; ++cy) {
    if (cy < box_y0 || cy > box_y1) {
      visit(cy, cx0, cx1, gather);
    } else {
      visit(cy, cx0, box_x0 - 1, gather);
      visit(cy, box_x1 + 1, cx1, gather);
    }
  }

  // Keep those within the tightened bound whose half-plane against robot `best` reaches a
  // corner of the box (the second filter of the header comment).
  const double bound = Bound(u);
  const double corner_x[4] = {bx0, bx1, bx0, bx1};
  const double corner_y[4] = {by0, by0, by1, by1};
  CornerDistances best_corners;
  best_corners.Measure(corner_x, corner_y, grid.x[best], grid.y[best]);
  Index k = 0;
  int lowest = static_cast<int>(grid.n_points);
  int highest = 0;
  for (Index g = 0; g < gathered; ++g) {
    const int j = candidate[g];
    const double tolerance = kRelativeMargin * (gathered_max[g] + u) + kAbsoluteMargin;
    CornerDistances corners;
    corners.Measure(corner_x, corner_y, grid.x[j], grid.y[j]);
    const bool keep =
        corners.SomeCornerWithin(best_corners, tolerance) & (gathered_min[g] <= bound);
    candidate[k] = j;
    k += keep ? 1 : 0;
    lowest = keep ? std::min(lowest, j) : lowest;
    highest = keep ? std::max(highest, j) : highest;
  }
  SortIndices(candidate, k, lowest, highest, scratch.mark.data());
  for (Index c = 0; c < k; ++c) {
    scratch.candidate_x[c] = robot_x[candidate[c]];
    scratch.candidate_y[c] = robot_y[candidate[c]];
  }
  seed = best;
  return k;
}

// FindCandidates for at most kFewRobots robots, without the grid: every robot's distances to
// the box, and the second test against every robot instead of only the one achieving U. Any
// robot a gives a valid second test (the header's argument holds for every a, with max_a for
// U), so this keeps every robot the grid's search keeps but the ones another robot shuts out of
// the whole box. Which non-owners a tile carries changes no sum: a robot owning no sample of
// the tile is under no lane's mask, and adds zero to its cell.
Index FindCandidatesAmongAll(const SampleTiles& tiles, Index t,
                             const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                             const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                             IndexedScratch& scratch) {
  const double bx0 = tiles.min_x[t];
  const double bx1 = tiles.max_x[t];
  const double by0 = tiles.min_y[t];
  const double by1 = tiles.max_y[t];
  const double corner_x[4] = {bx0, bx1, bx0, bx1};
  const double corner_y[4] = {by0, by0, by1, by1};
  const Box box(bx0, bx1, by0, by1);
  const Index n = robot_x.size();
  eigen_assert(n <= kFewRobots);
  double min_d2[kFewRobots];
  double max_d2[kFewRobots];
  CornerDistances corners[kFewRobots];
  double u = std::numeric_limits<double>::infinity();
  for (Index j = 0; j < n; ++j) {
    const double rx = robot_x[j];
    const double ry = robot_y[j];
    const BoxDistances to_box = box.To(rx, ry);
    min_d2[j] = to_box.min_d2;
    max_d2[j] = to_box.max_d2;
    u = std::min(u, max_d2[j]);
    corners[j].Measure(corner_x, corner_y, rx, ry);
  }
  const double bound = Bound(u);
  Index k = 0;
  for (Index j = 0; j < n; ++j) {
    bool keep = min_d2[j] <= bound;
    for (Index a = 0; a < n && keep; ++a) {
      const double tolerance = kRelativeMargin * (max_d2[j] + max_d2[a]) + kAbsoluteMargin;
      keep = corners[j].SomeCornerWithin(corners[a], tolerance);
    }
    if (!keep) continue;
    scratch.candidate[k] = static_cast<int>(j);
    scratch.candidate_x[k] = robot_x[j];
    scratch.candidate_y[k] = robot_y[j];
    ++k;
  }
  return k;
}

// The candidates of tile t, by whichever search suits the number of robots.
Index TileCandidates(const SampleTiles& tiles, Index t, const RobotIndex& grid,
                     const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& robot_y, IndexedScratch& scratch,
                     int& seed) {
  if (robot_x.size() <= kFewRobots) {
    return FindCandidatesAmongAll(tiles, t, robot_x, robot_y, scratch);
  }
  eigen_assert(grid.n_points == robot_x.size());
  return FindCandidates(tiles, t, grid, robot_x, robot_y, scratch, seed);
}

simd::Problem<double> TileProblem(const SampleTiles& tiles, Index t, const IndexedScratch& scratch,
                                  Index k) {
  const Index b = tiles.begin[t];
  return {tiles.x.data() + b,
          tiles.y.data() + b,
          tiles.weight.data() + b,
          tiles.begin[t + 1] - b,
          scratch.candidate_x.data(),
          scratch.candidate_y.data(),
          k};
}

}  // namespace

Index DefaultTileSize(Index n_samples, Index n_robots) {
  const Index per_cell = n_robots > 0 ? n_samples / n_robots : n_samples;
  return std::clamp<Index>(per_cell, 128, 1024);
}

void MakeSampleTiles(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                     const Eigen::Ref<const Eigen::ArrayXd>& sample_weight, Index tile_size,
                     SampleTiles& tiles) {
  const Index s = sample_x.size();
  tile_size = std::max(tile_size, kGroup);
  std::vector<int> order(static_cast<size_t>(s));
  std::iota(order.begin(), order.end(), 0);
  // k-d split, left half first, so that consecutive tiles are neighbours. Split points are
  // multiples of kGroup from the start, so only the last tile needs padding. Ties in the
  // coordinate are broken by index: the halves are then the same sets on every platform.
  std::vector<std::pair<Index, Index>> leaves;
  std::vector<std::pair<Index, Index>> pending;
  if (s > 0) pending.push_back({0, s});
  while (!pending.empty()) {
    const auto [b, e] = pending.back();
    pending.pop_back();
    if (e - b <= tile_size) {
      leaves.push_back({b, e});
      continue;
    }
    double x0 = sample_x[order[b]], x1 = x0, y0 = sample_y[order[b]], y1 = y0;
    for (Index i = b; i < e; ++i) {
      x0 = std::min(x0, sample_x[order[i]]);
      x1 = std::max(x1, sample_x[order[i]]);
      y0 = std::min(y0, sample_y[order[i]]);
      y1 = std::max(y1, sample_y[order[i]]);
    }
    const bool along_x = x1 - x0 >= y1 - y0;
    const Eigen::Ref<const Eigen::ArrayXd>& c = along_x ? sample_x : sample_y;
    const Index half = ((e - b) / 2 + kGroup / 2) / kGroup * kGroup;
    const Index mid = b + std::clamp<Index>(half, kGroup, e - b - 1);
    std::nth_element(order.begin() + b, order.begin() + mid, order.begin() + e,
                     [&](int p, int q) { return c[p] < c[q] || (c[p] == c[q] && p < q); });
    pending.push_back({mid, e});
    pending.push_back({b, mid});
  }

  const Index n_tiles = static_cast<Index>(leaves.size());
  Index n_slots = 0;
  tiles.max_tile = 0;
  for (const auto& [b, e] : leaves) {
    const Index padded = (e - b + kGroup - 1) / kGroup * kGroup;
    n_slots += padded;
    tiles.max_tile = std::max(tiles.max_tile, padded);
  }
  tiles.n_samples = s;
  for (Eigen::ArrayXd* a : {&tiles.x, &tiles.y, &tiles.weight}) a->resize(n_slots);
  tiles.source.resize(n_slots);
  tiles.begin.resize(n_tiles + 1);
  for (Eigen::ArrayXd* a : {&tiles.min_x, &tiles.max_x, &tiles.min_y, &tiles.max_y}) {
    a->resize(n_tiles);
  }
  Index slot = 0;
  for (Index t = 0; t < n_tiles; ++t) {
    const auto [b, e] = leaves[static_cast<size_t>(t)];
    // Within a tile, samples in the caller's order: the layout depends on the sets alone.
    std::sort(order.begin() + b, order.begin() + e);
    tiles.begin[t] = static_cast<int>(slot);
    const Index padded = (e - b + kGroup - 1) / kGroup * kGroup;
    for (Index i = 0; i < padded; ++i) {
      const int from = order[static_cast<size_t>(std::min(b + i, e - 1))];
      tiles.x[slot + i] = sample_x[from];
      tiles.y[slot + i] = sample_y[from];
      tiles.source[slot + i] = b + i < e ? from : -1;
    }
    const auto seg = [&](const Eigen::ArrayXd& a) { return a.segment(slot, padded); };
    tiles.min_x[t] = seg(tiles.x).minCoeff();
    tiles.max_x[t] = seg(tiles.x).maxCoeff();
    tiles.min_y[t] = seg(tiles.y).minCoeff();
    tiles.max_y[t] = seg(tiles.y).maxCoeff();
    slot += padded;
  }
  tiles.begin[n_tiles] = static_cast<int>(slot);
  SetTileWeights(sample_weight, tiles);
  // The single-owner sums: the kernel's own, run with one robot (anywhere: every sample is its).
  for (Eigen::ArrayXd* a : {&tiles.single_mass, &tiles.single_moment_x, &tiles.single_moment_y}) {
    a->setZero(n_tiles);
  }
  const double origin = 0.0;
  for (Index t = 0; t < n_tiles; ++t) {
    const Index b = tiles.begin[t];
    simd::Sums sums{&tiles.single_mass[t], &tiles.single_moment_x[t], &tiles.single_moment_y[t]};
    simd::Fused(
        simd::Problem<double>{tiles.x.data() + b, tiles.y.data() + b, tiles.weight.data() + b,
                              tiles.begin[t + 1] - b, &origin, &origin, 1},
        sums, /*objective=*/false);
  }
  tiles.single_sums_valid = true;
}

void SetTileWeights(const Eigen::Ref<const Eigen::ArrayXd>& sample_weight, SampleTiles& tiles) {
  for (Index i = 0; i < tiles.source.size(); ++i) {
    tiles.weight[i] = tiles.source[i] >= 0 ? sample_weight[tiles.source[i]] : 0.0;
  }
  tiles.single_sums_valid = false;
}

Index MaxTileSlots(Index tile_size) {
  return (std::max(tile_size, kGroup) + kGroup - 1) / kGroup * kGroup;
}

void IndexedScratch::Reserve(Index n_robots, Index max_tile) {
  robots.Reserve(n_robots);
  candidate.resize(n_robots);
  for (Eigen::ArrayXd* a : {&candidate_x, &candidate_y, &gathered_min_d2, &gathered_max_d2,
                            &tile_mass, &tile_moment_x, &tile_moment_y}) {
    a->resize(n_robots);
  }
  tile_owner.resize(max_tile);
  mark = Eigen::Array<uint64_t, Eigen::Dynamic, 1>::Zero((n_robots + 63) / 64);
}

double AssignAndAccumulateIndexed(const SampleTiles& tiles, const RobotIndex& robots,
                                  const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                                  const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                                  IndexedScratch& scratch, CellMomentsRef cells, bool objective) {
  cells.mass.setZero();
  cells.moment_x.setZero();
  cells.moment_y.setZero();
  if (robot_x.size() == 0) return 0.0;
  double h = 0.0;
  int seed = 0;
  for (Index t = 0; t + 1 < tiles.begin.size(); ++t) {
    const Index k = TileCandidates(tiles, t, robots, robot_x, robot_y, scratch, seed);
    // One candidate owns every sample of the tile (a finite robot: a NaN owns none), so its
    // sums are the tile's single-owner sums.
    if (k == 1 && !objective && tiles.single_sums_valid && std::isfinite(scratch.candidate_x[0]) &&
        std::isfinite(scratch.candidate_y[0])) {
      const int j = scratch.candidate[0];
      cells.mass[j] += tiles.single_mass[t];
      cells.moment_x[j] += tiles.single_moment_x[t];
      cells.moment_y[j] += tiles.single_moment_y[t];
      continue;
    }
    scratch.tile_mass.head(k).setZero();
    scratch.tile_moment_x.head(k).setZero();
    scratch.tile_moment_y.head(k).setZero();
    simd::Sums sums{scratch.tile_mass.data(), scratch.tile_moment_x.data(),
                    scratch.tile_moment_y.data()};
    simd::Fused(TileProblem(tiles, t, scratch, k), sums, objective);
    for (Index c = 0; c < k; ++c) {
      const int j = scratch.candidate[c];
      cells.mass[j] += scratch.tile_mass[c];
      cells.moment_x[j] += scratch.tile_moment_x[c];
      cells.moment_y[j] += scratch.tile_moment_y[c];
    }
    h += sums.objective;
  }
  return objective ? h : std::numeric_limits<double>::quiet_NaN();
}

void AssignNearestIndexed(const SampleTiles& tiles, const RobotIndex& robots,
                          const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                          const Eigen::Ref<const Eigen::ArrayXd>& robot_y, IndexedScratch& scratch,
                          Eigen::Ref<Eigen::ArrayXi> owner) {
  static_assert(sizeof(int) == sizeof(int32_t));
  if (robot_x.size() == 0) return;
  int seed = 0;
  for (Index t = 0; t + 1 < tiles.begin.size(); ++t) {
    const Index k = TileCandidates(tiles, t, robots, robot_x, robot_y, scratch, seed);
    int32_t* local = reinterpret_cast<int32_t*>(scratch.tile_owner.data());
    simd::Nearest<double, false>(TileProblem(tiles, t, scratch, k), local);
    for (Index s = tiles.begin[t]; s < tiles.begin[t + 1]; ++s) {
      const int from = tiles.source[s];
      if (from >= 0) owner[from] = scratch.candidate[local[s - tiles.begin[t]]];
    }
  }
}

bool IndexedRouteWins(Index n_samples, Index n_robots) {
  return n_robots >= kIndexedMinRobots &&
         static_cast<double>(n_samples) * static_cast<double>(n_robots) >= kIndexedMinPairs;
}

}  // namespace mrcov::kernels
