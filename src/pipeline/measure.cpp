#include "sharplines/measure.hpp"

#include "sharplines/normals.hpp"

#include "pipeline/ring_walk.hpp"

#include <omp.h>

#include <Eigen/Cholesky>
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

// The rows of a least-squares quadric height over `centre` and `ids` in the frame of
// `plane`, the offsets divided by their RMS distance from the centre (returned; 0, and no
// row, when all coincide with it): row(k, terms, height) for k = 0 (the centre) to ids.size(),
// terms = x^2, xy, y^2, x, y, 1 and height along the normal. Shared by the residual and the
// wall split.
template <class Row>
double quadric_rows(std::span<const Eigen::Vector3f> p, std::uint32_t centre, const std::vector<std::uint32_t>& ids,
                    const LocalPlane& plane, Row&& row) {
  double scale2 = 0.0;
  for (std::uint32_t j : ids) scale2 += (p[j] - p[centre]).cast<double>().squaredNorm();
  const double scale = std::sqrt(scale2 / static_cast<double>(ids.size()));
  if (!(scale > 0.0)) return 0.0;
  for (std::size_t k = 0; k <= ids.size(); ++k) {
    const std::uint32_t j = k == 0 ? centre : ids[k - 1];
    const Eigen::Vector3d d = (p[j] - p[centre]).cast<double>() / scale;
    const double x = d.dot(plane.u), y = d.dot(plane.v);
    Eigen::Matrix<double, 6, 1> terms;
    terms << x * x, x * y, y * y, x, y, 1.0;
    row(k, terms, d.dot(plane.normal));
  }
  return scale;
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
    const double scale = quadric_rows(p, centre, sheet, plane, [&](std::size_t k, const auto& terms, double height) {
      a.row(static_cast<Eigen::Index>(k)) = terms.transpose();
      z(static_cast<Eigen::Index>(k)) = height;
    });
    if (!(scale > 0.0)) return 0.0;
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    if (qr.rank() < 6) return -1.0;
    const double ssr = (a * qr.solve(z) - z).squaredNorm() * scale * scale;
    const double dof = static_cast<double>(count - 6);
    const double w = 1.0 - 2.0 / (9.0 * dof) + kNoiseQuantileZ * std::sqrt(2.0 / (9.0 * dof));
    return ssr / (dof * w * w * w);
  }
};

// The far side of a thin wall, where noise fills the gap between the wall's two sides
// (about 1 s of noise on a wall 3-5 s thick: t13_data, TR12J_OCC) and fit_sheet's gap cut
// keeps both. A quadric height fitted to the centre's wider kWallRings-ring (about 60
// points: one sheet's curvature is gone from its residuals) then leaves them in two groups,
// one per side. The best 2-means split of the sorted residuals (each group at least an
// eighth) leaves a within-group sum of squares that, for one Gaussian sheet of m points,
// is 0.36 of the total on average and below 0.363 - 0.85 / sqrt(m) in about 1% of samples
// (simulated, m = 30 to 80); two sheets 3.5 sigma apart fall below it in 80-97% (4 sigma:
// all). Returns the ids of `wide` in the group without the centre, sorted; empty when the
// split is not below that bound. Fixed-size normal equations, and the 4-ring grown on from
// the 2-ring already walked: a first version (QR, the walk from the start, serial) added
// 0.5 s to a noisy 50k-point detect; this one, at every sample, 0.06-0.08 s (2 threads).
class WallSplit {
 public:
  const std::vector<std::uint32_t>& far_side(std::span<const Eigen::Vector3f> p, std::uint32_t centre,
                                             const std::vector<std::uint32_t>& wide, const LocalPlane& plane) {
    far_.clear();
    const std::size_t count = wide.size() + 1;
    if (count < 24) return far_;
    row_.resize(count);
    Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> atz = Eigen::Matrix<double, 6, 1>::Zero();
    const double scale = quadric_rows(p, centre, wide, plane, [&](std::size_t k, const auto& terms, double height) {
      ata.selfadjointView<Eigen::Lower>().rankUpdate(terms);
      atz += terms * height;
      row_[k] = {terms, height};
    });
    if (!(scale > 0.0)) return far_;
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>, Eigen::Lower> ldlt(ata);
    const Eigen::Matrix<double, 6, 1> d = ldlt.vectorD().cwiseAbs();
    if (ldlt.info() != Eigen::Success || !(d.minCoeff() > 1e-9 * d.maxCoeff())) return far_;
    const Eigen::Matrix<double, 6, 1> coef = ldlt.solve(atz);
    res_.resize(count);
    for (std::size_t k = 0; k < count; ++k)
      res_[k] = {row_[k].first.dot(coef) - row_[k].second, static_cast<std::uint32_t>(k)};
    std::sort(res_.begin(), res_.end());
    // Prefix sums of the sorted residuals and their squares: every split's sum of squares in O(1).
    sum_.assign(count + 1, 0.0);
    sq_.assign(count + 1, 0.0);
    for (std::size_t k = 0; k < count; ++k) {
      sum_[k + 1] = sum_[k] + res_[k].first;
      sq_[k + 1] = sq_[k] + res_[k].first * res_[k].first;
    }
    const auto within = [&](std::size_t lo, std::size_t hi) {
      const double s1 = sum_[hi] - sum_[lo];
      return sq_[hi] - sq_[lo] - s1 * s1 / static_cast<double>(hi - lo);
    };
    const double total = within(0, count);
    double best = total;
    std::size_t cut = 0;
    const std::size_t least = std::max<std::size_t>(4, count / 8);
    for (std::size_t c = least; c + least <= count; ++c) {
      const double v = within(0, c) + within(c, count);
      if (v < best) best = v, cut = c;
    }
    const double bound = 0.363 - 0.85 / std::sqrt(static_cast<double>(count));
    if (cut == 0 || !(best < bound * total)) return far_;
    std::size_t at = 0;
    while (res_[at].second != 0) ++at;  // the centre's place
    const std::size_t lo = at < cut ? cut : 0, hi = at < cut ? count : cut;
    for (std::size_t k = lo; k < hi; ++k) far_.push_back(wide[res_[k].second - 1]);
    std::sort(far_.begin(), far_.end());
    return far_;
  }

