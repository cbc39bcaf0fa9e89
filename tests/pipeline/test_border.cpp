#include "sharplines/border.hpp"
#include "sharplines/border_lines.hpp"
#include "sharplines/join_border.hpp"
#include "sharplines/measure.hpp"

#include "pipeline/ring_walk.hpp"
#include "pipeline/step1_fixture.hpp"

#include "sharplines/pipeline.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

using namespace sharplines;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Eigen::Vector3f> at_angles(const std::vector<double>& degrees, float r = 1.0f) {
  std::vector<Eigen::Vector3f> out;
  for (double a : degrees) {
    const double t = a * kPi / 180.0;
    out.emplace_back(r * static_cast<float>(std::cos(t)), r * static_cast<float>(std::sin(t)), 0.0f);
  }
  return out;
}

using Scan = test::WithStep1;

Scan step1_of(const PointCloud& cloud) { return test::with_step1(cloud); }

std::vector<std::uint8_t> border_of(const Scan& s, const BorderParams& params = {}) {
  return detect_border(s.points, s.step1.rings, s.step1.adjacency, s.step1.normals, s.step1.clustering, params);
}

// Distance of p (input coordinates) to the outline of the square [lo, hi]^2 in z = 0.
double to_square_outline(const Vec3& p, double lo, double hi) {
  return std::min({p.x() - lo, hi - p.x(), p.y() - lo, hi - p.y()});
}

std::size_t count(const std::vector<std::uint8_t>& flags) {
  std::size_t n = 0;
  for (std::uint8_t f : flags) n += f;
  return n;
}

// Connected components among vertices of degree >= 1, and the number of independent cycles.
std::pair<std::size_t, std::size_t> components_and_cycles(const ClusterGraph& g) {
  std::vector<std::uint8_t> seen(g.vertex_count(), 0);
  std::size_t components = 0, vertices = 0;
  for (std::uint32_t s = 0; s < g.vertex_count(); ++s) {
    if (seen[s] || g.degree(s) == 0) continue;
    ++components;
    std::vector<std::uint32_t> stack{s};
    seen[s] = 1;
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      ++vertices;
      for (std::uint32_t w : g.neighbours[v])
        if (!seen[w]) seen[w] = 1, stack.push_back(w);
    }
  }
  return {components, g.edge_count() + components - vertices};
}

}  // namespace

TEST(LargestRingGap, QuarterTurnsLeaveRightAngles) {
  const Eigen::Vector3f origin = Eigen::Vector3f::Zero(), up = Eigen::Vector3f::UnitZ();
  EXPECT_NEAR(largest_ring_gap(origin, up, at_angles({0, 90, 180, 270})), kPi / 2, 1e-6);
  EXPECT_NEAR(largest_ring_gap(origin, up, at_angles({0, 45, 90, 135, 180})), kPi, 1e-6);
  EXPECT_NEAR(largest_ring_gap(origin, up, at_angles({10, 350, 100, 200})), 150 * kPi / 180, 1e-6);
  // The normal sets the plane: the same ring in the xz plane, seen along y.
  std::vector<Eigen::Vector3f> xz;
  for (const auto& q : at_angles({0, 45, 90, 135, 180})) xz.emplace_back(q.x(), 0.0f, q.y());
  EXPECT_NEAR(largest_ring_gap(origin, Eigen::Vector3f::UnitY(), xz), kPi, 1e-6);
}

TEST(LargestRingGap, DuplicatesAndTooFewDirectionsCountAsNothing) {
  const Eigen::Vector3f origin = Eigen::Vector3f::Zero(), up = Eigen::Vector3f::UnitZ();
  auto ring = at_angles({0, 120, 240});
  ring.push_back(origin);  // a duplicate of the point has no direction
  EXPECT_NEAR(largest_ring_gap(origin, up, ring), 2 * kPi / 3, 1e-6);
  EXPECT_DOUBLE_EQ(largest_ring_gap(origin, up, at_angles({30})), 2 * kPi);
  EXPECT_DOUBLE_EQ(largest_ring_gap(origin, up, {}), 2 * kPi);
}

