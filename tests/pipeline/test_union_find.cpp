// The lock-free union-find behind region growing and the outliers' parts.
#include "pipeline/union_find.hpp"
#include "pipeline/thread_count.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace sharplines::detail {
namespace {

Adjacency symmetric_random_graph(std::uint32_t n, int edges_per_point, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::vector<std::uint32_t>> lists(n);
  for (std::uint32_t i = 0; i < n; ++i)
    for (int t = 0; t < edges_per_point; ++t) {
      const std::uint32_t j = rng() % n;
      if (j == i) continue;
      lists[i].push_back(j);
      lists[j].push_back(i);
    }
  Adjacency a;
  for (auto& l : lists) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    a.indices.insert(a.indices.end(), l.begin(), l.end());
    a.offsets.push_back(static_cast<std::uint32_t>(a.indices.size()));
  }
  return a;
}

// Components by a plain depth-first search, each named by its smallest index.
template <class Linked>
std::vector<std::uint32_t> reference_roots(const Adjacency& a, Linked linked) {
  const std::uint32_t n = static_cast<std::uint32_t>(a.size());
  std::vector<std::uint32_t> root(n, n), stack;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (root[s] != n) continue;
    root[s] = s;  // met in increasing order: s is the smallest of its component
    stack.assign(1, s);
    while (!stack.empty()) {
      const std::uint32_t p = stack.back();
      stack.pop_back();
      for (std::uint32_t q : a[p])
        if (root[q] == n && linked(std::min(p, q), std::max(p, q))) root[q] = s, stack.push_back(q);
    }
  }
  return root;
}

TEST(ComponentRoots, EveryPointAtTheSmallestIndexOfItsComponentForAnyThreadCount) {
  for (std::uint32_t n : {1u, 2u, 100u, 20000u})
    for (int degree : {1, 3}) {
      const Adjacency a = symmetric_random_graph(n, degree, n + static_cast<unsigned>(degree));
      // A link rule that is symmetric but not trivial: about half the pairs pass.
      const auto linked = [](std::uint32_t p, std::uint32_t q) { return ((p * 2654435761u) ^ (q * 40503u)) % 7 < 4; };
      const std::vector<std::uint32_t> expected = reference_roots(a, linked);
      for (int threads : {1, 2, 3, 5}) {
        const ThreadCount count(threads);
        EXPECT_EQ(component_roots(a, linked), expected) << n << " points, " << threads << " threads";
      }
    }
}

TEST(ComponentRoots, NoLinksLeaveEveryPointAloneAndAllLinksJoinAComponent) {
  const Adjacency a = symmetric_random_graph(500, 3, 9);
  const std::vector<std::uint32_t> alone = component_roots(a, [](std::uint32_t, std::uint32_t) { return false; });
  for (std::uint32_t i = 0; i < 500; ++i) EXPECT_EQ(alone[i], i);
  const std::vector<std::uint32_t> all = component_roots(a, [](std::uint32_t, std::uint32_t) { return true; });
  EXPECT_EQ(all, reference_roots(a, [](std::uint32_t, std::uint32_t) { return true; }));
}

}  // namespace
}  // namespace sharplines::detail
