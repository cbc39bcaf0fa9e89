// Step 1.2 and 1.4 of the method: least-squares planes (PCA) and the normals they give.
//
// Normals are unit, unoriented float vectors; the angle between two of them is
// acos(|n1 . n2|), in [0, 90] degrees.
#pragma once

#include "sharplines/types.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace sharplines {

// The least-squares plane through a point p and some other points.
struct LocalPlane {
  Eigen::Vector3d normal;     // eigenvector of the smallest eigenvalue of the covariance
  Eigen::Vector3d u, v;       // in-plane axes: (normal, u, v) is orthonormal
  Eigen::Vector3d lambda;     // covariance eigenvalues, increasing
  Eigen::Vector3d centre;     // centre of mass of the fitted points (the plane passes through it)
  // Surface variation lambda0 / (lambda0 + lambda1 + lambda2), in [0, 1/3]: 0 on a plane.
  double variation() const;
};

// Inputs:  p       the point the plane is fitted around (always part of the fit)
//          points  candidate points
//          subset  positions in `points` to use (second form); the first uses all
// Output:  the PCA plane through p and those points (computed in double, relative to p).
//          Fewer than 2 other points: normal (0, 0, 1), variation 0.
LocalPlane fit_local_plane(const Eigen::Vector3f& p, std::span<const Eigen::Vector3f> points);
LocalPlane fit_local_plane(const Eigen::Vector3f& p, std::span<const Eigen::Vector3f> points,
                           std::span<const std::uint32_t> subset);

// Angle in degrees between two unoriented unit normals: acos(|a . b|), in [0, 90]
// (computed as atan2(|a x b|, |a . b|), accurate for small angles).
double normal_angle_deg(const Eigen::Vector3f& a, const Eigen::Vector3f& b);

// Step 1.4 for every point (the plain, non-fused form; run_step1 does the same per point).
//
// Inputs:  points     N points
//          rings      N Delaunay 1-rings (delaunay_rings)
// Outputs: normals    N unit normals of the plane through each point and its ring
//          variation  N local normal variations (the surface variation of that fit),
//                     the seed order of the region growing
void ring_normals(std::span<const Eigen::Vector3f> points, const Adjacency& rings,
                  std::vector<Eigen::Vector3f>& normals, std::vector<float>& variation);

}  // namespace sharplines
