#include "pipeline/spatial_order.hpp"

#include "pipeline/radix_sort.hpp"

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <utility>

namespace sharplines::detail {

MortonGrid MortonGrid::of_box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  MortonGrid g;
  g.lo = lo;
  g.scale = 2097151.0 / std::max((hi - lo).maxCoeff(), 1e-30f);
  return g;
}

MortonGrid MortonGrid::of(std::span<const Eigen::Vector3f> p) {
  if (p.empty()) return MortonGrid();
  Eigen::Vector3f lo = p[0], hi = p[0];
  for (const Eigen::Vector3f& x : p) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return of_box(lo, hi);
}

MortonGrid MortonGrid::of(const WorkingPoints& points) {
  return points.has_whole_box() ? of_box(points.whole_lo, points.whole_hi) : of(points.p);
}

MortonRanges::MortonRanges(std::span<const Eigen::Vector3f> p) : MortonRanges(p, MortonGrid::of(p)) {}

MortonRanges::MortonRanges(const WorkingPoints& points) : MortonRanges(points.p, MortonGrid::of(points)) {}

MortonRanges::MortonRanges(std::span<const Eigen::Vector3f> p, const MortonGrid& grid) : p_(p), grid_(grid) {
  // Each thread checks a contiguous share, one code a point (was two: each pair's both).
  const auto n = static_cast<std::int64_t>(p.size());
  bool sorted = true;
#pragma omp parallel reduction(&& : sorted)
  {
    const std::int64_t threads = omp_get_num_threads(), t = omp_get_thread_num();
    const std::int64_t lo = n * t / threads, hi = n * (t + 1) / threads;
    std::uint64_t previous = lo > 0 ? grid_.code(p[static_cast<std::size_t>(lo) - 1]) : 0;
    for (std::int64_t i = lo; i < hi && sorted; ++i) {
      const std::uint64_t code = grid_.code(p[static_cast<std::size_t>(i)]);
      sorted = previous <= code;
      previous = code;
    }
  }
  valid_ = sorted;
}

std::size_t MortonRanges::lower_bound(std::uint64_t code) const {
  std::size_t lo = 0, hi = p_.size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (grid_.code(p_[mid]) < code) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

namespace {

template <class T>
void scatter(std::vector<T>& values, const std::vector<std::uint32_t>& order) {
  if (values.empty()) return;
  std::vector<T> out(values.size());
  for (std::size_t s = 0; s < order.size(); ++s) out[order[s]] = values[s];
  values.swap(out);
}

}  // namespace

std::vector<std::uint32_t> morton_order(const std::vector<Eigen::Vector3f>& p) {
  const std::size_t n = p.size();
  std::vector<std::uint32_t> order(n);
  if (n == 0) return order;
  const MortonGrid grid = MortonGrid::of(p);
  struct Key {
    std::uint64_t code;
    std::uint32_t index;
  };
  std::vector<Key> keys(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
    keys[i] = {grid.code(p[static_cast<std::size_t>(i)]), static_cast<std::uint32_t>(i)};
  }
  const auto before = [&](const Key& a, const Key& b) {
    if (a.code != b.code) return a.code < b.code;
    const Eigen::Vector3f& x = p[a.index];
    const Eigen::Vector3f& y = p[b.index];
    for (int c = 0; c < 3; ++c)
      if (x[c] != y[c]) return x[c] < y[c];
    return a.index < b.index;
  };
  if (!std::is_sorted(keys.begin(), keys.end(), before)) {
    // By code (stable_radix_sort), then the rare runs of equal codes (points within one
    // finest cell) by coordinates and index, as `before` orders them.
    stable_radix_sort(keys, 63, [](const Key& k) { return k.code; });
    for (std::size_t a = 0; a < n;) {
      std::size_t b = a + 1;
      while (b < n && keys[b].code == keys[a].code) ++b;
      if (b - a > 1) std::sort(keys.begin() + static_cast<std::ptrdiff_t>(a), keys.begin() + static_cast<std::ptrdiff_t>(b), before);
      a = b;
    }
  }
  for (std::size_t s = 0; s < n; ++s) order[s] = keys[s].index;
  return order;
}

bool is_identity(const std::vector<std::uint32_t>& order) {
  for (std::size_t s = 0; s < order.size(); ++s)
    if (order[s] != s) return false;
  return true;
}

std::vector<Eigen::Vector3f> gather(const std::vector<Eigen::Vector3f>& p, const std::vector<std::uint32_t>& order) {
  std::vector<Eigen::Vector3f> out(order.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < static_cast<std::int64_t>(order.size()); ++s)
    out[static_cast<std::size_t>(s)] = p[order[static_cast<std::size_t>(s)]];
  return out;
}

PointLabels per_point_to_input_order(PointLabels sorted, const std::vector<std::uint32_t>& order) {
  if (is_identity(order)) return sorted;
  scatter(sorted.normals, order);
  scatter(sorted.variation, order);
  scatter(sorted.clustering.label, order);
  scatter(sorted.border, order);
  scatter(sorted.outlier, order);
  if (!sorted.first_copy.empty()) {
    // A copy's first is the lowest input index of its position: copies sort by input index.
    std::vector<std::uint32_t> first(order.size());
    for (std::size_t s = 0; s < order.size(); ++s) first[order[s]] = order[sorted.first_copy[s]];
    sorted.first_copy = std::move(first);
  }
  return sorted;
}

}  // namespace sharplines::detail
