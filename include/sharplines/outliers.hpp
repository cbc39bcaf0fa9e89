// Outliers: points that belong to no surface. A scanner leaves isolated points and small
// clumps away from the part (reflections, dust, mixed pixels); each would become a cluster of
// its own, touch the surface through its Delaunay ring, and grow a line to nowhere. The paper
// assumes they were removed beforehand; we remove them ourselves, before step 2.
#pragma once

#include "sharplines/types.hpp"

#include <cstdint>
#include <vector>

namespace sharplines {

struct OutlierParams {
  // Adjacency edges longer than this many times the median edge length are cut. On a
  // surface the edges are about one spacing long (the longest of a random sample rarely
  // exceed 3 medians); a density ratio of 64 between two regions is needed before an edge
  // between real points is cut (in 2D, spacing grows with the square root of the density).
  double edge_factor = 8.0;
  // Parts (connected over the uncut edges) with fewer points are outliers. 0: none is.
  std::size_t min_part = 20;
  // Points farther than off_surface_noise x noise + off_surface_spacing x spacing from the
  // plane through their neighbours are outliers too: stray points near the part (a few
  // spacings off it) that no edge is long enough to cut off. noise and spacing: measure.hpp;
  // spacing 0 turns this test off.
  double noise = 0, spacing = 0;
  double off_surface_noise = 3.0;
  double off_surface_spacing = 1.5;
};

// Flags the outliers: the points off the surface (above), and the points of parts of fewer
// than params.min_part points once the
// long edges of `adjacency` are cut; the largest part never is. Exact duplicates count once (pass first_copy from step 1,
// or empty). Deterministic; linear in points + adjacency entries.
//
// Inputs:  points      working points (P)
//          adjacency   symmetric point adjacency over the P points (step 1)
//          first_copy  per point, the lowest index with the same coordinates, or empty
// Output:  P flags, 1 for an outlier; empty when there is none
// Throws std::invalid_argument when the sizes differ.
std::vector<std::uint8_t> find_outliers(const WorkingPoints& points, const Adjacency& adjacency,
                                        const std::vector<std::uint32_t>& first_copy,
                                        const OutlierParams& params = {});

}  // namespace sharplines
