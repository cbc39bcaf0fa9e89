#include "sharplines/close.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

using namespace sharplines;

namespace {

// The 40 unit steps around the square [0,10]^2, counter-clockwise from the origin.
std::vector<Vec3> square_ring() {
  std::vector<Vec3> pts;
  for (int i = 0; i < 10; ++i) pts.emplace_back(i, 0, 0);
  for (int i = 0; i < 10; ++i) pts.emplace_back(10, i, 0);
  for (int i = 0; i < 10; ++i) pts.emplace_back(10 - i, 10, 0);
  for (int i = 0; i < 10; ++i) pts.emplace_back(0, 10 - i, 0);
  return pts;
}

// A polyline through pts (appended to g); closed adds the last-first edge.
std::uint32_t polyline(LineGraph& g, const std::vector<Vec3>& pts, bool closed) {
  const auto first = static_cast<std::uint32_t>(g.vertex_count());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::uint32_t v = g.add_vertex(pts[i], 1);
    if (i > 0) g.add_edge(v - 1, v);
  }
  if (closed) g.add_edge(first, static_cast<std::uint32_t>(g.vertex_count() - 1));
  return first;
}

std::size_t min_degree(const LineGraph& g) {
  std::size_t m = ~std::size_t{0};
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) m = std::min(m, g.degree(v));
  return m;
}

// A C shape of 8 vertices whose two ends are 1 apart, with 7 edges between them.
std::vector<Vec3> c_shape(double x0) {
  return {{x0, 0, 0}, {x0 + 1, 0, 0}, {x0 + 2, 0, 0}, {x0 + 2, 1, 0},
          {x0 + 2, 2, 0}, {x0 + 1, 2, 0}, {x0, 2, 0}, {x0, 1, 0}};
}

}  // namespace

TEST(CloseLines, JoinsTheTwoEndsOfAGap) {
  LineGraph g;
  polyline(g, square_ring(), false);  // the last step, (0,1)-(0,0), is missing
  CloseStats st;
  const LineGraph c = close_lines(g, {4, 5}, 1.0, &st);
  ASSERT_EQ(c.vertex_count(), 40u);
  EXPECT_EQ(c.edge_count(), 40u);
  EXPECT_TRUE(c.has_edge(0, 39));
  EXPECT_EQ(min_degree(c), 2u);
  EXPECT_EQ(st.joined_endpoints, 1u);
  EXPECT_EQ(st.joined_lines, 0u);
  EXPECT_EQ(st.open_endpoints, 0u);
  EXPECT_EQ(st.removed_vertices, 0u);
}

TEST(CloseLines, JoinsAnEndToALineWhenNoEndIsNear) {
  LineGraph g;
  polyline(g, square_ring(), true);  // 0..39
  std::vector<Vec3> bar;
  for (int y = 1; y <= 9; ++y) bar.emplace_back(5, y, 0);
  polyline(g, bar, false);  // 40..48, ends 1 away from (5,0) = 5 and (5,10) = 25
  CloseStats st;
  const LineGraph c = close_lines(g, {3, 2}, 1.0, &st);
  ASSERT_EQ(c.vertex_count(), 49u);
  EXPECT_EQ(c.edge_count(), 40u + 8u + 2u);
  EXPECT_TRUE(c.has_edge(40, 5));
  EXPECT_TRUE(c.has_edge(48, 25));
  EXPECT_EQ(st.joined_endpoints, 0u);
  EXPECT_EQ(st.joined_lines, 2u);
  EXPECT_EQ(min_degree(c), 2u);
}

TEST(CloseLines, RefusesAShortCycleAndThenPrunesTheLine) {
  LineGraph g;
  polyline(g, c_shape(0), false);
  CloseStats st;
  const LineGraph refused = close_lines(g, {3, 7}, 1.0, &st);  // the path has 7 edges: <= d
  EXPECT_EQ(refused.vertex_count(), 0u);
  EXPECT_EQ(st.open_endpoints, 2u);
  EXPECT_EQ(st.removed_vertices, 8u);
  EXPECT_DOUBLE_EQ(st.removed_length, 7.0);

  const LineGraph joined = close_lines(g, {3, 6}, 1.0, &st);  // 7 > d: a cycle of 8
  EXPECT_EQ(joined.vertex_count(), 8u);
  EXPECT_EQ(joined.edge_count(), 8u);
  EXPECT_TRUE(joined.has_edge(0, 7));
}

TEST(CloseLines, NoFallBackFromEndpointToLine) {
  LineGraph g;
  polyline(g, c_shape(0), false);  // 0..7; ends (0,0) and (0,1)
  std::vector<Vec3> ring;
  for (int i = 0; i < 12; ++i) {
    const double a = 2.0 * 3.141592653589793 * i / 12;
    ring.emplace_back(-3.5 + 2.0 * std::cos(a), 0.5 + 2.0 * std::sin(a), 0);
  }
  polyline(g, ring, true);  // 8..19; vertex 8 at (-1.5, 0.5), 1.58 from both ends
  // Each end sees the other end first (refused: 7 edges <= d) and must not take the ring.
  const LineGraph c = close_lines(g, {3, 10});
  EXPECT_EQ(c.vertex_count(), 12u);
  EXPECT_EQ(c.edge_count(), 12u);
  // With the C too far for a refused endpoint to be in N, case 2 joins the ring.
  LineGraph h;
  polyline(h, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 0, 0}}, false);
  polyline(h, ring, true);
  CloseStats st;
  const LineGraph d = close_lines(h, {2, 3}, 1.0, &st);
  EXPECT_EQ(st.joined_lines, 1u);  // (0,0) joins the ring; (5,0) stays open and is pruned
  EXPECT_EQ(d.vertex_count(), 12u);
}

