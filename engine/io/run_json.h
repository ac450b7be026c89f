#pragma once
// A run's summary as JSON.

#include <nlohmann/json.hpp>

#include "engine/run.h"

namespace mrcov::io {

// Every field of the summary; `include_timing` adds compute_seconds, which is not a result.
nlohmann::json RunSummaryToJson(const engine::RunSummary& summary, bool include_timing);

}  // namespace mrcov::io
