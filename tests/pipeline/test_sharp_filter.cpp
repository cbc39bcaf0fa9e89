#include "sharplines/sharp_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

// With a mask, the flagged vertices alone, each as without it.
TEST(SharpFilter, SideAnglesAtTheFlaggedVerticesOnly) {
  const Crease c = crease(45.0);
  const std::vector<double> all = side_angles_deg(c.line, c.all, c.points, c.clustering, 3.0, 6);
  std::vector<std::uint8_t> only(c.line.vertex_count(), 0);
  only[1] = only[4] = 1;
  const std::vector<double> some = side_angles_deg(c.line, c.all, c.points, c.clustering, 3.0, 6, &only);
  for (std::size_t v = 0; v < only.size(); ++v) EXPECT_EQ(some[v], only[v] ? all[v] : -1.0) << v;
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

// A line across a flat face (one cluster on both sides) above a thin wall's other side: a
// sheet 2 below, under one side only, in the same cluster (as round a rounded rim), joined to
// the face by a few edges across the wall, as rings that reached over it join them. Fitted
// over the ball, that side's plane stands up across the two sheets; on the face's sheet
// alone, both sides are the face.
TEST(SharpFilter, ThinWallsOtherSideIsNotASide) {
  Crease c = crease(0.0, 40, true);
  const std::size_t face_points = c.points.size();
  for (int x = 0; x < 40; ++x)
    for (int t = 1; t <= 10; ++t) {
      c.points.p.emplace_back(static_cast<float>(x), static_cast<float>(-t), -2.0f);
      c.clustering.label.push_back(0);
      ++c.clustering.size[0];
    }
  Adjacency surface;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    for (std::size_t j = 0; j < c.points.size(); ++j) {
      const float d = (c.points.p[i] - c.points.p[j]).norm();
      const bool across = (i < face_points) != (j < face_points) && d < 2.01f && (i * 7 + j * 7) % 5 == 0;
      if (j != i && (d < 1.01f || across)) surface.indices.push_back(static_cast<std::uint32_t>(j));
    }
    surface.offsets.push_back(static_cast<std::uint32_t>(surface.indices.size()));
  }
  const std::vector<double> ball = side_angles_deg(c.line, c.all, c.points, c.clustering, 3.0, 6);
  const std::vector<double> sheet =
      side_angles_deg(c.line, c.all, c.points, c.clustering, 3.0, 6, nullptr, &surface, 1.0);
  for (std::size_t v = 1; v + 1 < c.line.vertex_count(); ++v) {
    EXPECT_GT(ball[v], 30.0) << v;  // what the check saw before: a crease
    EXPECT_LT(sheet[v], 1.0) << v;
  }
  Params p;
  EXPECT_EQ(drop_shallow_lines(c.line, c.all, c.points, c.clustering, 1.0, p).vertex_count(), c.line.vertex_count());
  EXPECT_EQ(drop_shallow_lines(c.line, c.all, c.points, c.clustering, 1.0, p, nullptr, &surface).vertex_count(), 0u);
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

namespace {

// A closed square loop of 4 n vertices, side n (1 apart), in the plane z = 0.
LineGraph square_loop(int n) {
  LineGraph g;
  for (int k = 0; k < 4 * n; ++k) {
    const int side = k / n, t = k % n;
    const Vec3 p = side == 0   ? Vec3(t, 0, 0)
                   : side == 1 ? Vec3(n, t, 0)
                   : side == 2 ? Vec3(n - t, n, 0)
                               : Vec3(0, n - t, 0);
    const std::uint32_t v = g.add_vertex(p);
    if (k > 0) g.add_edge(v - 1, v);
  }
  g.add_edge(0, static_cast<std::uint32_t>(4 * n - 1));
  return g;
}

// Two sides whose normals are `angle_deg` apart.
VertexSides sides_at(double angle_deg) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  VertexSides s;
  s.count = 2;
  s.side[0].normal = Vec3(0, 0, 1);
  s.side[1].normal = Vec3(0, std::sin(a), std::cos(a));
  return s;
}

// No points: the side angles are unknown (only a vertex with one face around it needs them).
const ClusterGraph kNone;
const WorkingPoints kNoPoints;
const Clustering kNoClusters;

struct Evidence {
  std::vector<FacesMeet> meets;
  std::vector<VertexSides> sides;
};

// drop_unmet_lines without points (the side angles unknown).
LineGraph drop_without_points(const LineGraph& g, const Evidence& e, const Params& p = Params{},
                              SharpFilterStats* st = nullptr, std::vector<std::uint8_t>* kept = nullptr) {
  return drop_unmet_lines(g, e.meets, &e.sides, kNone, kNoPoints, kNoClusters, 1.0, p, st, kept);
}

// The first `placed` vertices placed on sides meeting at `angle_deg`, the rest `other`.
Evidence evidence(std::size_t n, std::size_t placed, double angle_deg, FacesMeet other) {
  Evidence e;
  for (std::size_t v = 0; v < n; ++v) {
    e.meets.push_back(v < placed ? FacesMeet::placed : other);
    e.sides.push_back(v < placed ? sides_at(angle_deg) : VertexSides{});
  }
  return e;
}

}  // namespace

