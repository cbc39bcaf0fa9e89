// Steps 1.5 and 1.6 of the method: the symmetric adjacency of the points, and the region
// growing that splits them into clusters of consistent normals.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/report.hpp"
#include "sharplines/types.hpp"

#include <Eigen/Core>

#include <span>

namespace sharplines {

// Step 1.5 (decision: symmetrised): p ~ q when q is in ring(p) or p is in ring(q).
//
// Inputs:  rings  N lists, each sorted by index, without self entries
// Output:  N lists, each sorted and without repeats; q in list p exactly when p in list q
Adjacency symmetrise(const Adjacency& rings);

// Step 1.6: region growing. The seed is the unassigned point of smallest variation (ties
// by index); the cluster grows breadth-first over the adjacency, taking q from an adjacent
// cluster point p when angle(n_p, n_q) = acos(|n_p . n_q|) <= alpha_max. Repeated until
// every point has a cluster. Computed as the connected components of the edges that pass
// (the same clusters, numbered in the same seed order: see the definition), by a parallel
// union-find: near-linear time, any thread count gives the same labels.
//
// Inputs:  adjacency      N symmetric lists (symmetrise)
//          normals        N unit normals (unoriented)
//          variation      N seed priorities (smaller first)
//          alpha_max_deg  max angle between normals of adjacent points of one cluster
// Output:  labels 0 .. count-1 numbered in seed order, and the size of each cluster
Clustering grow_regions(const Adjacency& adjacency, std::span<const Eigen::Vector3f> normals,
                        std::span<const float> variation, double alpha_max_deg);

// Step 1.7 (a deviation, README): small clusters as long as a crease are cut into short pieces.
// On regular sampling (a CAD tessellation's vertices, a grid) every point of a crease has the
// same normal, so one small cluster runs the crease's whole length and step 2 gives it one
// vertex at its middle: the lines then cut across faces (a subdivided box: F1 0.81, 1.0 with
// 0.002 of jitter). A small cluster (size below the mean cluster size, as step 2 judges
// large) whose diameter over its own adjacency exceeds kLongClusterHops edges is cut by its
// breadth-first depth from one end of that diameter into pieces kClusterPieceHops deep; the
// first piece keeps the label, the others take new labels after the last (in cluster order).
// Random sampling's small clusters are a point or two: untouched. Step 1 and the regrowth
// without outliers cut them; the noise path's regrowth does not (noise breaks the regularity,
// and its larger small clusters, cut, put lines on a sphere at 1.0 s).
//
// Inputs:  adjacency   N symmetric lists the clustering was grown over
//          clustering  labels and sizes (grow_regions)
// Output:  clustering with the long small clusters cut; the number of clusters cut
inline constexpr int kLongClusterHops = 8;
inline constexpr int kClusterPieceHops = 2;
std::size_t split_long_clusters(const Adjacency& adjacency, Clustering& clustering);

// The report's summary of a clustering: large (size >= mean) and small cluster counts, the
// mean size of the small ones, and the mean ring size.
Report::Segmentation segmentation_stats(const Clustering& clustering, const Adjacency& rings);
// The same, of rings known by their number of entries in all (rings.indices.size()).
Report::Segmentation segmentation_stats(const Clustering& clustering, std::size_t ring_entries);

}  // namespace sharplines