TEST(CloseLines, KeepsLongOpenLinesOnRequest) {
  LineGraph g;
  polyline(g, square_ring(), true);
  std::vector<Vec3> tail;
  for (int i = 1; i <= 9; ++i) tail.emplace_back(10 + 3 * i, 0, 0);  // 3 apart, never joined
  const std::uint32_t t0 = polyline(g, tail, false);
  g.add_edge(10, t0);  // hangs from (10,0): length 3 + 8 * 3 = 27
  CloseParams p{2, 3};
  EXPECT_EQ(close_lines(g, p).vertex_count(), 40u);
  p.keep_open_lines = true;
  p.min_open_length = 27.0;
  CloseStats st;
  EXPECT_EQ(close_lines(g, p, 1.0, &st).vertex_count(), 49u);
  EXPECT_EQ(st.kept_open_pieces, 1u);
  p.min_open_length = 27.5;
  EXPECT_EQ(close_lines(g, p, 1.0, &st).vertex_count(), 40u);
  EXPECT_DOUBLE_EQ(st.removed_length, 27.0);
}

TEST(CloseLines, LongOpenLinesStayByDefaultUnlessClosedOnly) {
  LineGraph g;
  polyline(g, square_ring(), true);
  std::vector<Vec3> tail, spur;
  for (int i = 1; i <= 12; ++i) tail.emplace_back(10 + 3 * i, 0, 0);  // 3 apart, never joined
  const std::uint32_t t0 = polyline(g, tail, false);
  g.add_edge(10, t0);  // hangs from (10,0): length 36, above the default 30 mean edges
  for (int i = 1; i <= 4; ++i) spur.emplace_back(0, -3.0 * i, 0);
  const std::uint32_t s0 = polyline(g, spur, false);
  g.add_edge(0, s0);  // a spur from (0,0): length 12, below it
  const CloseParams p{2, 3};
  ASSERT_TRUE(p.keep_open_lines);
  ASSERT_EQ(p.min_open_length, 30.0);
  CloseStats st;
  EXPECT_EQ(close_lines(g, p, 1.0, &st).vertex_count(), 40u + 12u);  // the tail kept, the spur gone
  EXPECT_EQ(st.kept_open_pieces, 1u);
  EXPECT_DOUBLE_EQ(st.removed_length, 12.0);
  CloseParams strict = p;
  strict.closed_only = true;
  EXPECT_EQ(close_lines(g, strict, 1.0, &st).vertex_count(), 40u);
  EXPECT_EQ(st.kept_open_pieces, 0u);
}

TEST(CloseLines, RandomGraphsEndWithMinimumDegreeTwo) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  for (int round = 0; round < 10; ++round) {
    LineGraph g;
    for (int i = 0; i < 200; ++i) g.add_vertex(Vec3(u(rng), u(rng), 0), 1);
    for (int k = 0; k < 180; ++k) g.add_edge(static_cast<std::uint32_t>(rng() % 200), static_cast<std::uint32_t>(rng() % 200));
    CloseParams strict{8, 4};
    strict.closed_only = true;  // the paper's closing; by default long open pieces stay
    const LineGraph c = close_lines(g, strict);
    if (c.vertex_count() > 0) {
      EXPECT_GE(min_degree(c), 2u);
    }
  }
  EXPECT_THROW(close_lines(LineGraph{}, {0, 3}), std::invalid_argument);
}

TEST(AutomaticCloseParams, StraightLineOfUnitSteps) {
  LineGraph g;
  std::vector<Vec3> line;
  for (int i = 0; i < 100; ++i) line.emplace_back(i, 0, 0);
  polyline(g, line, false);
  // e = 1, R = 6: a middle vertex has 10 others strictly within 6.
  const CloseParams p = automatic_close_params(g, 5);
  EXPECT_EQ(p.n, 10);
  EXPECT_EQ(p.d, 15);
  const CloseParams q = automatic_close_params(g, 7);  // R = 8: 14 others, 2 d_max = 14
  EXPECT_EQ(q.n, 14);
  EXPECT_EQ(q.d, 21);
}

TEST(AutomaticCloseParams, TwoCloseLinesRaiseN) {
  LineGraph g;
  std::vector<Vec3> a, b;
  for (int i = 0; i < 100; ++i) a.emplace_back(i, 0, 0), b.emplace_back(i, 0.5, 0);
  polyline(g, a, false);
  polyline(g, b, false);
  // Within 6 of a middle vertex: 10 on its own line, 11 on the other (|dx| <= 5).
  const CloseParams p = automatic_close_params(g, 5);
  EXPECT_EQ(p.n, 21);
  EXPECT_EQ(p.d, 26);
  const CloseParams none = automatic_close_params(LineGraph{}, 5);
  EXPECT_EQ(none.n, 10);
  EXPECT_EQ(none.d, 15);
}

TEST(AutomaticCloseParams, NIsCappedAtEightDMax) {
  LineGraph g;
  for (int k = 0; k < 10; ++k) {
    std::vector<Vec3> line;
    for (int i = 0; i < 100; ++i) line.emplace_back(i, 0.1 * k, 0);
    polyline(g, line, false);
  }
  const CloseParams p = automatic_close_params(g, 5);  // b is about 10 + 9 * 11, capped
  EXPECT_EQ(p.n, 40);
  EXPECT_EQ(p.d, 45);
}
