#include "sharplines/fit.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>

using namespace sharplines;

namespace {

constexpr double pi = std::numbers::pi;

// Adds the vertices of a polyline as one curve; `shared` maps corner ids given by the caller
// to vertices made once, so that curves can meet at the same vertex.
struct Builder {
  Curves c;
  std::uint32_t add(const Vec3& p) {
    c.positions.push_back(p);
    return static_cast<std::uint32_t>(c.positions.size() - 1);
  }
  // A straight run from vertex a to vertex b with `inner` vertices between.
  void segment(std::uint32_t a, std::uint32_t b, int inner, double noise = 0.0, std::mt19937* rng = nullptr) {
    Curve cv;
    cv.vertices.push_back(a);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int k = 1; k <= inner; ++k) {
      Vec3 p = c.positions[a] + (c.positions[b] - c.positions[a]) * k / (inner + 1.0);
      if (rng) p += noise * Vec3(g(*rng), g(*rng), g(*rng));
      cv.vertices.push_back(add(p));
    }
    cv.vertices.push_back(b);
    c.curves.push_back(cv);
  }
  void loop(const std::vector<Vec3>& pts) {
    Curve cv;
    cv.closed = true;
    for (const Vec3& p : pts) cv.vertices.push_back(add(p));
    c.curves.push_back(cv);
  }
  void open(const std::vector<Vec3>& pts) {
    Curve cv;
    for (const Vec3& p : pts) cv.vertices.push_back(add(p));
    c.curves.push_back(cv);
  }
};

FitResult fit(const Curves& c, double tol) {
  FitParams p;
  p.tolerance = tol;
  return fit_curves(c, p);
}

// Consecutive primitives share their end point; a closed curve ends where it starts; every
// primitive's own geometry starts and ends at its points; no vertex is beyond the tolerance.
void expect_chained(const FitResult& r) {
  for (const FittedCurve& c : r.curves) {
    ASSERT_FALSE(c.primitives.empty());
    for (std::size_t k = 1; k < c.primitives.size(); ++k)
      EXPECT_EQ(c.primitives[k].start, c.primitives[k - 1].end);
    if (c.closed) {
      EXPECT_EQ(c.primitives.back().end, c.primitives.front().start);
    }
    EXPECT_LE(c.max_deviation, r.tolerance);
    for (const Primitive& p : c.primitives) {
      EXPECT_LE((point_at(p, r.points, 0.0) - r.points[p.start]).norm(), 1e-9);
      EXPECT_LE((point_at(p, r.points, 1.0) - r.points[p.end]).norm(), 1e-9);
      EXPECT_LE(p.max_deviation, r.tolerance);
    }
  }
}

std::vector<Vec3> circle(const Vec3& centre, const Vec3& normal, double radius, int n, double from = 0.0,
                         double to = 2 * pi, bool closed = true) {
  const Vec3 e1 = normal.unitOrthogonal(), e2 = normal.normalized().cross(e1);
  std::vector<Vec3> out;
  const int count = closed ? n : n + 1;
  for (int k = 0; k < count; ++k) {
    const double a = from + (to - from) * k / n;
    out.push_back(centre + radius * (std::cos(a) * e1 + std::sin(a) * e2));
  }
  return out;
}

}  // namespace

TEST(Fit, SquareLoopIsFourLinesMeetingAtFourSharedCorners) {
  std::vector<Vec3> pts;
  const Vec3 corner[4] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < 10; ++k) pts.push_back(corner[s] + (corner[(s + 1) % 4] - corner[s]) * k / 10.0);
  Builder b;
  b.loop(pts);
  const FitResult r = fit(b.c, 0.01);
  ASSERT_EQ(r.curves.size(), 1u);
  EXPECT_TRUE(r.curves[0].closed);
  ASSERT_EQ(r.curves[0].primitives.size(), 4u);
  std::set<std::uint32_t> ends;
  for (const Primitive& p : r.curves[0].primitives) {
    EXPECT_EQ(p.kind, PrimitiveKind::line);
    ends.insert(p.start);
    // each end is one of the corners, exactly
    double best = 1e9;
    for (const Vec3& c : corner) best = std::min(best, (r.points[p.start] - c).norm());
    EXPECT_EQ(best, 0.0);
  }
  EXPECT_EQ(ends.size(), 4u);
  expect_chained(r);
}

TEST(Fit, CubeWireframeIsTwelveLinesOnEightJunctions) {
  Builder b;
  std::uint32_t v[8];
  for (int i = 0; i < 8; ++i) v[i] = b.add(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) b.segment(v[i], v[i | bit], 30);
  const FitResult r = fit(b.c, 0.01);
  EXPECT_EQ(r.curves.size(), 12u);
  EXPECT_EQ(r.primitive_count(), 12u);
  EXPECT_EQ(r.primitive_count(PrimitiveKind::line), 12u);
  EXPECT_EQ(r.points.size(), 8u);
  EXPECT_EQ(r.junctions, 8u);
  for (const Vec3& p : r.points)  // relocation keeps exact corners where they are
    EXPECT_LE((p - p.array().round().matrix()).norm(), 1e-12);
  expect_chained(r);
}

