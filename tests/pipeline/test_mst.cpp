#include "sharplines/mst.hpp"

#include <gtest/gtest.h>

using namespace sharplines;

namespace {

using EdgeList = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// A unit square of small clusters 0-3 with a diagonal, small 4 hanging off 1, a large
// cluster 5 in the middle of the square touching 0, 2 and 4, and small 6 reachable only
// through the large cluster.
ClusterGraph square_with_large_centre() {
  ClusterGraph g;
  g.add_vertex(Vec3(0, 0, 0), 1, false, 0);
  g.add_vertex(Vec3(1, 0, 0), 1, false, 1);
  g.add_vertex(Vec3(1, 1, 0), 1, false, 2);
  g.add_vertex(Vec3(0, 1, 0), 1, false, 3);
  g.add_vertex(Vec3(3, 0, 0), 1, false, 4);
  g.add_vertex(Vec3(0.5, 0.5, 0), 40, true, 5);
  g.add_vertex(Vec3(10, 0, 0), 2, false, 6);
  for (auto [a, b] : EdgeList{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}, {1, 4}, {5, 0}, {5, 2}, {5, 4}, {5, 6}})
    g.add_edge(a, b);
  return g;
}

}  // namespace

TEST(MstForest, ExactTreeWithTiesBrokenByIdsAndLargeDropped) {
  const ClusterGraph f = mst_forest(square_with_large_centre());
  // The four unit edges tie: (0,1), (0,3), (1,2) are taken, (2,3) closes a cycle. The large
  // centre is nearer than 1 to the square, but its edges weigh more than any small one.
  ASSERT_EQ(f.vertex_count(), 6u);
  EXPECT_EQ(f.edges(), (EdgeList{{0, 1}, {0, 3}, {1, 2}, {1, 4}}));
  EXPECT_EQ(f.cluster, (std::vector<std::int32_t>{0, 1, 2, 3, 4, 6}));
  EXPECT_EQ(f.degree(5), 0u);  // old 6: only the large cluster linked it
  for (auto l : f.large) EXPECT_EQ(l, 0);
}

TEST(MstForest, ShorterEdgeWinsOverTies) {
  ClusterGraph g = square_with_large_centre();
  g.position[3] = Vec3(0, 0.9, 0);  // (0,3) now 0.9, (2,3) about 1.005: (1,2) and (0,1) remain
  const ClusterGraph f = mst_forest(g);
  EXPECT_EQ(f.edges(), (EdgeList{{0, 1}, {0, 3}, {1, 2}, {1, 4}}));
  g.position[3] = Vec3(0.9, 1, 0);  // (2,3) 0.1, (0,3) about 1.345: (0,3) is dropped
  EXPECT_EQ(mst_forest(g).edges(), (EdgeList{{0, 1}, {1, 2}, {1, 4}, {2, 3}}));
}

TEST(MstForest, ForestOfSeveralComponentsIsSpanning) {
  ClusterGraph g;
  for (int i = 0; i < 8; ++i) g.add_vertex(Vec3(i, (i * 37) % 5, 0), 1, false, i);
  for (auto [a, b] : EdgeList{{0, 1}, {1, 2}, {0, 2}, {3, 4}, {4, 5}, {5, 3}, {5, 6}, {3, 6}}) g.add_edge(a, b);
  const ClusterGraph f = mst_forest(g);
  EXPECT_EQ(f.vertex_count(), 8u);
  EXPECT_EQ(f.edge_count(), 2u + 3u);  // components {0,1,2}, {3,4,5,6}, {7}
  EXPECT_EQ(mst_forest(g).edges(), f.edges());
}
