// Avoidance layer: one Velocity Obstacle decision (ScoreCandidates + ChooseCandidate, eqs.
// 3.19-3.21 and Appendix D) for C candidates against T threats, the kernel beside the scalar
// reference. The reference decision is 258 candidates (u*, zero, 8 speeds x 32 headings)
// against a few threats. Counters: decisions/s and candidate-threat pairs/s.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "bench/bench_common.h"
#include "bench/scalar_reference.h"
#include "engine/rng.h"
#include "kernels/velocity_obstacle.h"

namespace mrcov::bench {
namespace {

struct Decision {
  Decision(Eigen::Index n_candidates, Eigen::Index n_threats) {
    // The engine's candidate set: u*, zero, then speeds x 32 headings (MODEL.md §4 step 5).
    candidate_x.setZero(n_candidates);
    candidate_y.setZero(n_candidates);
    candidate_x[0] = 0.6;
    candidate_y[0] = 0.3;
    const Eigen::Index polar = n_candidates - 2;
    const Eigen::Index headings = 32;
    const Eigen::Index speeds = polar / headings;
    for (Eigen::Index c = 0; c < polar; ++c) {
      const double magnitude = 1.5 * static_cast<double>(c / headings + 1) / speeds;
      const double angle = 2.0 * std::numbers::pi * static_cast<double>(c % headings) / headings;
      candidate_x[2 + c] = magnitude * std::cos(angle);
      candidate_y[2 + c] = magnitude * std::sin(angle);
    }
    engine::Rng rng(9, engine::Stream::kSamples);
    for (Eigen::ArrayXd* a : {&rel_x, &rel_y, &vel_x, &vel_y, &radius}) a->resize(n_threats);
    for (Eigen::Index b = 0; b < n_threats; ++b) {
      rel_x[b] = 8.0 * rng.Uniform() - 4.0;
      rel_y[b] = 8.0 * rng.Uniform() - 4.0;
      vel_x[b] = 0.2 * rng.Uniform() - 0.1;
      vel_y[b] = 0.2 * rng.Uniform() - 0.1;
      radius[b] = 2.25;
    }
    free.setConstant(n_candidates, false);
    gap.setZero(n_candidates);
    first_contact.setZero(n_candidates);
  }
  Eigen::ArrayXd candidate_x, candidate_y, rel_x, rel_y, vel_x, vel_y, radius;
  Eigen::Array<bool, Eigen::Dynamic, 1> free;
  Eigen::ArrayXd gap, first_contact;
};

template <bool kFast>
void Decide(benchmark::State& state) {
  Decision d(state.range(0), state.range(1));
  const kernels::ThreatsRef threats{d.rel_x, d.rel_y, d.vel_x, d.vel_y, d.radius};
  const kernels::CandidateScoresRef scores{d.free, d.gap, d.first_contact};
  for (auto _ : state) {
    Eigen::Index chosen = 0;
    if (kFast) {
      kernels::ScoreCandidates(d.candidate_x, d.candidate_y, threats, 10.0, scores);
      chosen = kernels::ChooseCandidate(d.candidate_x, d.candidate_y, 0.6, 0.3, scores);
    } else {
      scalar_reference::ScoreCandidates(d.candidate_x, d.candidate_y, threats, 10.0, scores);
      chosen = scalar_reference::ChooseCandidate(d.candidate_x, d.candidate_y, 0.6, 0.3, scores);
    }
    benchmark::DoNotOptimize(chosen);
  }
  Rate(state, "decisions/s", 1.0);
  Rate(state, "pairs/s", static_cast<double>(state.range(0) * state.range(1)));
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (long c : {258L, 1026L, 4098L}) {
    for (long t : {1L, 3L, 5L, 50L, 500L}) b->Args({c, t});
  }
  b->ArgNames({"candidates", "threats"});
}

BENCHMARK(Decide<true>)->Name("VelocityObstacle")->Apply(Sizes);
BENCHMARK(Decide<false>)->Name("VelocityObstacle/scalar")->Apply(Sizes);

}  // namespace
}  // namespace mrcov::bench
