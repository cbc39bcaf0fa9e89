// The points sorted along a Morton (Z-order) curve, so that the neighbours of a point sit
// near it in memory whatever the order of the file. Every per-point stage after reading
// walks the points in this order: on a random-order scan, input order makes each of them a
// random walk over memory (cache-bound; the 10M runs showed it). Internal to src/pipeline.
#pragma once

#include "sharplines/pipeline.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <vector>

#include <span>

namespace sharplines::detail {

// The Morton grid of a point set: 2^21 cells per axis over its bounding box's largest side.
struct MortonGrid {
  Eigen::Vector3f lo = Eigen::Vector3f::Zero();
  double scale = 0.0;  // cells per unit length

  static MortonGrid of(std::span<const Eigen::Vector3f> p);
  // The grid of points.whole_lo/whole_hi when set (a subset keeps the grid of the cloud it
  // was taken from), else of points.p.
  static MortonGrid of(const WorkingPoints& points);
  static MortonGrid of_box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi);  // of() of points with that box
  std::uint32_t cell(float x, int axis) const;  // clamped to the grid
  std::uint64_t code(const Eigen::Vector3f& x) const;
};

// Box queries over points in Morton order, without a tree: the points of one cell of the
// grid at any level are one contiguous range of them, found by binary search.
class MortonRanges {
 public:
  // valid() is false when the points are not in the Morton order of their own grid.
  explicit MortonRanges(std::span<const Eigen::Vector3f> p);
  // The same in the grid of MortonGrid::of(points): the pipeline's points, and the subset
  // it keeps once it leaves out copies and outliers, are valid.
  explicit MortonRanges(const WorkingPoints& points);
  // Ranges over p in `grid` (every point of p inside its box); valid() when p is in its order.
  MortonRanges(std::span<const Eigen::Vector3f> p, const MortonGrid& grid);
  bool valid() const { return valid_; }
  // Calls f(i) for every point i in the box [lo, hi] (and some outside it), each once.
  template <class F>
  void for_each_in_box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, F&& f) const;

 private:
  std::size_t lower_bound(std::uint64_t code) const;
  std::span<const Eigen::Vector3f> p_;
  MortonGrid grid_;
  bool valid_ = false;
};

// order[s]: the input index of the point at position s. The order is fixed by the
// coordinates alone (equal Morton codes by x, y, z, then equal points by input index), so it
// does not depend on the input order, and the copies of a point sit together, lowest index
// first.
std::vector<std::uint32_t> morton_order(const std::vector<Eigen::Vector3f>& p);

// True when order[s] == s for every s (the points are already in Morton order).
bool is_identity(const std::vector<std::uint32_t>& order);

// The points at their sorted positions: out[s] = p[order[s]].
std::vector<Eigen::Vector3f> gather(const std::vector<Eigen::Vector3f>& p, const std::vector<std::uint32_t>& order);

// The per-point labels of the sorted points carried back to input order (values moved to
// order[s]): the pipeline's last step, which makes them the PointLabels it returns.
PointLabels per_point_to_input_order(PointLabels sorted, const std::vector<std::uint32_t>& order);

// The Morton code of cell coordinates (x in bit 0, y in 1, z in 2 of each triple). At level
// L, the code of (c >> L) is the full code >> 3L: cells of every level are code prefixes.
// Inline with cell() and code(), as the binary searches and the stages' order checks call
// them a dozen times a point (200k cube: 3.4% + 1.6% of detect's instructions out of line).
inline std::uint64_t spread_bits(std::uint64_t x) {  // 21 bits -> every third bit of 63
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

inline std::uint64_t interleave(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread_bits(x) | spread_bits(y) << 1 | spread_bits(z) << 2;
}

inline std::uint32_t MortonGrid::cell(float x, int axis) const {
  return static_cast<std::uint32_t>(std::clamp((static_cast<double>(x) - lo[axis]) * scale, 0.0, 2097151.0));
}

inline std::uint64_t MortonGrid::code(const Eigen::Vector3f& x) const {
  return interleave(cell(x[0], 0), cell(x[1], 1), cell(x[2], 2));
}

template <class F>
void MortonRanges::for_each_in_box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, F&& f) const {
  if (p_.empty()) return;
  std::uint32_t a[3], b[3];
  for (int axis = 0; axis < 3; ++axis) {
    a[axis] = grid_.cell(lo[axis], axis);  // cell() is monotone: points in the box fall in [a, b]
    b[axis] = grid_.cell(hi[axis], axis);
  }
  int level = 0;  // the coarsest cells span at most two per axis
  while (level < 21 && ((a[0] >> level) + 1 < (b[0] >> level) || (a[1] >> level) + 1 < (b[1] >> level) ||
                        (a[2] >> level) + 1 < (b[2] >> level)))
    ++level;
  const int shift = 3 * level;
  for (std::uint32_t z = a[2] >> level; z <= b[2] >> level; ++z)
    for (std::uint32_t y = a[1] >> level; y <= b[1] >> level; ++y)
      for (std::uint32_t x = a[0] >> level; x <= b[0] >> level; ++x) {
        const std::uint64_t prefix = interleave(x, y, z);
        const std::size_t begin = lower_bound(prefix << shift), end = lower_bound((prefix + 1) << shift);
        for (std::size_t i = begin; i < end; ++i) f(i);
      }
}

}  // namespace sharplines::detail
