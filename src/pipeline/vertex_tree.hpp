// A k-d tree over the vertex positions of a ClusterGraph (nanoflann), for the stages that
// search vertices by distance (close, border).
#pragma once

#include "sharplines/graph.hpp"

#include <nanoflann.hpp>

#include <cstddef>
#include <cstdint>

namespace sharplines {

struct VertexCloud {  // nanoflann adaptor over the vertex positions
  const ClusterGraph* g;
  std::size_t kdtree_get_point_count() const { return g->vertex_count(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return g->position[i][static_cast<Eigen::Index>(dim)]; }
  template <class BBox> bool kdtree_get_bbox(BBox&) const { return false; }
};
using VertexTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, VertexCloud>,
                                                       VertexCloud, 3, std::uint32_t>;

}  // namespace sharplines
