#include "sharplines/localise.hpp"
#include "sharplines/sharp_filter.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <ranges>
#include <utility>

using namespace sharplines;

namespace {

constexpr double pi = 3.141592653589793;

// Points on faces with Gaussian noise along each face's normal: face k is cluster k (large),
// the points within `crease` of the edge are single-point (small) clusters, as step 1
// leaves them. `all` has a vertex per cluster (only `large` matters to the stage).
struct Scene {
  WorkingPoints points;
  Clustering clustering;
  ClusterGraph all;
  LineGraph line;
  int faces = 0;

  void add(const Vec3& p, int face, bool near_crease) {
    points.p.push_back(p.cast<float>());
    if (near_crease) {
      clustering.label.push_back(static_cast<std::int32_t>(clustering.size.size()));
      clustering.size.push_back(1);
    } else {
      clustering.label.push_back(face);
      ++clustering.size[static_cast<std::size_t>(face)];
    }
  }
  void finish() {
    for (std::size_t c = 0; c < clustering.count(); ++c)
      all.add_vertex(Vec3::Zero(), clustering.size[c], static_cast<int>(c) < faces, static_cast<std::int32_t>(c));
  }
  std::uint32_t vertex(const Vec3& p) { return line.add_vertex(p, 1, false, static_cast<std::int32_t>(faces)); }
};

Scene start(int faces) {
  Scene s;
  s.faces = faces;
  s.clustering.size.assign(static_cast<std::size_t>(faces), 0);
  return s;
}

// Two half planes meeting at the x axis at dihedral angle `angle`: A = {(x, t, 0)}, B =
// {(x, t cos a, t sin a)}, t > 0, sampled uniformly at density 1/h^2 over x in [-12h, 32h],
// t < 12h, noise sigma along each normal. The line: 21 vertices along x in [0, 20h], off the
// axis by 0.3-0.6 h in random directions.
Scene wedge(double angle, double h, double sigma, std::uint32_t seed) {
  Scene s = start(2);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-12 * h, 32 * h), ut(0, 12 * h), u01(0, 1);
  std::normal_distribution<double> noise(0.0, sigma);
  const Vec3 da(0, 1, 0), db(0, std::cos(angle), std::sin(angle));
  const Vec3 na(0, 0, 1), nb = Vec3(1, 0, 0).cross(db);
  for (int i = 0; i < 2 * 44 * 12; ++i) {
    const int face = i % 2;
    const double x = ux(rng), t = ut(rng);
    const Vec3 p = Vec3(x, 0, 0) + t * (face ? db : da) + noise(rng) * (face ? nb : na);
    s.add(p, face, t < 1.5 * h);
  }
  s.finish();
  for (int k = 0; k <= 20; ++k) {
    const double a = 2 * pi * u01(rng), r = h * (0.3 + 0.3 * u01(rng));
    const std::uint32_t v = s.vertex(Vec3(k * h, r * std::cos(a), r * std::sin(a)));
    if (k > 0) s.line.add_edge(v - 1, v);
  }
  return s;
}

double axis_distance(const Vec3& p) { return p.tail<2>().norm(); }

double max_axis_distance(const ClusterGraph& g) {
  double d = 0;
  for (const Vec3& p : g.position) d = std::max(d, axis_distance(p));
  return d;
}

}  // namespace

// h: the spacing the stage is given (the pipeline's mean edge, about 2.2 s), density 1/h^2;
// noise 0.15 h (about 0.3 s), the noisy radius of 10 h. Measured: the vertices end within
// 0.10 h (90 deg) and 0.09 h (45 deg) of the edge, from 0.3-0.6 h before.
TEST(LocaliseLines, TwoPlanesAt90DegreesWithNoise) {
  const double h = 0.1;
  const Scene s = wedge(pi / 2, h, 0.15 * h, 3);
  LocaliseStats st;
  const LineGraph out = localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, true, &st);
  EXPECT_EQ(st.moved, 21u);
  EXPECT_EQ(st.unfitted, 0u);
  EXPECT_GT(max_axis_distance(s.line), 0.29 * h);
  EXPECT_LT(max_axis_distance(out), 0.15 * h);
  for (std::uint32_t v = 0; v < out.vertex_count(); ++v)  // moved across the edge, not along it
    EXPECT_NEAR(out.position[v].x(), s.line.position[v].x(), 0.6 * h) << v;
}

