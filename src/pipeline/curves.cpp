#include "sharplines/curves.hpp"

#include <algorithm>

namespace sharplines {

namespace {

// Visited flags per directed slot of the neighbour lists; marking an edge marks both slots.
struct EdgeMarks {
  const ClusterGraph& g;
  std::vector<std::size_t> slot;
  std::vector<std::uint8_t> used;
  explicit EdgeMarks(const ClusterGraph& graph) : g(graph), slot(graph.vertex_count() + 1, 0) {
    for (std::size_t v = 0; v < g.vertex_count(); ++v) slot[v + 1] = slot[v] + g.neighbours[v].size();
    used.assign(slot.back(), 0);
  }
  std::size_t index(std::uint32_t a, std::uint32_t b) const {
    const auto& n = g.neighbours[a];
    return slot[a] + static_cast<std::size_t>(std::lower_bound(n.begin(), n.end(), b) - n.begin());
  }
  bool is_used(std::uint32_t a, std::uint32_t b) const { return used[index(a, b)] != 0; }
  void mark(std::uint32_t a, std::uint32_t b) { used[index(a, b)] = used[index(b, a)] = 1; }
};

}  // namespace

Curves to_curves(const ClusterGraph& g, const Vec3& origin) {
  const std::size_t n = g.vertex_count();
  Curves out;
  constexpr std::uint32_t none = ~0u;
  std::vector<std::uint32_t> id(n, none);
  for (std::uint32_t v = 0; v < n; ++v)
    if (g.degree(v) > 0) {
      id[v] = static_cast<std::uint32_t>(out.positions.size());
      out.positions.push_back(g.position[v] + origin);
    }

  EdgeMarks marks(g);
  auto finish = [&](std::vector<std::uint32_t>& chain, bool closed) {
    Curve c;
    c.closed = closed;
    // Junctions are shared by the curves meeting there, so they do not decide the kind
    // (a border line ending on a sharp junction stays border), unless all are junctions.
    // The majority of the others does: a border line that closing bridged through a stray
    // sharp vertex or two stays border.
    bool all_border = true;
    std::size_t inner = 0, inner_border = 0;
    for (std::uint32_t v : chain) {
      c.vertices.push_back(id[v]);
      const bool border = g.kind[v] == CurveKind::border;
      all_border = all_border && border;
      if (g.degree(v) == 2) ++inner, inner_border += border;
    }
    const bool is_border = inner > 0 ? 2 * inner_border > inner : all_border;
    c.kind = is_border ? CurveKind::border : CurveKind::sharp;
    out.curves.push_back(std::move(c));
  };

  std::vector<std::uint32_t> chain;
  // Walks from `start` through `first` along degree-2 vertices until a junction (or start).
  auto walk = [&](std::uint32_t start, std::uint32_t first) {
    chain.assign(1, start);
    std::uint32_t prev = start, cur = first;
    marks.mark(prev, cur);
    while (cur != start && g.degree(cur) == 2) {
      chain.push_back(cur);
      const std::uint32_t next = g.neighbours[cur][0] == prev ? g.neighbours[cur][1] : g.neighbours[cur][0];
      prev = cur, cur = next;
      marks.mark(prev, cur);
    }
    return cur;
  };

  for (std::uint32_t j = 0; j < n; ++j) {
    if (g.degree(j) == 2 || g.degree(j) == 0) continue;
    for (std::uint32_t w : g.neighbours[j]) {
      if (marks.is_used(j, w)) continue;
      const std::uint32_t end = walk(j, w);
      if (end == j) {
        finish(chain, true);  // back at its own junction: a loop, the junction listed once
      } else {
        chain.push_back(end);
        finish(chain, false);
      }
    }
  }
  for (std::uint32_t v = 0; v < n; ++v) {
    if (g.degree(v) != 2 || marks.is_used(v, g.neighbours[v][0])) continue;
    walk(v, g.neighbours[v][0]);  // a loop of degree-2 vertices; v is its smallest unvisited one
    finish(chain, true);
  }
  return out;
}

}  // namespace sharplines
