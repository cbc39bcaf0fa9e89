#include "sharplines/smooth.hpp"

#include "pipeline/spatial_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace sharplines;

namespace {

constexpr double pi = 3.141592653589793;

LineGraph polyline(const std::vector<Vec3>& pts, bool closed) {
  LineGraph g;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::uint32_t v = g.add_vertex(pts[i], 1);
    if (i > 0) g.add_edge(v - 1, v);
  }
  if (closed) g.add_edge(0, static_cast<std::uint32_t>(pts.size() - 1));
  return g;
}

double mean_radius(const ClusterGraph& g) {
  double r = 0;
  for (const auto& p : g.position) r += p.head<2>().norm();
  return r / static_cast<double>(g.vertex_count());
}

double radius_spread(const ClusterGraph& g) {
  const double m = mean_radius(g);
  double s = 0;
  for (const auto& p : g.position) s += std::pow(p.head<2>().norm() - m, 2);
  return std::sqrt(s / static_cast<double>(g.vertex_count()));
}

}  // namespace

TEST(SmoothTaubin, StraightPolylineStaysStraightAndEndsStay) {
  std::vector<Vec3> pts;
  double x = 0;
  for (int i = 0; i < 30; ++i) pts.emplace_back(x, 2.0, -1.0), x += 0.5 + 0.1 * (i % 3);
  const ClusterGraph s = smooth_taubin(polyline(pts, false), 0.5, -0.53, 20);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_DOUBLE_EQ(s.position[i].y(), 2.0);
    EXPECT_DOUBLE_EQ(s.position[i].z(), -1.0);
  }
  EXPECT_EQ(s.position.front(), pts.front());
  EXPECT_EQ(s.position.back(), pts.back());
}

TEST(SmoothTaubin, NoisyCircleDoesNotShrink) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<Vec3> pts;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n, r = 1.0 + noise(rng);
    pts.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  }
  const LineGraph g = polyline(pts, true);
  const ClusterGraph s = smooth_taubin(g, 0.5, -0.53, 20);
  EXPECT_NEAR(mean_radius(s), 1.0, 0.01);
  EXPECT_LT(radius_spread(s), 0.5 * radius_spread(g));  // the noise is smoothed out
}

TEST(SmoothTaubin, JunctionsDoNotMove) {
  // A theta: junctions 0 and 1 joined by three bent paths.
  LineGraph g;
  g.add_vertex(Vec3(0, 0, 0), 1);
  g.add_vertex(Vec3(10, 0, 0), 1);
  for (double y : {-3.0, 0.5, 4.0}) {
    std::uint32_t prev = 0;
    for (int i = 1; i < 10; ++i) {
      const std::uint32_t v = g.add_vertex(Vec3(i, y * std::sin(pi * i / 10) + 0.1 * (i % 2), 0), 1);
      g.add_edge(prev, v);
      prev = v;
    }
    g.add_edge(prev, 1);
  }
  const ClusterGraph s = smooth_taubin(g, 0.5, -0.53, 20);
  EXPECT_EQ(s.position[0], g.position[0]);
  EXPECT_EQ(s.position[1], g.position[1]);
  EXPECT_NE(s.position[5], g.position[5]);
}

namespace {

// Two half planes meeting at the x axis: A = {z = 0, y > 0} (cluster 0), B = {y = 0, z > 0}
// (cluster 1), sampled on a grid of step h, and 20 single-point clusters (2..21) near the
// axis, off it by up to 0.4 h. A third face C = {y = z, y < 0}... is not needed here.
struct Wedge {
  WorkingPoints points;
  Clustering clustering;
  ClusterGraph all;
  LineGraph line;
};

Wedge make_wedge(double h, bool second_face) {
  Wedge w;
  auto add_point = [&](const Vec3& p, std::int32_t label) {
    w.points.p.push_back(p.cast<float>());
    w.clustering.label.push_back(label);
  };
  for (int i = -5; i <= 25; ++i)
    for (int j = 1; j <= 8; ++j) {
      add_point(Vec3(i * h, j * h, 0), 0);
      add_point(second_face ? Vec3(i * h, 0, j * h) : Vec3(i * h, j * h, 0.0001 * j), 1);
    }
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> off(-0.4 * h, 0.4 * h);
  std::vector<Vec3> line;
  for (int k = 0; k < 20; ++k) {
    line.emplace_back(k * h, std::abs(off(rng)) * 0.5 + 0.1 * h, std::abs(off(rng)) * 0.5 + 0.1 * h);
    add_point(line.back(), 2 + k);
  }
  w.clustering.size.assign(22, 1);
  w.clustering.size[0] = w.clustering.size[1] = 31 * 8;
  w.all.add_vertex(Vec3(10 * h, 4 * h, 0), 248, true, 0);
  w.all.add_vertex(Vec3(10 * h, 0, 4 * h), 248, true, 1);
  for (int k = 0; k < 20; ++k) {
    const std::uint32_t v = w.all.add_vertex(line[static_cast<std::size_t>(k)], 1, false, 2 + k);
    w.all.add_edge(v, 0), w.all.add_edge(v, 1);
    const std::uint32_t u = w.line.add_vertex(line[static_cast<std::size_t>(k)], 1, false, 2 + k);
    if (k > 0) w.line.add_edge(u - 1, u);
  }
  return w;
}

}  // namespace

