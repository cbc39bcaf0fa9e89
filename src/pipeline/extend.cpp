#include "sharplines/extend.hpp"

#include <nanoflann.hpp>

#include <algorithm>

namespace sharplines {

namespace {

struct SmallCloud {  // nanoflann adaptor over the representatives of the small clusters
  const ClusterGraph* g;
  std::vector<std::uint32_t> ids;
  std::size_t kdtree_get_point_count() const { return ids.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return g->position[ids[i]][static_cast<Eigen::Index>(dim)]; }
  template <class BBox> bool kdtree_get_bbox(BBox&) const { return false; }
};
using SmallTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, SmallCloud>,
                                                      SmallCloud, 3, std::uint32_t>;

// Number of large vertices adjacent to both a and b (lists are sorted), stopping at 2.
int shared_large(const ClusterGraph& g, std::uint32_t a, std::uint32_t b) {
  const auto& na = g.neighbours[a];
  const auto& nb = g.neighbours[b];
  int shared = 0;
  for (std::size_t i = 0, j = 0; i < na.size() && j < nb.size();) {
    if (na[i] < nb[j]) { ++i; continue; }
    if (nb[j] < na[i]) { ++j; continue; }
    if (g.large[na[i]] && ++shared == 2) return shared;
    ++i, ++j;
  }
  return shared;
}

}  // namespace

double largest_small_edge(const ClusterGraph& g) {
  double d = 0.0;
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    if (g.large[v]) continue;
    for (std::uint32_t w : g.neighbours[v])
      if (v < w && !g.large[w]) d = std::max(d, (g.position[v] - g.position[w]).norm());
  }
  return d;
}

ClusterGraph extend_graph(const ClusterGraph& all) {
  ClusterGraph out = all;
  const double D = largest_small_edge(all);
  if (D <= 0.0) return out;

  SmallCloud cloud{&all, {}};
  for (std::uint32_t v = 0; v < all.vertex_count(); ++v)
    if (!all.large[v]) cloud.ids.push_back(v);
  SmallTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));

  std::vector<std::pair<std::uint32_t, double>> found;
  const nanoflann::SearchParams unsorted(32, 0.0f, false);
  for (std::uint32_t v : cloud.ids) {
    found.clear();
    const Vec3& p = all.position[v];
    tree.radiusSearch(p.data(), D * D, found, unsorted);
    for (const auto& [k, d2] : found) {
      const std::uint32_t w = cloud.ids[k];
      // Each pair once (v < w); the distance test again in double, strict, as the rule says.
      if (w <= v || all.has_edge(v, w)) continue;
      if ((all.position[w] - p).norm() >= D) continue;
      if (shared_large(all, v, w) >= 2) out.add_edge(v, w);
    }
  }
  return out;
}

}  // namespace sharplines