 private:
  std::vector<std::pair<Eigen::Matrix<double, 6, 1>, double>> row_;
  std::vector<std::pair<double, std::uint32_t>> res_;
  std::vector<double> sum_, sq_;
  std::vector<std::uint32_t> far_;
};
constexpr int kWallRings = 4;
// A residual (a variance) below (kWallFloor x the nearest distance)^2 is a clean face's:
// no wall test there (clean parts measure 0.000-0.010 s; the noise path starts near 0.14 s).
constexpr double kWallFloor = 0.02;
// Every kWallProbe-th sample tests for a wall first; only where more than kWallGate of those
// samples split (one Gaussian sheet: 1-1.5% of the corpus's samples; t13_data and TR12J_OCC
// 40-75%, shape at 1.0 s 13%) are the others tested, and otherwise the probes' splits are
// undone: a cloud without thin walls measures what it did without the test, at an eighth of
// its cost (hinge at 1.0 s, 50k points: +0.08 s testing every sample).
constexpr std::size_t kWallProbe = 8;
constexpr double kWallGate = 0.05;

struct Sample {
  double nearest = -1.0, tangent = 0.0;  // nearest < 0: not a sample (too few neighbours)
  double residual = -1.0;                // after the wall test, when it ran (< 0: none)
  double one_sheet = -1.0;               // before it
  bool split = false;  // the wall test ran and split
};

struct SampleScratch {
  std::vector<std::uint32_t> two_ring, wide, sheet, kept;
  detail::RingWalk walk;
  SheetFit fit;
  WallSplit wall;
};