TEST(RingGapExceeds, AgreesWithLargestRingGapOnRandomNeighbourhoods) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::uniform_int_distribution<int> count(0, 12);
  const Eigen::Vector3f p(0.1f, -0.2f, 0.3f);
  int disagreements = 0, exceeded = 0, tried = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector3f normal = Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized();
    std::vector<Eigen::Vector3f> near;
    const int m = count(rng);
    for (int j = 0; j < m; ++j) near.push_back(p + Eigen::Vector3f(u(rng), u(rng), u(rng)));
    if (trial % 7 == 0 && m > 0) near.push_back(near.front());  // a repeated direction
    if (trial % 11 == 0) near.assign(3, p + Eigen::Vector3f(0.5f, 0.1f, 0));  // one direction only
    for (double degrees : {45.0, 90.0, 179.0, 200.0, 300.0}) {
      const double t = degrees * std::numbers::pi / 180.0;
      const double gap = largest_ring_gap(p, normal, near);
      if (std::abs(gap - t) < 1e-9) continue;  // a tie: either answer is right
      ++tried;
      exceeded += gap > t;
      disagreements += ring_gap_exceeds(p, normal, near, t) != (gap > t);
    }
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(exceeded, tried / 10);
  EXPECT_LT(exceeded, tried * 9 / 10);
}

TEST(DetectBorder, GridBorderIsExactlyItsOuterRow) {
  PointCloud grid;
  const int n = 30;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) grid.points.emplace_back(i, j, 0);
  const Scan s = step1_of(grid);
  const auto border = border_of(s);
  for (std::size_t p = 0; p < grid.size(); ++p) {
    const Vec3& q = grid.points[p];
    const bool outer = q.x() == 0 || q.y() == 0 || q.x() == n - 1 || q.y() == n - 1;
    EXPECT_EQ(border[p] != 0, outer) << q.transpose();
  }
  EXPECT_EQ(count(border), 4u * (n - 1));
}

TEST(DetectBorder, SparseStripeInsideAFaceIsNoBorder) {
  // Uniform random points in [0,1]^2, kept with probability 1/4 in the stripe 0.4 < x < 0.6:
  // a sharp density step of 4 (scanner sampling varies by 3, smoothly).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PointCloud cloud;
  while (cloud.size() < 8000) {
    const double x = u(rng), y = u(rng);
    if (x > 0.4 && x < 0.6 && u(rng) > 0.25) continue;
    cloud.points.emplace_back(x, y, 0.0);
  }
  const double spacing = std::sqrt(1.0 / 8000.0);  // of the dense part, about
  const Scan s = step1_of(cloud);
  const auto border = border_of(s);
  std::size_t near_outline = 0;
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    if (!border[p]) continue;
    const double d = to_square_outline(cloud.points[p], 0.0, 1.0);
    EXPECT_LT(d, 4 * spacing) << "interior border point at " << cloud.points[p].transpose();
    near_outline += d < 4 * spacing;
  }
  EXPECT_GT(near_outline, 4 * 0.8 / spacing);  // the outline, about one point per spacing
  // A single Delaunay ring would not do: its obtuse angles read as gaps inside the face.
  BorderParams one_ring;
  one_ring.ring_depth = 1;
  const auto naive = border_of(s, one_ring);
  std::size_t inside = 0;
  for (std::size_t p = 0; p < cloud.size(); ++p)
    inside += naive[p] && to_square_outline(cloud.points[p], 0.0, 1.0) > 4 * spacing;
  EXPECT_GT(inside, cloud.size() / 10);
}

