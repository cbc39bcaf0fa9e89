// Outliers: points that belong to no surface. A scanner leaves isolated points and small
// clumps away from the part (reflections, dust, mixed pixels); each would become a cluster of
// its own, touch the surface through its Delaunay ring, and grow a line to nowhere. The paper
// assumes they were removed beforehand; we remove them ourselves, before step 2.
#pragma once

#include "sharplines/params.hpp"
#include "sharplines/types.hpp"

#include <cstdint>
#include <vector>

namespace sharplines {

// Flags the outliers: the points off the surface (farther than params.off_surface_noise x
// noise + params.off_surface_spacing x spacing from the plane through their neighbours;
// spacing 0 turns this test off), and the points of parts of fewer than params.min_part
// points once the edges of `adjacency` longer than params.edge_factor median edges are cut
// (the largest part never is), and the sparse points (second shortest edge above
// params.sparse_factor median edges) in sets of fewer than params.sparse_region, connected over
// the edges the parts keep (at most edge_factor median edges). Exact duplicates count once (pass first_copy from step 1,
// or empty). Deterministic; linear in points + adjacency entries.
//
// Inputs:  points      working points (P)
//          adjacency   symmetric point adjacency over the P points (step 1)
//          first_copy  per point, the lowest index with the same coordinates, or empty
//          noise, spacing  measure.hpp's estimates for these points (CloudMeasure noise, spacing)
// Output:  P flags, 1 for an outlier; empty when there is none
// Throws std::invalid_argument when the sizes differ.
std::vector<std::uint8_t> find_outliers(const WorkingPoints& points, const Adjacency& adjacency,
                                        const std::vector<std::uint32_t>& first_copy, double noise,
                                        double spacing, const OutlierParams& params = {});

}  // namespace sharplines
