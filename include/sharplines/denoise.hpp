// Normals that survive noise, for the region growing of noisy scans. The 1-ring normal of
// the method is fitted to about 7 points within one spacing: at a noise of 0.3 spacing
// adjacent normals already differ by a median 18 degrees (measured on the generated parts),
// far above the growth threshold of 8, and step 1 shatters every face. Here the normal is
// first fitted to a wider neighbourhood (the s-ring), then sharpened back towards the creases
// by bilateral filtering over the adjacency: each normal becomes the mean of its neighbours'
// normals weighted by how close they are to it in angle, so faces average out and normals
// across a crease, far apart in angle, do not mix.
#pragma once

#include "sharplines/types.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace sharplines {

// The wider fit as the noise stage resolves it from NoiseParams and the measured noise.
struct WideFit {
  int support_rings = 1;   // the plane is fitted to the point and its s-ring (1: the 1-ring)
  // Shifted fits: each point takes the wider fit, among those of its shift_rings-ring, with
  // the least surface variation whose plane passes within shift_distance of it: near a
  // crease a fit wholly on the point's own face wins over one straddling the crease.
  int shift_rings = 0;     // 0: each point keeps its own fit
  double shift_distance = 0;
};

// Normals (and surface variations, the seed order of the growth) of planes fitted to wider
// neighbourhoods than the 1-ring, optionally shifted as above.
//
// Inputs:  points     working points (P)
//          adjacency  symmetric point adjacency (step 1)
// Outputs: normals    P unit normals (replaced)
//          variation  P surface variations of the chosen fits (replaced)
// Throws std::invalid_argument when the sizes differ.
void fit_wide_normals(const WorkingPoints& points, const Adjacency& adjacency, const WideFit& fit,
                      std::vector<Eigen::Vector3f>& normals, std::vector<float>& variation);

// `iterations` bilateral passes over the adjacency: each normal becomes the mean of its own
// and its neighbours' normals weighted by exp(-(angle / range_deg)^2), their angle to it. Deterministic: every pass reads the
// previous pass only, whatever the thread count.
// Throws std::invalid_argument when normals and adjacency differ in size.
void bilateral_filter_normals(const Adjacency& adjacency, int iterations, double range_deg,
                              std::vector<Eigen::Vector3f>& normals);

// The median angle, in degrees, between the normals of adjacent points, over every
// (P / max_samples)-th point's edges: the normal noise on faces (creases are a minority).
double median_neighbour_angle_deg(const std::vector<Eigen::Vector3f>& normals, const Adjacency& adjacency,
                                  std::size_t max_samples = 20000);

}  // namespace sharplines