TEST(DetectBorder, ScannerSampledPlaneHasItsBorderOnlyAtTheOutline) {
  SynthOptions options;
  options.sampling = Sampling::scanner;
  options.points = 8000;
  const SynthShape plane = generate_shape("plane", options);
  const Scan s = step1_of(plane.cloud);
  const auto border = border_of(s);
  for (std::size_t p = 0; p < plane.cloud.size(); ++p)
    if (border[p]) {
      EXPECT_LT(to_square_outline(plane.cloud.points[p], -0.5, 0.5), 6 * plane.spacing);  // spacing: s
    }
  EXPECT_GT(count(border), static_cast<std::size_t>(4 * 0.8 / (2 * plane.spacing)));  // one per 2 s
}

TEST(DetectBorder, ClosedCubeHasNoBorder) {
  SynthOptions options;
  options.points = 8000;
  for (Sampling sampling : {Sampling::uniform, Sampling::scanner}) {
    options.sampling = sampling;
    const Scan s = step1_of(generate_shape("cube", options).cloud);
    EXPECT_EQ(count(border_of(s)), 0u);
  }
}

// detect_border's shortcuts (the 1-ring, the rings of a gap's two sides, round by round)
// only decide what the definition decides: the ring_depth-ring of every point of a large
// cluster, its largest gap against the threshold. Compared point by point, small sets kept.
TEST(DetectBorder, ShortcutsDecideAsTheFullRingDepthTest) {
  struct Case {
    const char* shape;
    Sampling sampling;
    double noise;
  };
  std::size_t compared = 0, flagged = 0;
  for (const Case& c : {Case{"opencube", Sampling::uniform, 0.0}, Case{"opencube", Sampling::uniform, 0.6},
                        Case{"plane", Sampling::scanner, 0.6}, Case{"brick", Sampling::scanner, 0.0},
                        Case{"cube", Sampling::uniform, 2.0}}) {  // noise in s
    SCOPED_TRACE(c.shape);
    SynthOptions options;
    options.points = 6000;
    options.sampling = c.sampling;
    options.noise = c.noise;
    const Scan s = step1_of(generate_shape(c.shape, options).cloud);
    BorderParams params;
    params.min_points = 0;
    const auto border = border_of(s, params);
    const double mean = static_cast<double>(s.points.size()) / static_cast<double>(s.step1.clustering.count());
    detail::RingWalk walk;
    for (std::uint32_t p = 0; p < s.points.size(); ++p) {
      bool expected = false;
      if (static_cast<double>(s.step1.clustering.size[static_cast<std::size_t>(s.step1.clustering.label[p])]) >= mean) {
        walk.reach(p, s.step1.rings, params.ring_depth);
        std::vector<Eigen::Vector3f> near;
        for (std::uint32_t q : walk.members())
          if (q != p) near.push_back(s.points.p[q]);
        expected = largest_ring_gap(s.points.p[p], s.step1.normals[p], near) > params.angle_deg * kPi / 180.0;
        ++compared;
      }
      flagged += expected;
      ASSERT_EQ(border[p] != 0, expected) << "point " << p;
    }
  }
  EXPECT_GT(compared, 15000u);
  EXPECT_GT(flagged, 500u);  // the open shapes have a border to find
}

TEST(DetectBorder, SizesMustMatch) {
  const Scan s = step1_of(generate_shape("plane", SynthOptions{.points = 500}).cloud);
  std::vector<Eigen::Vector3f> normals = s.step1.normals;
  normals.pop_back();
  EXPECT_THROW(detect_border(s.points, s.step1.rings, s.step1.adjacency, normals, s.step1.clustering),
               std::invalid_argument);
}

