#include "sharplines/eval.hpp"

#include "eval/eval_fixtures.hpp"
#include "sharplines/error.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

namespace sharplines {
namespace {

using test::add_polyline;
using test::add_square;
using test::cube_edges;

TEST(GraphStats, SquareLoopIsOneCycleWithoutEndpoints) {
  Curves c;
  add_square(c, 1.0, 0.0);
  const GraphStats s = graph_stats(c);
  EXPECT_EQ(s.vertices, 4u);
  EXPECT_EQ(s.edges, 4u);
  EXPECT_EQ(s.endpoints, 0u);
  EXPECT_EQ(s.junctions, 0u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.cycles, 1u);
}

TEST(GraphStats, SquareAsSeparateSidesMergesCoincidentCorners) {
  Curves c;
  const Vec3 corner[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int i = 0; i < 4; ++i) add_polyline(c, corner[i], corner[(i + 1) % 4], 3);
  const GraphStats s = graph_stats(c);
  EXPECT_EQ(s.vertices, 12u);
  EXPECT_EQ(s.edges, 12u);
  EXPECT_EQ(s.endpoints, 0u);
  EXPECT_EQ(s.junctions, 0u);
  EXPECT_EQ(s.cycles, 1u);
}

TEST(GraphStats, PathHasTwoEndpointsAndNoCycle) {
  Curves c;
  add_polyline(c, Vec3(0, 0, 0), Vec3(1, 2, 3), 5);
  const GraphStats s = graph_stats(c);
  EXPECT_EQ(s.vertices, 6u);
  EXPECT_EQ(s.edges, 5u);
  EXPECT_EQ(s.endpoints, 2u);
  EXPECT_EQ(s.junctions, 0u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.cycles, 0u);
}

TEST(GraphStats, HandBuiltCubeHasEightJunctionsAndFiveCycles) {
  const GraphStats s = graph_stats(cube_edges(4));
  EXPECT_EQ(s.vertices, 8u + 12u * 3u);
  EXPECT_EQ(s.edges, 48u);
  EXPECT_EQ(s.junctions, 8u);
  EXPECT_EQ(s.endpoints, 0u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.cycles, 5u);
}

TEST(GraphStats, SyntheticCubeGroundTruthHasEightJunctionsAndFiveCycles) {
  const GraphStats s = graph_stats(generate_shape("cube").ground_truth);
  EXPECT_EQ(s.junctions, 8u);
  EXPECT_EQ(s.endpoints, 0u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.cycles, 5u);
}

TEST(GraphStats, DuplicateEdgesCountOnce) {
  Curves c;
  add_polyline(c, Vec3(0, 0, 0), Vec3(2, 0, 0), 2);
  add_polyline(c, Vec3(2, 0, 0), Vec3(1, 0, 0), 1);  // the second edge again, reversed
  const GraphStats s = graph_stats(c);
  EXPECT_EQ(s.vertices, 3u);
  EXPECT_EQ(s.edges, 2u);
  EXPECT_EQ(s.endpoints, 2u);
  EXPECT_EQ(s.cycles, 0u);
}

TEST(GraphStats, ClosedCurveOfTwoVerticesHasNoExtraEdge) {
  Curves c;
  add_polyline(c, Vec3(0, 0, 0), Vec3(1, 0, 0), 1);
  c.curves.back().closed = true;
  const GraphStats s = graph_stats(c);
  EXPECT_EQ(s.edges, 1u);
  EXPECT_EQ(s.cycles, 0u);
}

TEST(GraphStats, ThetaGraphHasTwoJunctionsAndTwoCycles) {
  Curves c;
  add_polyline(c, Vec3(0, 0, 0), Vec3(1, 0, 0), 2);
  add_polyline(c, Vec3(0, 0, 0), Vec3(1, 0, 0), 1);
  c.positions.emplace_back(0.5, 1, 0);
  Curve arc;
  arc.vertices = {c.curves[0].vertices.front(), std::uint32_t(c.positions.size() - 1), c.curves[0].vertices.back()};
  c.curves.push_back(arc);
  const GraphStats s = graph_stats(c);
  EXPECT_EQ(s.vertices, 4u);
  EXPECT_EQ(s.edges, 5u);
  EXPECT_EQ(s.junctions, 2u);
  EXPECT_EQ(s.endpoints, 0u);
  EXPECT_EQ(s.cycles, 2u);
}

TEST(GraphStats, CountsComponentsIsolatedVerticesAndZeroLengthEdges) {
  Curves c;
  add_square(c, 1.0, 0.0);
  add_square(c, 1.0, 5.0);
  c.positions.emplace_back(9, 9, 9);
  c.positions.emplace_back(9, 9, 9);
  c.curves.push_back({{std::uint32_t(c.positions.size() - 2), std::uint32_t(c.positions.size() - 1)}, false,
                      CurveKind::sharp});  // zero length: one isolated vertex
  c.positions.emplace_back(7, 7, 7);       // used by no curve: not counted
  const GraphStats s = graph_stats(c);
  EXPECT_EQ(s.vertices, 9u);
  EXPECT_EQ(s.edges, 8u);
  EXPECT_EQ(s.components, 3u);
  EXPECT_EQ(s.cycles, 2u);
  EXPECT_EQ(s.endpoints, 0u);
}

TEST(GraphStats, NegativeZeroMergesWithZero) {
  Curves c;
  c.positions = {{0.0, 0.0, 0.0}, {1, 0, 0}, {-0.0, 0.0, -0.0}, {0, 1, 0}};
  c.curves.push_back({{0, 1}, false, CurveKind::sharp});
  c.curves.push_back({{2, 3}, false, CurveKind::sharp});
  const GraphStats s = graph_stats(c);
  EXPECT_EQ(s.vertices, 3u);
  EXPECT_EQ(s.endpoints, 2u);
  EXPECT_EQ(s.components, 1u);
}

TEST(GraphStats, EmptyCurvesHaveNothing) {
  const GraphStats s = graph_stats(Curves{});
  EXPECT_EQ(s.vertices, 0u);
  EXPECT_EQ(s.components, 0u);
  EXPECT_EQ(s.cycles, 0u);
}

TEST(GraphStats, VertexIndexOutOfRangeIsAnInputError) {
  Curves c;
  c.positions = {{0, 0, 0}};
  c.curves.push_back({{0, 1}, false, CurveKind::sharp});
  EXPECT_THROW(graph_stats(c), InputError);
}

}  // namespace
}  // namespace sharplines
