// add_shadow_borders: the seen surface's own borders inside faces (shadow_borders.hpp).
//
// Why a dense sample of the mesh rather than the triangles: CAD meshes have long slivers
// (a cylinder is a fan of triangles the length of the part), so whether a triangle was hit
// says nothing about where on it the views stopped. Why the views' rasters meshed rather than
// a radius around each return: a face seen at 70 degrees has rows of returns three footprints
// apart, one seen straight on one; a radius that closes the gaps of the first pushes the
// border past the last returns by as much (on the corpus scans, up to a row's spacing beyond
// the cloud, where no detector can put it), while the raster's triangles end at the last
// returns, as the cloud does.
#include "synth/shadow_borders.hpp"

#include "core/point_tree.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace sharplines::synth_detail {

namespace {

double hash_uniform(std::uint64_t x) {  // splitmix64: the same sample whatever the threads
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

struct Sample {
  Vec3 p;
  std::uint32_t triangle;
};

// About `density` samples per unit area, uniform on each triangle (its count rounded at random,
// so that slivers of a tenth of a sample's area get their share on average).
std::vector<Sample> dense_sample(const TriangleMesh& mesh, double density, std::uint64_t seed) {
  std::vector<Sample> out;
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const std::uint64_t k = seed * 0x100000001b3ull ^ (std::uint64_t{f} * 0x9e3779b97f4a7c15ull);
    const auto n = static_cast<std::size_t>(std::floor(area * density + hash_uniform(k)));
    for (std::size_t i = 0; i < n; ++i) {
      double u = hash_uniform(k ^ (2 * i + 1) * 0xd1b54a32d192ed03ull), v = hash_uniform(k ^ (2 * i + 2) * 0xd1b54a32d192ed03ull);
      if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
      out.push_back({a + u * (b - a) + v * (c - a), f});
    }
  }
  return out;
}

// Two samples of the same face: their triangles face within the crease angle `cone` (its
// cosine; either winding: not every mesh is wound consistently) and each lies near the
// other's plane (not the other sheet of a thin wall; the allowance grows with distance for
// curved faces).
bool same_face(const Vec3& p, const Vec3& np, const Vec3& q, const Vec3& nq, double cone, double spacing) {
  if (std::abs(np.dot(nq)) < cone) return false;
  const Vec3 d = q - p;
  const double allowance = 0.5 * spacing + 0.2 * d.norm();
  return std::abs(np.dot(d)) <= allowance && std::abs(nq.dot(d)) <= allowance;
}

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  bool join(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
};

}  // namespace

