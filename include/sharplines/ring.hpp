// Step 1.3 of the method: the Delaunay 1-ring of a point among its k nearest neighbours,
// projected onto their least-squares plane.
//
// The ring is found without a triangulation (ALGORITHM.md, decision): with p at the origin,
// every other point q is inverted to w = q / |q|^2. A circle through p maps to a line, its
// inside to the far side of that line, so q has an empty circle through p and q (is a
// Delaunay neighbour) exactly when w lies on the boundary of the convex hull of
// {images} U {origin}. Points on a hull edge between two vertices are kept: they are
// co-circular with p, and the ring is then the union over all valid triangulations, so it
// does not depend on tie-breaking (a perfect grid gives 8 neighbours). The one exception:
// on a hull edge through the origin (p on the border of the patch), the images on it lie
// on a ray from p, and only the nearest point of that ray (the edge's far vertex) is a
// neighbour; the others are hidden behind it.
#pragma once

#include "sharplines/types.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace sharplines {

// Inputs:  q          2D points around the origin (the origin itself not among them)
//          tolerance  absolute uncertainty of the positions (0 for exact input). Points
//                     nearer the origin than ~4 x tolerance are duplicates of it: they are
//                     ring members but never inverted, so the rest of the ring is as if
//                     they were absent. Near-collinear images within what that
//                     uncertainty explains count as collinear (co-circular input).
// Output:  positions in q of the Delaunay neighbours of the origin, increasing
std::vector<std::uint32_t> delaunay_ring_of_origin(std::span<const Eigen::Vector2d> q, double tolerance = 0.0);

// The ring of p among its neighbours, as in step 1: the PCA plane through p and the
// neighbours, projection onto it, then delaunay_ring_of_origin.
//
// Inputs:  p           the point
//          neighbours  its k nearest neighbours (positions)
//          tolerance   absolute uncertainty of the positions (see position_tolerance)
// Output:  positions in `neighbours` of the ring members, increasing
// (Step 1 calls a form that reuses its buffers from point to point: src/pipeline/ring_scratch.hpp.)
std::vector<std::uint32_t> local_delaunay_ring(const Eigen::Vector3f& p, std::span<const Eigen::Vector3f> neighbours,
                                               double tolerance);

// Uncertainty of float coordinates: a few half-ulps of the largest coordinate magnitude.
double position_tolerance(std::span<const Eigen::Vector3f> points);

// Step 1.3 for every point (the plain, non-fused form; run_step1 does the same per point):
// each point's neighbours on its own sheet (keep_own_sheet, sheets.hpp), then its ring.
//
// Inputs:  points  N points
//          knn     their k nearest neighbours (k_nearest_neighbours), by increasing distance
// Output:  N rings, each sorted by point index
Adjacency delaunay_rings(std::span<const Eigen::Vector3f> points, const Adjacency& knn);

}  // namespace sharplines