TEST(LocaliseLines, TwoPlanesAt45DegreesWithNoise) {
  const double h = 0.1;
  const Scene s = wedge(pi / 4, h, 0.15 * h, 4);
  LocaliseStats st;
  std::vector<VertexSides> sides;
  std::vector<FacesMeet> meets;
  const LineGraph out =
      localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, true, &st, &sides, &meets);
  EXPECT_EQ(st.moved, 21u);
  EXPECT_LT(max_axis_distance(out), 0.15 * h);
  ASSERT_EQ(meets.size(), out.vertex_count());
  // placed, on the two faces at 45 degrees (loosely, farther than noisy_met_off from the data,
  // at 2 of 21: ANoisyCloudsTrueCreaseIsPlacedFirmly counts how often)
  for (std::uint32_t v = 0; v < out.vertex_count(); ++v) {
    EXPECT_TRUE(meets[v] == FacesMeet::placed || meets[v] == FacesMeet::placed_loosely) << v;
    ASSERT_EQ(sides[v].count, 2u) << v;
    EXPECT_NEAR(std::abs(sides[v].side[0].normal.dot(sides[v].side[1].normal)), std::cos(pi / 4), 0.02) << v;
  }
}

// A closed cylinder side x^2 + y^2 = 1, z in (0, 0.4), meeting its bottom disc z = 0: the
// edge is the unit circle. Spacing h = 0.02, noise 0.1 h, the noisy radius (10 h): over it a
// plane misses the side by 1 h. Measured: every vertex within 0.16 h of the circle (0.57 h
// with planes only), from 0.3-0.6 h before.
TEST(LocaliseLines, CylinderMeetingAPlaneLandsOnTheCircle) {
  const double h = 0.02, sigma = 0.1 * h;
  Scene s = start(2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> noise(0.0, sigma);
  const int side = static_cast<int>(2 * pi * 0.4 / (h * h)), disc = static_cast<int>(pi / (h * h));
  for (int i = 0; i < side; ++i) {
    const double a = 2 * pi * u01(rng), z = 0.4 * u01(rng), r = 1 + noise(rng);
    s.add(Vec3(r * std::cos(a), r * std::sin(a), z), 0, z < 1.5 * h);
  }
  for (int i = 0; i < disc; ++i) {
    const double a = 2 * pi * u01(rng), r = std::sqrt(u01(rng));
    s.add(Vec3(r * std::cos(a), r * std::sin(a), noise(rng)), 1, r > 1 - 1.5 * h);
  }
  s.finish();
  const int n = 100;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * pi * k / n, off = h * (0.3 + 0.3 * u01(rng)), b = 2 * pi * u01(rng);
    const double r = 1 + off * std::cos(b), z = off * std::sin(b);
    const std::uint32_t v = s.vertex(Vec3(r * std::cos(a), r * std::sin(a), z));
    if (k > 0) s.line.add_edge(v - 1, v);
  }
  s.line.add_edge(0, n - 1);
  LocaliseStats st;
  const LineGraph out = localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, true, &st);
  LocaliseParams planes;
  planes.curved_f = std::numeric_limits<double>::infinity();
  const LineGraph flat = localise_lines(s.line, s.all, s.points, s.clustering, h, planes, true);
  const auto circle_distance = [](const Vec3& p) { return std::hypot(p.head<2>().norm() - 1.0, p.z()); };
  double before = 0, after = 0, with_planes = 0;
  for (std::uint32_t v = 0; v < out.vertex_count(); ++v) {
    before = std::max(before, circle_distance(s.line.position[v]));
    after = std::max(after, circle_distance(out.position[v]));
    with_planes = std::max(with_planes, circle_distance(flat.position[v]));
  }
  EXPECT_EQ(st.moved, static_cast<std::size_t>(n));
  EXPECT_GT(st.quadrics, 0u);
  EXPECT_GT(before, 0.29 * h);
  EXPECT_LT(after, 0.25 * h);
  EXPECT_GT(with_planes, 0.4 * h);  // the quadric is what places it
}

