// Step 1.1 of the method: the k nearest neighbours of every point (the point itself
// excluded), from a nanoflann KD-tree over the float working coordinates.
//
// Ties are broken by index: the result is the k smallest (squared distance, index) pairs,
// in that order, whatever the tree's visiting order. Perfect grids have many equal
// distances, and the rings built from the neighbours must not depend on the tree.
#pragma once

#include "sharplines/types.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace sharplines {

// A KD-tree over a set of points, queried one point at a time (the fused step 1 keeps no
// neighbour lists). The points must outlive the tree and not move.
class NeighbourSearch {
 public:
  explicit NeighbourSearch(std::span<const Eigen::Vector3f> points);
  ~NeighbourSearch();
  NeighbourSearch(const NeighbourSearch&) = delete;
  NeighbourSearch& operator=(const NeighbourSearch&) = delete;

  // The k nearest neighbours of points[i], i excluded, by increasing (squared distance,
  // index). Writes min(k, N-1) entries to index[] and dist2[] (each of room k) and
  // returns that count. Thread-safe (const).
  int query(std::uint32_t i, int k, std::uint32_t* index, float* dist2) const;

  // The same for an arbitrary position (no point excluded).
  int query(const Eigen::Vector3f& position, int k, std::uint32_t* index, float* dist2) const;

  std::size_t size() const { return points_.size(); }

 private:
  friend Adjacency k_nearest_neighbours(std::span<const Eigen::Vector3f> points, int k);
  // query(i, ...), faster when `previous` is a nearby point whose k-th neighbour distance
  // (squared) is known: that bounds the answer's distances before the search starts.
  int query_near(std::uint32_t i, int k, std::uint32_t previous, float previous_kth_dist2, std::uint32_t* index,
                 float* dist2) const;
  struct Tree;
  std::span<const Eigen::Vector3f> points_;
  std::unique_ptr<Tree> tree_;
};

// Inputs:  points  N points
//          k       neighbours per point (>= 1)
// Output:  CSR lists: the min(k, N-1) nearest neighbours of each point, by increasing
//          (distance, index). Fastest when nearby points have nearby indices (each search
//          is bounded by the previous point's answer). The pipeline's step 1 queries point by
//          point instead and keeps no lists.
Adjacency k_nearest_neighbours(std::span<const Eigen::Vector3f> points, int k);

}  // namespace sharplines
