#pragma once
// The Voronoi partition of any sample set (eqs. 3.2-3.4, 3.10) past brute force for many
// robots: the samples are grouped once into small spatial tiles; per iteration, each tile keeps
// only the robots that can own one of its samples, found on the robots' bucket grid
// (kernels/robot_index.h), and the vectorised kernel of kernels/partition_simd.h runs over the
// tile against those. O(S k + tiles x g) per iteration, k the candidates per tile (1-10 when a
// tile is about one robot cell) and g the robots gathered for them, instead of O(S n).
//
// Exactness. Let a tile's samples span the box B (their exact bounding box, so its corners are
// sample coordinates), and for robot j let min_j and max_j be its smallest and largest squared
// distance to B, computed with rounded operations; U = min_j max_j, achieved by robot a. Let q
// be a sample of the tile and o any robot of smallest computed d2(q, o) = dx*dx + dy*dy (the
// owner, or a robot tied with it). Every computed squared distance is the exact one times
// (1 +- 4 eps) at most (a rounded difference, two rounded squares and a rounded sum, all of
// positive terms), and q lies in B. A robot is a candidate when it passes two tests:
//  1. min_j <= U (1 + 1e-9) + 1e-300: o passes, as min_o <= d2(q, o) <= d2(q, a) <= max_a = U
//     in exact arithmetic up to a factor 1 + 20 eps ~ 1 + 2e-15;
//  2. some corner c of B has d2(c, j) <= d2(c, a) + 1e-9 (max_j + U) + 1e-300: the exact
//     d2(x, o) - d2(x, a) is affine in x, so its minimum over B is at a corner, and it is at
//     most 8 eps (max_o + U) at q, as the computed d2(q, o) <= d2(q, a); o passes.
// (The absolute 1e-300 keeps the bounds normal numbers, so the relative argument also holds
// near underflow.) So the candidates contain every robot tied for nearest. They are kept in
// increasing index order and the kernel computes the same d2 as brute force (same operands,
// same operations, no contraction) with the same strict comparison, so its first minimum is the
// lowest-index nearest robot: brute force's owner, bit for bit. The gathering of candidates
// from the grid is conservative too (see FindCandidates in the source). Only the sums' order
// differs: tile by tile, so mass, moments and objective agree within 1e-12 relative.

#include <Eigen/Core>
#include <cstdint>

#include "kernels/partition.h"
#include "kernels/robot_index.h"

namespace mrcov::kernels {

// The samples in tile order, built once per model (the samples are static; a drifting density
// changes only the weights: SetTileWeights). Tiles hold a multiple of the kernel's group of
// vectors (32 samples with AVX-512), so the kernel never takes its scalar tail: only the last
// tile needs padding, with copies of its last sample of weight zero, which add exactly zero to
// every sum.
struct SampleTiles {
  Eigen::ArrayXd x;       // (n_slots) samples of tile t in slots begin[t] .. begin[t + 1] - 1
  Eigen::ArrayXd y;       // (n_slots)
  Eigen::ArrayXd weight;  // (n_slots) 0 for padding
  Eigen::ArrayXi source;  // (n_slots) index into the caller's sample arrays, -1 for padding
  Eigen::ArrayXi begin;   // (n_tiles + 1)
  Eigen::ArrayXd min_x;   // (n_tiles) bounding box of the tile's samples
  Eigen::ArrayXd max_x;   // (n_tiles)
  Eigen::ArrayXd min_y;   // (n_tiles)
  Eigen::ArrayXd max_y;   // (n_tiles)
  Eigen::Index n_samples = 0;
  Eigen::Index max_tile = 0;  // slots of the largest tile
  // Each tile's sums when one robot owns all its samples, as the kernel adds them up (they do
  // not depend on where the robot is): a tile with a single candidate takes these instead of a
  // pass over its samples, when the objective is not asked for. Valid from MakeSampleTiles
  // until SetTileWeights changes the weights (a drifting density: then every tile is summed).
  Eigen::ArrayXd single_mass;      // (n_tiles)
  Eigen::ArrayXd single_moment_x;  // (n_tiles)
  Eigen::ArrayXd single_moment_y;  // (n_tiles)
  bool single_sums_valid = false;
};

// Samples per tile for S samples and n robots: about one robot cell's worth of samples, S / n,
// kept between 128 and 1024. Measured on random samples and robots (a sweep of 32 to 2048 per
// tile at S = 1e4 .. 1e6, n = 50 .. 5000): smaller tiles have fewer candidates but more
// per-tile work (the candidate search, the kernel's set-up and reductions), larger ones the
// reverse; one cell's worth was within 20% of the best size everywhere.
Eigen::Index DefaultTileSize(Eigen::Index n_samples, Eigen::Index n_robots);

// The most slots a tile of MakeSampleTiles(..., tile_size, ...) takes, padding included: what
// IndexedScratch needs before the samples are known (samples drawn per run).
Eigen::Index MaxTileSlots(Eigen::Index tile_size);

// Groups the samples into tiles of at most `tile_size` samples by recursive halving of the
// longer side of each group's bounding box (a k-d split at the median), so that tiles are
// compact whatever the samples' distribution. Deterministic. Allocates (set-up only).
void MakeSampleTiles(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                     const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                     const Eigen::Ref<const Eigen::ArrayXd>& sample_weight, Eigen::Index tile_size,
                     SampleTiles& tiles);

// Refreshes the tiles' weights from the caller's sample order, which invalidates the single
// owner sums. Allocates nothing.
void SetTileWeights(const Eigen::Ref<const Eigen::ArrayXd>& sample_weight, SampleTiles& tiles);

// Per-run buffers of the indexed route, sized once for n robots and one tile layout.
struct IndexedScratch {
  // Allocates (set-up only).
  void Reserve(Eigen::Index n_robots, const SampleTiles& tiles) {
    Reserve(n_robots, tiles.max_tile);
  }
  void Reserve(Eigen::Index n_robots, Eigen::Index max_tile);

