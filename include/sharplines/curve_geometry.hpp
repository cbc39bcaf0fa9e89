// After the localisation: what a surface fitter needs next about each curve (issue 20, item
// 2): the two faces it separates, the angle at which they meet and whether the edge is convex
// or concave; and at each vertex the outward normals of the two faces. No peer gives these;
// the localisation has fitted the faces already, so they cost a pass over the line vertices.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/localise.hpp"
#include "sharplines/types.hpp"

#include <vector>

namespace sharplines {

// How the faces' normals are oriented: convexity needs to know which side of each face is
// outside, and a fitted plane's normal has no sign. Two faces meeting at a line are
// oriented alike when each normal points away from the other face's points on the same
// side, n_a . d_b and n_b . d_a of one sign (d: the direction along a face away from the
// line), which holds for a cube's outward and for its inward normals alike; along a curve,
// one face's normals at consecutive vertices nearly agree. These relations, weighted by how
// clearly they hold (|n_a . d_b| is the sine of the angle between the faces' normals;
// |n . n'| along a curve), summed into votes between super nodes (below; each other side is
// one of its own), give a maximum spanning forest over them; each tree is then turned over whole when the flux of its normals, sum of n . (x - c) about its
// centre c, is negative (outward normals of a closed surface make it positive), and left
// unoriented when the flux is below 5% of the sum of |n . (x - c)| (a lone straight crease
// has no inside): its convexity unknown, its side normals zero. Relations run along the
// graph's edges, and across a vertex without sides (an unfitted junction) between its
// neighbours.
//
// The lines alone do not tell a hole's rim or a hollow's inside from the outside: a loop
// whose faces' outward normals point at its own centre has negative flux. So the cloud
// orients itself first (orient_sides): each side then has a `group` (the connected part of
// the cloud it lies on) and `along` (its normal's sign against the part's outward point
// normals); the sides of one group are one super node with those signs, and a tree holding
// groups is turned as they say, by their sizes; the flux decides only trees without any
// (sides the cloud could not orient). Measured on the corpus (scripts/geometry_quality.py):
// with the lines' relations alone, 28% of the side normals of hinge and part1 pointed in.
//
// Per curve (in curves.geometry):
//  - faces: the pair of clusters most of its vertices of degree 2 stand between (smaller id
//    first; a curve without such a vertex takes its ends'); a border curve: its vertices'
//    most common face, face_b -1;
//  - dihedral_deg: the mean over those vertices of the angle between d_a and d_b;
//  - convexity: what most of those vertices say (convex when n_a . d_b < 0 with n_a
//    outward, the other face bending away from the outside), unknown on a tie or when
//    the vertex's two relations disagree.
// Per position (curves.side_normal_a/b): the outward normals of the curve's face_a and
// face_b at a vertex of degree 1 or 2 whose sides are those faces (matched by cluster; else
// in the vertex's own order, smaller cluster first); zero at junctions and where unknown.
//
// Inputs:  curves  to_curves(g, origin): its positions are g's vertices of degree >= 1, in
//                  increasing order
//          g       the graph the curves came from (G_smooth)
//          sides   one per vertex of g (localise_lines' `sides`)
//          relating  (optional) one per vertex of g: 0 where a vertex's own two faces are not
//                  related (the vertices subdivide_long_edges added: placed on another pair
//                  than their neighbours, they turned whole trees over, t13_data at 0.3 s
//                  0.996 -> 0.55 of its side normals outward); its faces still relate along
//                  the line
// Output:  curves.geometry, side_normal_a and side_normal_b filled; positions untouched
// Throws std::invalid_argument when curves, g and sides do not match.
void describe_curves(Curves& curves, const ClusterGraph& g, const std::vector<VertexSides>& sides,
                     const std::vector<std::uint8_t>* relating = nullptr);

// Fills each side's group and along from the cloud's own orientation: each connected piece
// of a cluster (over `adjacency`) is walked breadth first, each normal turned to agree with
// the one it was reached from (within a cluster, neighbouring normals are within the growth
// angle, so the sign cannot waver); neighbouring pieces vote, over the edges between them,
// by the dot of their oriented normals, and a maximum spanning forest of the pieces orients
// them all (Hoppe et al.'s tree over 1 - |n . n'|, at the scale of pieces: the crease's small
// clusters, whose normals turn from one face to the other, carry it across), with the lines'
// own relations as votes between the pieces their sides stand on (at a vertex, its two faces;
// along a line, one face at neighbouring vertices: strong, summed over a crease); each tree, a
// connected part of the cloud, is turned outward by the flux of its normals. Needed because
// the lines alone do not connect the inside of a hollow to its outside (measured: t13_data,
// whose inner walls' lines came out inside out). group: the part; along: the sign of the
// side's fitted normal against its point's outward normal, 0 when more than 60 degrees
// apart. Serial and ordered: the same whatever the threads.
// Two sheets facing each other along a point's normal (a thin wall's sides, a slot's) vote for
// opposed outward normals too when sheet_edge (the mean edge the search is scaled by) is
// positive: the pipeline's clean clouds only. `relating` as for describe_curves.
// Inputs:  sides   one per vertex of `lines` (localise_lines' output)
//          points, adjacency, normals, clustering  what localise_lines saw (step 1's)
void orient_sides(std::vector<VertexSides>& sides, const ClusterGraph& lines, const WorkingPoints& points,
                  const Adjacency& adjacency, const std::vector<Eigen::Vector3f>& normals, const Clustering& clustering,
                  double sheet_edge = 0.0, const std::vector<std::uint8_t>* relating = nullptr);

}  // namespace sharplines
