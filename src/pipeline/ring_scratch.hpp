// The forms of ring.hpp's functions that step 1 calls once per point: the same results, with
// every buffer reused from point to point (one scratch per thread), so no allocation per
// point. Internal to src/pipeline.
#pragma once

#include "sharplines/ring.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace sharplines {

struct RingScratch {
  std::vector<Eigen::Vector2d> q, w;
  std::vector<double> tol, r2;
  std::vector<std::uint32_t> order, sorted, hull, candidates, below;
  std::vector<std::uint8_t> state;
  std::vector<double> xs;
};

// delaunay_ring_of_origin (ring.hpp), its result in `ring`.
void delaunay_ring_of_origin(std::span<const Eigen::Vector2d> q, double tolerance, std::vector<std::uint32_t>& ring,
                             RingScratch& scratch);
// local_delaunay_ring (ring.hpp), its result in `ring`.
void local_delaunay_ring(const Eigen::Vector3f& p, std::span<const Eigen::Vector3f> neighbours, double tolerance,
                         std::vector<std::uint32_t>& ring, RingScratch& scratch);

}  // namespace sharplines
