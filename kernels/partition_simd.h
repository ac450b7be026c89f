#pragma once
// Internal to kernels/partition.cc and kernels/partition_f32.cc: the nearest-robot search and
// the fused accumulation of eqs. 3.2-3.4 and 3.10, written once over "lanes" (AVX-512, AVX2 or
// one scalar) and a precision (float64 or float32). Not a public header.
//
// Exactness: every lane computes d2 = dx*dx + dy*dy with separate multiplies and an add (the
// build has -ffp-contract=off, and no fused multiply-add touches a distance) and keeps the
// running minimum with a strict comparison over robots in index order, so every owner equals
// that of the scalar loop bit for bit, ties going to the lowest index. Only the sums differ:
// lanes and blocks are summed separately, then added, and with AVX-512 the register path adds
// w * x to a sum with one rounding (an explicit FMA) where the scalar loop rounds twice.

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <type_traits>

#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#endif

namespace mrcov::kernels::simd {

using Index = Eigen::Index;

// One scalar per "vector": the portable fallback and the tail of every vector loop.
template <typename Scalar>
struct ScalarLanes {
  using T = Scalar;
  using V = Scalar;
  using M = bool;
  static constexpr bool kVectorMasks = false;
  static constexpr int kWidth = 1;
  static V Load(const T* p) { return *p; }
  static V Set1(T a) { return a; }
  static V Zero() { return T(0); }
  static V Add(V a, V b) { return a + b; }
  static V Sub(V a, V b) { return a - b; }
  static V Mul(V a, V b) { return a * b; }
  static V Min(V a, V b) { return a < b ? a : b; }  // a when a < b, else b: the strict update
  static M Less(V a, V b) { return a < b; }
  static M Greater(V a, V b) { return a > b; }
  static M Equal(V a, V b) { return a == b; }
  static M EqualWhere(M m, V a, V b) { return m && a == b; }
  static V Select(M m, V if_true, V if_false) { return m ? if_true : if_false; }
  static V AddMasked(V acc, M m, V v) { return m ? acc + v : acc; }
  static V AddProductMasked(V acc, M m, V a, V b) { return m ? acc + a * b : acc; }
  static V AddProduct(V acc, V a, V b) { return acc + a * b; }
  static double SumToDouble(V v) { return static_cast<double>(v); }
  static void StoreIndex(int32_t* out, V index) { *out = static_cast<int32_t>(index); }
};

#if defined(__AVX512F__)
struct Avx512Double {
  using T = double;
  using V = __m512d;
  using M = __mmask8;
  static constexpr bool kVectorMasks = false;
  static constexpr int kWidth = 8;
  static V Load(const T* p) { return _mm512_loadu_pd(p); }
  static V Set1(T a) { return _mm512_set1_pd(a); }
  static V Zero() { return _mm512_setzero_pd(); }
  static V Add(V a, V b) { return _mm512_add_pd(a, b); }
  static V Sub(V a, V b) { return _mm512_sub_pd(a, b); }
  static V Mul(V a, V b) { return _mm512_mul_pd(a, b); }
  static V Min(V a, V b) { return _mm512_min_pd(a, b); }
  static M Less(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
  static M Greater(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
  static M Equal(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_EQ_OQ); }
  // The compare under a mask: one instruction, no separate mask operation.
  static M EqualWhere(M m, V a, V b) { return _mm512_mask_cmp_pd_mask(m, a, b, _CMP_EQ_OQ); }
  static V Select(M m, V if_true, V if_false) { return _mm512_mask_blend_pd(m, if_false, if_true); }
  // acc + v where m is set, or acc + a * b there with one rounding.
  static V AddMasked(V acc, M m, V v) { return _mm512_mask_add_pd(acc, m, acc, v); }
  static V AddProductMasked(V acc, M m, V a, V b) { return _mm512_mask3_fmadd_pd(a, b, acc, m); }
  static V AddProduct(V acc, V a, V b) { return _mm512_fmadd_pd(a, b, acc); }
  static double SumToDouble(V v) { return _mm512_reduce_add_pd(v); }
  static void StoreIndex(int32_t* out, V index) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm512_cvttpd_epi32(index));
  }
};

