#include "sharplines/denoise.hpp"

#include "sharplines/normals.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sharplines {
namespace {

// The s-ring of i (without i), sorted: breadth-first over the adjacency, `seen` stamped per i.
void gather_rings(const Adjacency& adjacency, std::uint32_t i, int depth, std::vector<std::uint32_t>& out,
                  std::vector<std::uint32_t>& frontier, std::vector<std::uint32_t>& next) {
  out.clear();
  frontier.assign(1, i);
  for (int d = 0; d < depth && !frontier.empty(); ++d) {
    next.clear();
    for (std::uint32_t v : frontier)
      for (std::uint32_t w : adjacency[v]) next.push_back(w);
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    frontier.clear();
    for (std::uint32_t w : next)
      if (w != i && !std::binary_search(out.begin(), out.end(), w)) frontier.push_back(w);
    const std::size_t old = out.size();
    out.insert(out.end(), frontier.begin(), frontier.end());
    std::inplace_merge(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(old), out.end());
  }
}

}  // namespace

void filter_normals(const WorkingPoints& points, const Adjacency& adjacency, const NormalFilterParams& params,
                    std::vector<Eigen::Vector3f>& normals, std::vector<float>& variation) {
  const std::size_t n = points.size();
  if (adjacency.size() != n) throw std::invalid_argument("filter_normals: points and adjacency differ in size");
  normals.resize(n);
  variation.resize(n);
  if (params.support_rings >= 1) {
#pragma omp parallel
    {
      std::vector<std::uint32_t> support, frontier, next;
#pragma omp for schedule(dynamic, 1024)
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
        gather_rings(adjacency, static_cast<std::uint32_t>(i), params.support_rings, support, frontier, next);
        const LocalPlane plane = fit_local_plane(points.p[static_cast<std::size_t>(i)], points.p, support);
        normals[static_cast<std::size_t>(i)] = plane.normal.cast<float>();
        variation[static_cast<std::size_t>(i)] = static_cast<float>(plane.variation());
      }
    }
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
