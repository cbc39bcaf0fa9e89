#include "sharplines/segmentation.hpp"

#include "pipeline/union_find.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <numeric>

namespace sharplines {

Adjacency symmetrise(const Adjacency& rings) {
  const std::size_t n = rings.size();
  const auto ni = static_cast<std::int64_t>(n);
  // Most ring relations are mutual; only the one-sided entries add a reverse entry. One pass
  // finds them (a bit per entry: 0.1 byte a point at step 1's memory peak) and counts the
  // reverse entries per point, so the output is allocated once at its final size and
  // filled without searching again.
  std::vector<std::uint64_t> one_sided((rings.indices.size() + 63) / 64, 0);
  std::vector<std::uint32_t> extra(n, 0);
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t v = 0; v < ni; ++v)
    for (std::uint32_t e = rings.offsets[static_cast<std::size_t>(v)]; e < rings.offsets[static_cast<std::size_t>(v) + 1]; ++e) {
      const std::uint32_t u = rings.indices[e];
      bool mutual = false;  // lists of ~6: a scan without branches beats a binary search
      for (std::uint32_t w : rings[u]) mutual |= w == static_cast<std::uint32_t>(v);
      if (mutual) continue;
      std::atomic_ref<std::uint64_t>(one_sided[e / 64]).fetch_or(std::uint64_t{1} << (e % 64), std::memory_order_relaxed);
      std::atomic_ref<std::uint32_t>(extra[u]).fetch_add(1, std::memory_order_relaxed);
    }
  Adjacency adj;
  adj.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    adj.offsets[i + 1] = adjacency_offset(std::uint64_t{adj.offsets[i]} + rings[i].size() + extra[i]);
  adj.indices.resize(adj.offsets[n]);
  // extra[] becomes the fill cursor of the reverse entries.
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) {
    const auto r = rings[static_cast<std::size_t>(i)];
    std::copy(r.begin(), r.end(), adj.indices.begin() + static_cast<std::ptrdiff_t>(adj.offsets[static_cast<std::size_t>(i)]));
    extra[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(r.size());
  }
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t v = 0; v < ni; ++v)
    for (std::uint32_t e = rings.offsets[static_cast<std::size_t>(v)]; e < rings.offsets[static_cast<std::size_t>(v) + 1]; ++e) {
      if (!(one_sided[e / 64] >> (e % 64) & 1)) continue;
      const std::uint32_t u = rings.indices[e];
      const std::uint32_t slot = std::atomic_ref<std::uint32_t>(extra[u]).fetch_add(1, std::memory_order_relaxed);
      adj.indices[adj.offsets[u] + slot] = static_cast<std::uint32_t>(v);
    }
  // The fill order above depends on the threads; sorting makes the result not.
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < ni; ++i)
    if (adj.offsets[static_cast<std::size_t>(i) + 1] - adj.offsets[static_cast<std::size_t>(i)] > rings[static_cast<std::size_t>(i)].size())
      std::sort(adj.indices.begin() + static_cast<std::ptrdiff_t>(adj.offsets[static_cast<std::size_t>(i)]),
                adj.indices.begin() + static_cast<std::ptrdiff_t>(adj.offsets[static_cast<std::size_t>(i) + 1]));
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
  // The growth test is one per edge and symmetric (|n_p . n_q| is the same float either
  // way round), so a region grown breadth-first from its seed is exactly the connected
  // component of its seed over the edges that pass: it takes every point they reach, and
  // none of an earlier region (that region would have taken the point first). The seeds only
  // number the regions. So the components come from a union-find over the passing edges, on
  // every thread, and each is numbered by its flattest point (variation, then index): the
  // seed the sequential growth starts it from. Same labels, same numbers, whatever the
  // thread count (tests: GrowRegions.UnionFindEqualsBreadthFirstGrowth*). It also needs no
  // sorted list of all seeds (8 bytes a point at step 1's memory peak).
  const std::size_t n = adjacency.size();
  const double min_cos = std::cos(alpha_max_deg * (3.14159265358979323846 / 180.0));  // angle <= alpha <=> |cos| >= cos alpha
  const auto ni = static_cast<std::int64_t>(n);
  const std::vector<std::uint32_t> parent = detail::component_roots(adjacency, [&](std::uint32_t p, std::uint32_t q) {
    return std::abs(static_cast<double>(normals[p].dot(normals[q]))) >= min_cos;
  });

  // Each component's seed: its smallest (variation, index) key.
  Clustering c;
  c.label.assign(n, -1);
  std::int32_t components = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (parent[i] == i) c.label[i] = components++;  // roots only, for now
  std::vector<std::uint64_t> seed(static_cast<std::size_t>(components), ~std::uint64_t{0});
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const std::uint64_t key = (std::uint64_t{sortable_bits(variation[u])} << 32) | static_cast<std::uint64_t>(u);
    std::atomic_ref<std::uint64_t> best(seed[static_cast<std::size_t>(c.label[parent[u]])]);
    for (std::uint64_t now = best.load(std::memory_order_relaxed); key < now;)
      if (best.compare_exchange_weak(now, key, std::memory_order_relaxed)) break;
  }
  // Numbered in seed order: the keys are all different, so the order is one.
  std::vector<std::int32_t> by_seed(static_cast<std::size_t>(components));
  std::iota(by_seed.begin(), by_seed.end(), 0);
  std::sort(by_seed.begin(), by_seed.end(), [&](std::int32_t a, std::int32_t b) {
    return seed[static_cast<std::size_t>(a)] < seed[static_cast<std::size_t>(b)];
  });
  std::vector<std::int32_t> number(static_cast<std::size_t>(components));
  for (std::int32_t r = 0; r < components; ++r) number[static_cast<std::size_t>(by_seed[static_cast<std::size_t>(r)])] = r;
  // The other points read their root's label, then the roots change theirs.
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (parent[u] != u) c.label[u] = number[static_cast<std::size_t>(c.label[parent[u]])];
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (parent[u] == u) c.label[u] = number[static_cast<std::size_t>(c.label[u])];
  }
  c.size.assign(static_cast<std::size_t>(components), 0);
  for (std::int32_t l : c.label) ++c.size[static_cast<std::size_t>(l)];
  return c;
}