// The second part: a loop goes when fewer than half of its vertices that say anything sit
// where two faces meet at the angle; vertices whose faces meet off the data (a fillet's
// corner; on a noisy cloud, farther than the clean limit: placed loosely) or below the angle
// say it does not, those with no faces or parallel ones nothing.
TEST(SharpFilter, DropsLinesWhoseFacesMeetNowhereAlongThem) {
  const Params p;  // min_met_share 0.5, angle 30
  const LineGraph loop = square_loop(10);  // 40 vertices
  const std::size_t n = loop.vertex_count();
  struct Case {
    std::size_t placed;
    double angle;
    FacesMeet other;
    bool dropped;
  };
  for (const Case& c : {Case{40, 90, FacesMeet::placed, false}, Case{0, 90, FacesMeet::off_the_data, true},
                        Case{16, 90, FacesMeet::off_the_data, true}, Case{24, 90, FacesMeet::off_the_data, false},
                        Case{40, 20, FacesMeet::placed, true}, Case{40, 40, FacesMeet::placed, false},
                        Case{0, 90, FacesMeet::no_meeting, false}, Case{4, 90, FacesMeet::no_meeting, false},
                        Case{0, 90, FacesMeet::too_far, false}, Case{16, 90, FacesMeet::placed_loosely, true},
                        Case{24, 90, FacesMeet::placed_loosely, false}}) {
    SCOPED_TRACE(testing::Message() << c.placed << " placed at " << c.angle << ", rest " << static_cast<int>(c.other));
    const Evidence e = evidence(n, c.placed, c.angle, c.other);
    SharpFilterStats st;
    std::vector<std::uint8_t> kept;
    const LineGraph out = drop_without_points(loop, e, p, &st, &kept);
    ASSERT_EQ(kept.size(), n);
    EXPECT_EQ(st.dropped_pieces, c.dropped ? 1u : 0u);
    EXPECT_EQ(out.vertex_count(), c.dropped ? 0u : n);
    EXPECT_EQ(static_cast<std::size_t>(std::count(kept.begin(), kept.end(), 1)), out.vertex_count());
    if (c.dropped) {
      EXPECT_NEAR(st.dropped_length, 40.0, 1e-9);
    }
  }
}

// The vertices subdivide_long_edges appended (0 in `counted`) do not count: a loop whose
// 40 own vertices say their faces meet off the data goes though 60 appended ones say they
// meet (counted, they would keep it); a single edge cut in pieces is judged by its two ends.
TEST(SharpFilter, TheVerticesALongEdgesCutAddedDoNotJudgeItsPiece) {
  const Params p;
  LineGraph loop = square_loop(10);  // 40 vertices
  std::size_t added = 0;
  loop = subdivide_long_edges(loop, 1.0 / 2.5, &added);  // every edge of 1 in 3 pieces
  ASSERT_EQ(added, 80u);
  Evidence e = evidence(loop.vertex_count(), 0, 90, FacesMeet::off_the_data);
  for (std::size_t v = 40; v < loop.vertex_count(); ++v) e.meets[v] = FacesMeet::placed, e.sides[v] = sides_at(90);
  SharpFilterStats counted, judged;
  drop_unmet_lines(loop, e.meets, &e.sides, kNone, kNoPoints, kNoClusters, 1.0, p, &counted);
  EXPECT_EQ(counted.dropped_pieces, 0u);
  std::vector<std::uint8_t> own(loop.vertex_count(), 0);
  std::fill(own.begin(), own.begin() + 40, std::uint8_t{1});
  drop_unmet_lines(loop, e.meets, &e.sides, kNone, kNoPoints, kNoClusters, 1.0, p, &judged, nullptr, nullptr, nullptr,
                   &own);
  EXPECT_EQ(judged.dropped_pieces, 1u);
  // One edge between two ends that say no, cut in 4: its 3 inner vertices say yes, yet the
  // piece is judged by its ends, as uncut.
  LineGraph edge;
  edge.add_vertex(Vec3(0, 0, 0));
  edge.add_vertex(Vec3(4, 0, 0));
  edge.add_edge(0, 1);
  const LineGraph cut = subdivide_long_edges(edge, 1.0, &added);
  ASSERT_EQ(added, 3u);
  Evidence f = evidence(cut.vertex_count(), 0, 90, FacesMeet::off_the_data);
  for (std::size_t v = 2; v < cut.vertex_count(); ++v) f.meets[v] = FacesMeet::placed, f.sides[v] = sides_at(90);
  SharpFilterStats one;
  const std::vector<std::uint8_t> ends{1, 1, 0, 0, 0};
  drop_unmet_lines(cut, f.meets, &f.sides, kNone, kNoPoints, kNoClusters, 1.0, p, &one, nullptr, nullptr, nullptr, &ends);
  EXPECT_EQ(one.dropped_pieces, 1u);
}

