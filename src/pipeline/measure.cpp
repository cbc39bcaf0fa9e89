#include "sharplines/measure.hpp"

#include "sharplines/normals.hpp"

#include "pipeline/ring_walk.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sharplines {
namespace {

// The element of rank floor(q size) (q in [0, 1)); 0 when empty.
double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  auto at = v.begin() + static_cast<std::ptrdiff_t>(static_cast<double>(v.size()) * q);
  std::nth_element(v.begin(), at, v.end());
  return *at;
}

double median(std::vector<double>& v) { return quantile(v, 0.5); }

// The noise is the 15th percentile of the samples' normalised residuals (measure.hpp); z is
// the standard normal quantile of 0.15, for the Wilson-Hilferty chi^2 quantile.
constexpr double kNoiseQuantile = 0.15;
constexpr double kNoiseQuantileZ = -1.0364333894937898;

// The sheet of `centre` within its 2-ring `ring`: a thin wall puts the other side of the
// wall in the ring too, a few s away along the normal. Starts from the plane of the centre's
// nearest neighbours (one side of any wall thicker than about 2 s), then, twice: the offsets
// of the ring points from that plane, sorted, cut at every gap wider than the mean distance h
// from the centre to its three nearest neighbours (within one sheet, offsets spread without
// such gaps: the noise and the curvature spread them continuously), and the centre's group
// refitted. `sheet` gets the ring points kept (the centre not among them); empty when the
// centre's group has fewer than 10 points.
LocalPlane fit_sheet(std::span<const Eigen::Vector3f> p, std::uint32_t centre, const std::vector<std::uint32_t>& ring,
                     std::vector<std::uint32_t>& sheet) {
  std::vector<std::pair<double, std::uint32_t>> order;
  order.reserve(ring.size() + 1);
  for (std::uint32_t j : ring) order.emplace_back((p[j] - p[centre]).cast<double>().squaredNorm(), j);
  std::sort(order.begin(), order.end());
  const std::size_t near = std::min<std::size_t>(6, order.size());
  const std::size_t h_count = std::min<std::size_t>(3, order.size());
  double h = 0.0;
  for (std::size_t k = 0; k < h_count; ++k) h += std::sqrt(order[k].first);
  h /= static_cast<double>(std::max<std::size_t>(1, h_count));
  sheet.clear();
  for (std::size_t k = 0; k < near; ++k) sheet.push_back(order[k].second);
  LocalPlane plane = fit_local_plane(p[centre], p, sheet);
  std::vector<std::pair<double, std::uint32_t>> offset;
  for (int pass = 0; pass < 2; ++pass) {
    offset.clear();
    offset.emplace_back((p[centre].cast<double>() - plane.centre).dot(plane.normal), centre);
    for (std::uint32_t j : ring) offset.emplace_back((p[j].cast<double>() - plane.centre).dot(plane.normal), j);
    std::sort(offset.begin(), offset.end());
    std::size_t at = 0;
    while (offset[at].second != centre) ++at;
    std::size_t lo = at, hi = at + 1;  // the centre's group: [lo, hi)
    while (lo > 0 && offset[lo].first - offset[lo - 1].first <= h) --lo;
    while (hi < offset.size() && offset[hi].first - offset[hi - 1].first <= h) ++hi;
    sheet.clear();
    for (std::size_t k = lo; k < hi; ++k)
      if (offset[k].second != centre) sheet.push_back(offset[k].second);
    if (sheet.size() + 1 < 10) {
      sheet.clear();
      return plane;
    }
    std::sort(sheet.begin(), sheet.end());
    plane = fit_local_plane(p[centre], p, sheet);
  }
  return plane;
}

