// k nearest neighbours of points in Morton order, from the cells of the Morton grid instead
// of a tree. The points of one grid cell are one contiguous run of the sorted points, and
// consecutive points mostly share a cell, so the candidates of a whole cell (the points of
// the 3 x 3 x 3 cells around it) are gathered once and every point of the cell picks its k
// nearest among them: no tree walk per query. A point whose k-th candidate is not provably
// nearer than every point outside the 27 cells (sparse parts) looks in the 125 around; if
// that is not enough either (stray points), it asks a KD-tree (NeighbourSearch, built on
// first need). The answer is exactly NeighbourSearch::query's:
// the k smallest (squared distance, index) pairs, the distance summed in float as nanoflann
// does. Internal to src/pipeline.
#pragma once

#include "sharplines/neighbours.hpp"

#include "pipeline/spatial_order.hpp"

#include <Eigen/Core>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <utility>
#include <vector>

namespace sharplines::detail {

class CellNeighbours {
 public:
  // Per-thread state: the candidates of the cell last queried.
  struct Scratch {
    std::uint64_t cell = ~std::uint64_t{0};
    double bound_lo[3] = {0, 0, 0}, bound_hi[3] = {0, 0, 0};  // the gathered cells' box
    std::vector<float> x, y, z, d2;  // candidates' coordinates (apart: the distances vectorise)
    std::vector<std::uint32_t> index;
    std::vector<std::uint64_t> top;  // the k best so far, as (d2 bits, index) keys
    std::vector<std::uint32_t> near;  // the candidates within the bound, in candidate order
    // The last query answered with this scratch and its k-th distance: by the triangle
    // inequality, the next query's k nearest lie within that distance plus the step.
    std::uint32_t last = ~std::uint32_t{0};
    double last_kth = 0.0;
    // The 5 x 5 x 5 cells around, for the points the 27 cannot settle (kept apart: the 27
    // stay), made when first needed.
    std::unique_ptr<Scratch> wide;
  };

  // points: in Morton order of their own grid (MortonRanges(points).valid()); else every
  // query goes to the tree. k >= 1.
  CellNeighbours(std::span<const Eigen::Vector3f> points, int k);
  ~CellNeighbours();
  CellNeighbours(const CellNeighbours&) = delete;
  CellNeighbours& operator=(const CellNeighbours&) = delete;

  // As NeighbourSearch::query(i, k, ...): min(k, N-1) entries, by increasing (d2, index).
  int query(std::uint32_t i, std::uint32_t* index, float* dist2, Scratch& scratch) const;

  int level() const { return level_; }  // cell side: 2^level grid steps (-1: no cells)
  // Queries answered by the tree so far (for tests and tuning).
  std::size_t tree_queries() const { return tree_queries_.load(std::memory_order_relaxed); }

 private:
  void gather(std::uint64_t cell, const std::uint32_t c[3], int reach, Scratch& s) const;
  int select(std::uint32_t i, int want, float bound2, std::uint32_t* index, float* dist2, Scratch& s) const;
  std::size_t cell_start(std::uint64_t key) const;
  const NeighbourSearch& tree() const;

  std::span<const Eigen::Vector3f> p_;
  int k_;
  MortonGrid grid_;
  int level_ = -1;
  // The occupied cells, in Morton order (their keys increase), and where each starts.
  std::vector<std::uint64_t> cell_key_;
  std::vector<std::uint32_t> cell_begin_;  // one more than cells: the end
  mutable std::once_flag tree_once_;
  mutable std::unique_ptr<NeighbourSearch> tree_;
  mutable std::atomic<std::size_t> tree_queries_{0};
};

}  // namespace sharplines::detail
