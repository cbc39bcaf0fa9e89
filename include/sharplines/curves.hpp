// The lines of a graph as curves: the output of the method.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/types.hpp"

#include <cstdint>
#include <span>

namespace sharplines {

// Splits a graph into curves: maximal chains between junctions (vertices of degree != 2),
// and loops of degree-2 vertices without a junction as closed curves. A chain that leaves a
// junction and comes back to it is a closed curve starting at that junction. Order: chains
// by their start junction (increasing id) and then by the start neighbour (increasing id);
// then the junction-free loops by their smallest vertex, walked towards its smaller neighbour.
// A curve is of kind border when most (more than half) of its vertices of degree 2 are
// (its junctions, shared with other curves, do not count; a curve of junctions only is
// border when all of them are), else sharp. A chain through vertices flagged in `cut_at` is
// cut there when the kind changes: into curves of one kind each, sharing the flagged vertex
// (which counts as their junction); a loop so cut becomes open curves. The pipeline flags
// the junctions the sharpness check left with two lines, where a border line can run on
// into a sharp one that stands alone (sharp_filter.hpp, cuts_with_met_sharp_side;
// docs/REAL_PARTS.md, "The cut at former junctions").
//
// Inputs:  g       the final graph (G_smooth), positions in working coordinates
//          origin  added to every position (WorkingPoints::origin) to give input coordinates
//          cut_at  empty, or per vertex of g: 1 where a chain may be cut
// Output:  positions of the vertices of degree >= 1 (in increasing id order) and the curves
//          over them; spacing left at 0
Curves to_curves(const ClusterGraph& g, const Vec3& origin, std::span<const std::uint8_t> cut_at = {});

}  // namespace sharplines