// The measures at point i (measure.hpp); the wall test only when `wall_test`.
Sample measure_sample(std::span<const Eigen::Vector3f> p, const Adjacency& adjacency, std::uint32_t i, bool wall_test,
                      SampleScratch& s) {
  Sample out;
  s.walk.reach(i, adjacency, 2);
  s.two_ring.clear();
  for (std::uint32_t j : s.walk.members())
    if (j != i) s.two_ring.push_back(j);
  if (s.two_ring.size() + 1 < 8) return out;  // too few for a residual worth the name
  // The nearest neighbour in space, over the whole 2-ring (measure.hpp).
  double nearest2 = std::numeric_limits<double>::infinity();
  for (std::uint32_t j : s.two_ring) nearest2 = std::min(nearest2, (p[j] - p[i]).cast<double>().squaredNorm());
  out.nearest = std::sqrt(nearest2);
  // The sheet of the centre, its plane and the quadric residual (measure.hpp).
  const LocalPlane plane = fit_sheet(p, i, s.two_ring, s.sheet);
  double tangent2 = std::numeric_limits<double>::infinity();
  for (std::uint32_t j : s.sheet.empty() ? s.two_ring : s.sheet) {
    const Eigen::Vector3d d = (p[j] - p[i]).cast<double>();
    const double along = d.dot(plane.normal);
    tangent2 = std::min(tangent2, d.squaredNorm() - along * along);
  }
  out.tangent = std::sqrt(std::max(tangent2, 0.0));
  out.residual = out.one_sheet = s.fit.residual(p, i, s.sheet, plane);
  // The far side of a thin wall that no gap cut off, looked for only where the residual is
  // not negligible (a clean cloud's flat faces: none of them).
  if (!wall_test || !(out.residual > kWallFloor * kWallFloor * nearest2)) return out;
  for (int d = 2; d < kWallRings; ++d)  // the walk holds the 2-ring: two rings more
    if (!s.walk.expand(adjacency)) break;
  s.wide.clear();
  for (std::uint32_t j : s.walk.members())
    if (j != i) s.wide.push_back(j);
  const std::vector<std::uint32_t>& far = s.wall.far_side(p, i, s.wide, plane);
  if (far.empty()) return out;
  s.kept.clear();
  for (std::uint32_t j : s.sheet)
    if (!std::binary_search(far.begin(), far.end(), j)) s.kept.push_back(j);
  if (s.kept.size() + 1 < 10) return out;
  out.split = true;
  out.residual = s.fit.residual(p, i, s.kept, plane);
  return out;
}

}  // namespace

CloudMeasure measure_cloud(const WorkingPoints& points, const Adjacency& adjacency, std::size_t max_samples) {
  CloudMeasure m;
  const std::size_t n = points.size();
  if (n == 0 || adjacency.size() != n) return m;
  const std::size_t stride = std::max<std::size_t>(1, (n + max_samples - 1) / std::max<std::size_t>(1, max_samples));

  // The samples are measured in parallel, each into its own slot, and summed in sample
  // order: the same bits whatever the thread count.
  const std::size_t count = (n + stride - 1) / stride;
  std::vector<Sample> sample(count);
  std::vector<std::size_t> edge_count(count + 1, 0);
  for (std::size_t c = 0; c < count; ++c)
    edge_count[c + 1] = edge_count[c] + adjacency[c * stride].size();
  std::vector<double> edges(edge_count[count], 0.0);
  std::vector<SampleScratch> scratch(static_cast<std::size_t>(omp_get_max_threads()));
  // The probes first (every kWallProbe-th sample, wall test on), then the others, tested
  // only behind the gate: each sample is measured once.
  const auto measure = [&](bool probes, bool wall_test) {
#pragma omp parallel for schedule(dynamic, 64)
    for (std::int64_t c = 0; c < static_cast<std::int64_t>(count); ++c) {
      if ((c % kWallProbe == 0) != probes) continue;
      const auto i = static_cast<std::uint32_t>(static_cast<std::size_t>(c) * stride);
      std::size_t e = edge_count[static_cast<std::size_t>(c)];
      for (std::uint32_t j : adjacency[i]) edges[e++] = (points.p[i] - points.p[j]).cast<double>().norm();
      sample[static_cast<std::size_t>(c)] =
          measure_sample(points.p, adjacency, i, wall_test, scratch[static_cast<std::size_t>(omp_get_thread_num())]);
    }
  };
  measure(true, true);
  std::size_t probes = 0, split = 0;
  for (std::size_t c = 0; c < count; c += kWallProbe) probes += sample[c].one_sheet >= 0.0, split += sample[c].split;
  const bool walls = static_cast<double>(split) > kWallGate * static_cast<double>(probes);
  if (!walls)
    for (std::size_t c = 0; c < count; c += kWallProbe) sample[c].residual = sample[c].one_sheet, sample[c].split = false;
  measure(false, walls);
  std::erase_if(edges, [](double l) { return !(l > 0.0); });
  std::vector<double> residuals;
  double nearest_sum = 0.0, tangent_sum = 0.0;
  for (const Sample& x : sample) {
    if (x.nearest < 0.0) continue;
    nearest_sum += x.nearest;
    tangent_sum += x.tangent;
    ++m.samples;
    if (x.residual >= 0.0) residuals.push_back(x.residual);
    m.wall_share += x.split;
  }
  if (m.samples > 0) m.wall_share /= static_cast<double>(m.samples);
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
