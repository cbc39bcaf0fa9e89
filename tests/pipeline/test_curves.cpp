#include "sharplines/curves.hpp"

#include <gtest/gtest.h>

using namespace sharplines;

namespace {

using Ids = std::vector<std::uint32_t>;

ClusterGraph graph(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
                   CurveKind kind = CurveKind::sharp) {
  ClusterGraph g;
  for (std::size_t i = 0; i < n; ++i) g.add_vertex(Vec3(static_cast<double>(i), 0, 0), 1, false, -1, kind);
  for (auto [a, b] : edges) g.add_edge(a, b);
  return g;
}

}  // namespace

TEST(ToCurves, SquareLoopIsOneClosedCurve) {
  const Curves c = to_curves(graph(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}), Vec3(100, 0, 0));
  ASSERT_EQ(c.curves.size(), 1u);
  EXPECT_TRUE(c.curves[0].closed);
  EXPECT_EQ(c.curves[0].vertices, (Ids{0, 1, 2, 3}));
  EXPECT_EQ(c.curves[0].kind, CurveKind::sharp);
  ASSERT_EQ(c.positions.size(), 4u);
  EXPECT_EQ(c.positions[2], Vec3(102, 0, 0));
  EXPECT_EQ(c.segment_count(), 4u);
}

TEST(ToCurves, FigureEightIsTwoLoopsThroughOneJunction) {
  const Curves c = to_curves(graph(7, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {4, 5}, {5, 6}, {6, 0}}), Vec3::Zero());
  ASSERT_EQ(c.curves.size(), 2u);
  EXPECT_TRUE(c.curves[0].closed);
  EXPECT_TRUE(c.curves[1].closed);
  EXPECT_EQ(c.curves[0].vertices, (Ids{0, 1, 2, 3}));
  EXPECT_EQ(c.curves[1].vertices, (Ids{0, 4, 5, 6}));
}

TEST(ToCurves, ThetaIsThreeChainsBetweenTwoJunctions) {
  const Curves c = to_curves(graph(6, {{0, 2}, {2, 1}, {0, 3}, {3, 4}, {4, 1}, {0, 5}, {5, 1}}), Vec3::Zero());
  ASSERT_EQ(c.curves.size(), 3u);
  EXPECT_EQ(c.curves[0].vertices, (Ids{0, 2, 1}));
  EXPECT_EQ(c.curves[1].vertices, (Ids{0, 3, 4, 1}));
  EXPECT_EQ(c.curves[2].vertices, (Ids{0, 5, 1}));
  for (const auto& curve : c.curves) EXPECT_FALSE(curve.closed);
}

TEST(ToCurves, IsolatedVerticesAreDroppedAndKindFollowsTheVertices) {
  // 0 isolated; 1-2-3 a path of border vertices; 4-5-6 a triangle with two sharp vertices.
  ClusterGraph g = graph(7, {{1, 2}, {2, 3}, {4, 5}, {5, 6}, {6, 4}}, CurveKind::border);
  g.kind[4] = g.kind[5] = CurveKind::sharp;
  const Curves c = to_curves(g, Vec3::Zero());
  ASSERT_EQ(c.positions.size(), 6u);
  EXPECT_EQ(c.positions[0], Vec3(1, 0, 0));
  ASSERT_EQ(c.curves.size(), 2u);
  EXPECT_EQ(c.curves[0].vertices, (Ids{0, 1, 2}));
  EXPECT_FALSE(c.curves[0].closed);
  EXPECT_EQ(c.curves[0].kind, CurveKind::border);
  EXPECT_EQ(c.curves[1].vertices, (Ids{3, 4, 5}));
  EXPECT_TRUE(c.curves[1].closed);
  EXPECT_EQ(c.curves[1].kind, CurveKind::sharp);
}

TEST(ToCurves, KindIsTheMajorityOfTheVerticesBetweenJunctions) {
  // Theta between junctions 0 and 1 (both sharp): 0-2-3-4-1 border but for 3; 0-5-1 sharp;
  // 0-6-1 border. A triangle 7-8-9 with one sharp vertex of three stays border.
  ClusterGraph g = graph(10, {{0, 2}, {2, 3}, {3, 4}, {4, 1}, {0, 5}, {5, 1}, {0, 6}, {6, 1},
                              {7, 8}, {8, 9}, {9, 7}}, CurveKind::border);
  g.kind[0] = g.kind[1] = g.kind[3] = g.kind[5] = g.kind[8] = CurveKind::sharp;
  const Curves c = to_curves(g, Vec3::Zero());
  ASSERT_EQ(c.curves.size(), 4u);
  EXPECT_EQ(c.curves[0].vertices, (Ids{0, 2, 3, 4, 1}));
  EXPECT_EQ(c.curves[0].kind, CurveKind::border);
  EXPECT_EQ(c.curves[1].vertices, (Ids{0, 5, 1}));
  EXPECT_EQ(c.curves[1].kind, CurveKind::sharp);
  EXPECT_EQ(c.curves[2].vertices, (Ids{0, 6, 1}));
  EXPECT_EQ(c.curves[2].kind, CurveKind::border);
  EXPECT_EQ(c.curves[3].kind, CurveKind::border);
  // A curve of junctions only (the edges of a K4) is border only when both ends are.
  ClusterGraph k4 = graph(4, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}, CurveKind::border);
  for (const Curve& curve : to_curves(k4, Vec3::Zero()).curves) EXPECT_EQ(curve.kind, CurveKind::border);
  k4.kind[0] = CurveKind::sharp;
  std::size_t sharp = 0;
  for (const Curve& curve : to_curves(k4, Vec3::Zero()).curves) sharp += curve.kind == CurveKind::sharp;
  EXPECT_EQ(sharp, 3u);  // the three edges at vertex 0
}
