#pragma once
// The k nearest of a stream of robots by squared distance, ties to the lower index: the
// neighbour choice of GatherThreats (max_neighbors, orca's neighbours) and of a reactive
// obstacle. Works in a caller's buffer sized at set-up for every robot (each robot is offered
// at most once), written through a plain pointer: no push_back, whose growth path (a call the
// compiler cannot see through) would make every caller's loop reload what it holds.

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace mrcov::engine {

// The order the kept robots come out in: by index, or nearest first (RVO2's neighbours).
enum class RobotOrder { kIndex, kNearestFirst };

class NearestRobots {
 public:
  using Entry = std::pair<double, Eigen::Index>;  // (squared distance, robot)

  // `buffer` holds at least as many entries as robots will be offered.
  NearestRobots(std::vector<Entry>& buffer, size_t keep)
      : kept_(buffer.data()), capacity_(buffer.size()), keep_(keep) {}

  // A few kept (RVO2 keeps 10) stay sorted as they come, each rejected by one comparison with
  // the farthest once the list is full; more are selected when the stream ends.
  void Offer(double d2, Eigen::Index robot) {
    const Entry entry{d2, robot};
    if (!insert_) {
      eigen_assert(size_ < capacity_);
      kept_[size_++] = entry;
      return;
    }
    if (keep_ == 0) return;
    if (size_ < keep_) {
      eigen_assert(size_ < capacity_);
      kept_[size_++] = entry;
    } else if (entry < kept_[size_ - 1]) {
      kept_[size_ - 1] = entry;
    } else {
      return;
    }
    // Down to its place from the end (most candidates that get in are far ones), each farther
    // one it passes moved back by one.
    Entry* at = kept_ + size_ - 1;
    for (; at != kept_ && entry < *(at - 1); --at) *at = *(at - 1);
    *at = entry;
  }

  // Whether every robot at a squared distance of `d2` or more would be turned away: the list
  // kept by insertion is full and its farthest is nearer than that (none is kept with keep 0).
  bool TurnsAwayFrom(double d2) const {
    return insert_ && (keep_ == 0 || (size_ == keep_ && kept_[size_ - 1].first < d2));
  }

  // The kept robots, in `order`.
  std::span<const Entry> Finish(RobotOrder order) {
    Entry* end = kept_ + size_;
    if (!insert_ && size_ > keep_) {
      std::nth_element(kept_, kept_ + keep_, end);
      size_ = keep_;
      end = kept_ + size_;
    }
    if (order == RobotOrder::kNearestFirst) {
      if (!insert_) std::sort(kept_, end);
    } else {
      std::sort(kept_, end, [](const Entry& a, const Entry& b) { return a.second < b.second; });
    }
    return {kept_, size_};
  }

  // Up to this many are kept by insertion.
  static constexpr size_t kInsertUpTo = 16;

 private:
  Entry* kept_;
  size_t capacity_;
  size_t keep_;
  size_t size_ = 0;
  bool insert_ = keep_ <= kInsertUpTo;
};

}  // namespace mrcov::engine