TEST(Fit, JunctionWithHooksMovesToWhereTheArmsMeet) {
  // Three straight arms from the origin, whose detected junction sits 1.6 tolerances off,
  // each arm bending towards it over its last 2.5 tolerances (as detect's lines do).
  Builder b;
  const Vec3 off(0.004, 0.004, 0.003);
  const std::uint32_t j = b.add(off);
  for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}) {
    Curve cv;
    cv.vertices.push_back(j);
    for (int k = 1; k <= 100; ++k) {
      const double t = k * 0.01;
      const double hook = std::max(0.0, 1.0 - t / 0.01);  // fades out within 0.01
      cv.vertices.push_back(b.add(t * dir + hook * off));
    }
    b.c.curves.push_back(cv);
  }
  const FitResult r = fit(b.c, 0.004);
  EXPECT_EQ(r.primitive_count(), 3u);
  EXPECT_EQ(r.primitive_count(PrimitiveKind::line), 3u);
  EXPECT_LE(r.points[0].norm(), 1e-4);  // the junction, now at the arms' meeting point
  expect_chained(r);
}

TEST(Fit, SampledCircleIsOneCircleWithItsRadiusAndCentre) {
  const Vec3 centre(1, 2, 3), normal = Vec3(1, 1, 2).normalized();
  Builder b;
  b.loop(circle(centre, normal, 0.75, 120));
  const FitResult r = fit(b.c, 1e-3);
  ASSERT_EQ(r.primitive_count(), 1u);
  const Primitive& p = r.curves[0].primitives[0];
  EXPECT_EQ(p.kind, PrimitiveKind::circle);
  EXPECT_NEAR(p.radius, 0.75, 1e-9);
  EXPECT_LE((p.centre - centre).norm(), 1e-9);
  EXPECT_NEAR(std::abs(p.normal.dot(normal)), 1.0, 1e-9);
  EXPECT_EQ(p.start, p.end);
  EXPECT_NEAR((r.points[p.start] - centre).norm(), 0.75, 1e-9);
  expect_chained(r);
}

TEST(Fit, HalfCircleIsOneArcRunningFromStartToEnd) {
  const Vec3 centre(0, 0, 1), normal(0, 1, 1);
  Builder b;
  b.open(circle(centre, normal, 2.0, 50, 0.3, 0.3 + pi, false));
  const FitResult r = fit(b.c, 1e-3);
  ASSERT_EQ(r.primitive_count(), 1u);
  const Primitive& p = r.curves[0].primitives[0];
  EXPECT_EQ(p.kind, PrimitiveKind::arc);
  EXPECT_NEAR(p.radius, 2.0, 1e-9);
  EXPECT_NEAR(p.sweep, pi, 1e-9);
  EXPECT_LE((point_at(p, r.points, 0.5) - b.c.positions[25]).norm(), 1e-9);
  expect_chained(r);
}

TEST(Fit, SlotIsLinesAndArcsInTurn) {
  // A stadium: two straight sides and two half circles of radius 0.5.
  std::vector<Vec3> pts;
  for (int k = 0; k < 40; ++k) pts.push_back(Vec3(2.0 * k / 40, -0.5, 0));
  for (int k = 0; k < 30; ++k) {
    const double a = -pi / 2 + pi * k / 30;
    pts.push_back(Vec3(2 + 0.5 * std::cos(a), 0.5 * std::sin(a), 0));
  }
  for (int k = 0; k < 40; ++k) pts.push_back(Vec3(2.0 - 2.0 * k / 40, 0.5, 0));
  for (int k = 0; k < 30; ++k) {
    const double a = pi / 2 + pi * k / 30;
    pts.push_back(Vec3(0.5 * std::cos(a), 0.5 * std::sin(a), 0));
  }
  Builder b;
  b.loop(pts);
  const FitResult r = fit(b.c, 1e-3);
  EXPECT_EQ(r.primitive_count(PrimitiveKind::line), 2u);
  EXPECT_EQ(r.primitive_count(PrimitiveKind::arc), 2u);
  EXPECT_EQ(r.primitive_count(), 4u);
  for (const Primitive& p : r.curves[0].primitives)
    if (p.kind == PrimitiveKind::arc) {
      EXPECT_NEAR(p.radius, 0.5, 1e-9);
    }
  expect_chained(r);
}

TEST(Fit, HelixIsSplinesWithinTolerance) {
  std::vector<Vec3> pts;
  for (int k = 0; k <= 400; ++k) {
    const double a = 4 * pi * k / 400;
    pts.push_back(Vec3(std::cos(a), std::sin(a), 0.4 * a));
  }
  Builder b;
  b.open(pts);
  const FitResult r = fit(b.c, 2e-3);
  EXPECT_GE(r.primitive_count(PrimitiveKind::spline), 1u);
  EXPECT_EQ(r.primitive_count(PrimitiveKind::circle), 0u);
  // fewer primitives than the arcs alone would need
  EXPECT_LE(r.primitive_count(), 4u);
  expect_chained(r);
  // The spline also stays near the helix between the vertices.
  for (const Primitive& p : r.curves[0].primitives)
    for (int k = 0; k <= 200; ++k) {
      const Vec3 q = point_at(p, r.points, k / 200.0);
      EXPECT_NEAR(std::hypot(q.x(), q.y()), 1.0, 4e-3);
    }
}