// The corner of three faces x = 0, y = 0, z = 0 (each a quarter plane, points with the two
// other coordinates positive), noise 0.15 h; a junction 0.7 h off the corner with three lines
// along the edges. Measured: the junction ends 0.14 h from the corner, the others within
// 0.11 h of their edge.
TEST(LocaliseLines, JunctionMovesToTheCornerOfThreeFaces) {
  const double h = 0.1, sigma = 0.15 * h;
  Scene s = start(3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 14 * h);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int i = 0; i < 3 * 14 * 14; ++i) {
    const int face = i % 3;
    Vec3 p;
    p[face] = noise(rng);
    p[(face + 1) % 3] = u(rng);
    p[(face + 2) % 3] = u(rng);
    s.add(p, face, std::min(p[(face + 1) % 3], p[(face + 2) % 3]) < 1.5 * h);
  }
  s.finish();
  const std::uint32_t j = s.vertex(Vec3(0.4 * h, 0.3 * h, 0.5 * h));
  for (int axis = 0; axis < 3; ++axis) {
    std::uint32_t prev = j;
    for (int k = 1; k <= 8; ++k) {
      Vec3 p = Vec3::Constant(0.3 * h);
      p[axis] = k * h;
      const std::uint32_t v = s.vertex(p);
      s.line.add_edge(prev, v);
      prev = v;
    }
  }
  LocaliseStats st;
  const LineGraph out = localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, true, &st);
  EXPECT_EQ(st.junctions, 1u);
  EXPECT_GT(s.line.position[j].norm(), 0.7 * h);
  EXPECT_LT(out.position[j].norm(), 0.2 * h);
  double worst = 0;
  for (std::uint32_t v = 1; v < out.vertex_count(); ++v) {  // the others onto their edge
    const Vec3& p = out.position[v];
    double off = 0;
    for (int a = 0; a < 3; ++a)
      if (std::abs(p[a]) > std::abs(p[(a + 1) % 3]) && std::abs(p[a]) > std::abs(p[(a + 2) % 3]))
        off = std::hypot(p[(a + 1) % 3], p[(a + 2) % 3]);
    worst = std::max(worst, off);
    EXPECT_LT(off, 0.2 * h) << v;
  }
}

TEST(LocaliseLines, AVertexWithOneFaceStaysAndIsCounted) {
  const double h = 0.1;
  Scene s = wedge(pi / 2, h, 0.0, 5);
  LocaliseStats edge_only;
  localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, false, &edge_only);
  // Another vertex far from the edge, over face A only.
  const std::uint32_t v = s.line.add_vertex(Vec3(10 * h, 8 * h, 0.5 * h), 1, false, 2);
  LocaliseStats st;
  std::vector<FacesMeet> meets;
  const LineGraph out =
      localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, false, &st, nullptr, &meets);
  EXPECT_EQ(st.unfitted, edge_only.unfitted + 1);
  EXPECT_EQ(st.moved, edge_only.moved);
  EXPECT_EQ(out.position[v], s.line.position[v]);
  EXPECT_EQ(meets[v], FacesMeet::one_face);
}

// An occlusion shadow: the seen floor z = 0 (y >= 0) ends at the x axis, a wall y = -2h
// stands beside it, seen head-on at twice the floor's density, so that within the fit's
// radius it has more points than the floor. The border vertices along the floor's end stay
// on the floor; projected onto the most populated face, they went 2h across to the wall,
// off the data (Pump_TopCover's clean scan: 13% of its border vertices over 2 s off the part).
TEST(LocaliseLines, ABorderVertexStaysOnTheFaceItLiesOn) {
  const double h = 0.1;
  Scene s = start(2);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> ux(-12 * h, 32 * h), ut(0, 12 * h);
  for (int i = 0; i < 44 * 12; ++i) s.add(Vec3(ux(rng), ut(rng), 0.0), 0, false);
  for (int i = 0; i < 2 * 44 * 12; ++i) s.add(Vec3(ux(rng), -2 * h, ut(rng)), 1, false);
  s.finish();
  for (int k = 0; k <= 20; ++k) {
    const std::uint32_t v = s.vertex(Vec3(k * h, 0.2 * h, 0.0));
    s.line.kind[v] = CurveKind::border;
    if (k > 0) s.line.add_edge(v - 1, v);
  }
  LocaliseStats st;
  const LineGraph out = localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, false, &st);
  EXPECT_EQ(st.moved, 21u);
  for (std::uint32_t v = 0; v < out.vertex_count(); ++v) {
    EXPECT_NEAR(out.position[v].z(), 0.0, 0.01 * h) << v;
    EXPECT_NEAR(out.position[v].y(), 0.2 * h, 0.1 * h) << v;
  }
}

