// Open clouds (ALGORITHM.md, "Open clouds"): the border of a scan that is not a closed
// solid, found per point, chained into lines of kind border, and joined to the sharp lines
// just before step 6, so that sharp lines running into the border still end in loops.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/types.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <span>
#include <vector>

namespace sharplines {

// The largest angle between consecutive directions around `p` of its ring neighbours,
// projected onto the plane through p normal to `normal`. Neighbours closer to p than
// ~1e-6 of the farthest (duplicates) or along the normal are skipped. In radians, in
// (0, 2 pi]; 2 pi when fewer than two directions are left (nothing on any side).
double largest_ring_gap(const Eigen::Vector3f& p, const Eigen::Vector3f& normal,
                        std::span<const Eigen::Vector3f> neighbours);

// largest_ring_gap(p, normal, neighbours) > threshold (radians), decided without computing
// any angle: the border test of every point, so it is the fast form.
bool ring_gap_exceeds(const Eigen::Vector3f& p, const Eigen::Vector3f& normal,
                      std::span<const Eigen::Vector3f> neighbours, double threshold);

struct BorderParams {
  double angle_deg = 90.0;  // gap above which a point is on the border (Params::border_angle_deg)
  int ring_depth = 3;       // the gap is measured over the ring's ring's ring (see below)
  int min_points = 10;      // connected sets of fewer border points are dropped
};

// A point is on the border when largest_ring_gap of its neighbourhood exceeds angle_deg.
// Decisions, all measured on the generated parts (docs/QUALITY.md):
//  - the neighbourhood is the ring_depth-ring through the Delaunay rings (ring, rings of
//    those, ...): a single ring of a random sample has obtuse Delaunay angles, gaps > 90
//    deg at 71% of the plane's points; the 2-ring still at 2.3% of the cube's, the 3-ring
//    at 0.2%. Rings follow the local density, so a sparse stripe leaves no gap;
//  - only points of large clusters count: at a crease the fitted normal may lie along the
//    crease, which folds the neighbourhood onto two rays (a 270 deg gap);
//  - connected sets (through the adjacency) of fewer than min_points are dropped: what is
//    left of the interior false positives is isolated.
// With this, none of cube, cylinders, lblock, cone (uniform and scanner) has a border point.
//
// Inputs:  points      P working points
//          rings       their Delaunay 1-rings (Step1Result::rings)
//          adjacency   symmetrised rings (Step1Result::adjacency)
//          normals     P unit normals (Step1Result::normals)
//          clustering  step 1's clusters (large: size >= mean size, as in step 2)
// Output:  P flags, 1 for border points
// Throws std::invalid_argument when the sizes differ.
std::vector<std::uint8_t> detect_border(const WorkingPoints& points, const Adjacency& rings,
                                        const Adjacency& adjacency, const std::vector<Eigen::Vector3f>& normals,
                                        const Clustering& clustering, const BorderParams& params = {});

struct BorderLineParams {
  double spacing = 0.0;       // point spacing; 0: the mean length of the adjacency edges
  double group_radius = 1.5;  // border points within this (spacings) of a seed form one vertex
  int d_max = 5;              // side branches shallower than this are pruned (as in step 5)
  // Line ends closer than this (spacings) are joined: the spanning tree's cut of a loop,
  // widened by the spur ends pruning may trim (measured up to 4.4 spacings on the plane).
  double max_gap = 8.0;
};

// Chains the border points into lines: border points are grouped (greedily in index order,
// each unassigned point seeds a group of the unassigned border points reachable from it
// through the adjacency within group_radius of it), each group a vertex at its centre of
// mass; two groups are linked when an adjacency edge links their points. The minimum
// spanning forest of that graph (edge length as weight) orders the groups along the border,
// prune_branches removes the spurs, and the two ends of each line are joined when they are
// within max_gap and no path of 2 d_max or fewer edges already links them (which closes a
// loop the spanning tree had to cut, or a small gap in the border).
//
// Inputs:  points, adjacency  working points and their symmetric adjacency (step 1)
//          border             per point, 1 for border points (detect_border)
//          params             as above
// Output:  a graph whose vertices are all of kind border (cluster -1, large 0, size = points
//          in the group); empty when there are no border points
ClusterGraph border_lines(const WorkingPoints& points, const Adjacency& adjacency,
                          const std::vector<std::uint8_t>& border, const BorderLineParams& params);

struct JoinBorderParams {
  double reach = 0.0;  // max distance from a sharp endpoint to the border vertex it joins
  double clear = 0.0;  // sharp vertices this close to a border point are removed
  double far = 0.0;    // what is left of a sharp line wholly within this of the border goes too
};

// Adds the border lines to the sharp lines (G_pruned_branches). Step 1 leaves small clusters
// along the border too (the normals of one-sided rings drift), which would double the border
// with a "sharp" line: sharp vertices within `clear` of a border point are removed, and so
// are the connected pieces of the sharp graph left wholly within `far` of the border. Then
// every endpoint of the sharp lines is joined to the nearest border vertex within `reach`
// (ends in id order), so a crease running into the border ends on it.
//
// Inputs:  sharp          G_pruned_branches
//          border         border_lines' output
//          border_points  positions of the border points (working coordinates)
//          params         distances in working units
// Output:  the union graph, ready for close_lines: the kept sharp vertices (in their order),
//          then the border vertices (in theirs); *joined counts the joins when given
ClusterGraph join_border(const ClusterGraph& sharp, const ClusterGraph& border, const std::vector<Vec3>& border_points,
                         const JoinBorderParams& params, std::size_t* joined = nullptr);

// Mean length of the adjacency edges (each counted once): the point spacing; 0 without edges.
double mean_edge_length(const WorkingPoints& points, const Adjacency& adjacency);

}  // namespace sharplines
