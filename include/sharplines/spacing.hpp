// The project's one unit of length: s, the mean distance from a point to its nearest
// neighbour in the clean cloud. Noise, tolerances (T = 2 s) and distances in reports and
// tables are given in s.
//
// For points spread uniformly at random over a surface of area A, s is about
// 0.5 sqrt(A / N); the median Delaunay edge the pipeline measures (report
// `measure.edge_median`) is about 2.2 s.
#pragma once

#include "sharplines/types.hpp"

#include <span>

namespace sharplines {

// Mean, over the points, of the distance to the nearest other point (exact, KD-tree).
// A point with an exact copy has distance 0 and counts as such. Deterministic, whatever the
// thread count (each distance is exact; the sum is taken in index order).
//
// Inputs:  points  at least 2 for a non-zero answer
// Output:  s, in the unit of the points; 0 for fewer than 2 points.
double mean_nearest_neighbour_distance(std::span<const Vec3> points);

}  // namespace sharplines
