#pragma once
// The k nearest of a stream of robots by squared distance, ties to the lower index: the
// neighbour choice of GatherThreats (max_neighbors, orca's neighbours) and of a reactive
// obstacle. Works in a caller's buffer reserved for every robot, so it allocates nothing.

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace mrcov::engine {

// The order the kept robots come out in: by index, or nearest first (RVO2's neighbours).
enum class RobotOrder { kIndex, kNearestFirst };

class NearestRobots {
 public:
  using Entry = std::pair<double, Eigen::Index>;  // (squared distance, robot)

  NearestRobots(std::vector<Entry>& buffer, size_t keep) : kept_(buffer), keep_(keep) {
    kept_.clear();
  }

  // A few kept (RVO2 keeps 10) stay sorted as they come, each rejected by one comparison with
  // the farthest once the list is full; more are selected when the stream ends.
  void Offer(double d2, Eigen::Index robot) {
    const Entry entry{d2, robot};
    if (!insert_) {
      kept_.push_back(entry);
      return;
    }
    if (keep_ == 0) return;
    if (kept_.size() < keep_) {
      kept_.push_back(entry);
    } else if (entry < kept_.back()) {
      kept_.back() = entry;
    } else {
      return;
    }
    // Down to its place from the end (most candidates that get in are far ones), each farther
    // one it passes moved back by one.
    auto at = kept_.end() - 1;
    for (; at != kept_.begin() && entry < *(at - 1); --at) *at = *(at - 1);
    *at = entry;
  }

  // Whether every robot at a squared distance of `d2` or more would be turned away: the list
  // kept by insertion is full and its farthest is nearer than that (none is kept with keep 0).
  bool TurnsAwayFrom(double d2) const {
    return insert_ && (keep_ == 0 || (kept_.size() == keep_ && kept_.back().first < d2));
  }

  // The kept robots, in `order`.
  const std::vector<Entry>& Finish(RobotOrder order) {
    if (!insert_ && kept_.size() > keep_) {
      std::nth_element(kept_.begin(), kept_.begin() + static_cast<std::ptrdiff_t>(keep_),
                       kept_.end());
      kept_.resize(keep_);
    }
    if (order == RobotOrder::kNearestFirst) {
      if (!insert_) std::sort(kept_.begin(), kept_.end());
    } else {
      std::sort(kept_.begin(), kept_.end(),
                [](const Entry& a, const Entry& b) { return a.second < b.second; });
    }
    return kept_;
  }

  // Up to this many are kept by insertion.
  static constexpr size_t kInsertUpTo = 16;

 private:
  std::vector<Entry>& kept_;
  size_t keep_;
  bool insert_ = keep_ <= kInsertUpTo;
};

}  // namespace mrcov::engine