// Too little evidence (under 3 in 10 of the vertices say anything): kept whatever it says.
TEST(SharpFilter, TooLittleEvidenceKeepsTheLine) {
  const LineGraph loop = square_loop(10);
  Evidence e = evidence(loop.vertex_count(), 0, 90, FacesMeet::no_meeting);
  for (std::size_t v = 0; v < 12; ++v) e.meets[v] = FacesMeet::off_the_data;  // 12 of 40
  EXPECT_EQ(drop_without_points(loop, e).vertex_count(), 0u);
  e.meets[11] = FacesMeet::no_meeting;  // 11 of 40
  EXPECT_EQ(drop_without_points(loop, e).vertex_count(), loop.vertex_count());
}

// A border lies on one face: never judged. Off with min_met_share 0 or angle 0.
TEST(SharpFilter, BordersAndTheSwitchesLeaveLinesAlone) {
  LineGraph loop = square_loop(5);
  const Evidence e = evidence(loop.vertex_count(), 0, 90, FacesMeet::off_the_data);
  Params p;
  p.sharp.min_met_share = 0;
  EXPECT_EQ(drop_without_points(loop, e, p).vertex_count(), loop.vertex_count());
  p = Params{};
  p.sharp.angle_deg = 0;
  EXPECT_EQ(drop_without_points(loop, e, p).vertex_count(), loop.vertex_count());
  for (std::uint32_t v = 0; v < loop.vertex_count(); ++v) loop.kind[v] = CurveKind::border;
  EXPECT_EQ(drop_without_points(loop, e).vertex_count(), loop.vertex_count());
}

// Two loops sharing a side (two faces of a box seen as a theta): the outer arcs and the shared
// side are three pieces between the two junctions. The arc whose faces meet off the data goes;
// the other two stay, and the kept mask says which vertices they are.
TEST(SharpFilter, APieceBetweenJunctionsGoesAlone) {
  LineGraph g;
  const auto chain = [&](std::uint32_t from, std::uint32_t to, const Vec3& bulge, int n) {
    std::uint32_t prev = from;
    for (int k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      const std::uint32_t v = g.add_vertex((1 - t) * g.position[from] + t * g.position[to] + 4 * t * (1 - t) * bulge);
      g.add_edge(prev, v);
      prev = v;
    }
    g.add_edge(prev, to);
  };
  const std::uint32_t a = g.add_vertex(Vec3(0, 0, 0)), b = g.add_vertex(Vec3(10, 0, 0));
  chain(a, b, Vec3(0, 5, 0), 10);   // vertices 2-10
  chain(a, b, Vec3(0, 0, 0), 10);   // 11-19: the shared side
  chain(a, b, Vec3(0, -5, 0), 10);  // 20-28
  Evidence e = evidence(g.vertex_count(), g.vertex_count(), 90, FacesMeet::placed);
  for (std::uint32_t v = 20; v <= 28; ++v) e.meets[v] = FacesMeet::off_the_data;
  SharpFilterStats st;
  std::vector<std::uint8_t> kept;
  const LineGraph out = drop_without_points(g, e, Params{}, &st, &kept);
  EXPECT_EQ(st.checked_pieces, 3u);
  EXPECT_EQ(st.dropped_pieces, 1u);
  EXPECT_EQ(out.vertex_count(), 20u);
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) EXPECT_EQ(kept[v], v < 20 ? 1 : 0) << v;
  EXPECT_EQ(out.degree(0), 2u);  // the junctions are corners of the loop left
  EXPECT_EQ(out.degree(1), 2u);
}

