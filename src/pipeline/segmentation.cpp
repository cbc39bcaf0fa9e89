#include "sharplines/segmentation.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <parallel/algorithm>

namespace sharplines {

Adjacency symmetrise(const Adjacency& rings) {
  const std::size_t n = rings.size();
  // Most ring relations are mutual; only the one-sided entries add a reverse entry. Their
  // count is known up front, so the output is allocated once at its final size. Which
  // entries they are is found again in the fill pass rather than kept (a byte per entry at
  // the step's memory peak, for a pass of binary searches in lists of ~6).
  const auto one_sided = [&](std::uint32_t v, std::uint32_t u) {
    const auto ru = rings[u];
    return !std::binary_search(ru.begin(), ru.end(), v);
  };
  std::vector<std::uint32_t> extra(n, 0);
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(n); ++v)
    for (std::uint32_t u : rings[static_cast<std::size_t>(v)])
      if (one_sided(static_cast<std::uint32_t>(v), u))
        std::atomic_ref<std::uint32_t>(extra[u]).fetch_add(1, std::memory_order_relaxed);
  Adjacency adj;
  adj.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    adj.offsets[i + 1] = adjacency_offset(std::uint64_t{adj.offsets[i]} + rings[i].size() + extra[i]);
  adj.indices.resize(adj.offsets[n]);
  // extra[] becomes the fill cursor of the reverse entries.
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
    const auto r = rings[i];
    std::copy(r.begin(), r.end(), adj.indices.begin() + static_cast<std::ptrdiff_t>(adj.offsets[i]));
    extra[i] = static_cast<std::uint32_t>(r.size());
  }
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(n); ++v)
    for (std::uint32_t u : rings[static_cast<std::size_t>(v)]) {
      if (!one_sided(static_cast<std::uint32_t>(v), u)) continue;
      const std::uint32_t slot = std::atomic_ref<std::uint32_t>(extra[u]).fetch_add(1, std::memory_order_relaxed);
      adj.indices[adj.offsets[u] + slot] = static_cast<std::uint32_t>(v);
    }
  // The fill order above depends on the threads; sorting makes the result not.
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i)
    if (adj.offsets[i + 1] - adj.offsets[i] > rings[i].size())
      std::sort(adj.indices.begin() + static_cast<std::ptrdiff_t>(adj.offsets[i]),
                adj.indices.begin() + static_cast<std::ptrdiff_t>(adj.offsets[i + 1]));
  return adj;
}

namespace {

// Float bits mapped so that unsigned order is numeric order (negative values included).
std::uint32_t sortable_bits(float x) {
  const std::uint32_t b = std::bit_cast<std::uint32_t>(x == 0.0f ? 0.0f : x);
  return (b & 0x80000000u) ? ~b : (b | 0x80000000u);
}

}  // namespace

Clustering grow_regions(const Adjacency& adjacency, std::span<const Eigen::Vector3f> normals,
                        std::span<const float> variation, double alpha_max_deg) {
  const std::size_t n = adjacency.size();
  // Seeds by (variation, index) in one sort of 64-bit keys, all different: any sort gives
  // the one order. In place and on every thread (libstdc++'s parallel quicksort): region
  // growing is step 1's memory peak, and a radix sort's second buffer sat on top of it.
  std::vector<std::uint64_t> seeds(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i)
    seeds[static_cast<std::size_t>(i)] = (std::uint64_t{sortable_bits(variation[static_cast<std::size_t>(i)])} << 32) |
                                         static_cast<std::uint64_t>(i);
  __gnu_parallel::sort(seeds.begin(), seeds.end(), std::less<std::uint64_t>(), __gnu_parallel::balanced_quicksort_tag());

  // angle <= alpha  <=>  |cos angle| >= cos alpha (acos is decreasing on [0, 1]).
  const double min_cos = std::cos(alpha_max_deg * (3.14159265358979323846 / 180.0));
  Clustering c;
  c.label.assign(n, -1);
  std::vector<std::uint32_t> queue;
  queue.reserve(1024);
  for (std::uint64_t key : seeds) {
    const auto seed = static_cast<std::uint32_t>(key & 0xffffffffu);
    if (c.label[seed] >= 0) continue;
    const auto id = static_cast<std::int32_t>(c.size.size());
    c.label[seed] = id;
    queue.clear();
    queue.push_back(seed);
    // Breadth first; the processed front of the queue is dropped now and then, so that the
    // queue holds about a front of the region, not the whole face (memory on big clouds).
    std::size_t size = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      if (head >= 4096 && 2 * head >= queue.size()) {
        queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(head));
        head = 0;
      }
      const std::uint32_t p = queue[head];
      const Eigen::Vector3f np = normals[p];
      for (std::uint32_t q : adjacency[p]) {
        if (c.label[q] >= 0) continue;
        if (std::abs(static_cast<double>(np.dot(normals[q]))) >= min_cos) {
          c.label[q] = id;
          queue.push_back(q);
          ++size;
        }
      }
    }
    c.size.push_back(static_cast<std::uint32_t>(size));
  }
  return c;
}

Report::Segmentation segmentation_stats(const Clustering& clustering, const Adjacency& rings) {
  Report::Segmentation seg;
  const std::size_t n = clustering.label.size();
  if (n == 0 || clustering.count() == 0) return seg;
  const double mean = static_cast<double>(n) / static_cast<double>(clustering.count());
  std::size_t small_points = 0;
  for (std::uint32_t s : clustering.size) {
    if (static_cast<double>(s) >= mean) {
      ++seg.clusters_large;
    } else {
      ++seg.clusters_small;
      small_points += s;
    }
  }
  seg.small_avg_size = seg.clusters_small ? static_cast<double>(small_points) / static_cast<double>(seg.clusters_small) : 0.0;
  seg.ring_avg_size = static_cast<double>(rings.indices.size()) / static_cast<double>(n);
  return seg;
}

}  // namespace sharplines
