#include "labels.hpp"

#include "sharplines/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

namespace sharplines::app {

static std::array<std::uint8_t, 3> bright_colour(std::size_t index) {
  const double hue = std::fmod(0.13 + 0.618033988749895 * static_cast<double>(index), 1.0) * 6.0;
  const double s = 0.85, v = 0.95;
  const int sector = static_cast<int>(hue);
  const double f = hue - sector, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    case 5: r = v; g = p; b = q; break;
    default: break;
  }
  auto byte = [](double x) { return static_cast<std::uint8_t>(std::lround(255.0 * x)); };
  return {byte(r), byte(g), byte(b)};
}

PointAttributes segmentation_attributes(const PointLabels& labels) {
  const Clustering& c = labels.clustering;
  const std::size_t n = c.label.size();
  double mean = 0;
  for (std::uint32_t s : c.size) mean += s;
  mean = c.count() > 0 ? mean / static_cast<double>(c.count()) : 0.0;

  std::vector<std::array<std::uint8_t, 3>> cluster_colour(c.count(), {60, 60, 60});
  std::vector<std::uint8_t> cluster_small(c.count(), 1);
  std::size_t large_index = 0;
  for (std::size_t i = 0; i < c.count(); ++i)
    if (c.size[i] >= mean) {
      cluster_small[i] = 0;
      cluster_colour[i] = bright_colour(large_index++);
    }

  PointAttributes a;
  a.cluster.assign(c.label.begin(), c.label.end());
  a.small.resize(n);
  a.rgb.resize(n);
  a.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    a.small[i] = cluster_small[c.label[i]];
    a.rgb[i] = cluster_colour[c.label[i]];
    a.normals[i] = labels.normals[i].cast<double>();
  }
  if (labels.border.size() == n) a.border = labels.border;
  return a;
}

namespace {

// 3 x 10 bits of a position in its box, interleaved: points close in space are mostly close
// in this order (the graph is built and walked on it, for the caches).
std::uint32_t morton(const Vec3& p, const Vec3& lo, double scale) {
  std::uint32_t key = 0;
  std::uint32_t c[3];
  for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint32_t>(std::clamp((p[k] - lo[k]) * scale, 0.0, 1023.0));
  for (int bit = 9; bit >= 0; --bit)
    for (int k = 0; k < 3; ++k) key = (key << 1) | ((c[k] >> bit) & 1u);
  return key;
}

}  // namespace

void orient_normals(const PointCloud& cloud, PointAttributes& a) {
  const std::size_t n = cloud.size();
  if (n < 2 || a.normals.size() != n) return;
  // The points renumbered along a Morton curve (ties by index), float about the centroid.
  Vec3 lo = cloud.points[0], hi = cloud.points[0], centre = Vec3::Zero();
  for (const Vec3& p : cloud.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p), centre += p;
  centre /= static_cast<double>(n);
  const double extent = (hi - lo).maxCoeff();
  const double scale = extent > 0 ? 1023.0 / extent : 0.0;
  std::vector<std::uint32_t> perm(n);
  {
    std::vector<std::uint64_t> keyed(n);
    for (std::size_t i = 0; i < n; ++i)
      keyed[i] = (static_cast<std::uint64_t>(morton(cloud.points[i], lo, scale)) << 32) | i;
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t r = 0; r < n; ++r) perm[r] = static_cast<std::uint32_t>(keyed[r]);
  }
  std::vector<Vec3> normal(n);
  for (std::size_t r = 0; r < n; ++r) normal[r] = a.normals[perm[r]];
  // Symmetric 8-nearest-neighbour lists: j is i's neighbour when i is j's.
  const int k = static_cast<int>(std::min<std::size_t>(8, n - 1));
  Adjacency g;
  {
    std::vector<std::uint32_t> knn;
    {
      std::vector<Eigen::Vector3f> local(n);
      for (std::size_t r = 0; r < n; ++r) local[r] = (cloud.points[perm[r]] - centre).cast<float>();
      knn = k_nearest_neighbours(local, k).indices;  // n k entries, the k of point r at r k
    }
    adjacency_offset(2 * static_cast<std::uint64_t>(k) * n);  // throws when the lists would not fit
    g.offsets.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (int m = 0; m < k; ++m) ++g.offsets[i + 1], ++g.offsets[knn[i * static_cast<std::size_t>(k) + static_cast<std::size_t>(m)] + 1];
    for (std::size_t i = 0; i < n; ++i) g.offsets[i + 1] += g.offsets[i];
    g.indices.resize(g.offsets[n]);
    std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (int m = 0; m < k; ++m) {
        const std::uint32_t j = knn[i * static_cast<std::size_t>(k) + static_cast<std::size_t>(m)];
        g.indices[fill[i]++] = j, g.indices[fill[j]++] = static_cast<std::uint32_t>(i);
      }
  }
  const auto point = [&](std::size_t r) -> const Vec3& { return cloud.points[perm[r]]; };
  // Connected parts (breadth first from the lowest index), each with its seed.
  std::vector<std::uint32_t> part(n, UINT32_MAX), order;
  order.reserve(n);
  std::vector<std::uint32_t> seeds;
  for (std::size_t s = 0; s < n; ++s) {
    if (part[s] != UINT32_MAX) continue;
    const auto id = static_cast<std::uint32_t>(seeds.size());
    const std::size_t first = order.size();
    part[s] = id;
    order.push_back(static_cast<std::uint32_t>(s));
    for (std::size_t q = first; q < order.size(); ++q)
      for (std::uint32_t j : g[order[q]])
        if (part[j] == UINT32_MAX) part[j] = id, order.push_back(j);
    seeds.push_back(static_cast<std::uint32_t>(s));
  }
  // Prim's tree from each seed; each normal is flipped to agree with its parent's.
  using Entry = std::tuple<float, std::uint32_t, std::uint32_t>;  // weight, point, parent
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  std::vector<std::uint8_t> done(n, 0);
  for (std::uint32_t seed : seeds) {
    heap.emplace(0.0f, seed, seed);
    while (!heap.empty()) {
      const auto [w, v, parent] = heap.top();
      heap.pop();
      if (done[v]) continue;
      done[v] = 1;
      if (v != parent && normal[v].dot(normal[parent]) < 0) normal[v] = -normal[v];
      for (std::uint32_t j : g[v])
        if (!done[j]) heap.emplace(static_cast<float>(1.0 - std::abs(normal[v].dot(normal[j]))), j, v);
    }
  }
  // Outward: the sum of n . (p - c) over a part is, for a closed surface sampled evenly, 3
  // times its volume (the divergence theorem), so positive exactly when the normals point
  // out; a part whose sum is negative is turned over whole.
  std::vector<double> flux(seeds.size(), 0.0), count(seeds.size(), 0.0);
  std::vector<Vec3> centroid(seeds.size(), Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) centroid[part[i]] += point(i), count[part[i]] += 1;
  for (std::size_t q = 0; q < seeds.size(); ++q) centroid[q] /= count[q];
  for (std::size_t i = 0; i < n; ++i) flux[part[i]] += normal[i].dot(point(i) - centroid[part[i]]);
  for (std::size_t i = 0; i < n; ++i)
    a.normals[perm[i]] = flux[part[i]] < 0 ? Vec3(-normal[i]) : normal[i];
}

}  // namespace sharplines::app
