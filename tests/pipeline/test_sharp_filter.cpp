#include "sharplines/sharp_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace sharplines;

namespace {

// Two faces meeting along the x axis at `angle_deg` between their normals: face 0 the
// half-plane z = 0, y > 0; face 1 turned up about the axis by the angle. Points 1 apart; the
// points on the axis are small clusters of 4 (clusters 2, 3, ...), each touching both faces
// and its neighbours along the axis. The line: those small clusters as one open chain.
struct Crease {
  WorkingPoints points;
  Clustering clustering;
  ClusterGraph all;
  LineGraph line;
};

// merged: both faces one cluster (0), as where a crease fades out.
Crease crease(double angle_deg, int length = 40, bool merged = false) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  Crease c;
  const int small = length / 4;
  c.clustering.size.assign(2 + static_cast<std::size_t>(small), 0);
  const auto add = [&](const Vec3& x, int label) {
    c.points.p.push_back(x.cast<float>());
    c.clustering.label.push_back(label);
    ++c.clustering.size[static_cast<std::size_t>(label)];
  };
  for (int x = 0; x < length; ++x) {
    add(Vec3(x, 0, 0), 2 + x / 4);
    for (int t = 1; t <= 10; ++t) {
      add(Vec3(x, t, 0), 0);
      add(Vec3(x, -t * std::cos(a), t * std::sin(a)), merged ? 0 : 1);
    }
  }
  c.all.add_vertex(Vec3(length / 2.0, 5, 0), c.clustering.size[0], true, 0);
  c.all.add_vertex(Vec3(length / 2.0, -5 * std::cos(a), 5 * std::sin(a)), c.clustering.size[1], true, 1);
  for (int k = 0; k < small; ++k) {
    const std::uint32_t v = c.all.add_vertex(Vec3(4.0 * k + 1.5, 0, 0), 4, false, 2 + k);
    c.all.add_edge(v, 0);
    c.all.add_edge(v, 1);
    if (k > 0) c.all.add_edge(v, v - 1);
    const std::uint32_t w = c.line.add_vertex(c.all.position[v], 4, false, 2 + k);
    if (k > 0) c.line.add_edge(w, w - 1);
  }
  return c;
}

}  // namespace

TEST(SharpFilter, SideAnglesAreTheFacesAngle) {
  for (double angle : {15.0, 45.0, 90.0}) {
    SCOPED_TRACE(angle);
    const Crease c = crease(angle);
    const std::vector<double> sides = side_angles_deg(c.line, c.all, c.points, c.clustering, 3.0, 6);
    ASSERT_EQ(sides.size(), c.line.vertex_count());
    for (double s : sides) EXPECT_NEAR(s, angle, 1.0);
  }
}

// One face on both sides: split by the plane through the line's tangent.
TEST(SharpFilter, OneFaceOnBothSidesIsSplitAlongTheLine) {
  for (double angle : {15.0, 60.0}) {
    SCOPED_TRACE(angle);
    const Crease c = crease(angle, 40, true);
    const std::vector<double> sides = side_angles_deg(c.line, c.all, c.points, c.clustering, 3.0, 6);
    for (double s : sides) EXPECT_NEAR(s, angle, 1.0);
  }
}

TEST(SharpFilter, DropsLinesWhoseSidesMeetBelowTheAngle) {
  Params p;  // sharp.angle_deg 30 by default
  for (double angle : {10.0, 20.0, 40.0, 90.0}) {
    SCOPED_TRACE(angle);
    const Crease c = crease(angle);
    SharpFilterStats st;
    const LineGraph out = drop_shallow_lines(c.line, c.all, c.points, c.clustering, 1.0, p, &st);
    EXPECT_EQ(st.checked_pieces, 1u);
    if (angle < 30.0) {
      EXPECT_EQ(out.vertex_count(), 0u);
      EXPECT_EQ(st.dropped_pieces, 1u);
      EXPECT_EQ(st.dropped_vertices, c.line.vertex_count());
      EXPECT_NEAR(st.dropped_length, 36.0, 1e-9);  // 10 vertices 4 apart
    } else {
      EXPECT_EQ(out.vertex_count(), c.line.vertex_count());
      EXPECT_EQ(st.dropped_pieces, 0u);
    }
  }
  p.sharp.angle_deg = 0;  // no check
  const Crease c = crease(10.0);
  EXPECT_EQ(drop_shallow_lines(c.line, c.all, c.points, c.clustering, 1.0, p).vertex_count(), c.line.vertex_count());
}

