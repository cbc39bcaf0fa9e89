// scan_mesh: the scanner simulator's views, their artefacts, and the ground truth restricted to
// what they saw (scan.hpp).
#include "sharplines/scan.hpp"

#include "sharplines/error.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

using sharplines::CurveKind;
using sharplines::ScanOptions;
using sharplines::TriangleMesh;
using sharplines::Vec3;

// The unit cube [0, 1]^3, two triangles a face, outward.
TriangleMesh cube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  return m;
}

// A square plate of side 1 at height z (z = 0 faces up, +z).
void add_square(TriangleMesh& m, double half, double z) {
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}});
  m.triangles.push_back({base, base + 1, base + 2});
  m.triangles.push_back({base, base + 2, base + 3});
}

Vec3 around(double azimuth_deg, double elevation_deg, double range) {
  const double a = azimuth_deg * std::numbers::pi / 180, e = elevation_deg * std::numbers::pi / 180;
  return Vec3(0.5, 0.5, 0.5) + range * Vec3(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
}

TEST(Scan, CubeSeenFromSixSidesHasItsTwelveEdgesSharp) {
  ScanOptions o;
  o.points = 30000;
  for (int axis = 0; axis < 3; ++axis)
    for (const double sign : {1.0, -1.0}) {
      const Vec3 d = sign * Vec3::Unit(axis) + 0.2 * Vec3(1, 2, 3).normalized();  // off-axis: no face edge-on
      o.positions.push_back(Vec3(0.5, 0.5, 0.5) + 4.0 * d.normalized());
    }
  const sharplines::ScanResult r = sharplines::scan_mesh(cube(), o);
  const sharplines::Curves& gt = r.sample.ground_truth;
  EXPECT_NEAR(gt.length(CurveKind::sharp), 12.0, 1e-9);
  EXPECT_NEAR(gt.length(CurveKind::border), 0.0, 1e-9);
  EXPECT_NEAR(gt.length(CurveKind::ambiguous), 0.0, 1e-9);
  EXPECT_GT(r.sample.cloud.size(), 20000u);
  EXPECT_LT(r.sample.cloud.size(), 45000u);
  EXPECT_NEAR(r.seen_area, 6.0, 1e-9);
  for (const Vec3& p : r.sample.cloud.points)  // clean: every point on the surface
    EXPECT_LT(std::min({std::abs(p.x()), std::abs(p.x() - 1), std::abs(p.y()), std::abs(p.y() - 1), std::abs(p.z()),
                        std::abs(p.z() - 1)}), 1e-5);
}

TEST(Scan, CubeSeenFromThreeAboveHasItsBottomSquareAsBorder) {
  ScanOptions o;
  o.points = 30000;
  o.positions = {around(0, 45, 4), around(120, 45, 4), around(240, 45, 4)};
  const sharplines::ScanResult r = sharplines::scan_mesh(cube(), o);
  const sharplines::Curves& gt = r.sample.ground_truth;
  // Top square and the four vertical edges: both faces seen. The bottom face is never seen:
  // its four edges are where the seen surface ends.
  EXPECT_NEAR(gt.length(CurveKind::sharp), 8.0, 1e-9);
  EXPECT_NEAR(gt.length(CurveKind::border), 4.0, 1e-9);
  for (const sharplines::Curve& c : gt.curves) {
    if (c.kind != CurveKind::border) continue;
    for (std::uint32_t v : c.vertices) EXPECT_EQ(gt.positions[v].z(), 0.0);
  }
  for (const Vec3& p : r.sample.cloud.points)  // nothing on the bottom face
    EXPECT_FALSE(p.z() < 1e-6 && std::min({p.x(), p.y(), 1 - p.x(), 1 - p.y()}) > 1e-3) << p.transpose();
}

// A box [-0.2, 0.2]^2 x [0, 0.4] standing on a plate of side 2 (z = 0), seen from one position
// at 35 degrees elevation: the box hides a shadow on the plate, and the seen surface ends at
// the shadow's outline: the convex hull of the box's corners projected from the eye onto the
// plate (a convex box; its bottom corners project onto themselves), less the box's footprint.
TEST(Scan, AnOcclusionShadowsOutlineIsBorderInTheGroundTruth) {
  TriangleMesh m;
  add_square(m, 1.0, 0.0);
  const TriangleMesh unit = cube();
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (const Vec3& p : unit.positions) m.positions.push_back(Vec3(0.4 * p.x() - 0.2, 0.4 * p.y() - 0.2, 0.4 * p.z()));
  for (const auto& t : unit.triangles) m.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  const double elevation = 35.0 * std::numbers::pi / 180.0, range = 4.0;
  const Vec3 eye(range * std::cos(elevation) * std::cos(0.3), range * std::cos(elevation) * std::sin(0.3),
                 range * std::sin(elevation));
  ScanOptions o;
  o.points = 30000;
  o.positions = {eye};
  const sharplines::ScanResult r = sharplines::scan_mesh(m, o);
  const sharplines::Curves& gt = r.sample.ground_truth;
  const double s = r.sample.spacing;

  // The shadow's outline on the plate (2D), and the distance to the box's footprint.
  std::vector<Eigen::Vector2d> corners;
  for (const Vec3& p : unit.positions) {
    const Vec3 v(0.4 * p.x() - 0.2, 0.4 * p.y() - 0.2, 0.4 * p.z());
    const Vec3 q = eye + (v - eye) * (eye.z() / (eye.z() - v.z()));
    corners.emplace_back(q.x(), q.y());
  }
  std::sort(corners.begin(), corners.end(), [](const auto& a, const auto& b) { return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y(); });
  std::vector<Eigen::Vector2d> hull;  // Andrew's monotone chain, counter-clockwise
  const auto turn = [](const Eigen::Vector2d& o2, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o2).x() * (b - o2).y() - (a - o2).y() * (b - o2).x();
  };
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const Eigen::Vector2d& c = corners[pass == 0 ? k : corners.size() - 1 - k];
      while (hull.size() >= start + 2 && turn(hull[hull.size() - 2], hull.back(), c) <= 0) hull.pop_back();
      hull.push_back(c);
    }
    hull.pop_back();
  }
  const auto segment_distance = [](const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d d = b - a;
    const double t = std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (q - a - t * d).norm();
  };
  const auto to_outline = [&](const Eigen::Vector2d& q) {
    double best = INFINITY;
    for (std::size_t k = 0; k < hull.size(); ++k) best = std::min(best, segment_distance(q, hull[k], hull[(k + 1) % hull.size()]));
    return best;
  };
  const auto inside = [&](const Eigen::Vector2d& q) {
    for (std::size_t k = 0; k < hull.size(); ++k)
      if (turn(hull[k], hull[(k + 1) % hull.size()], q) < 0) return false;
    return true;
  };
  const auto to_footprint = [](const Eigen::Vector2d& q) {
    const Eigen::Vector2d out = (q.cwiseAbs() - Eigen::Vector2d(0.2, 0.2)).cwiseMax(0.0);
    return out.norm();
  };
  const auto away = [&](const Vec3& p) {  // on the plate, off the box and off the plate's own rim
    return std::abs(p.z()) < 1e-9 && to_footprint(p.head<2>()) > 5.0 * s &&
           std::max(std::abs(p.x()), std::abs(p.y())) < 1.0 - 5.0 * s;
  };

  // Every border vertex on the plate away from the box lies on the outline, and the outline's
  // length away from the box is there (the chained band of border samples runs longer than
  // the line it follows: 1.10-1.14 over seeds 1-10).
  double border_length = 0.0;
  std::size_t vertices = 0;
  for (const sharplines::Curve& c : gt.curves) {
    if (c.kind != CurveKind::border) continue;
    for (std::size_t k = 0; k < c.vertices.size(); ++k) {
      const Vec3& p = gt.positions[c.vertices[k]];
      if (!away(p)) continue;
      ++vertices;
      // Within a row of returns of it on the seen side: the seen surface ends at the last
      // returns, as the cloud does. Rows come a pitch / cos(incidence) apart: at the shadow's
      // far end 1.18 s / 0.49 = 2.4 s (range 4.7 against about 4 for the cloud's s, incidence
      // 61 degrees), and the border sits within half the band (0.375 s) of where it ends.
      EXPECT_LT(to_outline(p.head<2>()), 3.0 * s) << p.transpose();
      if (inside(p.head<2>())) {
        EXPECT_LT(to_outline(p.head<2>()), 0.5 * s) << "in the shadow: " << p.transpose();
      }
      if (k + 1 < c.vertices.size() && away(gt.positions[c.vertices[k + 1]]))
        border_length += (gt.positions[c.vertices[k + 1]] - p).norm();
    }
  }
  double outline_length = 0.0;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2d a = hull[k], b = hull[(k + 1) % hull.size()];
    const int steps = 1000;
    for (int j = 0; j < steps; ++j) {
      const Eigen::Vector2d p = a + (j + 0.5) / steps * (b - a);
      if (away(Vec3(p.x(), p.y(), 0.0))) outline_length += (b - a).norm() / steps;
    }
  }
  EXPECT_GT(vertices, 50u);
  EXPECT_GT(outline_length, 0.5);  // the shadow is long enough to test
  EXPECT_GT(border_length, 0.95 * outline_length);
  EXPECT_LT(border_length, 1.3 * outline_length);
  EXPECT_NEAR(r.shadow_border_length, border_length, 0.1 * outline_length);

  // Nowhere else on the plate and nowhere on the seen faces of the box: its top is seen whole.
  for (const sharplines::Curve& c : gt.curves)
    for (const std::uint32_t v : c.vertices) {
      const Vec3& p = gt.positions[v];
      if (std::abs(p.z() - 0.4) < 1e-9) {
        EXPECT_NEAR(std::max(std::abs(p.x()), std::abs(p.y())), 0.2, 1e-9) << p.transpose();
      }
    }
}

