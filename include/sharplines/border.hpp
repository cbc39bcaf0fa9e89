// Open clouds (ALGORITHM.md, "Open clouds"): the border of a scan that is not a closed
// solid, found per point (here), chained into lines of kind border (border_lines.hpp), and
// joined to the sharp lines just before step 6 (join_border.hpp), so that sharp lines running
// into the border still end in loops.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/localise.hpp"
#include "sharplines/params.hpp"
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

// The border vertices of `lines` whose neighbourhood folds back become sharp: along the line
// (the median over the border vertices within 3 edges of it along the lines), more than
// params.fold_share of the points within 3 mean edges of the vertex lie farther from the
// plane of its 24 nearest points than 0.35 x their distance along it (19 degrees) and than
// 2.5 x the noise: the measured one, or the spread of the 12 nearest about their plane where
// that is more (a scan's range noise grows at grazing incidence), and at least a quarter of
// the mean edge. A knife edge (a blade's rim, a thin wall's) whose two faces grew into one
// large cluster has a one-sided ring, as a border has, and step 1 makes no sharp line there
// (one cluster, no boundary): the border line is its only line, of the wrong kind. A scan's
// border has nothing beyond its plane. Measured (docs/REAL_PARTS.md, "Knife edges, landed"):
// true borders fold at most 0.06 along the line (plane and opencube at 1.0 s, Pump_Nut's
// noisy scan), the propeller's knife edges at 1.0 s a median 0.15; wedges of 30 degrees and
// more are found clean, of 45 and more at 1.0 s (tests/pipeline/test_border.cpp).
// Each vertex from the input alone: the result does not depend on the thread count.
//
// Inputs:  lines   a line graph over `points` (working coordinates), kinds changed in place
//          edge    the mean edge (the ball's unit); noise  the measured noise (same unit)
// Returns how many vertices became sharp; `sharpened` (when given) lists them, increasing.
std::size_t sharpen_knife_edges(LineGraph& lines, const WorkingPoints& points, double edge, double noise,
                                const BorderParams& params = {}, std::vector<std::uint32_t>* sharpened = nullptr);

// The two faces of knife-edge vertices (sharpen_knife_edges made them sharp): the localisation
// fitted them one side, the cluster that holds both faces, so a curve through them had one
// face and no dihedral angle. The points within `radius` of the vertex are split by the plane
// through the line's tangent and their mean offset from the vertex (a blade's mid-plane:
// they all lie on one side of a knife edge, its two faces either side of their bisector),
// each half fitted by a plane: the vertex gets two sides, each with its half's plane
// normal turned away from the other half (outward: a knife edge is convex, the part ends
// there; the cloud's own orientation, carried round the rim by neighbouring normals, turns
// one face of a thin blade inside out, so the caller keeps these: along = 1), its direction into the half across the line (perpendicular to the line's tangent,
// in its plane), its most common cluster, and as its point the nearest one past 2 mean edges
// (a rim point's normal is neither face's: orient_sides orients the side by that point's;
// `reach`, in mean edges, is the half's nearest point's), where both halves have min_points
// and their planes meet at min_angle_deg or more (else the vertex keeps its sides). Orientation is left to orient_sides (curve_geometry.hpp).
// Each vertex from the input alone: the result does not depend on the thread count.
//
// Inputs:  lines     the line graph (positions, neighbours: the tangent)
//          vertices  those to describe (sharpen_knife_edges' `sharpened`)
//          points, clustering  the working points and their labels
//          radius    the ball, in the unit of the points; edge  the mean edge (reach's unit)
//          sides     one per vertex of `lines`, replaced at the vertices described
// Returns how many vertices got two sides; `described` (when given) lists them, increasing.
std::size_t describe_knife_edges(const LineGraph& lines, const std::vector<std::uint32_t>& vertices,
                                 const WorkingPoints& points, const Clustering& clustering, double radius,
                                 std::size_t min_points, double min_angle_deg, double edge,
                                 std::vector<VertexSides>& sides, std::vector<std::uint32_t>* described = nullptr);

}  // namespace sharplines
