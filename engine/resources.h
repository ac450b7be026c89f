#pragma once
// What a scenario's runs will cost, estimated from its fields before anything is allocated, and
// the limits a run or a sweep is refused over (README: "Resource limits").

#include <cstdint>
#include <optional>
#include <string>

#include "engine/scenario.h"
#include "engine/study.h"
#include "engine/validate.h"

namespace mrcov::engine {

// Memory a run model may take by default: its shared samples plus every run in flight.
inline constexpr uint64_t kDefaultMemoryLimit = uint64_t{4} << 30;  // 4 GiB
inline constexpr uint64_t kUnlimitedMemory = UINT64_MAX;
// Operations one run may take (partition sample-robot pairs plus avoidance candidate-threat
// pairs, summed over its iterations): about 1e10 are done per second, so 1e13 is hours.
inline constexpr double kMaxWorkPerRun = 1e13;

struct ResourceLimits {
  uint64_t memory_bytes = kDefaultMemoryLimit;  // kUnlimitedMemory: no limit
  double work_per_run = kMaxWorkPerRun;
};

// Upper estimates of the heap a scenario takes, in bytes, by where it is held.
struct MemoryEstimate {
  uint64_t shared = 0;   // once per model: grid samples, rows, tiles, candidate set
  uint64_t per_run = 0;  // every run in flight: state, scratch, uniform samples, trace
  // The field whose term is the largest of either part, e.g. "samples.grid_cells".
  std::string dominant;
  uint64_t dominant_bytes = 0;
};

MemoryEstimate EstimateMemory(const Scenario& scenario, bool trace);
// shared + per_run: one run of the scenario (with its trace when `trace`).
uint64_t EstimateBytes(const Scenario& scenario, bool trace);
// The nominal path a sweep's model on grid samples keeps (engine/nominal_path.h) when it has
// more than one seed, 0 when it keeps none; `mrcov run` computes none.
uint64_t NominalPathBytes(const Scenario& scenario);
// Operations of one run (see kMaxWorkPerRun).
double EstimateWork(const Scenario& scenario);

// "1.5 GiB", "640 KiB", "12 B".
std::string FormatBytes(uint64_t bytes);

// The problem when `concurrent` runs of the scenario (one model) would exceed the limits.
// Needs only fields Validate() has checked; allocates nothing of the scenario's size.
std::optional<Problem> CheckResources(const Scenario& scenario, bool trace, int concurrent,
                                      const ResourceLimits& limits);

// A study's sweep on `threads` threads: every point's shared part (points with the same samples
// share theirs) plus `threads` runs of the costliest point. The problem names the point.
struct StudyResourceProblem {
  size_t point = 0;
  Problem problem;
};
std::optional<StudyResourceProblem> CheckStudyResources(const Study& study, int threads,
                                                        const ResourceLimits& limits);

}  // namespace mrcov::engine
