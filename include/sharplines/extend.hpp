// Step 3 of the method: G_extended.
#pragma once

#include "sharplines/graph.hpp"

namespace sharplines {

// Closes the gaps left where an edge point's normal happened to match one face. Let D be
// the largest distance between the representatives of two small clusters adjacent in
// G_all. An edge is added between two small clusters that are not adjacent in G_all,
// share at least two large neighbouring clusters, and whose representatives are closer
// than D (strictly). Candidates come from a radius search over the small clusters'
// representatives, so the cost follows the number of close pairs, not all pairs.
//
// Inputs:  all  G_all (build_cluster_graph)
// Output:  G_extended: G_all with the added edges (same vertices, same order)
ClusterGraph extend_graph(const ClusterGraph& all);

// D of the rule above: the largest representative distance over small-small edges of g
// (0 when there is none).
double largest_small_edge(const ClusterGraph& g);

}  // namespace sharplines
