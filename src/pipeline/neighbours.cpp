#include "sharplines/neighbours.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sharplines {

namespace {

struct PointsAdaptor {
  std::span<const Eigen::Vector3f> pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  float kdtree_get_pt(std::uint32_t i, std::size_t dim) const { return pts[i][static_cast<int>(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

// Keeps the k smallest (dist2, index) pairs, sorted. nanoflann visits a leaf point only
// when dist < worstDist(); reporting the k-th distance rounded up one ulp lets points at
// exactly the k-th distance reach addPoint, which settles the tie by index. So the answer
// does not depend on the tree's visiting order.
class TieBreakingResultSet {
 public:
  using DistanceType = float;
  TieBreakingResultSet(std::uint32_t* index, float* dist2, int capacity, std::uint32_t self, float bound)
      : index_(index), dist2_(dist2), capacity_(capacity), self_(self), bound_(bound) {}

  bool full() const { return count_ == capacity_; }
  int size() const { return count_; }
  float worstDist() const {
    return full() ? std::nextafter(dist2_[capacity_ - 1], std::numeric_limits<float>::infinity()) : bound_;
  }
  bool addPoint(float d, std::uint32_t i) {
    if (i == self_ || !(d < bound_)) return true;
    if (full() && !less(d, i, dist2_[capacity_ - 1], index_[capacity_ - 1])) return true;
    int j = full() ? capacity_ - 1 : count_++;
    for (; j > 0 && less(d, i, dist2_[j - 1], index_[j - 1]); --j) {
      dist2_[j] = dist2_[j - 1];
      index_[j] = index_[j - 1];
    }
    dist2_[j] = d;
    index_[j] = i;
    return true;
  }

 private:
  static bool less(float da, std::uint32_t ia, float db, std::uint32_t ib) {
    return da < db || (da == db && ia < ib);
  }
  std::uint32_t* index_;
  float* dist2_;
  int capacity_;
  int count_ = 0;
  std::uint32_t self_;
  float bound_;  // no answer is this far or farther (a proven bound, or the float maximum)
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, PointsAdaptor, float, std::uint32_t>, PointsAdaptor, 3,
    std::uint32_t>;

}  // namespace

struct NeighbourSearch::Tree {
  PointsAdaptor adaptor;
  KdTree index;
  // Leaves of 16: measured a little faster than nanoflann's 10 for k = 20 queries.
  explicit Tree(std::span<const Eigen::Vector3f> pts)
      : adaptor{pts}, index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

NeighbourSearch::NeighbourSearch(std::span<const Eigen::Vector3f> points)
    : points_(points), tree_(std::make_unique<Tree>(points)) {
  if (!points.empty()) tree_->index.buildIndex();
}

NeighbourSearch::~NeighbourSearch() = default;

static int run_query(const KdTree& index, std::size_t n, const float* position, std::uint32_t self, int k,
                     std::uint32_t* out_index, float* out_dist2, float bound2 = std::numeric_limits<float>::max()) {
  if (k <= 0 || n == 0) return 0;
  TieBreakingResultSet result(out_index, out_dist2, k, self, bound2);
  index.findNeighbors(result, position, nanoflann::SearchParams(32, 0.0f, true));
  return result.size();
}

int NeighbourSearch::query(std::uint32_t i, int k, std::uint32_t* index, float* dist2) const {
  return run_query(tree_->index, points_.size(), points_[i].data(), i, k, index, dist2);
}

int NeighbourSearch::query_near(std::uint32_t i, int k, std::uint32_t previous, float previous_kth_dist2,
                                std::uint32_t* index, float* dist2) const {
  // The k neighbours of `previous` and `previous` itself are k points other than i (if i
  // is among them, `previous` replaces it) within r_prev + |p_i - p_prev| of p_i. The 1e-4
  // relative margin covers float rounding of the distances, so the bound never cuts an
  // answer and the result is exactly that of query().
  const double r = std::sqrt(static_cast<double>(previous_kth_dist2)) +
                   (points_[i] - points_[previous]).cast<double>().norm();
  const float bound2 = static_cast<float>(r * r * (1.0 + 1e-4) + 1e-30);
  const int found = run_query(tree_->index, points_.size(), points_[i].data(), i, k, index, dist2, bound2);
  if (static_cast<std::size_t>(found) == std::min<std::size_t>(static_cast<std::size_t>(k), points_.size() - 1)) return found;
  return query(i, k, index, dist2);  // cannot happen with a valid bound; kept as a guard
}

int NeighbourSearch::query(const Eigen::Vector3f& position, int k, std::uint32_t* index, float* dist2) const {
  return run_query(tree_->index, points_.size(), position.data(), std::numeric_limits<std::uint32_t>::max(), k,
                   index, dist2);
}

Adjacency k_nearest_neighbours(std::span<const Eigen::Vector3f> points, int k) {
  Adjacency out;
  const std::size_t n = points.size();
  const int kk = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(k, 0)), n ? n - 1 : 0));
  out.offsets.resize(n + 1);
  adjacency_offset(std::uint64_t{n} * static_cast<std::uint64_t>(kk));  // throws when n k does not fit
  for (std::size_t i = 0; i <= n; ++i) out.offsets[i] = static_cast<std::uint32_t>(i * static_cast<std::size_t>(kk));
  out.indices.resize(n * static_cast<std::size_t>(kk));
  if (kk == 0) return out;
  NeighbourSearch search(points);
  // Blocks of consecutive points, each searched from the one before it (query_near): the same
  // lists as one query per point, whatever the thread count.
  constexpr std::int64_t block = 4096;
  const std::int64_t blocks = (static_cast<std::int64_t>(n) + block - 1) / block;
#pragma omp parallel
  {
    std::vector<float> d2(static_cast<std::size_t>(kk));
#pragma omp for schedule(static)
    for (std::int64_t b = 0; b < blocks; ++b) {
      float previous_kth = 0.0f;
      for (std::int64_t i = b * block; i < std::min<std::int64_t>(static_cast<std::int64_t>(n), (b + 1) * block); ++i) {
        const auto u = static_cast<std::uint32_t>(i);
        std::uint32_t* into = out.indices.data() + out.offsets[u];
        if (i == b * block || !std::isfinite(previous_kth)) search.query(u, kk, into, d2.data());
        else search.query_near(u, kk, u - 1, previous_kth, into, d2.data());
        previous_kth = d2[static_cast<std::size_t>(kk - 1)];
      }
    }
  }
  return out;
}

}  // namespace sharplines
