// Step 2 of the method: G_all, the graph of clusters.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/types.hpp"

namespace sharplines {

// Builds G_all: a vertex per cluster, placed at the cluster's centre of mass, and an edge
// between two clusters when a point of one is adjacent to a point of the other. A cluster
// is large when its size is at least the mean cluster size (points / clusters), small
// otherwise. Vertex i of the result is cluster i. Linear in points + adjacency entries.
//
// Inputs:  points      working points (P of them)
//          adjacency   symmetric point adjacency over the P points (step 1)
//          clustering  a label in [0, C) per point and the size of each of the C clusters
// Output:  G_all with C vertices (position in working coordinates, size, large flag,
//          cluster id = vertex id, kind sharp), neighbour lists sorted
// Throws std::invalid_argument when the three inputs do not describe the same points.
ClusterGraph build_cluster_graph(const WorkingPoints& points, const Adjacency& adjacency,
                                 const Clustering& clustering);

}  // namespace sharplines