// Two faces at 60 degrees (a rounded knife edge) meeting through a fillet of radius r, points
// h apart: faces 0 and 1 beyond the fillet, the fillet's points small clusters. The line: 21
// vertices along the fillet's middle.
Scene knife_fillet(double h, double r, std::uint32_t seed, double fillet_density = 1.0) {
  Scene s = start(2);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-12 * h, 32 * h), u01(0, 1);
  const double half = pi / 6;  // half the 60 degrees between the faces
  const Vec3 da(0, 1, 0), db(0, std::cos(2 * half), std::sin(2 * half));
  const double tangent = r / std::tan(half);  // from the corner to where the fillet starts
  const Vec3 centre = r / std::sin(half) * Vec3(0, std::cos(half), std::sin(half));
  for (int i = 0; i < 2 * 44 * 12; ++i) {
    const int face = i % 2;
    s.add(Vec3(ux(rng), 0, 0) + (tangent + 12 * h * u01(rng)) * (face ? db : da), face, false);
  }
  const double arc = (pi - 2 * half) * r;  // 120 degrees of the circle, each point a small cluster
  for (int i = 0; i < static_cast<int>(fillet_density * 44 * arc / h / h); ++i) {
    const double a = -pi / 2 - (pi - 2 * half) * u01(rng);
    s.add(Vec3(ux(rng), 0, 0) + centre + r * Vec3(0, std::cos(a), std::sin(a)), 0, true);
  }
  s.finish();
  const Vec3 middle = centre - r * Vec3(0, std::cos(half), std::sin(half));
  for (int k = 0; k <= 20; ++k) {
    const std::uint32_t v = s.vertex(Vec3(k * h, 0, 0) + middle);
    if (k > 0) s.line.add_edge(v - 1, v);
  }
  return s;
}

// The fillet of radius 1.6h: the planes' corner lies 1.6h off it, with no point near it. The
// line along the fillet stays on it (max_off; max_gap is widened so that it does not decide);
// without the limit it went to the corner.
TEST(LocaliseLines, AVertexDoesNotMoveToTheCornerOfTwoPlanesOffThePart) {
  const double h = 0.1, r = 1.6 * h;
  const Scene s = knife_fillet(h, r, 11);
  LocaliseParams params;
  params.max_gap = 5.0;
  LocaliseStats st;
  std::vector<FacesMeet> meets;
  const LineGraph out = localise_lines(s.line, s.all, s.points, s.clustering, h, params, false, &st, nullptr, &meets);
  EXPECT_EQ(st.moved, 0u);
  for (std::uint32_t v = 0; v < out.vertex_count(); ++v) EXPECT_NEAR(axis_distance(out.position[v]), r, 0.2 * h) << v;
  // The faces meet, but off the data: what the second sharpness check reads as a fillet.
  for (std::uint32_t v = 0; v < out.vertex_count(); ++v) EXPECT_EQ(meets[v], FacesMeet::off_the_data) << v;
  params.max_off = 100;
  const LineGraph unlimited = localise_lines(s.line, s.all, s.points, s.clustering, h, params, false, &st);
  EXPECT_LT(max_axis_distance(unlimited), 0.3 * h);
}

// The two stages together, default parameters (sharp_filter.hpp): the line along a narrow
// fillet goes, the one along the same faces meeting at a crease stays.
TEST(LocaliseLines, TheSharpnessChecksSecondPartDropsAFilletsLineNotACreases) {
  const double h = 0.1;
  const Params params;
  // Vertices left, and pieces judged.
  const auto after = [&](const Scene& s) {
    std::vector<VertexSides> sides;
    std::vector<FacesMeet> meets;
    const LineGraph moved =
        localise_lines(s.line, s.all, s.points, s.clustering, h, params.localise, false, nullptr, &sides, &meets);
    SharpFilterStats st;
    const LineGraph out = drop_unmet_lines(moved, meets, &sides, s.all, s.points, s.clustering, h, params, &st);
    return std::pair{out.vertex_count(), st.checked_pieces};
  };
  // Radius 1 h: the faces meet 1 h off the fillet, within max_gap of their points: off the
  // data, dropped. Radius 3 h: they meet beyond max_gap, which says nothing (the blades of a
  // propeller give that on true creases): not judged, left to the first part.
  EXPECT_EQ(after(knife_fillet(h, 1.0 * h, 11)), std::pair(std::size_t{0}, std::size_t{1}));
  const Scene wide = knife_fillet(h, 3.0 * h, 11);
  EXPECT_EQ(after(wide), std::pair(wide.line.vertex_count(), std::size_t{0}));
  const Scene crease = wedge(pi / 3, h, 0.0, 11);
  EXPECT_EQ(after(crease), std::pair(crease.line.vertex_count(), std::size_t{1}));
}