TEST(SmoothSnap, VerticesNearTwoPlanesLandOnTheirIntersection) {
  const double h = 0.1;
  const Wedge w = make_wedge(h, true);
  SmoothParams p;
  SnapStats st;
  const ClusterGraph s = smooth_snap(w.line, w.all, w.points, w.clustering, h, p, &st);
  EXPECT_EQ(st.snapped, 20u);
  EXPECT_EQ(st.fell_back, 0u);
  for (std::uint32_t v = 0; v < s.vertex_count(); ++v) {
    EXPECT_NEAR(s.position[v].y(), 0.0, 1e-5) << v;
    EXPECT_NEAR(s.position[v].z(), 0.0, 1e-5) << v;
    EXPECT_NEAR(s.position[v].x(), w.line.position[v].x(), 0.5 * h) << v;
  }
}

TEST(SmoothSnap, NearlyParallelFacesFallBackToTaubin) {
  const double h = 0.1;
  const Wedge w = make_wedge(h, false);  // the two faces are the same plane
  SmoothParams p;
  SnapStats st;
  const ClusterGraph s = smooth_snap(w.line, w.all, w.points, w.clustering, h, p, &st);
  EXPECT_EQ(st.snapped, 0u);
  EXPECT_EQ(st.fell_back, 20u);
  EXPECT_EQ(s.position, smooth_taubin(smooth_taubin(w.line, 0.5, -0.53, 20), 0.5, -0.53, 2).position);
  EXPECT_THROW(smooth_snap(w.line, w.all, WorkingPoints{}, w.clustering, h, p), std::invalid_argument);
}

TEST(SmoothSnap, PointsInMortonOrderGiveTheSameLinesAsAnyOther) {
  // Points in Morton order are searched by ranges of that order, others through a tree:
  // both must keep the same points (a point more or less moves a fit far above 1e-12).
  const double h = 0.1;
  const Wedge w = make_wedge(h, true);
  const std::vector<std::uint32_t> order = detail::morton_order(w.points.p);
  ASSERT_FALSE(detail::is_identity(order));  // the wedge is built in another order
  Wedge sorted = w;
  sorted.points.p = detail::gather(w.points.p, order);
  for (std::size_t s = 0; s < order.size(); ++s) sorted.clustering.label[s] = w.clustering.label[order[s]];
  ASSERT_TRUE(detail::MortonRanges(sorted.points.p).valid());
  ASSERT_FALSE(detail::MortonRanges(w.points.p).valid());
  for (const double radius : {1.0, 3.0, 7.5}) {
    SmoothParams p;
    p.radius = radius;
    SnapStats a, b;
    const ClusterGraph by_tree = smooth_snap(w.line, w.all, w.points, w.clustering, h, p, &a);
    const ClusterGraph by_ranges = smooth_snap(w.line, w.all, sorted.points, sorted.clustering, h, p, &b);
    EXPECT_EQ(a.snapped, b.snapped);
    EXPECT_EQ(a.fell_back, b.fell_back);
    // The same points fitted, summed in another order: equal up to rounding.
    for (std::uint32_t v = 0; v < by_tree.vertex_count(); ++v)
      EXPECT_LT((by_tree.position[v] - by_ranges.position[v]).norm(), 1e-12) << radius << " " << v;
  }
}
