#include "sharplines/prune.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

using namespace sharplines;

namespace {

// Vertex i sits at (i, 0, 0), so a vertex of the result tells which input vertex it was.
std::uint32_t add(LineGraph& g) {
  return g.add_vertex(Vec3(static_cast<double>(g.vertex_count()), 0, 0), 1);
}

// Appends an arm of `length` new vertices hanging from `from`; returns its last vertex.
std::uint32_t arm(LineGraph& g, std::uint32_t from, int length) {
  for (int i = 0; i < length; ++i) {
    const std::uint32_t v = add(g);
    g.add_edge(from, v);
    from = v;
  }
  return from;
}

std::vector<int> origins(const LineGraph& g) {
  std::vector<int> out;
  for (const auto& p : g.position) out.push_back(static_cast<int>(p.x()));
  return out;
}

bool is_path(const LineGraph& g) {
  std::size_t ends = 0;
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    if (g.degree(v) > 2) return false;
    ends += g.degree(v) == 1;
  }
  return ends == 2 && g.edge_count() + 1 == g.vertex_count();
}

// The rule written out directly: depths and sizes by search on the current graph.
LineGraph naive_prune(const LineGraph& g, int d_max) {
  const std::size_t n = g.vertex_count();
  std::vector<std::uint8_t> alive(n, 1);
  auto walk = [&](std::uint32_t p, std::uint32_t q, bool remove, std::size_t& size) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{q, 0}};
    std::vector<std::uint32_t> from{p};
    std::uint32_t deepest = 0;
    size = 0;
    while (!stack.empty()) {
      auto [v, d] = stack.back();
      const std::uint32_t pv = from.back();
      stack.pop_back(), from.pop_back();
      ++size;
      deepest = std::max(deepest, d + 1);
      for (std::uint32_t w : g.neighbours[v])
        if (alive[w] && w != pv) stack.push_back({w, d + 1}), from.push_back(v);
      if (remove) alive[v] = 0;
    }
    return deepest;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::uint32_t p = 0; p < n; ++p) {
      if (!alive[p]) continue;
      std::vector<std::uint32_t> nb;
      for (std::uint32_t q : g.neighbours[p]) if (alive[q]) nb.push_back(q);
      if (nb.size() <= 2) continue;
      std::vector<std::uint32_t> longs, shorts;
      std::vector<std::uint32_t> depth(n), size(n);
      for (std::uint32_t q : nb) {
        std::size_t s = 0;
        depth[q] = walk(p, q, false, s);
        size[q] = static_cast<std::uint32_t>(s);
        (depth[q] >= static_cast<std::uint32_t>(d_max) ? longs : shorts).push_back(q);
      }
      std::vector<std::uint32_t> remove;
      if (longs.size() >= 2) remove = shorts;
      if (longs.size() == 1 && shorts.size() >= 2) {
        std::uint32_t keep = shorts[0];
        for (std::uint32_t q : shorts)
          if (depth[q] > depth[keep] || (depth[q] == depth[keep] && size[q] > size[keep])) keep = q;
        for (std::uint32_t q : shorts) if (q != keep) remove.push_back(q);
      }
      for (std::uint32_t q : remove) {
        std::size_t s = 0;
        walk(p, q, true, s);
        changed = true;
      }
    }
  }
  return g.induced(alive);
}

}  // namespace