TEST(BorderLines, PlaneBorderIsOneClosedLoop) {
  for (Sampling sampling : {Sampling::uniform, Sampling::scanner}) {
    SynthOptions options;
    options.sampling = sampling;
    options.points = 8000;
    const SynthShape plane = generate_shape("plane", options);
    const Scan s = step1_of(plane.cloud);
    const ClusterGraph lines = border_lines(s.points, s.step1.adjacency, border_of(s), mean_edge_length(s.points, s.step1.adjacency), 5, BorderParams{});
    ASSERT_GT(lines.vertex_count(), 0u);
    for (std::uint32_t v = 0; v < lines.vertex_count(); ++v) {
      EXPECT_EQ(lines.degree(v), 2u) << "vertex " << v;
      EXPECT_EQ(lines.kind[v], CurveKind::border);
      EXPECT_EQ(lines.cluster[v], -1);
      EXPECT_LT(to_square_outline(lines.position[v] + s.points.origin, -0.5, 0.5), 4 * plane.spacing);  // 4 s
    }
    EXPECT_EQ(components_and_cycles(lines), (std::pair<std::size_t, std::size_t>{1, 1}));
  }
}

TEST(BorderLines, NoBorderPointsNoLines) {
  const Scan s = step1_of(generate_shape("plane", SynthOptions{.points = 500}).cloud);
  const std::vector<std::uint8_t> none(s.points.size(), 0);
  EXPECT_EQ(border_lines(s.points, s.step1.adjacency, none, mean_edge_length(s.points, s.step1.adjacency), 5, BorderParams{}).vertex_count(), 0u);
}

TEST(JoinBorder, SharpEndsJoinTheNearestBorderVertexAndDoublesAreCleared) {
  // Border: the square loop through (0..10, 0..10) in unit steps. Sharp: a path from
  // (5,5) up to (5,8.5), its end 1.5 from the border vertex (5,10); and a short path along
  // the bottom side at y = 0.5 (a double of the border).
  LineGraph border;
  std::vector<Vec3> border_points;
  auto add = [&](double x, double y) {
    border.add_vertex(Vec3(x, y, 0), 1, false, -1, CurveKind::border);
    border_points.emplace_back(x, y, 0);
  };
  for (int i = 0; i < 10; ++i) add(i, 0);
  for (int i = 0; i < 10; ++i) add(10, i);
  for (int i = 0; i < 10; ++i) add(10 - i, 10);
  for (int i = 0; i < 10; ++i) add(0, 10 - i);
  for (std::uint32_t v = 0; v < 40; ++v) border.add_edge(v, (v + 1) % 40);
  LineGraph sharp;
  for (int i = 0; i < 8; ++i) {
    sharp.add_vertex(Vec3(5, 5 + 0.5 * i, 0), 1);
    if (i > 0) sharp.add_edge(static_cast<std::uint32_t>(i - 1), static_cast<std::uint32_t>(i));
  }
  for (int i = 0; i < 4; ++i) {
    sharp.add_vertex(Vec3(3 + i, 0.5, 0), 1);
    if (i > 0) sharp.add_edge(static_cast<std::uint32_t>(7 + i), static_cast<std::uint32_t>(8 + i));
  }
  JoinBorderDistances params;
  params.reach = 2.0;
  params.clear = 0.6;  // removes the bottom double (0.5 from the border)...
  params.far = 1.0;
  std::size_t joined = 0;
  const ClusterGraph g = join_border(sharp, border, border_points, params, &joined);
  ASSERT_EQ(g.vertex_count(), 8u + 40u);
  EXPECT_EQ(joined, 1u);  // (5,5) is 5 from the border: only (5,8.5) reaches it
  const std::uint32_t top = 8 + 25;  // border vertex (5,10)
  EXPECT_EQ(g.position[top], Vec3(5, 10, 0));
  EXPECT_TRUE(g.has_edge(7, top));
  EXPECT_EQ(g.edge_count(), 7u + 40u + 1u);
  for (std::uint32_t v = 0; v < 8; ++v) EXPECT_EQ(g.kind[v], CurveKind::sharp);
  for (std::uint32_t v = 8; v < g.vertex_count(); ++v) EXPECT_EQ(g.kind[v], CurveKind::border);

  // ...and with clear below 0.5 the double stays unless `far` takes it as a whole.
  params.clear = 0.4;
  EXPECT_EQ(join_border(sharp, border, border_points, params).vertex_count(), 8u + 40u);
  params.far = 0.4;
  EXPECT_EQ(join_border(sharp, border, border_points, params).vertex_count(), 12u + 40u);
}

