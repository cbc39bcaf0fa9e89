#include "sharplines/denoise.hpp"

#include "sharplines/normals.hpp"

#include "pipeline/ring_walk.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sharplines {

void filter_normals(const WorkingPoints& points, const Adjacency& adjacency, const NormalFilterParams& params,
                    std::vector<Eigen::Vector3f>& normals, std::vector<float>& variation) {
  const std::size_t n = points.size();
  if (adjacency.size() != n) throw std::invalid_argument("filter_normals: points and adjacency differ in size");
  normals.resize(n);
  variation.resize(n);
  std::vector<Eigen::Vector3f> centre(params.shift_rings > 0 && params.support_rings >= 1 ? n : 0);
  if (params.support_rings >= 1) {
#pragma omp parallel
    {
      detail::RingWalk walk;
      std::vector<std::uint32_t> support;
#pragma omp for schedule(dynamic, 1024)
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
        walk.start(static_cast<std::uint32_t>(i));
        for (int depth = 0; depth < params.support_rings; ++depth)
          if (!walk.expand(adjacency)) break;
        support.clear();  // the s-ring without i itself
        for (std::uint32_t j : walk.members())
          if (j != static_cast<std::uint32_t>(i)) support.push_back(j);
        const LocalPlane plane = fit_local_plane(points.p[static_cast<std::size_t>(i)], points.p, support);
        normals[static_cast<std::size_t>(i)] = plane.normal.cast<float>();
        variation[static_cast<std::size_t>(i)] = static_cast<float>(plane.variation());
        if (params.shift_rings > 0) {
          Eigen::Vector3d c = points.p[static_cast<std::size_t>(i)].cast<double>();
          for (std::uint32_t j : support) c += points.p[j].cast<double>();
          centre[static_cast<std::size_t>(i)] = (c / static_cast<double>(support.size() + 1)).cast<float>();
        }
      }
    }
  }
  if (params.support_rings >= 1 && params.shift_rings > 0) {
    const std::vector<Eigen::Vector3f> fitted = normals;
    const std::vector<float> fitted_variation = variation;
#pragma omp parallel
    {
      detail::RingWalk walk;
#pragma omp for schedule(dynamic, 1024)
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
        const Eigen::Vector3f& p = points.p[static_cast<std::size_t>(i)];
        walk.start(static_cast<std::uint32_t>(i));
        for (int depth = 0; depth < params.shift_rings; ++depth)
          if (!walk.expand(adjacency)) break;
        std::uint32_t best = static_cast<std::uint32_t>(i);
        for (std::uint32_t j : walk.members()) {  // sorted: ties go to the lowest index
          if (fitted_variation[j] >= fitted_variation[best]) continue;
          if (std::abs(fitted[j].dot(p - centre[j])) <= params.shift_distance) best = j;
        }
        normals[static_cast<std::size_t>(i)] = fitted[best];
        variation[static_cast<std::size_t>(i)] = fitted_variation[best];
      }
    }
    std::vector<Eigen::Vector3f>().swap(centre);
  }
  const double range = params.range_deg * (3.14159265358979323846 / 180.0);
  std::vector<Eigen::Vector3f> previous;
  for (int pass = 0; pass < params.iterations; ++pass) {
    previous = normals;
#pragma omp parallel for schedule(dynamic, 1024)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
      const Eigen::Vector3f ni = previous[static_cast<std::size_t>(i)];
      Eigen::Vector3d sum = ni.cast<double>();
      for (std::uint32_t j : adjacency[static_cast<std::size_t>(i)]) {
        const Eigen::Vector3f& nj = previous[j];
        const double c = static_cast<double>(ni.dot(nj));
        const double angle = std::atan2(static_cast<double>(ni.cross(nj).norm()), std::abs(c));
        const double w = std::exp(-(angle / range) * (angle / range));
        sum += (c < 0 ? -w : w) * nj.cast<double>();  // unoriented: flip to agree with ni
      }
      const double len = sum.norm();
      if (len > 0) normals[static_cast<std::size_t>(i)] = (sum / len).cast<float>();
    }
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
