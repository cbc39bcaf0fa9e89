#include "sharplines/on_data.hpp"

#include "pipeline/points_within.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace sharplines {

namespace {

// The points nearest x (ties by index; none when none lies within the search radius) and
// whether x is off the data (see on_data.hpp). `found` and `d2` are scratch.
struct Nearest {
  static constexpr std::size_t kCandidates = 4;
  std::array<std::uint32_t, kCandidates> nearest{};  // nearest first; `count` of them
  std::size_t count = 0;
  bool off = true;
};

Nearest nearest_on_data(const Vec3& x, const WorkingPoints& points, const detail::PointsWithin& near,
                        const detail::PointsWithin* far, double spacing, double max_off, double noise,
                        std::vector<std::pair<std::uint32_t, float>>& found, std::vector<float>& d2) {
  Nearest r;
  near.find(x.cast<float>(), found);
  // Nothing within the first radius: off the data for certain; the larger says where to go.
  if (found.empty() && far) far->find(x.cast<float>(), found);
  std::array<std::pair<double, std::uint32_t>, Nearest::kCandidates> best;
  for (const auto& hit : found) {
    const std::pair<double, std::uint32_t> item((points.p[hit.first].cast<double>() - x).squaredNorm(), hit.first);
    if (r.count < best.size()) {
      best[r.count++] = item;
      std::push_heap(best.begin(), best.begin() + static_cast<std::ptrdiff_t>(r.count));
    } else if (item < best.front()) {
      std::pop_heap(best.begin(), best.end());
      best.back() = item;
      std::push_heap(best.begin(), best.end());
    }
  }
  if (r.count == 0) return r;
  std::sort_heap(best.begin(), best.begin() + static_cast<std::ptrdiff_t>(r.count));
  for (std::size_t k = 0; k < r.count; ++k) r.nearest[k] = best[k].second;
  const double best2 = best[0].first;
  // Nearer than 0.4 of the limit at the mean edge: on the data wherever the density is up to
  // about 6 times the mean (scanner stripes vary 3x), without the local edge's search.
  if (best2 <= 0.16 * max_off * max_off * spacing * spacing) {
    r.off = false;
    return r;
  }
  near.find(points.p[r.nearest[0]], found);
  d2.clear();
  for (const auto& hit : found) d2.push_back(hit.second);
  const double local_edge = detail::local_mean_edge(d2, 1, spacing);  // past the point itself
  const double limit = max_off * std::min(local_edge, spacing) + 2.0 * noise;
  r.off = best2 > limit * limit;
  return r;
}

}  // namespace

LineGraph keep_lines_on_data(const LineGraph& lines, const WorkingPoints& points, const Adjacency& adjacency,
                             const Clustering& clustering, double spacing, double noise, const OnDataLimits& limits,
                             OnDataStats* stats, std::vector<VertexSides>* sides) {
  OnDataStats local;
  OnDataStats& st = stats ? *stats : local;
  st = OnDataStats{};
  LineGraph g = lines;
  const std::size_t nv = g.vertex_count();
  if (!(spacing > 0.0) || !(limits.vertex_off > 0.0) || !(limits.edge_off > 0.0) || points.size() == 0 || nv == 0)
    return g;
  if (adjacency.size() != points.size() || clustering.label.size() != points.size())
    throw std::invalid_argument("keep_lines_on_data: points, adjacency and clustering do not match");
  // A radius that holds the limit at the sparsest density scanners give (local edge up to
  // about twice the mean) and the 9 points of a local edge.
  const detail::PointsWithin near(points, std::max(4.0, 2.5 * std::max(limits.vertex_off, limits.edge_off)) * spacing);

  // Vertices: each from the input alone; then, in vertex order, each to the nearest of its
  // candidates that no other vertex took (two vertices at one place are one to whoever reads
  // the lines by position: a junction or an end that is not there).
  std::vector<Nearest> to(nv);
#pragma omp parallel
  {
    std::vector<std::pair<std::uint32_t, float>> found;
    std::vector<float> d2;
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t vi = 0; vi < static_cast<std::int64_t>(nv); ++vi) {
      const auto v = static_cast<std::uint32_t>(vi);
      if (g.degree(v) == 0) continue;
      to[v] = nearest_on_data(g.position[v], points, near, nullptr, spacing, limits.vertex_off, noise, found, d2);
    }
  }
  // A larger radius for the few with no point, or no point left, within the first (built
  // only when one needs it: on the 1M cube the search structure's setup alone is about 1% of
  // detect).
  std::unique_ptr<detail::PointsWithin> far_structure;
  const auto far = [&]() -> const detail::PointsWithin& {
    if (!far_structure) far_structure = std::make_unique<detail::PointsWithin>(points, 16.0 * spacing);
    return *far_structure;
  };
  // The few with no point within the first radius: their nearest point within the larger one.
  {
    std::vector<std::pair<std::uint32_t, float>> found;
    std::vector<float> d2;
    for (std::uint32_t v = 0; v < nv; ++v)
      if (g.degree(v) > 0 && to[v].count == 0)
        to[v] = nearest_on_data(g.position[v], points, near, &far(), spacing, limits.vertex_off, noise, found, d2);
  }
  // Points a vertex was put on (few: a set, not a flag a point, which at 10M points would be
  // 1 byte a point more at this stage).
  std::unordered_set<std::uint32_t> taken;
  // Where its candidates are all taken (vertices crowding over a hole: a long border edge
  // across it, cut by subdivide_long_edges, left the bearing's clean scan a vertex 8 s off
  // its data), the nearest point not taken within the first radius, else within the larger
  // one (few vertices get here). None: it stays.
  std::vector<std::pair<std::uint32_t, float>> ball;
  std::vector<std::pair<double, std::uint32_t>> by_distance;
  const auto nearest_untaken = [&](const Vec3& x) -> std::optional<std::uint32_t> {
    for (int pass = 0; pass < 2; ++pass) {
      (pass == 0 ? near : far()).find(x.cast<float>(), ball);
      by_distance.clear();
      for (const auto& hit : ball)
        by_distance.emplace_back((points.p[hit.first].cast<double>() - x).squaredNorm(), hit.first);
      std::sort(by_distance.begin(), by_distance.end());
      for (const auto& [d2, p] : by_distance)
        if (!taken.count(p)) return p;
    }
    return std::nullopt;
  };
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (!to[v].off || to[v].count == 0) continue;
    std::size_t k = 0;
    while (k < to[v].count && taken.count(to[v].nearest[k])) ++k;
    const std::optional<std::uint32_t> p =
        k < to[v].count ? std::optional(to[v].nearest[k]) : nearest_untaken(g.position[v]);
    if (!p) continue;
    taken.insert(*p);
    g.position[v] = points.p[*p].cast<double>();
    ++st.pulled;
  }

  // Edges through the air: sampled every quarter of a mean edge between their ends.
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> edges = g.edges();
  std::vector<std::uint8_t> air(edges.size(), 0);
  std::vector<std::array<std::uint32_t, 2>> ends(edges.size(), {UINT32_MAX, UINT32_MAX});