// A knife edge: two faces at 60 degrees meeting along the x axis, both on the side y > 0 (a
// blade's rim, a thin wall's), or face A alone (a scan's border). A line of border vertices
// along the edge: sharp on the knife edge, border where face A ends, at noise 0 and 1 s; and
// border too where face A's noise is 1 s but the cloud's measured noise only 0.1 s (a scan's
// range noise grows at the grazing incidence its borders are seen at).
TEST(SharpenKnifeEdges, AKnifeEdgeIsSharpAFacesEndIsBorder) {
  const double h = 0.1, s = 0.5 * h;  // one point per h^2 on each face: s, the mean nearest-neighbour distance, about h / 2
  struct Case {
    bool knife;
    double sigma, measured;  // the points' noise, and the noise sharpen_knife_edges is told
  };
  for (const Case c : {Case{true, 0.0, 0.0}, Case{true, s, s}, Case{false, 0.0, 0.0}, Case{false, s, s},
                       Case{false, s, 0.1 * s}}) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(-15 * h, 15 * h), uy(0, 12 * h);
    std::normal_distribution<double> noise(0.0, c.sigma > 0 ? c.sigma : 1.0);
    const double a = 60.0 * kPi / 180.0;
    const Vec3 db(0, std::cos(a), std::sin(a)), nb(0, -std::sin(a), std::cos(a));
    WorkingPoints points;
    for (int i = 0; i < 2 * 30 * 12; ++i) {
      const bool face_b = c.knife && i % 2 == 1;
      if (!c.knife && i % 2 == 1) continue;
      const double x = ux(rng), t = uy(rng), z = c.sigma > 0 ? noise(rng) : 0.0;
      const Vec3 p = face_b ? Vec3(x, 0, 0) + t * db + z * nb : Vec3(x, t, z);
      points.p.push_back(p.cast<float>());
    }
    LineGraph lines;
    for (int k = 0; k <= 20; ++k) lines.add_vertex(Vec3((k - 10) * h, 0, 0), 0, false, -1, CurveKind::border);
    for (std::uint32_t k = 0; k < 20; ++k) lines.add_edge(k, k + 1);
    const std::size_t changed = sharpen_knife_edges(lines, points, 1.1 * h, c.measured, BorderParams{});
    std::size_t sharp = 0;
    for (CurveKind kind : lines.kind) sharp += kind == CurveKind::sharp;
    EXPECT_EQ(changed, sharp);
    const std::string what = std::string(c.knife ? "knife edge" : "face's end") + ", noise " +
                             std::to_string(c.sigma / s) + " s, told " + std::to_string(c.measured / s) + " s";
    if (c.knife)
      EXPECT_GE(sharp, 19u) << what;  // the ends may see only half the fold
    else
      EXPECT_EQ(sharp, 0u) << what;
    if (c.knife) {  // off: every border vertex stays border
      BorderParams off;
      off.fold_share = 0.0;
      for (CurveKind& kind : lines.kind) kind = CurveKind::border;
      EXPECT_EQ(sharpen_knife_edges(lines, points, 1.1 * h, c.measured, off), 0u);
    }
  }
  // Nothing to do without border vertices.
  LineGraph none;
  none.add_vertex(Vec3::Zero());
  WorkingPoints one;
  one.p.push_back(Eigen::Vector3f::Zero());
  EXPECT_EQ(sharpen_knife_edges(none, one, 0.1, 0.0), 0u);
}