TEST(PruneBranches, KeepsDeepestShortBranchWhenOnlyOneIsLong) {
  LineGraph g;
  const std::uint32_t c = add(g);
  arm(g, c, 5);  // long: vertices 1..5
  arm(g, c, 2);  // short, depth 2: vertices 6, 7
  arm(g, c, 1);  // short, depth 1: vertex 8
  const LineGraph p = prune_branches(g, 5);
  EXPECT_EQ(origins(p), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_TRUE(is_path(p));
}

TEST(PruneBranches, RemovesShortBranchBetweenTwoLongOnes) {
  LineGraph g;
  const std::uint32_t c = add(g);
  arm(g, c, 5);  // 1..5
  arm(g, c, 3);  // 6..8, removed
  arm(g, c, 6);  // 9..14
  const LineGraph p = prune_branches(g, 5);
  EXPECT_EQ(origins(p), (std::vector<int>{0, 1, 2, 3, 4, 5, 9, 10, 11, 12, 13, 14}));
  EXPECT_TRUE(is_path(p));
}

TEST(PruneBranches, TiesGoToTheLargerBranchThenTheLowerId) {
  LineGraph g;
  const std::uint32_t c = add(g);      // 0, visited first
  arm(g, c, 5);                        // 1..5 long
  arm(g, c, 2);                        // 6, 7: depth 2, 2 vertices
  const std::uint32_t b1 = arm(g, c, 1);  // 8: with 9 and 10 below it, depth 2, 3 vertices
  arm(g, b1, 1);                       // 9
  arm(g, b1, 1);                       // 10
  // At 0 the larger of the two depth-2 branches (8) wins; at 8, 9 and 10 tie: 9 stays.
  const LineGraph p = prune_branches(g, 5);
  EXPECT_EQ(origins(p), (std::vector<int>{0, 1, 2, 3, 4, 5, 8, 9}));
  EXPECT_TRUE(is_path(p));
}

TEST(PruneBranches, PathIsUnchanged) {
  LineGraph g;
  arm(g, add(g), 9);
  const LineGraph p = prune_branches(g, 5);
  EXPECT_EQ(p.edges(), g.edges());
  EXPECT_EQ(p.position, g.position);
}

TEST(PruneBranches, CombLosesItsTeeth) {
  LineGraph g;
  std::vector<std::uint32_t> spine{add(g)};
  for (int i = 1; i < 12; ++i) spine.push_back(arm(g, spine.back(), 1));  // 0..11
  for (int i = 3; i <= 8; ++i) arm(g, spine[static_cast<std::size_t>(i)], 1);  // teeth 12..17
  const LineGraph p = prune_branches(g, 5);
  EXPECT_EQ(p.vertex_count(), 12u);
  EXPECT_TRUE(is_path(p));
  EXPECT_EQ(origins(p), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}));
}

TEST(PruneBranches, ToothDeeperThanTheSpineEndReplacesIt) {
  LineGraph g;
  std::vector<std::uint32_t> spine{add(g)};
  for (int i = 1; i < 12; ++i) spine.push_back(arm(g, spine.back(), 1));  // 0..11
  arm(g, spine[1], 2);  // 12, 13: at vertex 1, depth 2 beats the spine's end (vertex 0, depth 1)
  const LineGraph p = prune_branches(g, 5);
  EXPECT_EQ(origins(p), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}));
  EXPECT_TRUE(is_path(p));
}

TEST(PruneBranches, RejectsCyclesAndBadDepth) {
  LineGraph g;
  for (int i = 0; i < 3; ++i) add(g);
  g.add_edge(0, 1), g.add_edge(1, 2), g.add_edge(2, 0);
  EXPECT_THROW(prune_branches(g, 5), std::invalid_argument);
  EXPECT_THROW(prune_branches(LineGraph{}, 0), std::invalid_argument);
}

TEST(PruneBranches, RandomForestsMatchTheRuleWrittenOut) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    LineGraph g;
    const int n = 150 + static_cast<int>(rng() % 150);
    for (int i = 0; i < n; ++i) {
      const std::uint32_t v = add(g);
      // Mostly line-like growth (attach to a recent vertex), sometimes a new tree.
      if (i > 0 && rng() % 20 != 0) g.add_edge(v, static_cast<std::uint32_t>(i - 1 - static_cast<int>(rng() % std::min(i, 4))));
    }
    // Shuffle ids so that visiting order is not the growth order.
    std::vector<std::uint32_t> perm(g.vertex_count());
    for (std::uint32_t i = 0; i < perm.size(); ++i) perm[i] = i;
    std::shuffle(perm.begin(), perm.end(), rng);
    LineGraph h;
    for (std::uint32_t i = 0; i < perm.size(); ++i) h.add_vertex(g.position[perm[i]], 1);
    std::vector<std::uint32_t> inv(perm.size());
    for (std::uint32_t i = 0; i < perm.size(); ++i) inv[perm[i]] = i;
    for (auto [a, b] : g.edges()) h.add_edge(inv[a], inv[b]);
    for (int d_max : {2, 3, 5}) {
      const LineGraph got = prune_branches(h, d_max), want = naive_prune(h, d_max);
      ASSERT_EQ(got.position, want.position) << "seed " << seed << " d_max " << d_max;
      ASSERT_EQ(got.edges(), want.edges()) << "seed " << seed << " d_max " << d_max;
    }
  }
}