std::size_t split_long_clusters(const Adjacency& adjacency, Clustering& clustering) {
  const std::size_t n = clustering.label.size(), count = clustering.count();
  if (count == 0 || adjacency.size() != n) return 0;
  // Members per cluster (counting sort), for the small ones that could be long at all.
  const auto small = [&](std::size_t c) { return static_cast<std::uint64_t>(clustering.size[c]) * count < n; };
  const std::uint32_t min_size = kLongClusterHops + 1;
  std::vector<std::uint32_t> start(count + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<std::size_t>(clustering.label[i]);
    if (small(c) && clustering.size[c] >= min_size) ++start[c + 1];
  }
  for (std::size_t c = 0; c < count; ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> member(start[count]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const auto c = static_cast<std::size_t>(clustering.label[i]);
      if (small(c) && clustering.size[c] >= min_size) member[fill[c]++] = static_cast<std::uint32_t>(i);
    }
  }
  std::vector<std::int32_t> depth(n, -1);
  std::vector<std::uint32_t> queue;
  // Breadth first within cluster c from `from`: depths set on its members, the queue in order.
  const auto walk = [&](std::int32_t c, std::uint32_t from) {
    queue.assign(1, from);
    depth[from] = 0;
    for (std::size_t k = 0; k < queue.size(); ++k)
      for (std::uint32_t j : adjacency[queue[k]])
        if (clustering.label[j] == c && depth[j] < 0) depth[j] = depth[queue[k]] + 1, queue.push_back(j);
  };
  std::size_t cut = 0;
  for (std::size_t c = 0; c < count; ++c) {
    if (start[c + 1] == start[c]) continue;
    const auto label = static_cast<std::int32_t>(c);
    walk(label, member[start[c]]);  // the farthest from its first point: an end of a diameter
    const std::uint32_t end = queue.back();
    for (std::uint32_t i : queue) depth[i] = -1;
    walk(label, end);
    const int diameter = depth[queue.back()];
    if (diameter > kLongClusterHops) {
      ++cut;
      const int pieces = diameter / kClusterPieceHops + 1;
      const auto first_new = static_cast<std::int32_t>(clustering.size.size());
      clustering.size.resize(clustering.size.size() + static_cast<std::size_t>(pieces - 1), 0);
      for (std::uint32_t i : queue) {
        const int piece = depth[i] / kClusterPieceHops;
        if (piece == 0) continue;
        const std::int32_t to = first_new + piece - 1;
        clustering.label[i] = to;
        ++clustering.size[static_cast<std::size_t>(to)];
        --clustering.size[c];
      }
    }
    for (std::uint32_t i : queue) depth[i] = -1;
  }
  return cut;
}

Report::Segmentation segmentation_stats(const Clustering& clustering, const Adjacency& rings) {
  return segmentation_stats(clustering, rings.indices.size());
}

Report::Segmentation segmentation_stats(const Clustering& clustering, std::size_t ring_entries) {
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
  seg.ring_avg_size = static_cast<double>(ring_entries) / static_cast<double>(n);
  return seg;
}

}  // namespace sharplines
