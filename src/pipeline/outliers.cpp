#include "sharplines/outliers.hpp"

#include "sharplines/normals.hpp"

#include "pipeline/union_find.hpp"

#include <algorithm>
#include <stdexcept>

namespace sharplines {
namespace {

// Turns `root` (per point: the smallest index of its component, union_find.hpp, or, where
// `member` is false, the point's own index and no component) into dense component numbers,
// in the order of their roots, in place: root[i] <= i, so a point's root is renumbered before
// the point. Returns the number of components. Per-component counts then take a few bytes a
// component instead of 4 a point (find_outliers' arrays were 18 bytes a point at the 10M
// cube's outlier test, on top of step 1's products).
template <class Member>
std::uint32_t number_components(std::vector<std::uint32_t>& root, Member&& member) {
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < root.size(); ++i) {
    if (!member(i)) continue;
    root[i] = root[i] == i ? count++ : root[root[i]];
  }
  return count;
}

}  // namespace

std::vector<std::uint8_t> find_outliers(const WorkingPoints& points, const Adjacency& adjacency,
                                        const std::vector<std::uint32_t>& first_copy, double noise,
                                        double spacing, const OutlierParams& params) {
  const std::size_t n = points.size();
  if (adjacency.size() != n || (!first_copy.empty() && first_copy.size() != n))
    throw std::invalid_argument("find_outliers: points, adjacency and first_copy differ in size");
  if (params.min_part <= 0 || n == 0) return {};
  auto length2 = [&](std::size_t i, std::uint32_t j) { return (points.p[i] - points.p[j]).squaredNorm(); };

  // Median edge length from the edges of every 8th point (all of them in small clouds):
  // a deterministic sample of a few hundred thousand edges decides a median well enough.
  const std::size_t stride = n > 8192 ? 8 : 1;
  std::vector<float> sample;
  for (std::size_t i = 0; i < n; i += stride)
    for (std::uint32_t j : adjacency[i]) {
      const float l2 = length2(i, j);
      if (l2 > 0.0f) sample.push_back(l2);  // copies are adjacent to their first: no length
    }
  if (sample.empty()) return {};
  auto mid = sample.begin() + static_cast<std::ptrdiff_t>(sample.size() / 2);
  std::nth_element(sample.begin(), mid, sample.end());
  const double median2 = static_cast<double>(*mid);  // squared median edge
  const double cut2 = median2 * params.edge_factor * params.edge_factor;
  std::vector<float>().swap(sample);

  // Parts: the components of the edges no longer than the cut, numbered in the order of their
  // smallest index (union_find.hpp). The three tests below each only add flags, so they run
  // one after the other, each array freed before the next test's are made (peak memory).
  std::vector<std::uint8_t> outlier(n, 0);
  bool any = false;
  {
    std::vector<std::uint32_t> part = detail::component_roots(
        adjacency, [&](std::uint32_t i, std::uint32_t j) { return static_cast<double>(length2(i, j)) <= cut2; });
    std::vector<std::uint32_t> part_size(number_components(part, [](std::size_t) { return true; }), 0);
    for (std::size_t i = 0; i < n; ++i)
      if (first_copy.empty() || first_copy[i] == i) ++part_size[part[i]];
    // The largest part is never an outlier: a cloud smaller than min_part is still a cloud.
    // (The first of the largest: the one with the smallest index.)
    const std::uint32_t largest =
        static_cast<std::uint32_t>(std::max_element(part_size.begin(), part_size.end()) - part_size.begin());
    for (std::size_t i = 0; i < n; ++i) {
      if (part[i] != largest && part_size[part[i]] < static_cast<std::size_t>(params.min_part)) {
        outlier[i] = 1;
        any = true;
      }
    }
  }
  // Off the surface: the distance to the plane fitted to the neighbours, the point left out.
  if (spacing > 0) {
    const double limit = params.off_surface_noise * noise + params.off_surface_spacing * spacing;
#pragma omp parallel for schedule(dynamic, 4096) reduction(|| : any)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
      const auto nb = adjacency[static_cast<std::size_t>(i)];
      if (nb.size() < 3) continue;
      // The plane passes through the neighbours' centre, so p is no farther from it than from
      // that centre: within the limit there (all but a few points), no plane is needed. The
      // 1e-9 keeps rounding of the two centres from deciding.
      const Eigen::Vector3d anchor = points.p[nb[0]].cast<double>();
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t j : nb) sum += points.p[j].cast<double>() - anchor;
      const Eigen::Vector3d centre = anchor + sum / static_cast<double>(nb.size());
      if ((points.p[static_cast<std::size_t>(i)].cast<double>() - centre).norm() <= limit * (1.0 - 1e-9)) continue;
      // The plane through the neighbours alone: nb[0] anchors the fit, the rest join it.
      const LocalPlane plane = fit_local_plane(points.p[nb[0]], points.p, nb.subspan(1));
      const double d = std::abs(plane.normal.dot(points.p[static_cast<std::size_t>(i)].cast<double>() - plane.centre));
      if (d > limit) {
        outlier[static_cast<std::size_t>(i)] = 1;
        any = true;
      }
    }
  }
  // Sparse points in small sets: mixed pixels (outliers.hpp, OutlierParams::sparse_factor).
  // Measured on noisy scans of 4 corpus parts (range noise 0.5 s, 2% mixed pixels, 4 views):
  // mean F1 0.66 -> 0.81, the line length more than 1 s off the surface 9.8% -> 3.7%; their
  // clean scans within 0.016 either way; uniform samples (clean to 1.0 s) and the analytic
  // shapes unchanged but opencube's scanner sampling (0.904 -> 0.889: one point flagged).
  if (params.sparse_factor > 0) {
    // Tried and dropped: growing the sets over the points above 0.6 of the mark (hysteresis, so
    // that a sparsely sampled region's few points above it go with their region): the noisy
    // scans' F1 gain fell from +0.15 to +0.09 (mixed pixels joined larger sets), and the one
    // shape it was meant for (opencube, scanner sampling: 0.904 -> 0.889 here) lost as much,
    // from a single point either way.
    const double sparse2 = median2 * params.sparse_factor * params.sparse_factor;
    std::vector<std::uint8_t> sparse(n, 0);
    std::size_t sparse_count = 0;
#pragma omp parallel reduction(+ : sparse_count)
    {
      std::vector<float> edges;
#pragma omp for schedule(dynamic, 4096)
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
        edges.clear();
        for (std::uint32_t j : adjacency[static_cast<std::size_t>(i)])
          if (const float l2 = length2(static_cast<std::size_t>(i), j); l2 > 0.0f) edges.push_back(l2);
        if (edges.empty()) continue;
        // The second shortest edge: about the distance to the second nearest point. Not the
        // median: a point on the border of a part has ring edges along the border that reach far.
        auto m = edges.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(1, edges.size() - 1));
        std::nth_element(edges.begin(), m, edges.end());
        sparse[static_cast<std::size_t>(i)] = static_cast<double>(*m) > sparse2;
        sparse_count += sparse[static_cast<std::size_t>(i)];
      }
    }
    // None sparse (every clean or noisy generated cloud): no sets to find. Saves a
    // union-find over all edges and two arrays of n (1M cube, 2 threads: the outliers
  // stage 0.145-0.170 -> 0.140 s).
    if (sparse_count > 0) {
      // Over the edges no longer than the parts' cut: the Delaunay rings join mixed pixels
      // strewn behind different silhouettes by long edges into sets large enough to be kept.
      // Corpus scans, noisy: F1 with border 0.732 -> 0.755, line length over 2 s off the part
      // 3.1% -> 1.7% (sh1 0.767 -> 0.882, Pump_Nut 0.894 -> 0.946, part1 0.803 -> 0.874),
      // clean and misregistered scans within 0.001 (test_scan_detect.cpp). Numbered over the
      // sparse points only (the others are sets of their own, not counted).
      std::vector<std::uint32_t> set = detail::component_roots(adjacency, [&](std::uint32_t i, std::uint32_t j) {
        return sparse[i] && sparse[j] && static_cast<double>(length2(i, j)) <= cut2;
      });
      std::vector<std::uint32_t> region(number_components(set, [&](std::size_t i) { return sparse[i] != 0; }), 0);
      for (std::size_t i = 0; i < n; ++i)
        if (sparse[i] && (first_copy.empty() || first_copy[i] == i)) ++region[set[i]];
      for (std::size_t i = 0; i < n; ++i)
        if (sparse[i] && region[set[i]] < static_cast<std::uint32_t>(params.sparse_region)) outlier[i] = 1, any = true;
    }
  }
  if (!any) return {};
  return outlier;
}

}  // namespace sharplines
