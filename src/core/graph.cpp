#include "sharplines/graph.hpp"

#include <algorithm>

namespace sharplines {

std::size_t ClusterGraph::edge_count() const {
  std::size_t twice = 0;
  for (const auto& n : neighbours) twice += n.size();
  return twice / 2;
}

std::uint32_t ClusterGraph::add_vertex(const Vec3& p, std::uint32_t sz, bool is_large,
                                       std::int32_t cluster_id, CurveKind k) {
  position.push_back(p);
  size.push_back(sz);
  large.push_back(is_large ? 1 : 0);
  cluster.push_back(cluster_id);
  kind.push_back(k);
  neighbours.emplace_back();
  return static_cast<std::uint32_t>(position.size() - 1);
}

static bool insert_sorted(std::vector<std::uint32_t>& v, std::uint32_t x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it != v.end() && *it == x) return false;
  v.insert(it, x);
  return true;
}

static bool erase_sorted(std::vector<std::uint32_t>& v, std::uint32_t x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.end() || *it != x) return false;
  v.erase(it);
  return true;
}

bool ClusterGraph::add_edge(std::uint32_t a, std::uint32_t b) {
  if (a == b) return false;
  if (!insert_sorted(neighbours[a], b)) return false;
  insert_sorted(neighbours[b], a);
  return true;
}

bool ClusterGraph::remove_edge(std::uint32_t a, std::uint32_t b) {
  if (!erase_sorted(neighbours[a], b)) return false;
  erase_sorted(neighbours[b], a);
  return true;
}

bool ClusterGraph::has_edge(std::uint32_t a, std::uint32_t b) const {
  return std::binary_search(neighbours[a].begin(), neighbours[a].end(), b);
}

ClusterGraph ClusterGraph::induced(const std::vector<std::uint8_t>& keep) const {
  constexpr std::uint32_t none = ~0u;
  std::vector<std::uint32_t> new_id(vertex_count(), none);
  ClusterGraph out;
  for (std::uint32_t v = 0; v < vertex_count(); ++v)
    if (keep[v]) new_id[v] = out.add_vertex(position[v], size[v], large[v] != 0, cluster[v], kind[v]);
  for (std::uint32_t v = 0; v < vertex_count(); ++v) {
    if (new_id[v] == none) continue;
    auto& out_n = out.neighbours[new_id[v]];
    for (std::uint32_t w : neighbours[v])
      if (new_id[w] != none) out_n.push_back(new_id[w]);  // order kept: new ids are monotone
  }
  return out;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> ClusterGraph::edges() const {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  out.reserve(edge_count());
  for (std::uint32_t v = 0; v < vertex_count(); ++v)
    for (std::uint32_t w : neighbours[v])
      if (v < w) out.emplace_back(v, w);
  return out;
}

}  // namespace sharplines
