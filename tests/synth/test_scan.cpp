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