struct Avx512Float {
  using T = float;
  using V = __m512;
  using M = __mmask16;
  static constexpr bool kVectorMasks = false;
  static constexpr int kWidth = 16;
  static V Load(const T* p) { return _mm512_loadu_ps(p); }
  static V Set1(T a) { return _mm512_set1_ps(a); }
  static V Zero() { return _mm512_setzero_ps(); }
  static V Add(V a, V b) { return _mm512_add_ps(a, b); }
  static V Sub(V a, V b) { return _mm512_sub_ps(a, b); }
  static V Mul(V a, V b) { return _mm512_mul_ps(a, b); }
  static V Min(V a, V b) { return _mm512_min_ps(a, b); }
  static M Less(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ); }
  static M Greater(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ); }
  static M Equal(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_EQ_OQ); }
  // The compare under a mask: one instruction, no separate mask operation.
  static M EqualWhere(M m, V a, V b) { return _mm512_mask_cmp_ps_mask(m, a, b, _CMP_EQ_OQ); }
  static V Select(M m, V if_true, V if_false) { return _mm512_mask_blend_ps(m, if_false, if_true); }
  // acc + v where m is set, or acc + a * b there with one rounding.
  static V AddMasked(V acc, M m, V v) { return _mm512_mask_add_ps(acc, m, acc, v); }
  static V AddProductMasked(V acc, M m, V a, V b) { return _mm512_mask3_fmadd_ps(a, b, acc, m); }
  static V AddProduct(V acc, V a, V b) { return _mm512_fmadd_ps(a, b, acc); }
  static double SumToDouble(V v) {
    const __m256 low = _mm512_castps512_ps256(v);
    const __m256 high = _mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(v), 1));
    return _mm512_reduce_add_pd(_mm512_add_pd(_mm512_cvtps_pd(low), _mm512_cvtps_pd(high)));
  }
  static void StoreIndex(int32_t* out, V index) {
    _mm512_storeu_si512(out, _mm512_cvttps_epi32(index));
  }
};
#endif

