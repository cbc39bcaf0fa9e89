// Open clouds, third part: the border lines (border_lines.hpp) joined to the sharp lines,
// just before step 6.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/params.hpp"
#include "sharplines/types.hpp"

#include <cstddef>
#include <vector>

namespace sharplines {

// The distances join_border works with, in working units.
struct JoinBorderDistances {
  double reach = 0.0;  // max distance from a sharp endpoint to the border vertex it joins
  double clear = 0.0;  // sharp vertices this close to a border point are removed
  double far = 0.0;    // what is left of a sharp line wholly within this of the border goes too
};

// reach = (d_max + 1) spacing, the gap rule of automatic_close_params (close.hpp); clear and
// far = params.clear and params.far spacings.
JoinBorderDistances join_border_distances(const BorderParams& params, int d_max, double spacing);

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
//          distances      as above, in working units
// Output:  the union graph, ready for close_lines: the kept sharp vertices (in their order),
//          then the border vertices (in theirs); *joined counts the joins when given
LineGraph join_border(const LineGraph& sharp, const LineGraph& border, const std::vector<Vec3>& border_points,
                         const JoinBorderDistances& distances, std::size_t* joined = nullptr);

}  // namespace sharplines