// Least-squares quadric height z = a x^2 + b xy + c y^2 + d x + e y + f over the centre and
// its sheet, in the frame of the sheet's plane (z along its normal): the sum of squared
// residuals it leaves, divided by the 15th percentile of chi^2 with m - 6
// degrees of freedom (Wilson-Hilferty): over samples of Gaussian noise sigma, the 15th
// percentile of these is then sigma^2 whatever the mix of sample sizes (measure.hpp).
// Negative when there are too few points.
struct SheetFit {
  Eigen::MatrixXd a;
  Eigen::VectorXd z;
  double residual(std::span<const Eigen::Vector3f> p, std::uint32_t centre, const std::vector<std::uint32_t>& sheet,
                  const LocalPlane& plane) {
    const std::size_t count = sheet.size() + 1;
    if (count < 10) return -1.0;
    a.resize(static_cast<Eigen::Index>(count), 6);
    z.resize(static_cast<Eigen::Index>(count));
    double scale2 = 0.0;
    for (std::uint32_t j : sheet) scale2 += (p[j] - p[centre]).cast<double>().squaredNorm();
    const double scale = std::sqrt(scale2 / static_cast<double>(sheet.size()));
    if (!(scale > 0.0)) return 0.0;
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t j = k == 0 ? centre : sheet[k - 1];
      const Eigen::Vector3d d = (p[j] - p[centre]).cast<double>() / scale;
      const double x = d.dot(plane.u), y = d.dot(plane.v);
      a.row(static_cast<Eigen::Index>(k)) << x * x, x * y, y * y, x, y, 1.0;
      z(static_cast<Eigen::Index>(k)) = d.dot(plane.normal);
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    if (qr.rank() < 6) return -1.0;
    const double ssr = (a * qr.solve(z) - z).squaredNorm() * scale * scale;
    const double dof = static_cast<double>(count - 6);
    const double w = 1.0 - 2.0 / (9.0 * dof) + kNoiseQuantileZ * std::sqrt(2.0 / (9.0 * dof));
    return ssr / (dof * w * w * w);
  }
};

}  // namespace

CloudMeasure measure_cloud(const WorkingPoints& points, const Adjacency& adjacency, std::size_t max_samples) {
  CloudMeasure m;
  const std::size_t n = points.size();
  if (n == 0 || adjacency.size() != n) return m;
  const std::size_t stride = std::max<std::size_t>(1, (n + max_samples - 1) / std::max<std::size_t>(1, max_samples));

  std::vector<double> edges, residuals;
  double nearest_sum = 0.0, tangent_sum = 0.0;
  std::vector<std::uint32_t> two_ring, sheet;
  detail::RingWalk walk;
  SheetFit fit;
  for (std::size_t i = 0; i < n; i += stride) {
    for (std::uint32_t j : adjacency[i]) {
      const double l = (points.p[i] - points.p[j]).cast<double>().norm();
      if (l > 0.0) edges.push_back(l);
    }
    walk.reach(static_cast<std::uint32_t>(i), adjacency, 2);
    two_ring.clear();
    for (std::uint32_t j : walk.members())
      if (j != i) two_ring.push_back(j);
    if (two_ring.size() + 1 < 8) continue;  // too few for a residual worth the name
    // The nearest neighbour in space, over the whole 2-ring (measure.hpp).
    double nearest2 = std::numeric_limits<double>::infinity();
    for (std::uint32_t j : two_ring) nearest2 = std::min(nearest2, (points.p[j] - points.p[i]).cast<double>().squaredNorm());
    nearest_sum += std::sqrt(nearest2);
    ++m.samples;
    // The sheet of the centre, its plane and the quadric residual (measure.hpp).
    const LocalPlane plane = fit_sheet(points.p, static_cast<std::uint32_t>(i), two_ring, sheet);
    double tangent2 = std::numeric_limits<double>::infinity();
    for (std::uint32_t j : sheet.empty() ? two_ring : sheet) {
      const Eigen::Vector3d d = (points.p[j] - points.p[i]).cast<double>();
      const double along = d.dot(plane.normal);
      tangent2 = std::min(tangent2, d.squaredNorm() - along * along);
    }
    tangent_sum += std::sqrt(std::max(tangent2, 0.0));
    const double r = fit.residual(points.p, static_cast<std::uint32_t>(i), sheet, plane);
    if (r >= 0.0) residuals.push_back(r);
  }
  m.edge_median = median(edges);
  m.nn_spacing = m.samples > 0 ? nearest_sum / static_cast<double>(m.samples) : 0.0;
  m.s = m.samples > 0 ? tangent_sum / static_cast<double>(m.samples) : 0.0;
  m.noise = std::sqrt(quantile(residuals, kNoiseQuantile));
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