#if defined(__AVX2__)
struct Avx2Double {
  using T = double;
  using V = __m256d;
  using M = __m256d;
  static constexpr bool kVectorMasks = true;
  static constexpr int kWidth = 4;
  static V Load(const T* p) { return _mm256_loadu_pd(p); }
  static V Set1(T a) { return _mm256_set1_pd(a); }
  static V Zero() { return _mm256_setzero_pd(); }
  static V Add(V a, V b) { return _mm256_add_pd(a, b); }
  static V Sub(V a, V b) { return _mm256_sub_pd(a, b); }
  static V Mul(V a, V b) { return _mm256_mul_pd(a, b); }
  static V Min(V a, V b) { return _mm256_min_pd(a, b); }
  static M Less(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static M Greater(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static M Equal(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
  static M EqualWhere(M m, V a, V b) { return _mm256_and_pd(m, Equal(a, b)); }
  static M AndNot(M not_these, M these) { return _mm256_andnot_pd(not_these, these); }
  static V Select(M m, V if_true, V if_false) { return _mm256_blendv_pd(if_false, if_true, m); }
  static V AddMasked(V acc, M m, V v) { return _mm256_add_pd(acc, _mm256_and_pd(m, v)); }
  static V AddProductMasked(V acc, M m, V a, V b) { return AddMasked(acc, m, Mul(a, b)); }
  static V AddProduct(V acc, V a, V b) { return Add(acc, Mul(a, b)); }
  static double SumToDouble(V v) {
    const __m128d pair = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
    return _mm_cvtsd_f64(_mm_add_sd(pair, _mm_unpackhi_pd(pair, pair)));
  }
  static void StoreIndex(int32_t* out, V index) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm256_cvttpd_epi32(index));
  }
};

struct Avx2Float {
  using T = float;
  using V = __m256;
  using M = __m256;
  static constexpr bool kVectorMasks = true;
  static constexpr int kWidth = 8;
  static V Load(const T* p) { return _mm256_loadu_ps(p); }
  static V Set1(T a) { return _mm256_set1_ps(a); }
  static V Zero() { return _mm256_setzero_ps(); }
  static V Add(V a, V b) { return _mm256_add_ps(a, b); }
  static V Sub(V a, V b) { return _mm256_sub_ps(a, b); }
  static V Mul(V a, V b) { return _mm256_mul_ps(a, b); }
  static V Min(V a, V b) { return _mm256_min_ps(a, b); }
  static M Less(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  static M Greater(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
  static M Equal(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
  static M EqualWhere(M m, V a, V b) { return _mm256_and_ps(m, Equal(a, b)); }
  static M AndNot(M not_these, M these) { return _mm256_andnot_ps(not_these, these); }
  static V Select(M m, V if_true, V if_false) { return _mm256_blendv_ps(if_false, if_true, m); }
  static V AddMasked(V acc, M m, V v) { return _mm256_add_ps(acc, _mm256_and_ps(m, v)); }
  static V AddProductMasked(V acc, M m, V a, V b) { return AddMasked(acc, m, Mul(a, b)); }
  static V AddProduct(V acc, V a, V b) { return Add(acc, Mul(a, b)); }
  static double SumToDouble(V v) {
    return Avx2Double::SumToDouble(_mm256_add_pd(_mm256_cvtps_pd(_mm256_castps256_ps128(v)),
                                                 _mm256_cvtps_pd(_mm256_extractf128_ps(v, 1))));
  }
  static void StoreIndex(int32_t* out, V index) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_cvttps_epi32(index));
  }
};
#endif

// The widest lanes this build targets, per precision.
#if defined(__AVX512F__)
template <typename T>
using BestLanes = std::conditional_t<std::is_same_v<T, double>, Avx512Double, Avx512Float>;
#elif defined(__AVX2__)
template <typename T>
using BestLanes = std::conditional_t<std::is_same_v<T, double>, Avx2Double, Avx2Float>;
#else
template <typename T>
using BestLanes = ScalarLanes<T>;
#endif

// One partition problem: samples and robots as contiguous arrays.
template <typename T>
struct Problem {
  const T* sample_x;
  const T* sample_y;
  const T* sample_weight;
  Index n_samples;
  const T* robot_x;
  const T* robot_y;
  Index n_robots;
};

// Float64 sums the kernels add into (zeroed by the caller).
struct Sums {
  double* mass;      // (n_robots)
  double* moment_x;  // (n_robots)
  double* moment_y;  // (n_robots)
  double objective = 0.0;
};

// Products summed per lane in T before being carried into the float64 sums (for float32 this
// bounds the rounding error; see kF32PartialLength).
inline constexpr int kPartialLength = 64;

// Up to this many robots, the fused kernel keeps every cell's sums in registers and adds each
// vector of samples to its owners with masked adds; beyond, it scatters sample by sample.
inline constexpr int kRegisterRobots = 8;

// Nearest robot of G consecutive vectors of samples starting at s: G independent running
// minima hide the latency of the compare-and-select chain over the robots. Robot indices ride
// in T lanes: exact up to 2^24 robots in float32.
template <class L, int G>
inline void NearestGroup(const Problem<typename L::T>& p, Index s, typename L::V (&best)[G],
                         typename L::V (&owner)[G]) {
  using V = typename L::V;
  using T = typename L::T;
  V x[G];
  V y[G];
  for (int g = 0; g < G; ++g) {
    x[g] = L::Load(p.sample_x + s + g * L::kWidth);
    y[g] = L::Load(p.sample_y + s + g * L::kWidth);
    best[g] = L::Set1(std::numeric_limits<T>::infinity());
    owner[g] = L::Zero();
  }
  V robot = L::Zero();
  const V one = L::Set1(T(1));
  for (Index j = 0; j < p.n_robots; ++j) {
    const V rx = L::Set1(p.robot_x[j]);
    const V ry = L::Set1(p.robot_y[j]);
    for (int g = 0; g < G; ++g) {
      const V dx = L::Sub(x[g], rx);
      const V dy = L::Sub(y[g], ry);
      const V d2 = L::Add(L::Mul(dx, dx), L::Mul(dy, dy));
      const typename L::M closer = L::Less(d2, best[g]);
      best[g] = L::Min(d2, best[g]);
      owner[g] = L::Select(closer, robot, owner[g]);
    }
    robot = L::Add(robot, one);
  }
}

// Fused kernel for N <= kRegisterRobots robots, samples [begin, end) with (end - begin) a
// multiple of the lane width. The robots are unrolled and every cell's three sums live in
// registers. Per vector of samples, the N squared distances stay in registers with their
// prefix minima pre[j] = min(d2[0..j]); best = pre[N - 1]. Robot j owns the lanes where no
// lower robot reaches the minimum (pre[j - 1] > best) and its own distance does (d2[j] ==
// best): the first robot reaching the minimum, ties to the lowest index, as the strict running
// minimum of the scalar loop. The last robot needs no equality test. With AVX-512 the others
// take one compare under the mask of the first: two compares per robot, as a mask operation
// costs about as much as a compare there. With AVX2, where a mask is a vector and combining two
// costs an operation as well, a robot j between the first and the last owns the lanes where
// pre[j] reaches the minimum and pre[j - 1] did not (the same lanes, NaNs included: neither
// reaches a NaN minimum): one compare and one and-not instead of two compares and an and. Then
// three masked adds per robot (w, and w * x, w * y as fused multiply-adds with AVX-512: one
// rounding instead of two). Without kObjective the objective is left out; the cells' sums are
// the same either way.
template <class L, int N, bool kObjective>
void FusedFewRobots(const Problem<typename L::T>& p, Index begin, Index end, Sums& out) {
  using V = typename L::V;
  using M = typename L::M;
  V rx[N];
  V ry[N];
  for (int j = 0; j < N; ++j) {
    rx[j] = L::Set1(p.robot_x[j]);
    ry[j] = L::Set1(p.robot_y[j]);
  }
  constexpr Index kBlock = Index{kPartialLength} * L::kWidth;
  for (Index start = begin; start < end; start += kBlock) {
    const Index stop = std::min(start + kBlock, end);
    V mass[N];
    V moment_x[N];
    V moment_y[N];
    for (int j = 0; j < N; ++j) mass[j] = moment_x[j] = moment_y[j] = L::Zero();
    V objective = L::Zero();
    for (Index s = start; s < stop; s += L::kWidth) {
      const V x = L::Load(p.sample_x + s);
      const V y = L::Load(p.sample_y + s);
      const V w = L::Load(p.sample_weight + s);
      V d2[N];
      for (int j = 0; j < N; ++j) {
        const V dx = L::Sub(x, rx[j]);
        const V dy = L::Sub(y, ry[j]);
        d2[j] = L::Add(L::Mul(dx, dx), L::Mul(dy, dy));
      }
      V pre[N];
      pre[0] = d2[0];
      for (int j = 1; j < N; ++j) pre[j] = L::Min(d2[j], pre[j - 1]);
      const V best = pre[N - 1];
      if constexpr (kObjective) objective = L::AddProduct(objective, w, best);
      M reached{};  // AVX2: the lanes where pre[j - 1] reaches the minimum
      for (int j = 0; j < N; ++j) {
        M mine;
        if (j == 0) {
          mine = L::Equal(d2[0], best);
          reached = mine;
        } else if (j + 1 == N) {
          mine = L::Greater(pre[j - 1], best);
        } else if constexpr (L::kVectorMasks) {
          const M now = L::Equal(pre[j], best);
          mine = L::AndNot(reached, now);
          reached = now;
        } else {
          mine = L::EqualWhere(L::Greater(pre[j - 1], best), d2[j], best);
        }
        mass[j] = L::AddMasked(mass[j], mine, w);
        moment_x[j] = L::AddProductMasked(moment_x[j], mine, w, x);
        moment_y[j] = L::AddProductMasked(moment_y[j], mine, w, y);
      }
    }
    for (int j = 0; j < N; ++j) {
      out.mass[j] += L::SumToDouble(mass[j]);
      out.moment_x[j] += L::SumToDouble(moment_x[j]);
      out.moment_y[j] += L::SumToDouble(moment_y[j]);
    }
    if constexpr (kObjective) out.objective += L::SumToDouble(objective);
  }
}

// Where the scatter of the many-robot kernel adds: `copies` interleaved copies of the cell
// sums, so that consecutive samples of one cell do not wait on each other's stores.
struct ScatterTarget {
  double* mass;
  double* moment_x;
  double* moment_y;
  Index stride;     // between consecutive robots
  Index copy_step;  // between copies
  Index copy_mask;  // copies - 1, copies a power of two
};

// Fused kernel for any number of robots, samples [begin, end) with (end - begin) a multiple of
// G lane widths: owners of a block by NearestGroup, then a scalar scatter of the block's
// weights and first moments, products formed in float64 (exact for float32 inputs).
template <class L, int G>
void FusedManyRobots(const Problem<typename L::T>& p, Index begin, Index end,
                     const ScatterTarget& target, Sums& out) {
  using V = typename L::V;
  constexpr Index kStep = Index{G} * L::kWidth;
  constexpr Index kBlock = Index{kPartialLength} * L::kWidth;
  static_assert(kBlock % kStep == 0);
  alignas(64) int32_t owners[kBlock];
  for (Index start = begin; start < end; start += kBlock) {
    const Index stop = std::min(start + kBlock, end);
    V objective = L::Zero();
    for (Index s = start; s < stop; s += kStep) {
      V best[G];
      V owner[G];
      NearestGroup<L, G>(p, s, best, owner);
      for (int g = 0; g < G; ++g) {
        const V w = L::Load(p.sample_weight + s + g * L::kWidth);
        objective = L::Add(objective, L::Mul(w, best[g]));
        L::StoreIndex(owners + (s - start) + g * L::kWidth, owner[g]);
      }
    }
    out.objective += L::SumToDouble(objective);
    for (Index s = start; s < stop; ++s) {
      const Index at =
          (s & target.copy_mask) * target.copy_step + owners[s - start] * target.stride;
      const double w = static_cast<double>(p.sample_weight[s]);
      target.mass[at] += w;
      target.moment_x[at] += w * static_cast<double>(p.sample_x[s]);
      target.moment_y[at] += w * static_cast<double>(p.sample_y[s]);
    }
  }
}

template <class L, int N, bool kObjective = true>
void FusedFewDispatch(const Problem<typename L::T>& p, Index begin, Index end, Sums& out) {
  if constexpr (N <= kRegisterRobots) {
    if (p.n_robots == N) {
      FusedFewRobots<L, N, kObjective>(p, begin, end, out);
    } else {
      FusedFewDispatch<L, N + 1, kObjective>(p, begin, end, out);
    }
  }
}

// The fused kernel over all samples: the widest lanes for the bulk, scalar lanes for the tail.
// Adds into `out`, which the caller zeroes. Without `objective`, up to kRegisterRobots robots,
// out.objective is left as it is (more robots: the objective is computed all the same).
template <typename T>
void Fused(const Problem<T>& p, Sums& out, bool objective = true) {
  using L = BestLanes<T>;
  if (p.n_robots <= kRegisterRobots && !objective) {
    const Index bulk = p.n_samples - p.n_samples % L::kWidth;
    FusedFewDispatch<L, 1, false>(p, 0, bulk, out);
    FusedFewDispatch<ScalarLanes<T>, 1, false>(p, bulk, p.n_samples, out);
    return;
  }
  if (p.n_robots <= kRegisterRobots) {
    const Index bulk = p.n_samples - p.n_samples % L::kWidth;
    FusedFewDispatch<L, 1>(p, 0, bulk, out);
    FusedFewDispatch<ScalarLanes<T>, 1>(p, bulk, p.n_samples, out);
    return;
  }
  // Interleaved copies of the sums in a fixed stack buffer while they fit, else one copy
  // written straight into the output.
  constexpr Index kCopies = 4;
  constexpr Index kRecord = 4;  // mass, moment_x, moment_y, padding: one robot per half line
  constexpr Index kCapacity = 4096;
  alignas(64) double records[kCapacity];
  ScatterTarget target{out.mass, out.moment_x, out.moment_y, 1, 0, 0};
  const bool use_records = kCopies * kRecord * p.n_robots <= kCapacity;
  if (use_records) {
    std::fill(records, records + kCopies * kRecord * p.n_robots, 0.0);
    target = {records, records + 1, records + 2, kRecord, kRecord * p.n_robots, kCopies - 1};
  }
  constexpr int kGroup = 4;
  const Index bulk = p.n_samples - p.n_samples % (Index{kGroup} * L::kWidth);
  FusedManyRobots<L, kGroup>(p, 0, bulk, target, out);
  FusedManyRobots<ScalarLanes<T>, 1>(p, bulk, p.n_samples, target, out);
  if (use_records) {
    for (Index c = 0; c < kCopies; ++c) {
      for (Index j = 0; j < p.n_robots; ++j) {
        const double* r = records + (c * p.n_robots + j) * kRecord;
        out.mass[j] += r[0];
        out.moment_x[j] += r[1];
        out.moment_y[j] += r[2];
      }
    }
  }
}

// Owners (when `owner_out` is not null) and, with kObjective, the objective, over samples
// [begin, end) with (end - begin) a multiple of kGroup lane widths.
template <class L, bool kObjective>
double NearestRange(const Problem<typename L::T>& p, Index begin, Index end, int32_t* owner_out) {
  using V = typename L::V;
  constexpr int kGroup = L::kWidth == 1 ? 1 : 4;
  constexpr Index kStep = Index{kGroup} * L::kWidth;
  double objective = 0.0;
  for (Index s = begin; s < end; s += kStep) {
    V best[kGroup];
    V owner[kGroup];
    NearestGroup<L, kGroup>(p, s, best, owner);
    if (owner_out) {
      for (int g = 0; g < kGroup; ++g) L::StoreIndex(owner_out + s + g * L::kWidth, owner[g]);
    }
    if constexpr (kObjective) {
      V h = L::Zero();
      for (int g = 0; g < kGroup; ++g) {
        h = L::Add(h, L::Mul(L::Load(p.sample_weight + s + g * L::kWidth), best[g]));
      }
      objective += L::SumToDouble(h);
    }
  }
  return objective;
}

// Owners of all samples (ties to the lowest index), or with kObjective the objective H.
template <typename T, bool kObjective>
double Nearest(const Problem<T>& p, int32_t* owner_out) {
  using L = BestLanes<T>;
  const Index bulk = p.n_samples - p.n_samples % (Index{4} * L::kWidth);
  return NearestRange<L, kObjective>(p, 0, bulk, owner_out) +
         NearestRange<ScalarLanes<T>, kObjective>(p, bulk, p.n_samples, owner_out);
}

}  // namespace mrcov::kernels::simd
