#pragma once
// A sample of integer values kept as a histogram: what the sweep stores of every count metric
// (collisions per robot, total collisions) and of the per-seed differences of a paired
// comparison. It is the whole sample up to order, so rank tests and the bootstrap work on it
// exactly, in memory bounded by the number of distinct values.

#include <cstdint>
#include <utility>
#include <vector>

namespace mrcov::engine {

// (value, count) pairs in ascending order of value, every count > 0.
using Histogram = std::vector<std::pair<int64_t, int64_t>>;

}  // namespace mrcov::engine