#pragma omp parallel
  {
    std::vector<std::pair<std::uint32_t, float>> found;
    std::vector<float> d2;
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t ei = 0; ei < static_cast<std::int64_t>(edges.size()); ++ei) {
      const auto [a, b] = edges[static_cast<std::size_t>(ei)];
      const Vec3 pa = g.position[a], pb = g.position[b];
      const double length = (pb - pa).norm();
      const auto samples = static_cast<int>(std::ceil(length / (0.25 * spacing)));
      bool off = false;
      for (int k = 1; k < samples && !off; ++k)
        off = nearest_on_data(pa + (static_cast<double>(k) / samples) * (pb - pa), points, near, nullptr, spacing,
                              limits.edge_off, noise, found, d2)
                  .off;
      if (!off) continue;
      const Nearest na = nearest_on_data(pa, points, near, nullptr, spacing, limits.vertex_off, noise, found, d2);
      const Nearest nb = nearest_on_data(pb, points, near, nullptr, spacing, limits.vertex_off, noise, found, d2);
      if (na.count == 0 || nb.count == 0 || na.nearest[0] == nb.nearest[0]) continue;
      air[static_cast<std::size_t>(ei)] = 1;
      ends[static_cast<std::size_t>(ei)] = {na.nearest[0], nb.nearest[0]};
    }
  }

  // Each edge through the air rerouted over the points, in edge order (deterministic). The
  // search is local (bounded by the detour): its distances in a map, not arrays over all points.
  struct Reached {
    double dist;
    std::uint32_t prev;
  };
  std::unordered_map<std::uint32_t, Reached> reached_at;
  std::vector<std::uint32_t> path;
  using Item = std::pair<double, std::uint32_t>;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (!air[e]) continue;
    const auto [a, b] = edges[e];
    const auto [from, goal] = ends[e];
    reached_at.clear();
    const bool border_edge = g.kind[a] == CurveKind::border && g.kind[b] == CurveKind::border;
    const double detour = border_edge ? limits.border_detour : limits.sharp_detour;
    const double bound = detour * (g.position[b] - g.position[a]).norm() + spacing;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    reached_at[from] = {0.0, from};
    queue.emplace(0.0, from);
    bool reached = false;
    while (!queue.empty()) {
      const auto [d, u] = queue.top();
      queue.pop();
      if (d > reached_at.at(u).dist) continue;  // a stale entry
      if (u == goal) {
        reached = true;
        break;
      }
      if (d > bound) break;
      for (std::uint32_t w : adjacency[u]) {
        const double nd = d + (points.p[w] - points.p[u]).cast<double>().norm();
        const auto [it, fresh] = reached_at.try_emplace(w, Reached{nd, u});
        if (!fresh) {
          if (nd >= it->second.dist) continue;
          it->second = {nd, u};
        }
        queue.emplace(nd, w);
      }
    }
    if (!reached || reached_at.at(goal).dist > bound) {
      ++st.unrouted;
      continue;
    }
    path.clear();
    for (std::uint32_t u = goal;; u = reached_at.at(u).prev) {
      path.push_back(u);
      if (u == from) break;
    }
    std::reverse(path.begin(), path.end());
    const CurveKind kind = g.kind[a] == g.kind[b] ? g.kind[a] : CurveKind::sharp;
    g.remove_edge(a, b);
    std::uint32_t last = a;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const std::uint32_t p = path[k];
      const Vec3 x = points.p[p].cast<double>();
      if (taken.count(p) || (x - g.position[last]).norm() <= 1e-9 * spacing ||
          (x - g.position[b]).norm() <= 1e-9 * spacing)
        continue;
      taken.insert(p);
      const std::uint32_t v = g.add_vertex(x, 0, false, clustering.label[p], kind);
      if (sides) {  // the faces of the nearer end along the path
        const std::uint32_t end = 2 * k < path.size() ? a : b;
        const VertexSides copy = end < sides->size() ? (*sides)[end] : VertexSides{};
        sides->resize(v);  // a caller's shorter vector: empty sides up to v
        sides->push_back(copy);
      }
      g.add_edge(last, v);
      last = v;
    }
    g.add_edge(last, b);
    ++st.rerouted;
  }
  if (sides) sides->resize(g.vertex_count());
  return g;
}

}  // namespace sharplines
