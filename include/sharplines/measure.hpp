// Measuring the cloud before choosing parameters: its point spacing and its noise level,
// from the data alone (ALGORITHM.md has no such step; the paper set its parameters by hand
// for clean clouds). Every noise-dependent default of the pipeline is derived from these.
#pragma once

#include "sharplines/types.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <span>

namespace sharplines {

struct CloudMeasure {
  double edge_median = 0;  // median length of the adjacency edges (Delaunay 1-ring edges)
  double spacing = 0;      // point spacing along the surface: edge_median without the noise's share
  double noise = 0;        // estimated Gaussian sigma of the points along the surface normal
  double nn_spacing = 0;   // mean distance from a point to its nearest neighbour (below)
  double s = 0;            // the same within the fitted plane: the clean cloud's s (below)
  std::size_t samples = 0; // points the estimates were taken at
  double wall_share = 0;   // share of the samples a thin wall's far side was left out of (below)
};

// The noise: at each sampled point, its 2-ring (about 19 points within 2 spacings) cut down
// to the point's own sheet (the other side of a thin wall left out: offsets from the plane of
// the point's nearest neighbours, cut at gaps wider than the distance to its neighbours;
// where noise fills that gap, the group of the 4-ring's quadric residuals on the far side
// of a clear two-way split, on clouds where every 8th sample's test finds such splits
// often), a least-squares quadric height fitted to that sheet (so that curvature, fillets
// and cylinders leave no residual), and its sum of squared residuals divided by the 15th
// percentile of chi^2 with (points - 6) degrees of freedom; the noise is the square root of
// the 15th percentile of these over the samples. Creases and facet edges of tessellated
// parts leave large residuals at a minority of points, which a low percentile ignores; the
// chi^2 divisor makes it unbiased for Gaussian noise. Measured (docs/REAL_PARTS.md):
// clean corpus parts 0.000-0.010 s (the 2-ring plane median gave 0.03-1.8 s), noisy ones
// within 3% of the truth at 0.1-1.0 s except the two thin-walled parts (TR12J_OCC +20% at
// 0.1 s; at 1.0 s t13_data +8%, TR12J_OCC +17%: +37% and +53% before the split), the
// generated parts within 3%. The spacing is the median edge, less the noise's share of
// it (edge^2 = spacing^2 + 1.75 sigma^2, measured). Every decision of the pipeline reads
// `spacing` (about 2.2 s) and `noise`.
// Reported only, the unit s (spacing.hpp), over the same sampled points and their 2-rings
// (which hold the nearest neighbour) at no extra cost; an exact KD-tree pass over all points
// (mean_nearest_neighbour_distance) took 11 s of CPU at 1M random-order points on this
// machine, against 1.9 s for the whole detect (docs/PERFORMANCE.md):
//   nn_spacing  the mean distance from a point to the nearest point of its 2-ring: within 1%
//               of mean_nearest_neighbour_distance of all points on every generated part,
//               clean and noisy (0.992-1.003); noise makes it grow (1.24 s at 0.6 s of
//               noise, 1.76 s at 2 s);
//   s           the same distance taken within the plane of the point's sheet, which noise
//               along the normal does not move: an estimate of the clean cloud's s (spacing.hpp),
//               0.98-1.01 of it on every generated part from 0 to 2 s of noise (uniform and
//               scanner sampling; tests/pipeline/test_measure.cpp).
// Deterministic: sampled points are every (P / max_samples)-th, rounded up; measured in
// parallel and summed in sample order (the same bits whatever the thread count).
//
// Inputs:  points     working points (P)
//          adjacency  symmetric point adjacency (step 1)
// Output:  the estimates, in the unit of the points; all 0 when no point has an edge.
CloudMeasure measure_cloud(const WorkingPoints& points, const Adjacency& adjacency,
                           std::size_t max_samples = 20000);

// Mean length of the adjacency edges (each counted once): the unit of the lengths the border
// and smoothing stages take (params.hpp's "mean edges"); 0 without edges.
double mean_edge_length(const WorkingPoints& points, const Adjacency& adjacency);

}  // namespace sharplines