// A knife edge made sharp gets its two faces: the ball's points split by their own plane (the
// blade's mid-plane), each half a plane, its normal outward (away from the other face), its
// direction into the face across the line. A 60 degree wedge along the x axis: face a the
// half-plane z = 0, y > 0 (outward -z), face b turned up by 60 degrees (outward
// (0, -sin 60, cos 60)); at noise 0 and 1 s. A face's end (one plane) is not described.
TEST(DescribeKnifeEdges, AWedgeGetsItsTwoFacesOutward) {
  const double h = 0.1, s = 0.5 * h, a = 60.0 * kPi / 180.0;
  const Vec3 db(0, std::cos(a), std::sin(a)), nb(0, -std::sin(a), std::cos(a));
  for (const bool knife : {true, false})
    for (const double sigma : {0.0, s}) {
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> ux(-15 * h, 15 * h), uy(0, 12 * h);
      std::normal_distribution<double> noise(0.0, sigma > 0 ? sigma : 1.0);
      WorkingPoints points;
      Clustering clustering;
      for (int i = 0; i < 2 * 30 * 12; ++i) {
        const bool face_b = i % 2 == 1;
        if (!knife && face_b) continue;
        const double x = ux(rng), t = uy(rng), z = sigma > 0 ? noise(rng) : 0.0;
        points.p.push_back((face_b ? Vec3(x, 0, 0) + t * db + z * nb : Vec3(x, t, z)).cast<float>());
        clustering.label.push_back(0);  // one cluster holds both faces
      }
      clustering.size = {static_cast<std::uint32_t>(points.size())};
      LineGraph lines;
      for (int k = 0; k <= 20; ++k) lines.add_vertex(Vec3((k - 10) * h, 0, 0), 0, false, -1, CurveKind::sharp);
      for (std::uint32_t k = 0; k < 20; ++k) lines.add_edge(k, k + 1);
      std::vector<std::uint32_t> all(21);
      for (std::uint32_t k = 0; k < 21; ++k) all[k] = k;
      std::vector<VertexSides> sides(21);
      for (VertexSides& vs : sides) vs.count = 1;  // the border side the localisation fitted
      std::vector<std::uint32_t> described;
      const std::size_t n = describe_knife_edges(lines, all, points, clustering, 6 * h, 10, 10.0, 1.1 * h, sides, &described);
      const std::string what = std::string(knife ? "wedge" : "face's end") + ", noise " + std::to_string(sigma / s) + " s";
      EXPECT_EQ(n, described.size()) << what;
      if (!knife) {
        EXPECT_EQ(n, 0u) << what;
        for (const VertexSides& vs : sides) EXPECT_EQ(vs.count, 1) << what;
        continue;
      }
      EXPECT_GE(n, 19u) << what;  // the ends of the line see half a ball
      const double tolerance = sigma > 0 ? 8.0 : 2.0;  // degrees
      const auto angle = [](const Vec3& u, const Vec3& v) { return std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * 180.0 / kPi; };
      for (std::uint32_t v : described) {
        ASSERT_EQ(sides[v].count, 2) << what;
        // Which side is face a: the one whose normal is nearer -z.
        const bool swapped = sides[v].side[1].normal.z() < sides[v].side[0].normal.z() && sides[v].side[1].normal.y() > -0.5;
        const VertexSide& fa = sides[v].side[swapped ? 1 : 0];
        const VertexSide& fb = sides[v].side[swapped ? 0 : 1];
        EXPECT_LT(angle(fa.normal, Vec3(0, 0, -1)), tolerance) << what << " vertex " << v;
        EXPECT_LT(angle(fb.normal, nb), tolerance) << what << " vertex " << v;
        EXPECT_LT(angle(fa.inward, Vec3(0, 1, 0)), tolerance) << what << " vertex " << v;
        EXPECT_LT(angle(fb.inward, db), tolerance) << what << " vertex " << v;
        EXPECT_EQ(fa.cluster, 0);
        EXPECT_LT(fa.reach, 2.5) << what;  // its points reach the rim (as curve_geometry.cpp relates faces)
      }
    }
}
