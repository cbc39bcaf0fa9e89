// The per-point view of step 1 that `segment` and `detect --labels` write.
#pragma once

#include "sharplines/io.hpp"
#include "sharplines/pipeline.hpp"

namespace sharplines::app {

// cluster id, small flag, normal, and a colour per cluster: large clusters in distinct
// bright hues (golden-ratio steps, so neighbouring ids differ), small ones dark grey; and
// the border flag when labels.border holds one per point (detect with border detection on).
PointAttributes segmentation_attributes(const PointLabels& labels);

// Orients a.normals (one per point of `cloud`, unoriented) consistently, as Hoppe et al.
// 1992: over the symmetric 8-nearest-neighbour graph, a minimum spanning tree by the weight
// 1 - |n_i . n_j| is grown (Prim, ties by index) from the lowest index of each connected
// part, each normal taking the side of its tree parent's; then a part whose sum of
// n . (p - centroid) is negative is turned over (for a closed surface that sum is 3 times
// the volume with outward normals: outward on closed parts). Single-threaded, and the
// neighbours break ties by index: the same whatever the thread count.
void orient_normals(const PointCloud& cloud, PointAttributes& a);

}  // namespace sharplines::app
