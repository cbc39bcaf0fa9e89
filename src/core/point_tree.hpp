// A k-d tree over 3D positions (nanoflann), for every part that searches points by distance:
// the spacing estimate (core), line vertices in the graph stages (close, border lines,
// joining the border), curve facts (render). Internal (src/).
#pragma once

#include "sharplines/types.hpp"

#include <nanoflann.hpp>

#include <cstddef>
#include <cstdint>
#include <span>

namespace sharplines {

struct PointsAdaptor {  // nanoflann's adaptor over positions (ClusterGraph::position, a cloud, ...)
  std::span<const Vec3> pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<Eigen::Index>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using PointTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
                                                      PointsAdaptor, 3, std::uint32_t>;

}  // namespace sharplines
