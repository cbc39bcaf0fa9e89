// Step 4 of the method: G_pruned_mst.
#pragma once

#include "sharplines/graph.hpp"

namespace sharplines {

// Minimum spanning forest of G_extended, then the large clusters removed. Weights: the
// distance between representatives for an edge between two small clusters; every edge
// touching a large cluster weighs more than all small-small edges (the largest of those
// plus one). Kruskal with union-find; equal weights are ordered by (smaller id, larger
// id), so the forest does not depend on anything but the input. After the forest is built,
// every edge touching a large cluster and the large clusters themselves are deleted.
//
// Inputs:  extended  G_extended (extend_graph)
// Output:  G_pruned_mst: a forest over the small clusters, renumbered in increasing order
//          of their id in `extended` (positions, sizes, cluster ids carried over)
LineGraph mst_forest(const ClusterGraph& extended);

}  // namespace sharplines