// On a noisy cloud a vertex moves to a meeting point up to noisy_max_off (1.5 local mean
// edges) from the data, but one farther than noisy_met_off (0.75) says no to the sharpness
// check: placed loosely. The fillet of radius 1 h, sampled as its faces are: its planes'
// corner lies 1 h off it, about 1.1 local mean edges from the nearest point.
TEST(LocaliseLines, ANoisyCloudsLooseMeetingMovesTheVertexButSaysNo) {
  const double h = 0.1;
  const Scene s = knife_fillet(h, 1.0 * h, 11, 0.1);
  const Params params;
  std::vector<VertexSides> sides;
  std::vector<FacesMeet> meets;
  LocaliseStats st;
  const LineGraph moved =
      localise_lines(s.line, s.all, s.points, s.clustering, h, params.localise, true, &st, &sides, &meets);
  std::size_t loose = 0, placed = 0;
  for (FacesMeet m : meets) loose += m == FacesMeet::placed_loosely, placed += m == FacesMeet::placed;
  EXPECT_GE(loose, s.line.vertex_count() / 2);
  EXPECT_EQ(st.moved, loose + placed);
  SharpFilterStats dropped;
  const LineGraph left = drop_unmet_lines(moved, meets, &sides, s.all, s.points, s.clustering, h, params, &dropped);
  EXPECT_EQ(left.vertex_count(), 0u);
  // The clean limit: not moved at all.
  localise_lines(s.line, s.all, s.points, s.clustering, h, params.localise, false, &st, nullptr, &meets);
  EXPECT_EQ(std::count(meets.begin(), meets.end(), FacesMeet::placed_loosely), 0);
}

// ... and a true crease under the same noise says yes: the noise scatters the points round its
// corner too, but less far than a fillet's corner lies (noisy_met_off, 0.75 local mean edges:
// on the corpus at 1.0 s the true creases' vertices lie a median 0.57-0.62 local edges from
// the data, the tessellated fillets' 0.80-0.98). A right angle and a 45 degree crease, noise
// 1.0 s (s, the mean nearest-neighbour distance, is h / 2 here), five clouds each.
TEST(LocaliseLines, ANoisyCloudsTrueCreaseIsPlacedFirmly) {
  const double h = 0.1;
  const Params params;
  std::size_t all_loose = 0, all_vertices = 0;
  for (const double angle : {pi / 2, pi / 4})
    for (std::uint32_t seed = 1; seed <= 5; ++seed) {
      const Scene s = wedge(angle, h, 0.5 * h, seed);
      std::vector<VertexSides> sides;
      std::vector<FacesMeet> meets;
      const LineGraph moved =
          localise_lines(s.line, s.all, s.points, s.clustering, h, params.localise, true, nullptr, &sides, &meets);
      const auto loose = std::count(meets.begin(), meets.end(), FacesMeet::placed_loosely);
      const auto placed = std::count(meets.begin(), meets.end(), FacesMeet::placed);
      EXPECT_GE(placed, 2 * loose) << angle << " " << seed;  // the piece needs half to say yes
      all_loose += static_cast<std::size_t>(loose), all_vertices += meets.size();
      const LineGraph left = drop_unmet_lines(moved, meets, &sides, s.all, s.points, s.clustering, h, params);
      EXPECT_EQ(left.vertex_count(), s.line.vertex_count()) << angle << " " << seed;
    }
  EXPECT_LT(all_loose, all_vertices / 4);  // measured 38 of 210
}

// The adjacency of `points` by distance (brute force: test scenes are small): every pair
// closer than `reach`, as step 1's Delaunay edges join neighbours along the surface.
Adjacency adjacency_within(const WorkingPoints& points, double reach) {
  Adjacency a;
  const float r2 = static_cast<float>(reach * reach);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = 0; j < points.size(); ++j)
      if (j != i && (points.p[i] - points.p[j]).squaredNorm() < r2) a.indices.push_back(static_cast<std::uint32_t>(j));
    a.offsets.push_back(static_cast<std::uint32_t>(a.indices.size()));
  }
  return a;
}

