#include "sharplines/normals.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace sharplines {

double LocalPlane::variation() const {
  const double sum = lambda.sum();
  return sum > 0.0 ? std::max(0.0, lambda[0]) / sum : 0.0;
}

namespace {

template <class Point>
LocalPlane fit(const Eigen::Vector3f& p, std::size_t m, Point point) {
  // Relative to p, in double: float differences of close points are exact (Sterbenz), and
  // the covariance of a near-planar patch is ill-conditioned in float.
  const Eigen::Vector3d origin = p.cast<double>();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
  for (std::size_t j = 0; j < m; ++j) {
    const Eigen::Vector3d d = point(j).template cast<double>() - origin;
    sum += d;
    sq.noalias() += d * d.transpose();
  }
  LocalPlane plane;
  if (m < 2) {
    plane.normal = Eigen::Vector3d::UnitZ();
    plane.u = Eigen::Vector3d::UnitX();
    plane.v = Eigen::Vector3d::UnitY();
    plane.lambda = Eigen::Vector3d::Zero();
    plane.centre = origin + sum / static_cast<double>(m + 1);
    return plane;
  }
  const double count = static_cast<double>(m + 1);  // p itself is the point at 0
  const Eigen::Vector3d mean = sum / count;
  const Eigen::Matrix3d cov = sq / count - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov);
  plane.normal = eig.eigenvectors().col(0).normalized();
  plane.u = eig.eigenvectors().col(1).normalized();
  plane.v = plane.normal.cross(plane.u);
  plane.lambda = eig.eigenvalues();
  plane.centre = origin + mean;
  return plane;
}

}  // namespace

LocalPlane fit_local_plane(const Eigen::Vector3f& p, std::span<const Eigen::Vector3f> points) {
  return fit(p, points.size(), [&](std::size_t j) -> const Eigen::Vector3f& { return points[j]; });
}

LocalPlane fit_local_plane(const Eigen::Vector3f& p, std::span<const Eigen::Vector3f> points,
                           std::span<const std::uint32_t> subset) {
  return fit(p, subset.size(), [&](std::size_t j) -> const Eigen::Vector3f& { return points[subset[j]]; });
}

double normal_angle_deg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  // atan2 of |cross| and |dot| in double: acos of a float dot cannot resolve angles below
  // about 0.02 degrees (one ulp of 1 in float).
  const Eigen::Vector3d x = a.cast<double>(), y = b.cast<double>();
  return std::atan2(x.cross(y).norm(), std::abs(x.dot(y))) * (180.0 / 3.14159265358979323846);
}

void ring_normals(std::span<const Eigen::Vector3f> points, const Adjacency& rings,
                  std::vector<Eigen::Vector3f>& normals, std::vector<float>& variation) {
  const std::size_t n = points.size();
  normals.resize(n);
  variation.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
    const LocalPlane plane = fit_local_plane(points[i], points, rings[i]);
    normals[i] = plane.normal.cast<float>();
    variation[i] = static_cast<float>(plane.variation());
  }
}

}  // namespace sharplines