TEST(Fit, CylinderIntersectionIsSplinesWithinTolerance) {
  // x^2 + z^2 = 1 meets y^2 + z^2 = 0.49: (0.7 cos a, 0.7 sin a... ) one of its two loops.
  std::vector<Vec3> pts;
  for (int k = 0; k < 300; ++k) {
    const double a = 2 * pi * k / 300;
    const double y = 0.7 * std::cos(a), z = 0.7 * std::sin(a);
    pts.push_back(Vec3(std::sqrt(1.0 - z * z), y, z));
  }
  Builder b;
  b.loop(pts);
  const FitResult r = fit(b.c, 2e-3);
  EXPECT_GE(r.primitive_count(PrimitiveKind::spline), 1u);
  EXPECT_EQ(r.primitive_count(PrimitiveKind::circle), 0u);
  expect_chained(r);
}

TEST(Fit, NoisyEdgesWithinToleranceStayLines) {
  std::mt19937 rng(7);
  Builder b;
  std::uint32_t v[4];
  const Vec3 corner[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int i = 0; i < 4; ++i) v[i] = b.add(corner[i]);
  for (int i = 0; i < 4; ++i) b.segment(v[i], v[(i + 1) % 4], 80, 0.002, &rng);  // sigma 0.002
  const FitResult r = fit(b.c, 0.01);  // 5 sigma
  EXPECT_EQ(r.primitive_count(), 4u);
  EXPECT_EQ(r.primitive_count(PrimitiveKind::line), 4u);
  EXPECT_EQ(r.points.size(), 4u);
  expect_chained(r);
}

TEST(Fit, RandomPolylinesAreCoveredWithinToleranceAndChained) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec3> pts{Vec3::Zero()};
    Vec3 dir(1, 0, 0);
    for (int k = 0; k < 150; ++k) {
      dir = (dir + 0.3 * Vec3(u(rng), u(rng), u(rng))).normalized();
      pts.push_back(pts.back() + 0.02 * dir);
    }
    Builder b;
    if (trial % 2) b.open(pts);
    else b.loop(pts);
    const FitResult r = fit(b.c, 0.005);
    expect_chained(r);
  }
}

TEST(Fit, ToleranceRule) {
  Builder b;
  b.open({Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.2, 0, 0), Vec3(0.5, 0, 0)});
  EXPECT_DOUBLE_EQ(fit_tolerance(b.c, 0.01, 0.002), 0.034);
  EXPECT_DOUBLE_EQ(fit_tolerance(b.c), 0.2);  // twice the median segment (0.1, 0.1, 0.3)
  b.c.spacing = 0.05;
  EXPECT_DOUBLE_EQ(fit_tolerance(b.c), 0.15);
}

TEST(Fit, RefusesAToleranceThatIsNotPositive) {
  Builder b;
  b.open({Vec3(0, 0, 0), Vec3(1, 0, 0)});
  EXPECT_THROW(fit(b.c, 0.0), std::invalid_argument);
  EXPECT_THROW(fit(b.c, -1.0), std::invalid_argument);
}

TEST(Fit, SampledNetworkKeepsTheSharedPoints) {
  Builder b;
  b.loop(circle(Vec3::Zero(), Vec3::UnitZ(), 1.0, 100));
  const FitResult r = fit(b.c, 1e-3);
  const Curves c = sample_fit(r, 0.01);
  ASSERT_EQ(c.curves.size(), 1u);
  EXPECT_TRUE(c.curves[0].closed);
  EXPECT_NEAR(c.length(), 2 * pi, 1e-3);
}

TEST(Fit, LoopThroughAJunctionStartsAndEndsAtIt) {
  // A square loop whose corner (0, 0, 0) is also the end of a stick going down in z.
  std::vector<Vec3> pts;
  const Vec3 corner[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < 10; ++k) pts.push_back(corner[s] + (corner[(s + 1) % 4] - corner[s]) * k / 10.0);
  Builder b;
  b.loop(pts);
  const std::uint32_t j = b.c.curves[0].vertices[0];
  const std::uint32_t end = b.add(Vec3(0, 0, -1));
  b.segment(j, end, 10);
  const FitResult r = fit(b.c, 0.01);
  ASSERT_EQ(r.curves.size(), 2u);
  EXPECT_EQ(r.primitive_count(PrimitiveKind::line), 5u);
  EXPECT_EQ(r.points.size(), 5u);
  const FittedCurve& loop = r.curves[0];
  EXPECT_TRUE(loop.closed);
  EXPECT_EQ(loop.primitives.front().start, loop.primitives.back().end);
  EXPECT_EQ(r.points[loop.primitives.front().start], Vec3::Zero());
  EXPECT_EQ(r.curves[1].primitives.front().start, loop.primitives.front().start);  // one shared junction
  expect_chained(r);
}