// A thin wall 5 h thick: sheets x = 0 and x = 5h (y in [-12h, 32h], z in [-12h, 0]) that are
// one cluster, as a wall's two sides are when its faces grew round its end, and its top z = 0
// another; points within 1.5 h of the two top edges small, noise 0.1 h. The line along the
// edge x = z = 0, off it by 0.3-0.6 h. The noisy radius (10 h) holds both sheets: one fit
// through them is their mid-plane, which the top then joins (one face, nothing moves); each
// sheet fitted apart meets the top at the edge. Measured: every vertex within 0.22 h of the
// edge (half of them within 0.05 h: the top's narrow strip tilts its fit), from 0.3-0.6 h,
// its sides the sheet x = 0 and the top; without the adjacency (no split) none moves.
TEST(LocaliseLines, AThinWallsTwoSheetsOfOneClusterAreTwoFaces) {
  const double h = 0.1, w = 5 * h;
  Scene s = start(2);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uy(-12 * h, 32 * h), uz(-12 * h, 0), ux(0, w);
  std::normal_distribution<double> noise(0.0, 0.1 * h);
  for (int i = 0; i < 44 * 12; ++i)
    for (const double x : {0.0, w}) {
      const double z = uz(rng);
      s.add(Vec3(x + noise(rng), uy(rng), z), 0, z > -1.5 * h);
    }
  for (int i = 0; i < 44 * 5; ++i) {
    const double x = ux(rng);
    s.add(Vec3(x, uy(rng), noise(rng)), 1, x < 1.5 * h || x > w - 1.5 * h);
  }
  s.finish();
  std::uniform_real_distribution<double> u01(0, 1);
  for (int k = 0; k <= 20; ++k) {
    const double a = pi + pi / 2 * u01(rng), r = h * (0.3 + 0.3 * u01(rng));  // beside the edge, in the wall
    const std::uint32_t v = s.vertex(Vec3(-r * std::cos(a), k * h, r * std::sin(a)));
    if (k > 0) s.line.add_edge(v - 1, v);
  }
  const Adjacency adjacency = adjacency_within(s.points, 1.5 * h);
  const auto edge_distance = [](const Vec3& p) { return std::hypot(p.x(), p.z()); };
  LocaliseStats st;
  std::vector<VertexSides> sides;
  std::vector<FacesMeet> meets;
  const LineGraph out = localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, true, &st, &sides,
                                       &meets, &adjacency);
  EXPECT_EQ(st.moved, 21u);
  for (std::uint32_t v = 0; v < out.vertex_count(); ++v) {
    EXPECT_GT(edge_distance(s.line.position[v]), 0.29 * h) << v;
    EXPECT_LT(edge_distance(out.position[v]), 0.25 * h) << v;
    ASSERT_EQ(sides[v].count, 2u) << v;
    for (const VertexSide& side : sides[v].side | std::views::take(2)) {
      if (side.cluster == 0) {  // the sheet x = 0, and its nearest point on it, not on the other
        EXPECT_GT(std::abs(side.normal.x()), 0.99) << v;
        EXPECT_LT(std::abs(s.points.p[side.point].x()), 0.5 * h) << v;
      } else {
        EXPECT_EQ(side.cluster, 1) << v;
        EXPECT_GT(std::abs(side.normal.z()), 0.99) << v;
      }
    }
  }
  LocaliseStats whole;
  std::vector<FacesMeet> whole_meets;
  localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, true, &whole, nullptr, &whole_meets);
  EXPECT_EQ(whole.moved, 0u);
  for (FacesMeet m : whole_meets) EXPECT_EQ(m, FacesMeet::one_face);
}

// A rib 5 h wide: walls x = 0 and x = 5h (z < 0, clusters 0 and 2) under a top z = 0
// (cluster 1), points within 1.5 h of its two edges small, clean. A line down the rib's
// middle, z = -0.3 h, its vertices 0.2 h to either side in turn: each alone is nearest the
// edge on its own side, so placed one by one the line zigzags across the rib (about 5 h a
// step). Chosen along the line (choose_along_lines), every inner vertex takes the same edge.
TEST(LocaliseLines, ALineBetweenTwoCreasesFollowsOneOfThem) {
  const double h = 0.1, w = 5 * h;
  Scene s = start(3);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> uy(-12 * h, 32 * h), uz(-10 * h, 0), ux(0, w);
  for (int i = 0; i < 44 * 10; ++i) {
    const double z = uz(rng);
    s.add(Vec3(0, uy(rng), z), 0, z > -1.5 * h);
    s.add(Vec3(w, uy(rng), z), 2, z > -1.5 * h);
  }
  for (int i = 0; i < 44 * 5; ++i) {
    const double x = ux(rng);
    s.add(Vec3(x, uy(rng), 0), 1, x < 1.5 * h || x > w - 1.5 * h);
  }
  s.finish();
  for (int k = 0; k <= 20; ++k) {
    const std::uint32_t v = s.vertex(Vec3(w / 2 + (k % 2 ? 0.2 : -0.2) * h, k * h, -0.3 * h));
    if (k > 0) s.line.add_edge(v - 1, v);
  }
  LocaliseStats st;
  const LineGraph out = localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, false, &st);
  EXPECT_EQ(st.moved, 21u);
  int left = 0, right = 0;
  for (std::uint32_t v = 1; v < 20; ++v) {  // the inner vertices (the ends are each their own)
    const Vec3& p = out.position[v];
    const bool on_left = std::hypot(p.x(), p.z()) < 0.1 * h, on_right = std::hypot(p.x() - w, p.z()) < 0.1 * h;
    EXPECT_TRUE(on_left || on_right) << v << ": " << p.transpose();
    left += on_left, right += on_right;
  }
  EXPECT_TRUE(left == 19 || right == 19) << left << " left, " << right << " right";
}