TEST(Scan, RangeNoiseRunsAlongTheRaysWithTheSigmaAsked) {
  TriangleMesh plate;
  add_square(plate, 0.5, 0.0);
  ScanOptions o;
  o.points = 20000;
  o.positions = {Vec3(0, 0, 5)};  // straight above: normal incidence, the ray nearly along z
  o.range_noise = 0.5;
  const sharplines::ScanResult r = sharplines::scan_mesh(plate, o);
  double sum2 = 0;
  for (const Vec3& p : r.sample.cloud.points) sum2 += p.z() * p.z();
  const double sigma = std::sqrt(sum2 / static_cast<double>(r.sample.cloud.size()));
  EXPECT_NEAR(sigma / r.sample.spacing, 0.5, 0.05);
}

TEST(Scan, MixedPixelsLieBetweenTheSilhouetteAndWhatIsBehindIt) {
  TriangleMesh m;
  add_square(m, 0.5, 0.0);   // the part
  add_square(m, 3.0, -2.0);  // a wall behind it
  ScanOptions o;
  o.points = 30000;
  o.positions = {Vec3(0.3, 0.2, 6)};
  o.mixed_pixels = 0.02;
  const sharplines::ScanResult r = sharplines::scan_mesh(m, o);
  std::size_t mixed = 0, at_plate = 0;
  for (std::size_t i = 0; i < r.sample.cloud.size(); ++i) {
    const Vec3& p = r.sample.cloud.points[i];
    if (!r.mixed[i]) {
      EXPECT_TRUE(std::abs(p.z()) < 1e-5 || std::abs(p.z() + 2.0) < 1e-5);
      continue;
    }
    ++mixed;
    // Its ray from the scanner, where it crosses the plate's plane and the wall's.
    const Vec3& eye = o.positions[0];
    const auto from_axis_at = [&](double z) {
      const Vec3 q = eye + (p - eye) * ((eye.z() - z) / (eye.z() - p.z()));
      return std::max(std::abs(q.x()), std::abs(q.y()));
    };
    if (std::abs(from_axis_at(0.0) - 0.5) < 0.02) {  // grazing the plate's edge: between plate and wall
      ++at_plate;
      EXPECT_LT(p.z(), 1e-6);
      EXPECT_GT(p.z(), -2.0 - 1e-6);
    } else {  // grazing the wall's own edge, against nothing behind
      EXPECT_NEAR(from_axis_at(-2.0), 3.0, 0.02) << p.transpose();
    }
  }
  EXPECT_GT(at_plate, 0u);
  EXPECT_NEAR(static_cast<double>(mixed) / static_cast<double>(r.sample.cloud.size() - mixed), 0.02, 0.002);
}

