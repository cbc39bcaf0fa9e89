// The last step of G_smooth (issue 27: no line more than 2 s off the surface): the lines kept
// on the data. The smoothing and the localisation move vertices by fits; where no fit holds
// (a vertex the localisation did not place, pulled by the Taubin passes onto the chord of a
// bend; a border vertex, which moves within its face only) a vertex can be left away from
// every point, and an edge between two far vertices (closing across a gap, a border across a
// concave notch) can run through the air even when both its ends lie on the part.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/localise.hpp"
#include "sharplines/types.hpp"

#include <cstddef>
#include <vector>

namespace sharplines {

struct OnDataStats {
  std::size_t pulled = 0;    // vertices moved onto their nearest point
  std::size_t rerouted = 0;  // edges through the air replaced by a path over the points
  std::size_t unrouted = 0;  // ... left as they were: no path over the points short enough
};

// "Off the data", for a place x: farther from every point than `off` times the smaller of the
// mean edge and the local edge at x's nearest point (1.1 sqrt(pi / 8) times its distance to
// its 8th nearest neighbour: scanners' density varies; measured from x, off the data, every
// distance would carry x's offset), plus twice the noise (the points themselves scatter).
// On an even sample, a place on the surface is farther than f local edges from every point
// with probability exp(-pi (1.1 f)^2): 2% at 1 (the generated cylinders at 1.0 had 25 of
// their 814 exact vertices pulled and 35 edges rerouted, precision 1.000 -> 0.964), 0.02% at
// 1.5, 2.5e-7 at 2. Edges are sampled every quarter of a mean edge, many samples each: 2.
struct OnDataLimits {
  double vertex_off = 1.5;
  double edge_off = 2.0;
  // A rerouting path at most this times the edge's length: a border round a notch 1.5 times
  // deeper than wide is 4 times its mouth; a sharp line's path is held closer, since a line
  // through the air is as often a false one across a smooth face (Pump_TopCover at 0.1 s:
  // 6 rerouted 5 of its false lines and made them longer, F1 0.926 -> 0.861; 3 or less: none).
  double border_detour = 6.0;
  double sharp_detour = 2.0;
};

// - A vertex off the data moves to its nearest point not taken by another vertex (of its 4
//   nearest; where those are all taken, of the points within the search radius, else within
//   16 mean edges; none: it stays): two vertices at one place are one to whoever reads the
//   lines by position, a junction or an end that is not there. Its sides (when given) are
//   kept: the faces fitted where it was still describe the line there (cleared, they broke
//   the orientation's chains along the curves: convexity right at 0.3 s 0.929 -> 0.914).
// - An edge with a sample off the data (edge_off) is replaced by the shortest path over the
//   adjacency between the points nearest its ends, when that path is at most border_detour
//   (a border edge: both ends border) or sharp_detour times the edge's length (else left: a
//   path that long is not the line the edge stood for). The path's points not taken by a
//   vertex become vertices of the edge's kind (sharp when its ends differ), their cluster
//   their points' label, their sides (when given) those of the nearer end along the path.
//   New vertices are appended.
// Inputs:  lines      G_smooth after the localisation
//          points, adjacency, clustering  the working points, their adjacency and labels
//          spacing    the mean edge; 0 or less: `lines` unchanged
//          noise      the measured noise (Report::Measure::noise), a length
// The result does not depend on the thread count.
LineGraph keep_lines_on_data(const LineGraph& lines, const WorkingPoints& points, const Adjacency& adjacency,
                             const Clustering& clustering, double spacing, double noise,
                             const OnDataLimits& limits = {}, OnDataStats* stats = nullptr,
                             std::vector<VertexSides>* sides = nullptr);

}  // namespace sharplines
