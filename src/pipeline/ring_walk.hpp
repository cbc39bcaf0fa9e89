// Breadth-first walk over point lists (rings or adjacency), one ring at a time: the s-ring
// of a point is its ring, their rings, and so on, s deep. Shared by the border test, the
// wider normal fit and the noise estimate. Internal to src/pipeline.
#pragma once

#include "sharplines/types.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace sharplines::detail {

class RingWalk {
 public:
  // Starts at `centre`: members = {centre}, nothing added yet.
  void start(std::uint32_t centre) {
    members_.assign(1, centre);
    frontier_.assign(1, centre);
  }
  // Adds the next ring; false when nothing was left to add.
  // `lists`: an Adjacency, or anything whose [v] is a range of indices (MaskedRings).
  template <class Lists>
  bool expand(const Lists& lists) {
    next_.clear();
    for (std::uint32_t v : frontier_)
      for (std::uint32_t w : lists[v]) next_.push_back(w);
    std::sort(next_.begin(), next_.end());
    next_.erase(std::unique(next_.begin(), next_.end()), next_.end());
    frontier_.clear();
    for (std::uint32_t w : next_)
      if (!std::binary_search(members_.begin(), members_.end(), w)) frontier_.push_back(w);
    const std::size_t old = members_.size();
    members_.insert(members_.end(), frontier_.begin(), frontier_.end());
    std::inplace_merge(members_.begin(), members_.begin() + static_cast<std::ptrdiff_t>(old), members_.end());
    return !frontier_.empty();
  }
  // start(centre), then up to `depth` rings: members() is the depth-ring of centre.
  template <class Lists>
  void reach(std::uint32_t centre, const Lists& lists, int depth) {
    start(centre);
    for (int d = 0; d < depth; ++d)
      if (!expand(lists)) break;
  }
  const std::vector<std::uint32_t>& members() const { return members_; }  // sorted, the centre included
  const std::vector<std::uint32_t>& added() const { return frontier_; }   // by the last expand, sorted

 private:
  std::vector<std::uint32_t> members_, frontier_, next_;
};

}  // namespace sharplines::detail
