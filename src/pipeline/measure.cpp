#include "sharplines/measure.hpp"

#include "sharplines/normals.hpp"

#include "pipeline/ring_walk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sharplines {
namespace {

double median(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

CloudMeasure measure_cloud(const WorkingPoints& points, const Adjacency& adjacency, std::size_t max_samples) {
  CloudMeasure m;
  const std::size_t n = points.size();
  if (n == 0 || adjacency.size() != n) return m;
  const std::size_t stride = std::max<std::size_t>(1, (n + max_samples - 1) / std::max<std::size_t>(1, max_samples));

  std::vector<double> edges, residuals;
  double nearest_sum = 0.0, tangent_sum = 0.0;
  std::vector<std::uint32_t> two_ring;
  detail::RingWalk walk;
  for (std::size_t i = 0; i < n; i += stride) {
    for (std::uint32_t j : adjacency[i]) {
      const double l = (points.p[i] - points.p[j]).cast<double>().norm();
      if (l > 0.0) edges.push_back(l);
    }
    walk.reach(static_cast<std::uint32_t>(i), adjacency, 2);
    two_ring.clear();
    for (std::uint32_t j : walk.members())
      if (j != i) two_ring.push_back(j);
    const std::size_t fit_points = two_ring.size() + 1;
    if (fit_points < 8) continue;  // too few for a residual worth the name
    const LocalPlane plane = fit_local_plane(points.p[i], points.p, two_ring);
    // E[lambda0] = sigma^2 (m - 3) / m for m points on a plane (3 parameters fitted).
    residuals.push_back(std::max(0.0, plane.lambda[0]) * static_cast<double>(fit_points) /
                        static_cast<double>(fit_points - 3));
    // The nearest neighbour, in space and within the fitted plane (measure.hpp).
    double nearest2 = std::numeric_limits<double>::infinity(), tangent2 = nearest2;
    for (std::uint32_t j : two_ring) {
      const Eigen::Vector3d d = (points.p[j] - points.p[i]).cast<double>();
      nearest2 = std::min(nearest2, d.squaredNorm());
      const double along = d.dot(plane.normal);
      tangent2 = std::min(tangent2, d.squaredNorm() - along * along);
    }
    nearest_sum += std::sqrt(nearest2);
    tangent_sum += std::sqrt(std::max(tangent2, 0.0));
    ++m.samples;
  }
  m.edge_median = median(edges);
  m.nn_spacing = m.samples > 0 ? nearest_sum / static_cast<double>(m.samples) : 0.0;
  m.s = m.samples > 0 ? tangent_sum / static_cast<double>(m.samples) : 0.0;
  m.noise = std::sqrt(median(residuals));
  // Two independent normal offsets add 2 sigma^2 to a squared edge, but the Delaunay ring of
  // noisy points prefers the nearer of its candidates: 1.75 is the share measured on the
  // generated parts (spacing within 5% of the clean one from 0 to 1 spacing of noise).
  m.spacing = std::sqrt(std::max(m.edge_median * m.edge_median - 1.75 * m.noise * m.noise,
                                 0.25 * m.edge_median * m.edge_median));
  return m;
}

double mean_edge_length(const WorkingPoints& points, const Adjacency& adjacency) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < adjacency.size() && i < points.size(); ++i)
    for (std::uint32_t j : adjacency[i])
      if (j < points.size() && i < j) sum += (points.p[i] - points.p[j]).cast<double>().norm(), ++count;
  return count ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace sharplines
