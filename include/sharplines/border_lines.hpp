// Open clouds, second part: the border points (border.hpp) chained into lines of kind border.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/params.hpp"
#include "sharplines/types.hpp"

#include <cstdint>
#include <vector>

namespace sharplines {

// Chains the border points into lines: border points are grouped (greedily in index order,
// each unassigned point seeds a group of the unassigned border points reachable from it
// through the adjacency within params.group_radius of it), each group a vertex at its centre
// of mass; two groups are linked when an adjacency edge links their points. The minimum
// spanning forest of that graph (edge length as weight) orders the groups along the border,
// prune_branches (d_max) removes the spurs, and the two ends of each line are joined when
// they are within params.max_gap and no path of 2 d_max or fewer edges already links them
// (which closes a loop the spanning tree had to cut, or a small gap in the border).
//
// Inputs:  points, adjacency  working points and their symmetric adjacency (step 1)
//          border             per point, 1 for border points (detect_border)
//          spacing            the length group_radius and max_gap are counted in (the
//                             pipeline passes the mean Delaunay edge, mean_edge_length)
//          d_max              step 5's branch depth (params.prune.d_max)
//          params             params.border
// Output:  a graph whose vertices are all of kind border (cluster -1, large 0, size = points
//          in the group); empty when there are no border points
// Throws std::invalid_argument when the sizes differ.
LineGraph border_lines(const WorkingPoints& points, const Adjacency& adjacency,
                          const std::vector<std::uint8_t>& border, double spacing, int d_max,
                          const BorderParams& params);

}  // namespace sharplines
