// Step 7 of the method: G_smooth. Two ways to take the zigzag between cluster centres out.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/types.hpp"

#include <cstddef>

namespace sharplines {

// Taubin lambda/mu smoothing along the lines: each iteration moves every vertex of degree 2
// by lambda, then by mu, times its umbrella vector (mean of its two graph neighbours minus
// itself). Vertices of other degrees (junctions, endpoints) stay fixed. |mu| > lambda > 0
// keeps closed lines from shrinking.
//
// Inputs:  lines       G_closed (any graph)
//          lambda, mu  step factors (Params: 0.5, -0.53)
//          iterations  lambda/mu pairs (Params: 20)
// Output:  the same graph with moved positions
ClusterGraph smooth_taubin(const ClusterGraph& lines, double lambda, double mu, int iterations);

struct SnapParams {
  double spacing = 0.0;        // point spacing; 0: the mean length of the adjacency edges
  double radius = 3.0;         // radius of the local plane fits, in spacings
  double max_move = 3.0;       // a vertex moved further than this (in spacings) falls back
  double min_angle_deg = 10.0; // planes closer to parallel than this fall back
  int min_points = 6;          // points of a cluster within the radius needed for a fit
  bool second_ring = true;     // also the large clusters beside c's small neighbours in G_all
  double lambda = 0.5, mu = -0.53;  // Taubin, for the vertices that fall back
  int iterations = 20;
  int light_iterations = 2;    // Taubin over all line vertices after snapping
};

struct SnapStats {
  std::size_t snapped = 0;     // vertices put on the intersection of two (or three) planes
  std::size_t fell_back = 0;   // vertices left to Taubin smoothing
};

// Snaps each line vertex onto the intersection of the surfaces of the two large clusters
// beside it. For a vertex v of `lines` (cluster c), the candidates are the large clusters
// adjacent to c in G_all (with second_ring, also those adjacent to c's small neighbours);
// the two with the most points within `radius` of v are taken (ties: lower id) and a plane
// is fitted (least squares) to each one's points within that radius, which keeps the fit
// local, so curved faces (cylinders) work. v moves to the closest point of the planes'
// intersection line. A junction (degree >= 3) with three such clusters goes to the common
// point of the three planes when they are well apart, else stays. A vertex falls back to
// Taubin when fewer than two clusters qualify, the planes are within min_angle_deg of
// parallel, or the move exceeds max_move spacings. Then: Taubin with the snapped vertices
// and junctions fixed (iterations), and a light Taubin pass over all degree-2 vertices.
//
// Inputs:  lines       G_closed; cluster[v] is v's cluster id (>= 0 for cluster vertices)
//          all         G_all (vertex i = cluster i, as build_cluster_graph makes it)
//          points      working points; clustering  their labels
//          adjacency   point adjacency (only to estimate the spacing when params.spacing is 0)
// Output:  the same graph with moved positions; *stats filled when given
// Throws std::invalid_argument when `all`, `points` and `clustering` do not match.
ClusterGraph smooth_snap(const ClusterGraph& lines, const ClusterGraph& all, const WorkingPoints& points,
                         const Adjacency& adjacency, const Clustering& clustering,
                         const SnapParams& params, SnapStats* stats = nullptr);

}  // namespace sharplines