TEST(Scan, MisregistrationMovesEachViewButTheFirstRigidly) {
  ScanOptions o;
  o.points = 20000;
  o.views = 4;
  const sharplines::ScanResult clean = sharplines::scan_mesh(cube(), o);
  o.misregistration = 0.5;
  const sharplines::ScanResult moved = sharplines::scan_mesh(cube(), o);
  ASSERT_EQ(clean.sample.cloud.size(), moved.sample.cloud.size());
  const double s = clean.sample.spacing;
  for (std::size_t i = 0; i < clean.sample.cloud.size(); ++i) {
    const double d = (clean.sample.cloud.points[i] - moved.sample.cloud.points[i]).norm();
    if (clean.view[i] == 0) EXPECT_EQ(d, 0.0);
    else EXPECT_LT(d, 1.01 * 0.5 * s * 2.0);  // the shift, plus a rotation moving the extent as much
  }
  EXPECT_EQ(clean.sample.ground_truth.length(CurveKind::sharp), moved.sample.ground_truth.length(CurveKind::sharp));
}

TEST(Scan, SameBitsWhateverTheThreadCount) {
  ScanOptions o;
  o.points = 20000;
  o.views = 5;
  o.range_noise = 0.3;
  o.mixed_pixels = 0.01;
  o.misregistration = 0.2;
  omp_set_num_threads(1);
  const sharplines::ScanResult one = sharplines::scan_mesh(cube(), o);
  omp_set_num_threads(2);
  const sharplines::ScanResult two = sharplines::scan_mesh(cube(), o);
  EXPECT_EQ(one.sample.cloud.points, two.sample.cloud.points);
  EXPECT_EQ(one.sample.ground_truth.positions, two.sample.ground_truth.positions);
}

TEST(Scan, RefusesBadOptions) {
  const auto message = [](ScanOptions o) {
    try {
      sharplines::scan_mesh(cube(), o);
    } catch (const sharplines::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ScanOptions o;
  o.views = 0;
  EXPECT_EQ(message(o), "--scan must be between 1 and 64 views (got 0)");
  o = {};
  o.mixed_pixels = 0.5;
  EXPECT_NE(message(o).find("--mixed-pixels must be between 0 and 0.2"), std::string::npos);
  o = {};
  o.positions = {Vec3(0.5, 0.5, 0.6)};
  EXPECT_EQ(message(o), "a scanner position lies inside the part's bounding sphere");
  o = {};
  o.positions = {Vec3(0.5, 0.5, 10.0)};
  o.max_incidence_deg = 0.5;  // a cube face seen straight on still returns
  EXPECT_EQ(message(o), "no error");
}

}  // namespace
