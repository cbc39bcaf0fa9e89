#include "sharplines/spacing.hpp"

#include "core/point_tree.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace sharplines {

double mean_nearest_neighbour_distance(std::span<const Vec3> points) {
  const std::size_t n = points.size();
  if (n < 2) return 0.0;
  PointsAdaptor adaptor{points};
  PointTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  std::vector<double> nearest(n);
  // Queried in the tree's leaf order, so that consecutive queries walk the same nodes and
  // points: on 1M random-order points, 9.2 s of CPU (one thread) in index order, 2.2 s in
  // this order. Each result still lands at its point's index: the sum below is unchanged.
  const auto& leaf_order = tree.vAcc;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = leaf_order[k];
    // Two results: the point itself (distance 0) and its nearest other point; with exact
    // copies the second may be a copy, which is the point's true nearest distance (0).
    std::uint32_t index[2];
    double dist2[2];
    nanoflann::KNNResultSet<double, std::uint32_t> result(2);
    result.init(index, dist2);
    tree.findNeighbors(result, points[i].data(), nanoflann::SearchParams(32, 0.0, true));
    nearest[i] = std::sqrt(dist2[1]);
  }
  double sum = 0.0;
  for (double d : nearest) sum += d;  // in index order: the same bits with any thread count
  return sum / static_cast<double>(n);
}

}  // namespace sharplines
