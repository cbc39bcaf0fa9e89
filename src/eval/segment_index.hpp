// Nearest-segment distance queries for the evaluator (internal to src/eval).
#pragma once

#include "sharplines/types.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

namespace sharplines::eval_detail {

// A segment a -> a + d; a point is a segment with d = 0.
struct Segment {
  Vec3 a = Vec3::Zero();
  Vec3 d = Vec3::Zero();
};

// Squared distance from q to the segment (inline: the inner loop of every query).
inline double segment_distance2(const Segment& s, const Vec3& q) {
  const Vec3 aq = q - s.a;
  const double len2 = s.d.squaredNorm();
  if (len2 <= 0) return aq.squaredNorm();
  const double t = std::clamp(aq.dot(s.d) / len2, 0.0, 1.0);
  return (aq - t * s.d).squaredNorm();
}

// Exact distance from a query to the nearest of a fixed set of segments. A uniform grid of
// cells about twice the tolerance answers every query with a segment nearby from the 2x2x2
// block of cells around it; a query with nothing nearby (far off, or the prediction shifted)
// falls back to a k-d tree over samples of the segments, built on first need.
class SegmentIndex {
 public:
  // `step` is the sampling step along segments (T/4); `tolerance` sizes the cells.
  // Throws InputError("", ...) when the sampling would exceed `max_samples`.
  SegmentIndex(std::vector<Segment> segments, double tolerance, double step,
               double max_samples = 2e7);
  ~SegmentIndex();
  SegmentIndex(const SegmentIndex&) = delete;
  SegmentIndex& operator=(const SegmentIndex&) = delete;

  // Distance to the nearest segment; infinity when there are none. Not const: it caches
  // the candidates of the last cell (consecutive queries along a line share cells).
  double distance(const Vec3& q);

  bool empty() const { return segments_.empty(); }
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  struct Kd;
  // The cell of q, or with `block` the lower corner of the 2x2x2 block searched for q.
  std::uint64_t cell_key(const Vec3& q, bool& inside, bool block) const;
  const std::uint32_t* find_cell(std::uint64_t key, std::uint32_t& count) const;
  void gather(std::uint64_t key);
  double fallback(const Vec3& q, double best2);

  std::vector<Segment> segments_;
  double tolerance_ = 0, step_ = 0, cell_ = 0, inverse_cell_ = 0;
  Vec3 origin_ = Vec3::Zero();
  std::int64_t cells_[3] = {0, 0, 0};  // occupied cell range per axis: 0 .. cells_-1
  // Cells as an open-addressing hash (key -> slot) over a CSR list of segment ids.
  std::vector<std::uint64_t> hash_keys_;
  std::vector<std::uint32_t> hash_slot_;
  std::vector<std::uint64_t> cell_begin_;
  std::vector<std::uint32_t> cell_segments_;
  // Candidate cache.
  std::uint64_t cached_key_ = ~std::uint64_t{0};
  bool cached_valid_ = false;
  std::vector<std::uint32_t> candidates_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t stamp_now_ = 0;
  std::unique_ptr<Kd> kd_;
  std::uint32_t last_fallback_ = ~std::uint32_t{0};  // nearest segment of the last fall-back
};

}  // namespace sharplines::eval_detail
