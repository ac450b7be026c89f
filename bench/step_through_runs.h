#pragma once
// The engine-layer step benchmarks' loop: engine::Step through whole runs of a model, the state
// reset to the next seed outside the timing, each step profiled by stage; then the steps/s,
// robot-steps/s and microseconds-per-stage counters.

#include <benchmark/benchmark.h>

#include <cstdint>

#include "bench/bench_common.h"
#include "engine/model.h"
#include "engine/state.h"
#include "engine/step.h"

namespace mrcov::bench {

inline void StepThroughRuns(benchmark::State& bench_state, const engine::Model& model) {
  static const char* const kStageNames[engine::kStageCount] = {
      "sense_us", "partition_us", "preferred_us", "patrol_us",
      "avoid_us", "move_us",      "obstacle_us",  "measure_us"};
  engine::State state = engine::MakeState(model, 1);
  state.objective_each_step = false;  // as in a run without a trace: H at k = K only
  engine::Scratch scratch = engine::MakeScratch(model);
  engine::PartitionAndGoals(model, state, scratch);
  engine::StageProfile profile;
  uint64_t seed = 1;
  for (auto _ : bench_state) {
    engine::Step(model, state, scratch, &profile);
    if (state.k == model.iterations) {
      bench_state.PauseTiming();
      state = engine::MakeState(model, ++seed);
      state.objective_each_step = false;
      engine::PartitionAndGoals(model, state, scratch);
      bench_state.ResumeTiming();
    }
  }
  Rate(bench_state, "steps/s", 1.0);
  Rate(bench_state, "robot-steps/s", static_cast<double>(model.n_robots));
  for (int s = 0; s < engine::kStageCount; ++s) {
    bench_state.counters[kStageNames[s]] =
        1e6 * profile.seconds[static_cast<size_t>(s)] / static_cast<double>(profile.steps);
  }
}

}  // namespace mrcov::bench
