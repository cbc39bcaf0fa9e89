#include "sharplines/close.hpp"

#include "pipeline/graph_search.hpp"
#include "core/point_tree.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sharplines {

namespace {

double edge_length(const ClusterGraph& g, std::uint32_t a, std::uint32_t b) {
  return (g.position[a] - g.position[b]).norm();
}

// Puts back the deleted pieces (connected parts of the deleted vertices) that are at least
// min_length long, counting their edges to kept vertices too.
std::size_t restore_long_pieces(const ClusterGraph& g, std::vector<std::uint8_t>& alive,
                                double min_length) {
  const std::size_t n = g.vertex_count();
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<std::uint32_t> piece, stack;
  std::size_t restored = 0;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (alive[s] || seen[s] || g.degree(s) == 0) continue;
    piece.clear();
    double length = 0.0;
    seen[s] = 1;
    stack.assign(1, s);
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      piece.push_back(v);
      for (std::uint32_t w : g.neighbours[v]) {
        if (alive[w]) { length += edge_length(g, v, w); continue; }
        if (v < w) length += edge_length(g, v, w);
        if (!seen[w]) seen[w] = 1, stack.push_back(w);
      }
    }
    if (length >= min_length) {
      for (std::uint32_t v : piece) alive[v] = 1;
      ++restored;
    }
  }
  return restored;
}

}  // namespace

LineGraph close_lines(const LineGraph& pruned, const CloseParams& params, double unit, CloseStats* stats) {
  if (params.n < 1 || params.d < 0) throw std::invalid_argument("close_lines: needs n >= 1 and d >= 0");
  CloseStats local;
  CloseStats& st = stats ? *stats : local;
  st = CloseStats{};
  LineGraph g = pruned;
  const std::size_t nv = g.vertex_count();

  if (nv > 1) {
    PointsAdaptor cloud{pruned.position};
    PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    const std::size_t want = std::min<std::size_t>(static_cast<std::size_t>(params.n) + 1, nv);
    std::vector<std::uint32_t> idx(want);
    std::vector<double> d2(want);
    std::vector<std::pair<double, std::uint32_t>> near;
    std::vector<std::pair<std::uint32_t, double>> ball;
    const nanoflann::SearchParams unsorted(32, 0.0f, false);
    // BFS stamps: reached[v] == p + 1 when v is within d edges of the current endpoint p.
    std::vector<std::uint32_t> reached(nv, 0), frontier, next;
    std::vector<std::uint8_t> joined(nv, 0);
    for (std::uint32_t p = 0; p < nv; ++p) {
      if (g.degree(p) != 1 || joined[p]) continue;
      const std::size_t found = tree.knnSearch(pruned.position[p].data(), want, idx.data(), d2.data());
      near.clear();
      // Everything as close as the farthest of those, so that ties at the edge of N go by
      // id rather than by the tree's traversal order.
      const double worst = *std::max_element(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(found));
      ball.clear();
      tree.radiusSearch(pruned.position[p].data(), std::nextafter(worst, 2.0 * worst + 1.0), ball, unsorted);
      for (const auto& [i, dist2] : ball)
        if (i != p) near.emplace_back(dist2, i);
      std::sort(near.begin(), near.end());
      if (near.size() > static_cast<std::size_t>(params.n)) near.resize(static_cast<std::size_t>(params.n));

      const bool case1 = std::any_of(near.begin(), near.end(), [&](const auto& e) { return g.degree(e.second) == 1; });
      detail::mark_within(g, p, params.d, reached, p + 1, frontier, next);
      for (const auto& [dist2, q] : near) {
        const bool candidate = case1 ? g.degree(q) == 1 : g.degree(q) > 1;
        if (!candidate || reached[q] == p + 1) continue;
        g.add_edge(p, q);
        joined[p] = joined[q] = 1;
        ++(case1 ? st.joined_endpoints : st.joined_lines);
        break;
      }
    }
  }
  for (std::uint32_t v = 0; v < nv; ++v) st.open_endpoints += g.degree(v) == 1;

  // Peel vertices of degree < 2 until none is left.
  std::vector<std::uint8_t> alive(nv, 1);
  std::vector<std::uint32_t> deg(nv), queue;
  for (std::uint32_t v = 0; v < nv; ++v) {
    deg[v] = static_cast<std::uint32_t>(g.degree(v));
    if (deg[v] < 2) alive[v] = 0, queue.push_back(v);
  }
  while (!queue.empty()) {
    const std::uint32_t v = queue.back();
    queue.pop_back();
    for (std::uint32_t w : g.neighbours[v])
      if (alive[w] && --deg[w] < 2) alive[w] = 0, queue.push_back(w);
  }
  if (params.keep_open_lines && !params.closed_only) st.kept_open_pieces = restore_long_pieces(g, alive, params.min_open_length * unit);
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (alive[v]) continue;
    ++st.removed_vertices;
    for (std::uint32_t w : g.neighbours[v])
      if (alive[w] || v < w) st.removed_length += edge_length(g, v, w);
  }
  return g.induced(alive);
}

namespace {

// The rule of close.hpp: n and d only.
CloseParams automatic_n_and_d(const ClusterGraph& pruned, int d_max) {
  d_max = std::max(d_max, 1);
  CloseParams out;
  out.n = 2 * d_max;
  out.d = 3 * d_max;
  std::vector<double> lengths;
  for (const auto& [a, b] : pruned.edges()) lengths.push_back(edge_length(pruned, a, b));
  if (lengths.empty()) return out;
  std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
  const double e = lengths[lengths.size() / 2];
  const double radius = (d_max + 1) * e;
  if (!(radius > 0.0)) return out;  // all edges of length 0: nothing to measure with

  PointsAdaptor cloud{pruned.position};
  PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  std::vector<std::pair<std::uint32_t, double>> found;
  std::vector<std::size_t> counts;
  const nanoflann::SearchParams unsorted(32, 0.0f, false);
  for (std::uint32_t v = 0; v < pruned.vertex_count(); ++v) {
    if (pruned.degree(v) == 0) continue;
    found.clear();
    tree.radiusSearch(pruned.position[v].data(), radius * radius, found, unsorted);
    counts.push_back(found.size() - 1);  // minus v itself
  }
  std::nth_element(counts.begin(), counts.begin() + static_cast<std::ptrdiff_t>(counts.size() / 2), counts.end());
  const int ball = static_cast<int>(counts[counts.size() / 2]);
  out.n = std::clamp(ball, 2 * d_max, 8 * d_max);  // the cap bounds the cost on degenerate graphs
  out.d = out.n + d_max;
  return out;
}

}  // namespace

CloseParams automatic_close_params(const LineGraph& pruned, int d_max, CloseParams given) {
  const CloseParams rule = automatic_n_and_d(pruned, d_max);
  if (given.n == 0) given.n = rule.n;
  if (given.d == 0) given.d = rule.d;
  return given;
}

}  // namespace sharplines
