// A k-d tree over positions (nanoflann): a graph's vertex positions or a plain point set, for
// the stages that search by distance (close, border lines, joining the border).
#pragma once

#include "sharplines/types.hpp"

#include <nanoflann.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sharplines {

struct VertexCloud {  // nanoflann adaptor over positions (ClusterGraph::position, or any)
  const std::vector<Vec3>* position;
  std::size_t kdtree_get_point_count() const { return position->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*position)[i][static_cast<Eigen::Index>(dim)]; }
  template <class BBox> bool kdtree_get_bbox(BBox&) const { return false; }
};
using VertexTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, VertexCloud>,
                                                       VertexCloud, 3, std::uint32_t>;

}  // namespace sharplines
