// Step 5 of the method (Algorithm 2 of the paper): G_pruned_branches.
#pragma once

#include "sharplines/graph.hpp"

namespace sharplines {

// Removes short side branches. For a vertex p and an incident edge (p, q) the branch is the
// subtree reached through q once p is removed; its depth is the number of edges of the
// longest path from p into it. At every vertex p with more than 2 incident edges:
//  - at least 2 branches of depth >= d_max: every branch of depth < d_max is removed;
//  - exactly 1 branch of depth >= d_max and at least 2 shorter ones: only the deepest of the
//    short ones is kept (ties: the branch with more vertices, then the lower id of q).
// Removing a branch removes its vertices. Vertices are visited in id order, in passes
// repeated until one changes nothing. Branch depths come from one rerooting pass per sweep
// (linear); they stay exact through the sweep because a removal never shortens a branch
// seen from a vertex that remains (the deepest branch beyond p is always kept). Branch
// sizes, needed only for ties, are counted on the current graph when a tie occurs.
//
// Inputs:  forest  a forest (G_pruned_mst)
//          d_max   branch depth, in edges, below which a branch is a side branch (paper: 5)
// Output:  G_pruned_branches: the forest without the removed vertices, renumbered in
//          increasing order
// Throws std::invalid_argument when `forest` has a cycle or d_max < 1.
LineGraph prune_branches(const LineGraph& forest, int d_max);

}  // namespace sharplines