  RobotIndex robots;               // built by AssignAndAccumulateBy (kernels/partition_route.h)
  Eigen::ArrayXi candidate;        // (n_robots) global indices, increasing
  Eigen::ArrayXd candidate_x;      // (n_robots)
  Eigen::ArrayXd candidate_y;      // (n_robots)
  Eigen::ArrayXd gathered_min_d2;  // (n_robots) min_j of each robot gathered from the grid
  Eigen::ArrayXd gathered_max_d2;  // (n_robots) max_j of the same
  Eigen::ArrayXd tile_mass;        // (n_robots) the tile's sums, per candidate
  Eigen::ArrayXd tile_moment_x;    // (n_robots)
  Eigen::ArrayXd tile_moment_y;    // (n_robots)
  Eigen::ArrayXi tile_owner;       // (max_tile) the tile's owners, as candidate numbers
  Eigen::Array<uint64_t, Eigen::Dynamic, 1> mark;  // (n_robots / 64, rounded up) all zero
};

// Up to this many robots, a tile's candidates are found by testing every robot, without the
// bucket grid (which `robots` then need not hold): cheaper than the grid for few robots, and
// tighter (see FindCandidatesAmongAll in the source). No more than the fused kernel keeps in
// registers (kRegisterRobots in partition_simd.h): a tile's sums do not depend on which robots
// owning none of its samples are among its candidates as long as the kernel takes the same
// path, and with more robots a tighter set could move a tile from the scatter path (separate
// multiply and add) to the register path (fused multiply-add), changing the last bits.
inline constexpr Eigen::Index kFewRobots = 8;

// AssignAndAccumulate on the samples `tiles` was built from, `robots` built from (robot_x,
// robot_y) this iteration (when there are more than kFewRobots) (finite coordinates; samples may be
// infinite, as for brute force). Owners are brute force's exactly (see the header comment); sums
// within 1e-12 relative. Overwrites `cells`; allocates nothing. Without `objective` it returns NaN
// instead of H, and the cells' sums are the same bit for bit.
double AssignAndAccumulateIndexed(const SampleTiles& tiles, const RobotIndex& robots,
                                  const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                                  const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                                  IndexedScratch& scratch, CellMomentsRef cells,
                                  bool objective = true);

// The owners the indexed route assigns, in the caller's sample order (for the tests: they must
// equal AssignNearest's). Allocates nothing.
void AssignNearestIndexed(const SampleTiles& tiles, const RobotIndex& robots,
                          const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                          const Eigen::Ref<const Eigen::ArrayXd>& robot_y, IndexedScratch& scratch,
                          Eigen::Ref<Eigen::ArrayXi> owner);

// Whether the indexed route is expected to beat the vectorised brute force. Brute force costs
// S n vectorised pairs; the indexed route about S k pairs plus a candidate search per tile and
// the grid's build. Measured on bench_partition's IndexedBreakEven benchmarks (random samples
// and robots, medians of 5, core 1), brute force's time over the indexed route's: at n = 2,
// 0.7-0.9 (brute force wins); n = 3, 0.8-1.1; n = 4, 1.4-1.5 at S = 1e4 .. 1e5, 1.0 at S = 1e3
// and 0.95 at S = 1e6 (both stream the samples from memory); n = 6, 1.1-3.0; n = 8, 1.2-4.3.
// Hence n >= 4, and S n >= 1e4 keeps the smallest problems (S = 1e3 and n < 10: within 10-25%
// either way, too few tiles to amortise the search) on brute force.
inline constexpr Eigen::Index kIndexedMinRobots = 4;
inline constexpr double kIndexedMinPairs = 1e4;  // S n
bool IndexedRouteWins(Eigen::Index n_samples, Eigen::Index n_robots);

}  // namespace mrcov::kernels