// One face around the line: a line across that face, or a crease fading out whose two sides
// grew into one cluster. The face's points split along the line tell them apart.
TEST(SharpFilter, OneFaceAroundTheLineIsJudgedByItsSplitAngle) {
  for (double angle : {10.0, 60.0}) {
    SCOPED_TRACE(angle);
    const Crease c = crease(angle, 40, true);
    const Evidence e = evidence(c.line.vertex_count(), 0, 90, FacesMeet::one_face);
    const LineGraph out =
        drop_unmet_lines(c.line, e.meets, &e.sides, c.all, c.points, c.clustering, 1.0, Params{});
    EXPECT_EQ(out.vertex_count(), angle < 30 ? 0u : c.line.vertex_count());
  }
  // Without the points the angle is unknown: nothing said, the line stays.
  const LineGraph loop = square_loop(10);
  const Evidence e = evidence(loop.vertex_count(), 0, 90, FacesMeet::one_face);
  EXPECT_EQ(drop_without_points(loop, e).vertex_count(), loop.vertex_count());
}

// Where the check left a junction with two lines, a border line running on into a sharp one
// is cut there only when the sharp run stands as an open line would: long enough, its faces
// met where enough is said, and no curve of one edge left.
TEST(SharpFilter, CutsWhereABorderLineRunsIntoAMetSharpOne) {
  // A path of n vertices 1 apart along x, border at `border`.
  const auto path = [](std::uint32_t n, std::initializer_list<std::uint32_t> border) {
    LineGraph g;
    for (std::uint32_t v = 0; v < n; ++v) {
      const bool b = std::find(border.begin(), border.end(), v) != border.end();
      g.add_vertex(Vec3(v, 0, 0), 0, false, -1, b ? CurveKind::border : CurveKind::sharp);
      if (v > 0) g.add_edge(v - 1, v);
    }
    return g;
  };
  // What each vertex says: yes at `yes`, no at `no`, nothing elsewhere.
  const auto says = [](std::size_t n, std::initializer_list<std::uint32_t> yes, std::initializer_list<std::uint32_t> no) {
    std::vector<std::int8_t> s(n, -1);
    for (std::uint32_t v : yes) s[v] = 1;
    for (std::uint32_t v : no) s[v] = 0;
    return s;
  };
  using Ids = std::vector<std::uint32_t>;
  // 0 end, 1-3 border, 4 the candidate, 5-7 sharp (the run 4 long, to the end 8).
  const LineGraph g = path(9, {1, 2, 3});
  EXPECT_EQ(cuts_with_met_sharp_side(g, says(9, {5, 6, 7}, {}), {4}, 0.5, 4.0), Ids{4});
  EXPECT_EQ(cuts_with_met_sharp_side(g, says(9, {}, {}), {4}, 0.5, 4.0), Ids{4});          // nothing said
  EXPECT_EQ(cuts_with_met_sharp_side(g, says(9, {5}, {6, 7}), {4}, 0.5, 4.0), Ids{});       // 1 of 3 met
  EXPECT_EQ(cuts_with_met_sharp_side(g, says(9, {5, 6, 7}, {}), {4}, 0.5, 4.5), Ids{});     // too short
  EXPECT_EQ(cuts_with_met_sharp_side(g, says(9, {5, 6, 7}, {}), {1}, 0.5, 0.0), Ids{});     // beside the end
  // One kind on both sides: kept (to_curves does not cut there), even where nothing holds.
  EXPECT_EQ(cuts_with_met_sharp_side(path(9, {}), says(9, {}, {5, 6, 7}), {4}, 0.5, 100.0), Ids{4});
  // Two candidates: the cut at 4 goes (the sharp 5 does not meet), which makes 1-5 a border
  // run; the cut at 6 then changes the kind to the met sharp 7-9, and holds.
  const LineGraph two = path(11, {1, 2, 3});
  EXPECT_EQ(cuts_with_met_sharp_side(two, says(11, {7, 8, 9}, {5}), {4, 6}, 0.5, 2.0), Ids{6});
  // On a loop without a junction, the runs go round to the other candidate.
  LineGraph loop = path(10, {0, 1, 2, 3});
  loop.add_edge(9, 0);
  EXPECT_EQ(cuts_with_met_sharp_side(loop, says(10, {5, 6, 7, 8}, {}), {4, 9}, 0.5, 5.0), (Ids{4, 9}));
  // The sharp run too short, the cut at 4 goes; 9 is then one run round the loop, both sides of
  // one kind, and stays (to_curves does not cut a loop at one vertex).
  EXPECT_EQ(cuts_with_met_sharp_side(loop, says(10, {5, 6, 7, 8}, {}), {4, 9}, 0.5, 5.5), Ids{9});
}
