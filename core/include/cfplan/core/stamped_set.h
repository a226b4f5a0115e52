#pragma once
/// @file
/// A set of ids emptied in constant time, for per-query scratch reused across queries
/// (identification, the broad phases, the penetration tests, the sampler's event search), so a
/// query costs what it marks, not the size of the part.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cfplan {

/// Ids in [0, universe): an id belongs to the set when its stamp is the current generation.
class StampedSet {
 public:
  /// Empties the set for ids in [0, universe).
  void Clear(std::size_t universe) {
    if (stamp_.size() < universe) stamp_.resize(universe, 0);
    if (++generation_ == 0) {  // wrapped: no stale stamp may match
      std::fill(stamp_.begin(), stamp_.end(), 0);
      generation_ = 1;
    }
  }
  /// Adds `id`; true when it was not in the set.
  bool Insert(int id) {
    if (stamp_[id] == generation_) return false;
    stamp_[id] = generation_;
    return true;
  }
  bool Contains(int id) const { return stamp_[id] == generation_; }

 private:
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
};

}  // namespace cfplan
