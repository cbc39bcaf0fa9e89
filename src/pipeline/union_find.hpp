// Connected components: a serial union-find for graphs (DisjointSets), and the parallel one
// over a point adjacency (component_roots). Internal (src/pipeline, src/eval).
#pragma once

#include "sharplines/types.hpp"

#include <atomic>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace sharplines::detail {

// Union by smaller root: a set's root is its smallest element, whatever the order of unions.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];  // path halving
    return x;
  }
  // Joins the sets of a and b; false when they were one already.
  bool unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    if (a < b) std::swap(a, b);
    parent_[a] = b;
    return true;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

// The components of the graph of the adjacent pairs (p, q) that `linked(p, q)` accepts,
// each pair tested once (p < q; the adjacency is symmetric). Returns, per point, the root
// of its component: its smallest index, so the result is the same whatever the threads.
// A lock-free union-find: a root is linked only by a compare-exchange that sees it still a
// root, and always under the smaller root (so no cycle, and the smallest index stays the
// root); path halving only ever points a node at one of its ancestors.
template <class Linked>
std::vector<std::uint32_t> component_roots(const Adjacency& adjacency, Linked&& linked) {
  const auto n = static_cast<std::int64_t>(adjacency.size());
  std::vector<std::uint32_t> parent(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(i);
  const auto at = [&](std::uint32_t x) { return std::atomic_ref<std::uint32_t>(parent[x]); };
  const auto find = [&](std::uint32_t x) {
    for (;;) {
      std::uint32_t up = at(x).load(std::memory_order_relaxed);
      if (up == x) return x;
      const std::uint32_t next = at(up).load(std::memory_order_relaxed);
      if (next != up) at(x).compare_exchange_weak(up, next, std::memory_order_relaxed);
      x = next;
    }
  };
#pragma omp parallel for schedule(dynamic, 4096)
  for (std::int64_t i = 0; i < n; ++i) {
    const auto p = static_cast<std::uint32_t>(i);
    for (std::uint32_t q : adjacency[p]) {
      if (q <= p || !linked(p, q)) continue;
      for (std::uint32_t a = find(p), b = find(q); a != b; a = find(a), b = find(b)) {
        if (a < b) std::swap(a, b);
        std::uint32_t expected = a;
        if (at(a).compare_exchange_strong(expected, b, std::memory_order_acq_rel)) break;
      }
    }
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    at(static_cast<std::uint32_t>(i)).store(find(static_cast<std::uint32_t>(i)), std::memory_order_relaxed);
  return parent;
}

}  // namespace sharplines::detail
