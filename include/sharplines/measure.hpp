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
  std::size_t samples = 0; // points the estimates were taken at
};

// The noise is the median, over sampled points, of the residual RMS of the least-squares
// plane through the point's 2-ring (about 19 points within 2 spacings), corrected for the
// degrees of freedom of the fit; the median ignores the minority of points on creases. The
// spacing is the median edge, less the noise's share of it (edge^2 = spacing^2 + 1.75 sigma^2,
// measured).
// Deterministic: sampled points are every (P / max_samples)-th, rounded up.
//
// Inputs:  points     working points (P)
//          adjacency  symmetric point adjacency (step 1)
// Output:  the estimates, in the unit of the points; all 0 when no point has an edge.
CloudMeasure measure_cloud(const WorkingPoints& points, const Adjacency& adjacency,
                           std::size_t max_samples = 20000);

}  // namespace sharplines
