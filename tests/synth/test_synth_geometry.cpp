// The synthetic shapes against independent descriptions of their surfaces (shape_models.hpp):
// points on the surface, exact normals, area proportions, ground truth on the edges with the
// documented topology and length.
#include "shape_models.hpp"

#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numbers>
#include <numeric>

using namespace sharplines;
using synth_test::faces_at;
using synth_test::faces_of;

namespace {

constexpr double kPi = std::numbers::pi;

struct Case {
  std::string shape;
  bool equal_radii;
};
std::vector<Case> all_cases() {
  std::vector<Case> c;
  for (const std::string& s : shape_names()) c.push_back({s, false});
  c.push_back({"cylinders", true});
  return c;
}

SynthShape make(const Case& c, std::size_t points = 0) {
  SynthOptions o;
  o.points = points;
  o.equal_radii = c.equal_radii;
  return generate_shape(c.shape, o);
}

// Topology of the GT graph, vertices by index.
struct Topology {
  std::size_t vertices = 0, edges = 0, endpoints = 0, components = 0;
  std::map<std::size_t, std::size_t> degree_count;  // degree -> vertices (degree != 2)
  std::size_t cycles() const { return edges + components - vertices; }
};

Topology topology(const Curves& c) {
  std::vector<std::size_t> degree(c.positions.size(), 0);
  std::vector<std::uint32_t> parent(c.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  Topology t;
  const auto edge = [&](std::uint32_t a, std::uint32_t b) {
    ++degree[a], ++degree[b], ++t.edges;
    parent[find(a)] = find(b);
  };
  for (const Curve& cv : c.curves) {
    for (std::size_t i = 1; i < cv.vertices.size(); ++i) edge(cv.vertices[i - 1], cv.vertices[i]);
    if (cv.closed) edge(cv.vertices.back(), cv.vertices.front());
  }
  for (std::uint32_t v = 0; v < degree.size(); ++v) {
    if (degree[v] == 0) continue;
    ++t.vertices;
    if (find(v) == v) ++t.components;
    if (degree[v] == 1) ++t.endpoints;
    if (degree[v] != 2) ++t.degree_count[degree[v]];
  }
  return t;
}

double length_of(const Curves& c, CurveKind kind) {
  Curves only = c;
  only.curves.clear();
  for (const Curve& cv : c.curves)
    if (cv.kind == kind) only.curves.push_back(cv);
  return only.length();
}

std::size_t count_of(const Curves& c, CurveKind kind) {
  return std::count_if(c.curves.begin(), c.curves.end(), [kind](const Curve& cv) { return cv.kind == kind; });
}

// Length of one intersection loop of the unequal cylinders, by a fine polyline.
double intersection_loop_length(double r) {
  const int n = 200000;
  double len = 0;
  Vec3 prev(std::sqrt(1 - r * r), r, 0);
  for (int i = 1; i <= n; ++i) {
    const double t = 2 * kPi * i / n, c = std::cos(t);
    const Vec3 p(std::sqrt(1 - r * r * c * c), r * c, r * std::sin(t));
    len += (p - prev).norm();
    prev = p;
  }
  return len;
}

}  // namespace

TEST(SynthGeometry, EveryPointLiesOnTheAnalyticSurfaceWithItsExactNormal) {
  for (const Case& c : all_cases()) {
    SCOPED_TRACE(c.shape + (c.equal_radii ? " equal" : ""));
    const SynthShape s = make(c, 20'000);
    const auto faces = faces_of(c.shape, c.equal_radii);
    ASSERT_FALSE(faces.empty());
    std::size_t off = 0, bad_normal = 0;
    for (std::size_t i = 0; i < s.cloud.size(); ++i) {
      const std::vector<int> on = faces_at(faces, s.cloud.points[i]);
      if (on.empty()) {
        ++off;
        continue;
      }
      const Vec3 n = faces[on[0]].normal(s.cloud.points[i]);
      const double dot = c.shape == "plane" ? std::abs(n.dot(s.normals[i])) : n.dot(s.normals[i]);
      if (std::abs(s.normals[i].norm() - 1) > 1e-12 || dot < 1 - 1e-9) ++bad_normal;
    }
    EXPECT_EQ(off, 0u);
    EXPECT_EQ(bad_normal, 0u);
  }
}

TEST(SynthGeometry, CubeFacesGetOneSixthOfThePointsEach) {
  const SynthShape s = generate_shape("cube");
  const auto faces = faces_of("cube");
  std::vector<double> share(6, 0);
  for (const Vec3& p : s.cloud.points) share[faces_at(faces, p).at(0)] += 1.0 / s.cloud.size();
  const double sd = std::sqrt((1.0 / 6) * (5.0 / 6) / s.cloud.size());
  for (double f : share) EXPECT_NEAR(f, 1.0 / 6, 4 * sd);
}

TEST(SynthGeometry, AreasAndPointSharesMatchAnalyticAreas) {
  // Cone: bottom disc, cylinder, frustum (slant sqrt(1/2)), top disc.
  const std::map<std::string, std::vector<double>> areas{
      {"cone", {kPi, 2 * kPi, kPi * 1.5 * std::sqrt(0.5), kPi * 0.25}},
      {"lblock", {3, 3, 2, 1, 1, 1, 1, 2}},
      {"brick", {8 - 4 * kPi * 0.09 /* holes under the 4 tubes only */, 4 * 0.5, 4 * 0.5, 2 * 0.5, 2 * 0.5, 2 * kPi * 0.24, 2 * kPi * 0.24,
                 2 * kPi * 0.24, 2 * kPi * 0.24, 2 * kPi * 0.12, kPi * 0.09}},
  };
  for (const auto& [shape, expected] : areas) {
    SCOPED_TRACE(shape);
    const SynthShape s = generate_shape(shape, {.points = 60'000});
    const double total = std::accumulate(expected.begin(), expected.end(), 0.0);
    EXPECT_NEAR(s.spacing / std::sqrt(total / 60'000), 0.5, 0.01);  // s of uniform random points
    const auto faces = faces_of(shape);
    std::vector<double> share(faces.size(), 0);
    for (const Vec3& p : s.cloud.points) share[faces_at(faces, p).at(0)] += 1.0 / s.cloud.size();
    // The test's faces are listed in another order than the generator's for some shapes,
    // so compare sorted shares against sorted areas (the areas differ enough to pair up).
    std::vector<double> want;
    for (double a : expected) want.push_back(a / total);
    std::sort(want.begin(), want.end());
    std::sort(share.begin(), share.end());
    for (std::size_t i = 0; i < want.size(); ++i)
      EXPECT_NEAR(share[i], want[i], 4 * std::sqrt(want[i] * (1 - want[i]) / 60'000) + 1e-9);
  }
}

TEST(SynthGeometry, CylindersTrimmedAreaMatchesDirectIntegration) {
  for (bool equal : {false, true}) {
    const double r = equal ? 1.0 : 0.7;
    // A's surface inside B, integrated directly over theta (midpoint rule): 2 holes.
    const int n = 2'000'000;
    double holes = 0;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * kPi * (i + 0.5) / n, s2 = std::sin(t) * std::sin(t);
      if (s2 < r * r) holes += 2 * std::sqrt(r * r - s2) * 2 * kPi / n;
    }
    double inside = 0;  // B's surface inside A
    for (int i = 0; i < n; ++i) {
      const double t = 2 * kPi * (i + 0.5) / n, c = std::cos(t);
      inside += 2 * std::sqrt(1 - r * r * c * c) * r * 2 * kPi / n;
    }
    const double total = 2 * kPi * 3 - holes + 2 * kPi * r * 4 - inside + 2 * kPi + 2 * kPi * r * r;
    const SynthShape s = generate_shape("cylinders", {.points = 40'000, .equal_radii = equal});
    const double got = std::accumulate(s.face_area.begin(), s.face_area.end(), 0.0);
    EXPECT_NEAR(got, total, 1e-5 * total);
    EXPECT_EQ(s.face_area.size(), equal ? 8u : 7u);
    // A's lateral surface gets its share of the points.
    const auto faces = faces_of("cylinders", equal);
    double share = 0;
    for (const Vec3& p : s.cloud.points) share += faces_at(faces, p).at(0) == 0 ? 1.0 / s.cloud.size() : 0.0;
    const double want = (6 * kPi - holes) / total;
    EXPECT_NEAR(share, want, 4 * std::sqrt(want * (1 - want) / s.cloud.size()));
  }
}

TEST(SynthGeometry, FaceIdsAreTheDocumentedFaces) {
  const std::map<std::string, std::size_t> face_count{{"cube", 6}, {"opencube", 5}, {"lblock", 8},
                                                      {"cone", 4}, {"cylinders", 7}, {"brick", 11},
                                                      {"plane", 1}, {"sphere", 1}};
  for (const auto& [shape, count] : face_count) {
    SCOPED_TRACE(shape);
    const SynthShape s = generate_shape(shape, {.points = 20'000});
    ASSERT_EQ(s.face_area.size(), count);
    std::vector<std::size_t> used(count, 0);
    for (std::uint32_t f : s.face) ++used.at(f);
    for (std::size_t f = 0; f < count; ++f) EXPECT_GT(used[f], 0u) << "face " << f;
  }
}

TEST(SynthGeometry, GroundTruthHasTheDocumentedTopologyAndLength) {
  struct Want {
    std::size_t sharp, border;
    std::map<std::size_t, std::size_t> junctions;  // degree -> count
    std::size_t cycles;
    double sharp_length, border_length;
  };
  const double loop = intersection_loop_length(0.7);
  const double ring = 2 * kPi * 0.3;
  const std::map<std::string, Want> want{
      {"cube", {12, 0, {{3, 8}}, 5, 12, 0}},
      {"opencube", {8, 4, {{3, 8}}, 5, 8, 4}},
      {"lblock", {18, 0, {{3, 12}}, 7, 22, 0}},
      {"cone", {3, 0, {}, 3, 5 * kPi, 0}},
      {"cylinders", {6, 0, {}, 6, 4 * kPi + 2.8 * kPi + 2 * loop, 0}},
      {"cylinders equal", {8, 0, {{4, 2}}, 7, 0, 0}},  // length checked below
      {"brick", {14, 8, {{3, 8}}, 15, 12 + 2 + 6 * ring, 12 + 4 * ring}},
      {"plane", {0, 1, {}, 1, 0, 4}},
      {"sphere", {0, 0, {}, 0, 0, 0}},
  };
  for (const Case& c : all_cases()) {
    const std::string key = c.shape + (c.equal_radii ? " equal" : "");
    SCOPED_TRACE(key);
    const SynthShape s = make(c);
    const Curves& gt = s.ground_truth;
    const Want& w = want.at(key);
    EXPECT_EQ(gt.spacing, s.spacing);
    EXPECT_EQ(count_of(gt, CurveKind::sharp), w.sharp);
    EXPECT_EQ(count_of(gt, CurveKind::border), w.border);
    const Topology t = topology(gt);
    EXPECT_EQ(t.endpoints, 0u);
    std::map<std::size_t, std::size_t> junctions = t.degree_count;
    EXPECT_EQ(junctions, w.junctions);
    EXPECT_EQ(t.cycles(), w.cycles);
    if (key == "cylinders equal") {
      // 4 half-ellipses of semi-axes sqrt(2) and 1, by a fine polyline; 4 cap circles.
      double e = 0;
      const int n = 200000;
      for (int i = 0; i < n; ++i) {
        const double a = kPi * i / n, b = kPi * (i + 1) / n;
        e += (Vec3(std::sin(b), std::cos(b), std::sin(b)) - Vec3(std::sin(a), std::cos(a), std::sin(a))).norm();
      }
      EXPECT_NEAR(length_of(gt, CurveKind::sharp), 8 * kPi + 4 * e, 1e-4 * (8 * kPi + 4 * e));
    } else {
      EXPECT_NEAR(length_of(gt, CurveKind::sharp), w.sharp_length, 1e-4 * w.sharp_length);
    }
    EXPECT_NEAR(length_of(gt, CurveKind::border), w.border_length, 1e-4 * w.border_length);
  }
}

TEST(SynthGeometry, GroundTruthIsSampledFinelyOnTheEdgesOfTheSurface) {
  for (const Case& c : all_cases()) {
    SCOPED_TRACE(c.shape + (c.equal_radii ? " equal" : ""));
    const SynthShape s = make(c);
    const Curves& gt = s.ground_truth;
    const auto faces = faces_of(c.shape, c.equal_radii);
    std::vector<std::uint8_t> sharp(gt.positions.size(), 0), border(gt.positions.size(), 0);
    double longest = 0;
    for (const Curve& cv : gt.curves) {
      for (std::uint32_t v : cv.vertices) (cv.kind == CurveKind::sharp ? sharp : border)[v] = 1;
      const std::size_t n = cv.vertices.size();
      for (std::size_t i = 0; i + 1 < n + (cv.closed ? 1 : 0); ++i)
        longest = std::max(longest, (gt.positions[cv.vertices[(i + 1) % n]] - gt.positions[cv.vertices[i]]).norm());
    }
    EXPECT_LE(longest, s.spacing / 4);
    for (std::size_t v = 0; v < gt.positions.size(); ++v) {
      const std::size_t on = faces_at(faces, gt.positions[v], 1e-9).size();
      // A sharp point is where two faces meet; a border point is on one face's rim only.
      if (sharp[v]) {
        EXPECT_GE(on, 2u) << "vertex " << v;
      } else if (border[v]) {
        EXPECT_EQ(on, 1u) << "vertex " << v;
      }
    }
  }
}
