#include "sharplines/mst.hpp"

#include "pipeline/union_find.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace sharplines {

namespace {

struct WeightedEdge {
  double w;
  std::uint32_t a, b;  // a < b
};

}  // namespace

LineGraph mst_forest(const ClusterGraph& extended) {
  const ClusterGraph& g = extended;
  std::vector<WeightedEdge> edges;
  edges.reserve(g.edge_count());
  double heaviest_small = 0.0;
  for (const auto& [a, b] : g.edges()) {
    const bool small_small = !g.large[a] && !g.large[b];
    const double w = small_small ? (g.position[a] - g.position[b]).norm() : -1.0;
    if (small_small) heaviest_small = std::max(heaviest_small, w);
    edges.push_back({w, a, b});
  }
  const double large_weight = heaviest_small + 1.0;
  for (auto& e : edges)
    if (e.w < 0.0) e.w = large_weight;
  std::sort(edges.begin(), edges.end(), [](const WeightedEdge& x, const WeightedEdge& y) {
    return std::tie(x.w, x.a, x.b) < std::tie(y.w, y.a, y.b);
  });

  LineGraph forest(g);
  for (auto& n : forest.neighbours) n.clear();
  detail::DisjointSets uf(g.vertex_count());
  for (const auto& e : edges)
    if (uf.unite(e.a, e.b) && !g.large[e.a] && !g.large[e.b]) forest.add_edge(e.a, e.b);

  std::vector<std::uint8_t> keep(g.vertex_count());
  for (std::size_t v = 0; v < keep.size(); ++v) keep[v] = g.large[v] ? 0 : 1;
  return forest.induced(keep);
}

}  // namespace sharplines
