// Step 1's products restricted to a subset of the points: what steps 2-7 work on once exact
// duplicates (each position counted once) and outliers (outliers.hpp) are left out.
#pragma once

#include "sharplines/pipeline.hpp"

#include <cstdint>
#include <vector>

namespace sharplines {

struct Step1Subset {
  WorkingPoints points;               // the kept points, in increasing original index
  Step1Result step1;                  // rings, adjacency, normals, variation, clustering over them
  std::vector<std::uint32_t> original;  // per kept point: its index in the full cloud
};

// Keeps the points with keep[i] != 0. Rings and adjacency lose the entries of dropped
// points and are renumbered. With regrow, the clustering is grown again over the restricted
// adjacency (needed when dropped points could have joined regions), after refitting the
// normal of every point whose ring lost a member to its remaining ring; without, each cluster
// keeps its points, clusters left empty disappear and the rest are renumbered in order.
// Border, first_copy and outlier flags are not carried over.
// Throws std::invalid_argument when the sizes differ.
Step1Subset restrict_step1(const WorkingPoints& points, const Step1Result& step1,
                           const std::vector<std::uint8_t>& keep, bool regrow, double alpha_max_deg);

// The same, but the positions of `points` and step1's rings and adjacency are taken
// (restricted in place, left empty) rather than copied; step1's normals, variation and
// clustering are only read. Two copies of the lists were the peak of any run with an outlier
// or a copy (the 10M cube, one sparse point left out: peak 219 -> 147 bytes a point).
Step1Subset restrict_step1_taking_lists(WorkingPoints& points, Step1Result& step1,
                                        const std::vector<std::uint8_t>& keep, bool regrow, double alpha_max_deg);

}  // namespace sharplines