double add_shadow_borders(const TriangleMesh& mesh, double area, std::span<const Vec3> normal,
                          std::span<const Vec3> returns, std::span<const std::array<std::uint32_t, 3>> pixels,
                          double s, double crease_angle_deg, std::uint64_t seed, Curves& gt) {
  const double cone = std::cos(crease_angle_deg * std::numbers::pi / 180.0);
  double border_length = 0.0;
  if (!(s > 0.0) || !(area > 0.0) || pixels.empty()) return border_length;
  // 6 samples per s^2 (nearest neighbours about 0.2 s apart), at most 6M: a larger mesh gets a
  // sparser sample and a border radius grown to match. At 3 per s^2 the band of border samples
  // (0.75 s wide) had gaps of 4-5 s along a raster's staircase edge, cutting the chains.
  const double density = std::min(6.0 / (s * s), 6e6 / area);
  const double beside = std::max(0.75 * s, 1.84 / std::sqrt(density));
  const std::vector<Sample> samples = dense_sample(mesh, density, seed);
  if (samples.empty()) return border_length;
  std::vector<Vec3> at(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) at[i] = samples[i].p;
  PointsAdaptor adaptor{at};
  PointTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();

  // Seen: in a triangle of the views' range images. Each pixel triangle finds the samples in
  // the ball around its centroid that holds it, then keeps those on its plane and inside it.
  std::vector<std::uint8_t> seen(samples.size(), 0);
  {
    std::vector<std::pair<std::uint32_t, double>> found;
    for (const auto& px : pixels) {
      const Vec3 &a = returns[px[0]], &b = returns[px[1]], &c = returns[px[2]];
      const Vec3 centre = (a + b + c) / 3.0;
      const double r2 = std::max({(a - centre).squaredNorm(), (b - centre).squaredNorm(), (c - centre).squaredNorm()});
      const Vec3 ab = b - a, ac = c - a, n = ab.cross(ac);
      const double n2 = n.squaredNorm();
      if (!(n2 > 0.0)) continue;
      const Vec3 unit = n / std::sqrt(n2);
      found.clear();
      tree.radiusSearch(centre.data(), r2 * (1.0 + 1e-9) + 1e-300, found, nanoflann::SearchParams(32, 0.0f, false));
      for (const auto& [i, d2] : found) {
        if (seen[i]) continue;
        const Vec3 ap = at[i] - a;
        if (std::abs(unit.dot(ap)) > 0.5 * s) continue;  // another sheet
        // Barycentric coordinates in the triangle's plane (a hair of slack: a sample on a
        // shared edge belongs to both).
        const double u = ap.cross(ac).dot(n) / n2, v = ab.cross(ap).dot(n) / n2;
        if (u >= -1e-9 && v >= -1e-9 && u + v <= 1.0 + 1e-9) seen[i] = 1;
      }
    }
  }

  // Border samples: seen, with an unseen sample of the same face beside them; placed halfway
  // to the nearest such one.
  constexpr std::uint32_t none = ~std::uint32_t{0};
  std::vector<std::uint32_t> partner(samples.size(), none);
  const auto n = static_cast<std::int64_t>(samples.size());
#pragma omp parallel
  {
    std::vector<std::pair<std::uint32_t, double>> found;
#pragma omp for schedule(dynamic, 1024)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (!seen[i]) continue;
      found.clear();
      tree.radiusSearch(at[i].data(), beside * beside, found, nanoflann::SearchParams(32, 0.0f, true));
      const Vec3& ni = normal[samples[i].triangle];
      for (const auto& [j, d2] : found)  // sorted by distance; one query's answer is the same on any thread
        if (!seen[j] && same_face(at[i], ni, at[j], normal[samples[j].triangle], cone, s)) {
          partner[i] = j;
          break;
        }
    }
  }

  // Left to the curves already there: within 4 s of them (sampled every s / 4), the radius
  // within which scan_mesh counts a crease's side as seen. A face whose neighbour across a
  // crease is unseen is seen only up to its last row of returns, up to a row's spacing (2-3 s
  // at 45 degrees) short of the crease: that band is the crease's border, not a shadow.
  std::vector<Vec3> near_gt;
  for (const Curve& c : gt.curves) {
    const std::size_t m = c.vertices.size();
    for (std::size_t k = 0; k + 1 < m + (c.closed ? 1 : 0); ++k) {
      const Vec3 &a = gt.positions[c.vertices[k]], &b = gt.positions[c.vertices[(k + 1) % m]];
      const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * s))));
      for (int j = 0; j <= steps; ++j) near_gt.push_back(a + (j / static_cast<double>(steps)) * (b - a));
    }
  }
  PointsAdaptor gt_adaptor{near_gt};
  PointTree gt_tree(3, gt_adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  if (!near_gt.empty()) gt_tree.buildIndex();
  std::vector<Vec3> border;  // the border samples' places
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (partner[i] == none) continue;
    const Vec3 p = 0.5 * (at[i] + at[partner[i]]);
    if (!near_gt.empty()) {
      std::uint32_t index;
      double d2;
      gt_tree.knnSearch(p.data(), 1, &index, &d2);
      if (d2 <= 16.0 * s * s) continue;
    }
    border.push_back(p);
  }
  if (border.empty()) return border_length;

  // Linked into a minimum spanning forest (Kruskal; ties by index: deterministic). The band
  // of border samples is about 0.75 s wide at 6 samples per s^2, so along the border they come
  // about 0.2 s apart: a gap over 3 s (which cuts the chain) takes a run of a dozen missing.
  const double link = 3.0 * s * std::max(1.0, beside / (0.75 * s));
  struct Edge {
    double length;
    std::uint32_t a, b;
  };
  std::vector<Edge> edges;
  {
    PointsAdaptor border_adaptor{border};
    PointTree border_tree(3, border_adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    border_tree.buildIndex();
    std::vector<std::pair<std::uint32_t, double>> found;
    for (std::uint32_t i = 0; i < border.size(); ++i) {
      found.clear();
      border_tree.radiusSearch(border[i].data(), link * link, found, nanoflann::SearchParams(32, 0.0f, false));
      for (const auto& [j, d2] : found)
        if (j > i) edges.push_back({std::sqrt(d2), i, j});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.length != y.length ? x.length < y.length : x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  UnionFind forest(border.size());
  std::vector<std::vector<std::uint32_t>> adjacent(border.size());
  for (const Edge& e : edges)
    if (forest.join(e.a, e.b)) adjacent[e.a].push_back(e.b), adjacent[e.b].push_back(e.a);

  // Each tree's extent: a piece spanning under 4 s is the rim of a hole too small to ask for.
  std::vector<Vec3> lo(border.size(), Vec3::Constant(INFINITY)), hi(border.size(), Vec3::Constant(-INFINITY));
  for (std::uint32_t i = 0; i < border.size(); ++i) {
    const std::uint32_t r = forest.find(i);
    lo[r] = lo[r].cwiseMin(border[i]), hi[r] = hi[r].cwiseMax(border[i]);
  }

  // The forest's chains between nodes of degree other than 2; a chain from a leaf to a fork
  // shorter than 1.5 s is a spur of the band of border samples (it is two or three wide).
  const auto degree = [&](std::uint32_t v) { return adjacent[v].size(); };
  std::vector<std::vector<std::uint32_t>> chains;
  const auto walk = [&](std::uint32_t from, std::uint32_t next) {
    std::vector<std::uint32_t> chain = {from};
    std::uint32_t prev = from, cur = next;
    while (true) {
      chain.push_back(cur);
      if (degree(cur) != 2) break;
      const std::uint32_t after = adjacent[cur][0] == prev ? adjacent[cur][1] : adjacent[cur][0];
      prev = cur, cur = after;
    }
    return chain;
  };
  for (std::uint32_t v = 0; v < border.size(); ++v) {
    if (degree(v) == 2) continue;
    for (const std::uint32_t w : adjacent[v]) {
      std::vector<std::uint32_t> chain = walk(v, w);
      if (chain.front() > chain.back() || (chain.front() == chain.back() && chain[1] > chain[chain.size() - 2]))
        continue;  // each chain once: from its lower end
      chains.push_back(std::move(chain));
    }
  }
  const auto chain_length = [&](const std::vector<std::uint32_t>& c) {
    double len = 0.0;
    for (std::size_t k = 0; k + 1 < c.size(); ++k) len += (border[c[k + 1]] - border[c[k]]).norm();
    return len;
  };
  std::vector<std::uint32_t> index(border.size(), none);
  for (const std::vector<std::uint32_t>& c : chains) {
    const bool spur = (degree(c.front()) == 1) != (degree(c.back()) == 1);
    const double len = chain_length(c);
    if (spur && len < 1.5 * s) continue;
    const std::uint32_t r = forest.find(c.front());
    const bool small = (hi[r] - lo[r]).norm() < 4.0 * s;
    Curve curve;
    curve.kind = small ? CurveKind::ambiguous : CurveKind::border;
    for (const std::uint32_t v : c) {
      if (index[v] == none) index[v] = static_cast<std::uint32_t>(gt.positions.size()), gt.positions.push_back(border[v]);
      curve.vertices.push_back(index[v]);
    }
    if (!small) border_length += len;
    gt.curves.push_back(std::move(curve));
  }
  if (!gt.geometry.empty()) gt.geometry.resize(gt.curves.size());
  return border_length;
}

}  // namespace sharplines::synth_detail
