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

// A border line running on into a sharp one through a vertex where a junction was (the
// sharpness check dropped its third line): cut there, each curve of its own kind, sharing the
// vertex; not cut where both sides are of one kind, nor at vertices not flagged.
TEST(ToCurves, ChainsAreCutAtFlaggedVerticesWhereTheKindChanges) {
  // An open chain 0-1-...-8: 1-3 border, 4 flagged, 5-7 sharp (ends 0 and 8 are ends).
  ClusterGraph g = graph(9, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 6}, {6, 7}, {7, 8}});
  for (std::uint32_t v : {1u, 2u, 3u}) g.kind[v] = CurveKind::border;
  std::vector<std::uint8_t> cut(9, 0);
  cut[4] = 1;
  const Curves uncut = to_curves(g, Vec3::Zero());
  ASSERT_EQ(uncut.curves.size(), 1u);
  const Curves c = to_curves(g, Vec3::Zero(), cut);
  ASSERT_EQ(c.curves.size(), 2u);
  EXPECT_EQ(c.curves[0].vertices, (Ids{0, 1, 2, 3, 4}));
  EXPECT_EQ(c.curves[0].kind, CurveKind::border);
  EXPECT_EQ(c.curves[1].vertices, (Ids{4, 5, 6, 7, 8}));
  EXPECT_EQ(c.curves[1].kind, CurveKind::sharp);
  // Flagged at 2 as well (inside the border run): the two border pieces are one curve again.
  cut[2] = 1;
  EXPECT_EQ(to_curves(g, Vec3::Zero(), cut).curves.size(), 2u);
  // One kind on both sides: no cut.
  for (std::uint32_t v : {1u, 2u, 3u}) g.kind[v] = CurveKind::sharp;
  EXPECT_EQ(to_curves(g, Vec3::Zero(), cut).curves.size(), 1u);
}

TEST(ToCurves, LoopsAreCutIntoOpenCurvesOfOneKind) {
  // A loop without a junction, 0..9: 0-4 border, 5-9 sharp, flagged at 2 (inside the border
  // run), 5 and 0 (where the kind changes).
  ClusterGraph g = graph(10, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 6}, {6, 7}, {7, 8}, {8, 9}, {9, 0}});
  for (std::uint32_t v : {0u, 1u, 2u, 3u, 4u}) g.kind[v] = CurveKind::border;
  std::vector<std::uint8_t> cut(10, 0);
  cut[2] = cut[5] = 1;
  cut[0] = 1;
  const Curves c = to_curves(g, Vec3::Zero(), cut);
  ASSERT_EQ(c.curves.size(), 2u);
  std::size_t border = 0;
  for (const Curve& curve : c.curves) {
    EXPECT_FALSE(curve.closed);
    border += curve.kind == CurveKind::border;
    // From one flagged vertex where the kind changes to the other.
    const std::uint32_t a = curve.vertices.front(), b = curve.vertices.back();
    EXPECT_TRUE((a == 0 && b == 5) || (a == 5 && b == 0)) << a << " " << b;
  }
  EXPECT_EQ(border, 1u);
  EXPECT_EQ(c.segment_count(), 10u);  // every edge once
  // A single flag, or flags on a loop of one kind: the closed loop as before.
  std::vector<std::uint8_t> one(10, 0);
  one[5] = 1;
  EXPECT_EQ(to_curves(g, Vec3::Zero(), one).curves.size(), 1u);
  EXPECT_TRUE(to_curves(g, Vec3::Zero(), one).curves[0].closed);
  for (std::uint32_t v = 0; v < 10; ++v) g.kind[v] = CurveKind::sharp;
  const Curves same = to_curves(g, Vec3::Zero(), cut);
  ASSERT_EQ(same.curves.size(), 1u);
  EXPECT_TRUE(same.curves[0].closed);
  // A loop through a junction (a figure eight's lobe) is cut the same way.
  ClusterGraph eight = graph(7, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {4, 5}, {5, 6}, {6, 0}});
  eight.kind[1] = eight.kind[2] = CurveKind::border;
  std::vector<std::uint8_t> at2(7, 0);
  at2[2] = 1;
  const Curves lobes = to_curves(eight, Vec3::Zero(), at2);
  ASSERT_EQ(lobes.curves.size(), 3u);
  EXPECT_EQ(lobes.curves[0].vertices, (Ids{0, 1, 2}));
  EXPECT_EQ(lobes.curves[0].kind, CurveKind::border);
  EXPECT_EQ(lobes.curves[1].vertices, (Ids{2, 3, 0}));
  EXPECT_EQ(lobes.curves[1].kind, CurveKind::sharp);
  EXPECT_TRUE(lobes.curves[2].closed);
}
