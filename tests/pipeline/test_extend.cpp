#include "sharplines/extend.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace sharplines;

TEST(ExtendGraph, AddsExactlyOneEdgeAndRefusesTheOthers) {
  ClusterGraph g;
  for (int i = 0; i < 3; ++i) g.add_vertex(Vec3(10.0 * i, 10, 0), 100, true, i);  // large 0, 1, 2
  g.add_vertex(Vec3(0, 0, 0), 1, false, 3);
  g.add_vertex(Vec3(1, 0, 0), 1, false, 4);
  g.add_vertex(Vec3(0, 0.5, 0), 1, false, 5);
  g.add_vertex(Vec3(0, -0.5, 0), 1, false, 6);
  g.add_edge(3, 4);  // the only small-small edge: D = 1
  for (std::uint32_t s : {3u, 4u, 5u}) g.add_edge(s, 0), g.add_edge(s, 1);
  g.add_edge(6, 0), g.add_edge(6, 2);
  EXPECT_DOUBLE_EQ(largest_small_edge(g), 1.0);

  const ClusterGraph e = extend_graph(g);
  ASSERT_EQ(e.vertex_count(), g.vertex_count());
  EXPECT_EQ(e.edge_count(), g.edge_count() + 1);
  EXPECT_TRUE(e.has_edge(3, 5));   // shares 0 and 1, 0.5 apart
  EXPECT_FALSE(e.has_edge(4, 5));  // shares 0 and 1 but sqrt(1.25) > D apart
  EXPECT_FALSE(e.has_edge(3, 6));  // 0.5 apart but shares only cluster 0
  EXPECT_FALSE(e.has_edge(5, 6));  // exactly D apart (and one shared large)
}

TEST(ExtendGraph, WithoutSmallSmallEdgesNothingIsAdded) {
  ClusterGraph g;
  g.add_vertex(Vec3(0, 0, 0), 9, true);
  g.add_vertex(Vec3(1, 0, 0), 9, true);
  g.add_vertex(Vec3(0, 1, 0), 1, false);
  g.add_vertex(Vec3(0, 1.1, 0), 1, false);
  for (std::uint32_t s : {2u, 3u}) g.add_edge(s, 0), g.add_edge(s, 1);
  EXPECT_EQ(extend_graph(g).edge_count(), g.edge_count());
}

TEST(ExtendGraph, RandomGraphMatchesAllPairs) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  ClusterGraph g;
  const int large = 4, small = 300;
  for (int i = 0; i < large; ++i) g.add_vertex(Vec3(u(rng), u(rng), u(rng)), 50, true);
  for (int i = 0; i < small; ++i) g.add_vertex(Vec3(u(rng), u(rng), 0.1 * u(rng)), 1, false);
  for (std::uint32_t a = large; a < g.vertex_count(); ++a) {
    // One or two large neighbours each, and a few small-small edges between close vertices.
    g.add_edge(a, static_cast<std::uint32_t>(rng() % large));
    if (rng() % 10 < 7) g.add_edge(a, static_cast<std::uint32_t>(rng() % large));
    for (std::uint32_t b = a + 1; b < g.vertex_count(); ++b)
      if ((g.position[a] - g.position[b]).norm() < 1.5 && rng() % 10 == 0) g.add_edge(a, b);
  }
  const double D = largest_small_edge(g);
  ClusterGraph expect = g;
  for (std::uint32_t a = large; a < g.vertex_count(); ++a)
    for (std::uint32_t b = a + 1; b < g.vertex_count(); ++b) {
      if (g.has_edge(a, b) || (g.position[a] - g.position[b]).norm() >= D) continue;
      int shared = 0;
      for (std::uint32_t l = 0; l < large; ++l) shared += g.has_edge(a, l) && g.has_edge(b, l);
      if (shared >= 2) expect.add_edge(a, b);
    }
  const ClusterGraph e = extend_graph(g);
  EXPECT_GT(expect.edge_count(), g.edge_count());
  EXPECT_EQ(e.edges(), expect.edges());
}