// A Y of three arms from a junction at the origin: 3.5 long (cut in 4 at max 1), 0.5 (left),
// 2.0 (cut in 2), and a border-to-sharp edge of 1.5 off the first arm's end (cut in 2, the new
// vertex sharp). Old vertices keep their index, place and degree. At max 2 the 2.0 arm, not
// longer, is left.
TEST(SubdivideLongEdges, CutsEachLongEdgeIntoTheFewestEqualPieces) {
  LineGraph g;
  const std::uint32_t j = g.add_vertex(Vec3::Zero(), 5, false, 10);
  const std::uint32_t a = g.add_vertex(Vec3(3.5, 0, 0), 5, false, 11);
  const std::uint32_t b = g.add_vertex(Vec3(0, 0.5, 0), 5, false, 12);
  const std::uint32_t c = g.add_vertex(Vec3(0, 0, -2.0), 5, false, 13);
  const std::uint32_t d = g.add_vertex(Vec3(3.5, 1.5, 0), 0, false, -1, CurveKind::border);
  g.add_edge(j, a), g.add_edge(j, b), g.add_edge(j, c), g.add_edge(a, d);
  std::size_t added = 99;
  const LineGraph out = subdivide_long_edges(g, 1.0, &added);
  // 3.5 -> 4 pieces (3 new), 2.0 -> 2 pieces (1 new), 1.5 -> 2 (1 new).
  ASSERT_EQ(added, 5u);
  ASSERT_EQ(out.vertex_count(), g.vertex_count() + 5);
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    EXPECT_EQ(out.position[v], g.position[v]);
    EXPECT_EQ(out.degree(v), g.degree(v)) << v;
    EXPECT_EQ(out.kind[v], g.kind[v]);
  }
  EXPECT_EQ(out.edge_count(), g.edge_count() + 5);
  double longest = 0;
  for (const auto& [u, v] : out.edges()) longest = std::max(longest, (out.position[u] - out.position[v]).norm());
  EXPECT_LE(longest, 1.0 + 1e-12);
  // The first arm's new vertices at 0.875, 1.75, 2.625 along x, degree 2, of the nearer end's
  // cluster (the middle one of the first end's), sharp, size 0, not large.
  std::vector<std::pair<double, std::uint32_t>> on_arm;
  for (std::uint32_t v = 5; v < out.vertex_count(); ++v)
    if (out.position[v].y() == 0 && out.position[v].z() == 0) on_arm.emplace_back(out.position[v].x(), v);
  std::sort(on_arm.begin(), on_arm.end());
  ASSERT_EQ(on_arm.size(), 3u);
  const std::int32_t clusters[] = {10, 10, 11};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::uint32_t v = on_arm[k].second;
    EXPECT_NEAR(on_arm[k].first, 0.875 * static_cast<double>(k + 1), 1e-12);
    EXPECT_EQ(out.degree(v), 2u);
    EXPECT_EQ(out.cluster[v], clusters[k]) << k;
    EXPECT_EQ(out.kind[v], CurveKind::sharp);
    EXPECT_EQ(out.size[v], 0u);
    EXPECT_EQ(out.large[v], 0u);
  }
  EXPECT_FALSE(out.has_edge(j, a));
  // The border-to-sharp edge's new vertex is sharp, at its middle.
  bool found = false;
  for (std::uint32_t v = 5; v < out.vertex_count(); ++v)
    if ((out.position[v] - Vec3(3.5, 0.75, 0)).norm() < 1e-12) {
      found = true;
      EXPECT_EQ(out.kind[v], CurveKind::sharp);
    }
  EXPECT_TRUE(found);
  EXPECT_EQ(subdivide_long_edges(g, 2.0, &added).vertex_count(), g.vertex_count() + 1);  // 3.5 in 2
  EXPECT_EQ(added, 1u);
  // 0 (or less): unchanged; a huge edge against a tiny length: at most 256 pieces.
  EXPECT_EQ(subdivide_long_edges(g, 0.0, &added).vertex_count(), g.vertex_count());
  EXPECT_EQ(added, 0u);
  EXPECT_EQ(subdivide_long_edges(g, 1e-300, &added).vertex_count(), g.vertex_count() + 4 * 255);
}

