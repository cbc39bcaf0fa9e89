#include "sharplines/cluster_graph.hpp"

#include <algorithm>
#include <stdexcept>

namespace sharplines {

ClusterGraph build_cluster_graph(const WorkingPoints& points, const Adjacency& adjacency,
                                 const Clustering& clustering) {
  const std::size_t n_points = points.size();
  const std::size_t n_clusters = clustering.count();
  if (clustering.label.size() != n_points || adjacency.size() != n_points)
    throw std::invalid_argument("build_cluster_graph: points, adjacency and labels differ in size");
  for (std::int32_t l : clustering.label)
    if (l < 0 || static_cast<std::size_t>(l) >= n_clusters)
      throw std::invalid_argument("build_cluster_graph: cluster label out of range");

  // Centres of mass in double: float sums over large faces would lose digits.
  std::vector<Vec3> sum(n_clusters, Vec3::Zero());
  std::vector<std::uint32_t> count(n_clusters, 0);
  for (std::size_t i = 0; i < n_points; ++i) {
    const auto c = static_cast<std::size_t>(clustering.label[i]);
    sum[c] += points.p[i].cast<double>();
    ++count[c];
  }
  for (std::size_t c = 0; c < n_clusters; ++c)
    if (count[c] != clustering.size[c])
      throw std::invalid_argument("build_cluster_graph: cluster sizes do not match the labels");

  ClusterGraph g;
  g.position.reserve(n_clusters);
  for (std::size_t c = 0; c < n_clusters; ++c) {
    // size >= mean  <=>  size * C >= P, in integers so that no rounding decides.
    const bool large = static_cast<std::uint64_t>(count[c]) * n_clusters >= n_points;
    const Vec3 centre = count[c] ? Vec3(sum[c] / count[c]) : Vec3(Vec3::Zero());
    g.add_vertex(centre, count[c], large, static_cast<std::int32_t>(c));
  }

  // Points grouped by cluster (counting sort), then one sweep per cluster with a stamp per
  // neighbouring cluster: linear, and each neighbour list is built once, without duplicates.
  std::vector<std::size_t> start(n_clusters + 1, 0);
  for (std::size_t c = 0; c < n_clusters; ++c) start[c + 1] = start[c] + count[c];
  std::vector<std::uint32_t> order(n_points);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n_points; ++i)
      order[fill[static_cast<std::size_t>(clustering.label[i])]++] = static_cast<std::uint32_t>(i);
  }
  constexpr std::uint32_t none = ~0u;
  std::vector<std::uint32_t> stamp(n_clusters, none);
  for (std::size_t c = 0; c < n_clusters; ++c) {
    auto& out = g.neighbours[c];
    stamp[c] = static_cast<std::uint32_t>(c);  // no self loops
    for (std::size_t k = start[c]; k < start[c + 1]; ++k)
      for (std::uint32_t j : adjacency[order[k]]) {
        if (j >= n_points) throw std::invalid_argument("build_cluster_graph: adjacency index out of range");
        const auto l = static_cast<std::uint32_t>(clustering.label[j]);
        if (stamp[l] != c) {
          stamp[l] = static_cast<std::uint32_t>(c);
          out.push_back(l);
        }
      }
    std::sort(out.begin(), out.end());
  }
  // Adjacency is meant to be symmetric; make the cluster edges so even if it is not.
  // (add_edge only grows the list of l here, never the one being read.)
  for (std::uint32_t c = 0; c < n_clusters; ++c)
    for (std::size_t k = 0; k < g.neighbours[c].size(); ++k) {
      const std::uint32_t l = g.neighbours[c][k];
      if (!g.has_edge(l, c)) g.add_edge(l, c);
    }
  return g;
}

}  // namespace sharplines
