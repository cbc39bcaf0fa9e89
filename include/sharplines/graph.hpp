// The graph that steps 2 to 7 of the method transform: a vertex per cluster (placed at its
// representative point), edges between clusters that touch. Every stage takes one and
// returns a new one (G_all, G_extended, G_pruned_mst, G_pruned_branches, G_closed, G_smooth).
#pragma once

#include "sharplines/types.hpp"

#include <cstdint>
#include <vector>

namespace sharplines {

// One cluster id per point (step 1's output) and the size of each cluster.
struct Clustering {
  std::vector<std::int32_t> label;   // per point: its cluster, 0 .. count()-1
  std::vector<std::uint32_t> size;   // per cluster: number of points

  std::size_t count() const { return size.size(); }
};

struct ClusterGraph {
  // Per vertex.
  std::vector<Vec3> position;           // representative point (cluster centre of mass)
  std::vector<std::uint32_t> size;      // points in the cluster (0 for added vertices)
  std::vector<std::uint8_t> large;      // 1 when the cluster is large (size >= mean size)
  std::vector<std::int32_t> cluster;    // cluster id in the Clustering; -1 when none
  std::vector<CurveKind> kind;          // sharp, or border (border vertices, before step 6)
  std::vector<std::vector<std::uint32_t>> neighbours;  // sorted, symmetric, no self loops

  std::size_t vertex_count() const { return position.size(); }
  std::size_t edge_count() const;
  std::size_t degree(std::uint32_t v) const { return neighbours[v].size(); }

  std::uint32_t add_vertex(const Vec3& p, std::uint32_t size = 0, bool large = false,
                           std::int32_t cluster = -1, CurveKind kind = CurveKind::sharp);
  // Adds the undirected edge a-b; returns false (and does nothing) if it exists or a == b.
  bool add_edge(std::uint32_t a, std::uint32_t b);
  bool remove_edge(std::uint32_t a, std::uint32_t b);
  bool has_edge(std::uint32_t a, std::uint32_t b) const;

  // The subgraph on the vertices with keep[v] != 0, renumbered in increasing order.
  ClusterGraph induced(const std::vector<std::uint8_t>& keep) const;
  // Each edge once, as (a, b) with a < b, in increasing order.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges() const;
};

// The graph of steps 4 to 7 (G_pruned_mst .. G_smooth) and of the border lines: lines over
// vertices that are small clusters of G_all (cluster[v] indexes G_all's vertices, which are
// the Clustering's clusters, as smooth_snap relies on) or added vertices (cluster -1: border
// groups). ClusterGraph's layout; a distinct type so that a line stage cannot be handed the
// cluster graph (G_all, G_extended) by mistake. A LineGraph can be read as a ClusterGraph
// (to_curves, the pictures); the converse is explicit.
struct LineGraph : ClusterGraph {
  LineGraph() = default;
  explicit LineGraph(ClusterGraph g) : ClusterGraph(std::move(g)) {}
  LineGraph induced(const std::vector<std::uint8_t>& keep) const { return LineGraph(ClusterGraph::induced(keep)); }
};

}  // namespace sharplines
