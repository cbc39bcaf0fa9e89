// Step 7 of the method: G_smooth. Two ways to take the zigzag between cluster centres out.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/params.hpp"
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
LineGraph smooth_taubin(const LineGraph& lines, double lambda, double mu, int iterations);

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
//          spacing     the length params.radius and params.max_move are counted in (the
//                      pipeline passes the mean Delaunay edge, measure.hpp's mean_edge_length);
//                      0 or less: no snapping, Taubin only
//          params      params.smooth (the Taubin fields serve the vertices that fall back)
// Output:  the same graph with moved positions; *stats filled when given
// Throws std::invalid_argument when `all`, `points` and `clustering` do not match.
LineGraph smooth_snap(const LineGraph& lines, const ClusterGraph& all, const WorkingPoints& points,
                         const Clustering& clustering, double spacing, const SmoothParams& params,
                         SnapStats* stats = nullptr);

}  // namespace sharplines
