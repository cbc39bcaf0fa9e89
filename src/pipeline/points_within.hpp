// The points within a radius of a query point, for the stages after step 1 that search the
// cloud around line vertices (sharp_filter, smooth_snap, localise). Internal to src/pipeline.
#pragma once

#include "pipeline/spatial_order.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

namespace sharplines::detail {

class PointsWithin {
 public:
  // By ranges of the Morton order when the points are in it (the pipeline's, and the subset
  // it keeps: MortonRanges(points)), else through a k-d tree built here (on 1M points the
  // tree took most of smooth_snap's time).
  PointsWithin(const WorkingPoints& points, double radius);
  ~PointsWithin();
  PointsWithin(const PointsWithin&) = delete;
  PointsWithin& operator=(const PointsWithin&) = delete;

  // found: (index, d2) of exactly the points with d2 < radius^2, d2 summed in float over x,
  // y, z as nanoflann's L2_Simple does (so both ways find the same points), in no
  // particular order. Safe to call from several threads, each with its own `found`.
  void find(const Eigen::Vector3f& q, std::vector<std::pair<std::uint32_t, float>>& found) const;

  bool by_ranges() const { return ranges_.valid(); }  // for tests

 private:
  struct Tree;
  const WorkingPoints& points_;
  float radius_, r2_;
  MortonRanges ranges_;
  std::unique_ptr<Tree> tree_;
};

// The place of point j in `found` (a ball sorted by index: PointsWithin::find, then sorted),
// or found.size() when j is not in it.
inline std::size_t place_in(const std::vector<std::pair<std::uint32_t, float>>& found, std::uint32_t j) {
  const auto by_index = [](const std::pair<std::uint32_t, float>& a, std::uint32_t b) { return a.first < b; };
  const auto it = std::lower_bound(found.begin(), found.end(), j, by_index);
  return it != found.end() && it->first == j ? static_cast<std::size_t>(it - found.begin()) : found.size();
}

// Floods the ball `found` (sorted by index) from its place `seed` over `adjacency`: through
// the points j of the ball that `joins(j)` accepts, by edges of squared length up to max2,
// each place reached marked `mark` in `marks` (one per place; 0: not reached yet, and only
// those are entered). `queue` ends holding the places reached, in the order reached
// (keep_one_sheet; the localisation's split_into_sheets).
template <class Joins>
void flood_ball(const std::vector<std::pair<std::uint32_t, float>>& found, const WorkingPoints& points,
                const Adjacency& adjacency, std::size_t seed, float max2, Joins&& joins,
                std::vector<std::uint32_t>& marks, std::uint32_t mark, std::vector<std::uint32_t>& queue) {
  queue.assign({static_cast<std::uint32_t>(seed)});
  marks[seed] = mark;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t i = found[queue[head]].first;
    for (std::uint32_t j : adjacency[i]) {
      if (!joins(j) || (points.p[j] - points.p[i]).squaredNorm() > max2) continue;
      const std::size_t h = place_in(found, j);
      if (h == found.size() || marks[h]) continue;
      marks[h] = mark;
      queue.push_back(static_cast<std::uint32_t>(h));
    }
  }
}

// The local mean edge from the squared distances `d2` of the points found around a place:
// for points spread evenly over a surface the k-th nearest lies about sqrt(k / pi) over the
// root of the density away, and the mean Delaunay edge is about 1.1 over it; so 1.1
// sqrt(pi / 8) times the 8th nearest's distance. `skip` nearest are passed over first (1
// when the place is itself a point). Fewer than 8 + skip distances: `otherwise`. Reorders d2.
inline double local_mean_edge(std::vector<float>& d2, std::size_t skip, double otherwise) {
  const std::size_t k = 7 + skip;
  if (d2.size() <= k) return otherwise;
  std::nth_element(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(k), d2.end());
  return 1.1 * std::sqrt(std::numbers::pi / 8.0) * std::sqrt(static_cast<double>(d2[k]));
}

// The points of `found` (a ball's, from PointsWithin::find) on the sheet of the one nearest
// its centre: those reachable from it over `adjacency` (step 1's Delaunay edges) through points
// of the ball, by edges no longer than kSheetMaxEdge times the mean edge (`spacing`, or the
// local mean edge at the centre where the cloud is sparser, as on a scanner's grazing faces).
// A thin wall puts its other side within a few mean edges of a line vertex, and one cluster
// can hold both sides (joined round a rounded rim); points whose 20 nearest reached across
// the wall have rings that join its two sides by edges about the wall's thickness long
// (t13_data at 0.1 s, a wall of 2 units: 2.0-2.3, against a mean edge of 1.07). Returns found
// sorted by index; unchanged but sorted when spacing is 0 or the adjacency is not the points'.
// Measured on 20 corpus clouds (docs/REAL_PARTS.md, "One sheet"): 1.5 and 1.3 mean edges
// alike (mean F1 0.676 -> 0.687 / 0.689), 2 too long; the global mean edge alone cost the
// scanner-sampled clean clouds up to 0.012 (sh1), each point's own median edge gained half as
// much (the points whose rings reach across the wall have long edges of their own).
constexpr double kSheetMaxEdge = 1.5;
struct SheetScratch {
  std::vector<std::uint32_t> reached;
  std::vector<std::uint32_t> queue;
  std::vector<float> distances2;
};
void keep_one_sheet(std::vector<std::pair<std::uint32_t, float>>& found, const WorkingPoints& points,
                    const Adjacency& adjacency, double spacing, SheetScratch& scratch);

}  // namespace sharplines::detail