// A shallow chain with an open spur hung from its middle: the chain's two halves are dropped
// (sides at 10 degrees), and the spur, open and with no sides found (cluster -1), is not
// clearly sharp: dropped too, nothing is left.
TEST(SharpFilter, OpenPiecesStayOnlyWhenClearlySharp) {
  const Crease shallow = crease(10.0);
  LineGraph g = shallow.line;
  const std::uint32_t mid = 5;
  std::uint32_t prev = mid;
  for (int k = 1; k <= 3; ++k) {
    const std::uint32_t v = g.add_vertex(g.position[mid] + Vec3(0, 0, -2.0 * k));
    g.add_edge(prev, v);
    prev = v;
  }
  Params p;
  SharpFilterStats st;
  const LineGraph out = drop_shallow_lines(g, shallow.all, shallow.points, shallow.clustering, 1.0, p, &st);
  EXPECT_EQ(out.vertex_count(), 0u);
  EXPECT_EQ(st.dropped_pieces, 3u);
  // A sharp open chain stays open.
  const Crease sharp = crease(60.0);
  EXPECT_EQ(drop_shallow_lines(sharp.line, sharp.all, sharp.points, sharp.clustering, 1.0, p).vertex_count(),
            sharp.line.vertex_count());
}

// A closed loop whose sides are found along a short stretch only (a crease of 10 vertices;
// the rest of the loop, 100 vertices, runs where there are no points, as along a scan's border
// or a thin wall): thin evidence, kept unless the sides are clearly flat (below a third of the
// angle, 10 degrees). With the sides found along half the loop, judged at 30 degrees.
TEST(SharpFilter, ThinEvidenceDropsOnlyClearlyFlatLoops) {
  const auto loop_over = [](const Crease& c, int away) {
    LineGraph g = c.line;
    const std::uint32_t first = 0, last = static_cast<std::uint32_t>(g.vertex_count() - 1);
    std::uint32_t prev = last;
    for (int k = 0; k < away; ++k) {  // back from the last vertex to the first, 50 above the faces
      const double t = (k + 0.5) / away;
      const Vec3 p = (1 - t) * g.position[last] + t * g.position[first] + Vec3(0, 0, 50);
      const std::uint32_t v = g.add_vertex(p);
      g.add_edge(prev, v);
      prev = v;
    }
    g.add_edge(prev, first);
    return g;
  };
  Params p;
  for (double angle : {5.0, 20.0, 40.0}) {
    SCOPED_TRACE(angle);
    const Crease c = crease(angle);
    for (int away : {100, 10}) {
      SCOPED_TRACE(away);
      const LineGraph g = loop_over(c, away);
      SharpFilterStats st;
      const LineGraph out = drop_shallow_lines(g, c.all, c.points, c.clustering, 1.0, p, &st);
      EXPECT_EQ(st.checked_pieces, 1u);
      // 10 of 110 vertices with sides: thin, dropped below 10 degrees; 10 of 20: below 30.
      const bool dropped = away == 100 ? angle < 10.0 : angle < 30.0;
      EXPECT_EQ(st.dropped_pieces, dropped ? 1u : 0u);
      EXPECT_EQ(out.vertex_count(), dropped ? 0u : g.vertex_count());
    }
  }
}