// A boss: a cylinder of radius 10 h, its flat top a disc, the crease the top's rim; the line
// an octagon on the rim (chords of about 7.7 h, sagging 0.76 h inside it). Localised as it
// is, its vertices land on the rim but its edges still cut inside; cut into pieces of at most
// 1 h first, the pieces follow the rim. Measured: the line's samples a mean 0.58 h (at most
// 1.05 h) from the rim uncut, 0.10 h cut; between placed vertices at most 0.19 h (2 of the
// 65 vertices are left off the data's reach, as 2% of places on an even sample are: max_off).
TEST(SubdivideLongEdges, ABossRimLinedAsAnOctagonIsFollowedOnceCut) {
  const double h = 0.02, radius = 10 * h, sigma = 0.05 * h;
  Scene s = start(2);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> noise(0.0, sigma);
  const int side = static_cast<int>(2 * pi * radius * 12 * h / (h * h)), disc = static_cast<int>(pi * radius * radius / (h * h));
  for (int i = 0; i < side; ++i) {
    const double a = 2 * pi * u01(rng), z = -12 * h * u01(rng), r = radius + noise(rng);
    s.add(Vec3(r * std::cos(a), r * std::sin(a), z), 0, z > -1.5 * h);
  }
  for (int i = 0; i < disc; ++i) {
    const double a = 2 * pi * u01(rng), r = radius * std::sqrt(u01(rng));
    s.add(Vec3(r * std::cos(a), r * std::sin(a), noise(rng)), 1, r > radius - 1.5 * h);
  }
  s.finish();
  const int n = 8;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * pi * (k + 0.3 * u01(rng)) / n;
    const std::uint32_t v = s.vertex(Vec3(radius * std::cos(a), radius * std::sin(a), 0.3 * h));
    if (k > 0) s.line.add_edge(v - 1, v);
  }
  s.line.add_edge(0, n - 1);
  const auto rim_distance = [&](const Vec3& p) { return std::hypot(p.head<2>().norm() - radius, p.z()); };
  // Over samples every h / 20 along the edges (those between placed vertices, when given).
  const auto distances = [&](const LineGraph& g, const std::vector<FacesMeet>* placed) {
    double sum = 0, worst = 0;
    std::size_t count = 0;
    for (const auto& [a, b] : g.edges()) {
      if (placed && ((*placed)[a] != FacesMeet::placed || (*placed)[b] != FacesMeet::placed)) continue;
      for (int t = 0; t < 20; ++t) {
        const double d = rim_distance(g.position[a] + (t / 20.0) * (g.position[b] - g.position[a]));
        sum += d, worst = std::max(worst, d), ++count;
      }
    }
    return std::pair(sum / static_cast<double>(count), worst);
  };
  const LineGraph uncut = localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, false);
  std::size_t added = 0;
  const LineGraph pieces = subdivide_long_edges(s.line, h, &added);
  LocaliseStats st;
  std::vector<FacesMeet> meets;
  const LineGraph cut = localise_lines(pieces, s.all, s.points, s.clustering, h, LocaliseParams{}, false, &st,
                                       nullptr, &meets);
  EXPECT_GE(added, 8u * 7u);
  EXPECT_GE(st.moved, cut.vertex_count() * 9 / 10);
  for (std::uint32_t v = 0; v < cut.vertex_count(); ++v) EXPECT_EQ(cut.degree(v), 2u) << v;
  const auto [uncut_mean, uncut_worst] = distances(uncut, nullptr);
  EXPECT_GT(uncut_mean, 0.4 * h);
  EXPECT_GT(uncut_worst, 0.9 * h);
  EXPECT_LT(distances(cut, nullptr).first, 0.12 * h);
  EXPECT_LT(distances(cut, &meets).second, 0.25 * h);
}

TEST(LocaliseLines, OneAndTwoThreadsGiveTheSameBits) {
  const double h = 0.1;
  const Scene s = wedge(pi / 3, h, 0.3 * h, 6);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const LineGraph one = localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, true);
  omp_set_num_threads(2);
  const LineGraph two = localise_lines(s.line, s.all, s.points, s.clustering, h, LocaliseParams{}, true);
  omp_set_num_threads(saved);
  ASSERT_EQ(one.vertex_count(), two.vertex_count());
  for (std::uint32_t v = 0; v < one.vertex_count(); ++v) EXPECT_EQ(one.position[v], two.position[v]) << v;
}

TEST(LocaliseLines, MismatchedInputsAreRefused) {
  Scene s = wedge(pi / 2, 0.1, 0.0, 1);
  s.clustering.label.pop_back();
  EXPECT_THROW(localise_lines(s.line, s.all, s.points, s.clustering, 0.1, LocaliseParams{}, false), std::invalid_argument);
}
