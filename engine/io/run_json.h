#pragma once
// A run's summary as JSON.

#include <nlohmann/json.hpp>

#include "engine/run.h"

namespace mrcov::io {

// Every field of the summary; `include_timing` adds compute_seconds, which is not a result.
nlohmann::json RunSummaryToJson(const engine::RunSummary& summary, bool include_timing);

// What `mrcov run --json` writes and the Python module's run returns: the summary with its
// timing, each per-robot metric's statistics over the robots ("over_robots": metric ->
// sum, mean, min, median, p90, max, as an over-robots study's columns), the algorithm's name
// and the scenario run. The summary must have been summarised over robots (every Run's is).
nlohmann::json RunJson(const engine::RunSummary& summary, engine::Algorithm algorithm,
                       const engine::Scenario& scenario);

}  // namespace mrcov::io
