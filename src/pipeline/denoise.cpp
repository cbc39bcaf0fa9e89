#include "sharplines/denoise.hpp"

#include "sharplines/normals.hpp"

#include "pipeline/parallel_error.hpp"
#include "pipeline/ring_walk.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sharplines {

void fit_wide_normals(const WorkingPoints& points, const Adjacency& adjacency, const WideFit& fit,
                      std::vector<Eigen::Vector3f>& normals, std::vector<float>& variation) {
  const std::size_t n = points.size();
  if (adjacency.size() != n) throw std::invalid_argument("fit_wide_normals: points and adjacency differ in size");
  const bool shift = fit.shift_rings > 0;
  normals.resize(n);
  variation.resize(n);
  std::vector<Eigen::Vector3f> centre(shift ? n : 0);
  // The ring walks and supports grow inside the loop: an exception there (bad_alloc) is
  // carried out of the region by ParallelError rather than ending the program.
  detail::ParallelError error;
#pragma omp parallel
  {
    detail::RingWalk walk;
    std::vector<std::uint32_t> support;
#pragma omp for schedule(dynamic, 1024)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) error.run([&] {
      const auto u = static_cast<std::size_t>(i);
      walk.reach(static_cast<std::uint32_t>(u), adjacency, fit.support_rings);
      support.clear();  // the s-ring without the point itself (the fit always has it)
      for (std::uint32_t j : walk.members())
        if (j != u) support.push_back(j);
      const LocalPlane plane = fit_local_plane(points.p[u], points.p, support);
      normals[u] = plane.normal.cast<float>();
      variation[u] = static_cast<float>(plane.variation());
      if (shift) centre[u] = plane.centre.cast<float>();
    });
  }
  error.rethrow();
  if (!shift) return;
  const std::vector<Eigen::Vector3f> fitted = normals;
  const std::vector<float> fitted_variation = variation;
#pragma omp parallel
  {
    detail::RingWalk walk;
#pragma omp for schedule(dynamic, 1024)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) error.run([&] {
      const auto u = static_cast<std::size_t>(i);
      walk.reach(static_cast<std::uint32_t>(u), adjacency, fit.shift_rings);
      std::uint32_t best = static_cast<std::uint32_t>(u);
      for (std::uint32_t j : walk.members()) {  // sorted: ties go to the lowest index
        if (fitted_variation[j] >= fitted_variation[best]) continue;
        if (std::abs(fitted[j].dot(points.p[u] - centre[j])) <= fit.shift_distance) best = j;
      }
      normals[u] = fitted[best];
      variation[u] = fitted_variation[best];
    });
  }
  error.rethrow();
}

void bilateral_filter_normals(const Adjacency& adjacency, int iterations, double range_deg,
                              std::vector<Eigen::Vector3f>& normals) {
  const std::size_t n = normals.size();
  if (adjacency.size() != n) throw std::invalid_argument("bilateral_filter_normals: normals and adjacency differ in size");
  const double range = range_deg * (3.14159265358979323846 / 180.0);
  std::vector<Eigen::Vector3f> next(iterations > 0 ? n : 0);
  for (int pass = 0; pass < iterations; ++pass) {
#pragma omp parallel for schedule(dynamic, 1024)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
      const Eigen::Vector3f ni = normals[static_cast<std::size_t>(i)];
      Eigen::Vector3d sum = ni.cast<double>();
      for (std::uint32_t j : adjacency[static_cast<std::size_t>(i)]) {
        const Eigen::Vector3f& nj = normals[j];
        const double c = static_cast<double>(ni.dot(nj));
        const double angle = std::atan2(static_cast<double>(ni.cross(nj).norm()), std::abs(c));
        const double w = std::exp(-(angle / range) * (angle / range));
        sum += (c < 0 ? -w : w) * nj.cast<double>();  // unoriented: flip to agree with ni
      }
      const double len = sum.norm();
      next[static_cast<std::size_t>(i)] = len > 0 ? Eigen::Vector3f((sum / len).cast<float>()) : ni;
    }
    normals.swap(next);
  }
}

double median_neighbour_angle_deg(const std::vector<Eigen::Vector3f>& normals, const Adjacency& adjacency,
                                  std::size_t max_samples) {
  const std::size_t n = normals.size();
  if (n == 0 || adjacency.size() != n) return 0.0;
  const std::size_t stride = std::max<std::size_t>(1, (n + max_samples - 1) / std::max<std::size_t>(1, max_samples));
  std::vector<double> angles;
  for (std::size_t i = 0; i < n; i += stride)
    for (std::uint32_t j : adjacency[i]) angles.push_back(normal_angle_deg(normals[i], normals[j]));
  if (angles.empty()) return 0.0;
  auto mid = angles.begin() + static_cast<std::ptrdiff_t>(angles.size() / 2);
  std::nth_element(angles.begin(), mid, angles.end());
  return *mid;
}

}  // namespace sharplines
