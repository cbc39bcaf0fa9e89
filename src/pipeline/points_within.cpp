#include "pipeline/points_within.hpp"

#include <nanoflann.hpp>

namespace sharplines::detail {

namespace {

struct Adaptor {  // nanoflann's view of the working points
  const WorkingPoints* pts;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return pts->p[i][static_cast<Eigen::Index>(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

}  // namespace

struct PointsWithin::Tree {
  Adaptor adaptor;
  nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>, Adaptor, 3, std::uint32_t> index;
  explicit Tree(const WorkingPoints& p)
      : adaptor{&p}, index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

PointsWithin::PointsWithin(const WorkingPoints& points, double radius)
    : points_(points), radius_(static_cast<float>(radius)), r2_(static_cast<float>(radius * radius)), ranges_(points) {
  if (!ranges_.valid() && points.size() > 0) tree_ = std::make_unique<Tree>(points);
}

PointsWithin::~PointsWithin() = default;

void PointsWithin::find(const Eigen::Vector3f& q, std::vector<std::pair<std::uint32_t, float>>& found) const {
  found.clear();
  if (tree_) {
    tree_->index.radiusSearch(q.data(), r2_, found, nanoflann::SearchParams(32, 0.0f, false));
    return;
  }
  const Eigen::Vector3f half = Eigen::Vector3f::Constant(radius_);
  ranges_.for_each_in_box(q - half, q + half, [&](std::size_t i) {
    float d2 = 0.0f;
    for (int a = 0; a < 3; ++a) {
      const float d = q[a] - points_.p[i][a];
      d2 += d * d;
    }
    if (d2 < r2_) found.emplace_back(static_cast<std::uint32_t>(i), d2);
  });
}

void keep_one_sheet(std::vector<std::pair<std::uint32_t, float>>& found, const WorkingPoints& points,
                    const Adjacency& adjacency, double spacing, SheetScratch& scratch) {
  std::vector<std::uint32_t>& reached = scratch.reached;
  std::vector<float>& distances2 = scratch.distances2;
  std::sort(found.begin(), found.end());
  if (found.size() < 2 || !(spacing > 0.0) || adjacency.size() != points.size()) return;
  std::size_t start = 0;
  for (std::size_t k = 1; k < found.size(); ++k)
    if (found[k].second < found[start].second) start = k;  // ties: the lower index (found is sorted)
  // Where the cloud is sparser than on average (scanner sampling), the local mean edge there.
  distances2.clear();
  for (const auto& hit : found) distances2.push_back(hit.second);
  const double limit = kSheetMaxEdge * std::max(spacing, local_mean_edge(distances2, 0, 0.0));
  reached.assign(found.size(), 0);
  flood_ball(found, points, adjacency, start, static_cast<float>(limit * limit), [](std::uint32_t) { return true; },
             reached, 1, scratch.queue);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < found.size(); ++k)
    if (reached[k]) found[kept++] = found[k];
  found.resize(kept);
}

}  // namespace sharplines::detail
