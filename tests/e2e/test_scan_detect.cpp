// The whole method on a simulated scan (scan.hpp, Embree): what a scanner's artefacts must
// not make (issue 27). Two boxes on a floor seen from 4 positions, with range noise of 0.5 s
// and 2% mixed pixels: the mixed pixels strewn behind every silhouette make no line off the
// part.
#include "sharplines/detect.hpp"
#include "sharplines/scan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

using namespace sharplines;

namespace {

struct Box {
  Vec3 lo, hi;
};

const std::array<Box, 3> kBoxes = {Box{{-3, -3, -0.2}, {4, 4, 0}}, Box{{0, 0, 0}, {1, 1, 0.6}},
                                   Box{{1.6, 0.2, 0}, {2.2, 0.8, 1.0}}};

TriangleMesh boxes() {
  TriangleMesh m;
  for (const Box& b : kBoxes) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (int i = 0; i < 8; ++i)
      m.positions.emplace_back(i & 1 ? b.hi.x() : b.lo.x(), i & 2 ? b.hi.y() : b.lo.y(), i & 4 ? b.hi.z() : b.lo.z());
    // Corners by bits (x 1, y 2, z 4); each face outward.
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      m.triangles.push_back({base + q[0], base + q[1], base + q[2]});
      m.triangles.push_back({base + q[0], base + q[2], base + q[3]});
    }
  }
  return m;
}

// Distance from p to the nearest box surface (outside a box: to the box; inside: to its
// nearest face). The floor's top under the boxes counts too: a lower bound, enough here.
double off_part(const Vec3& p) {
  double best = INFINITY;
  for (const Box& b : kBoxes) {
    const Vec3 outside = (b.lo - p).cwiseMax(p - b.hi).cwiseMax(Vec3::Zero());
    const double inside = std::min((p - b.lo).minCoeff(), (b.hi - p).minCoeff());
    best = std::min(best, outside.norm() > 0 ? outside.norm() : inside);
  }
  return best;
}

}  // namespace

// Measured: 9.6% of the line vertices over 2 s off the part while the mixed pixels' sparse
// sets were joined over any ring edge (outliers.cpp), 2.0% since (and none of the border's).
TEST(ScanDetect, MixedPixelsMakeNoLineOffThePart) {
  ScanOptions o;
  o.views = 4;
  o.points = 65'000;
  o.range_noise = 0.5;
  o.mixed_pixels = 0.02;
  const ScanResult scan = scan_mesh(boxes(), o);
  const double s = scan.sample.spacing;
  ASSERT_GT(s, 0.0);
  const Detection d = detect(scan.sample.cloud);
  std::size_t vertices = 0, off = 0, border_off = 0;
  for (const Curve& c : d.curves.curves)
    for (std::uint32_t v : c.vertices) {
      const bool far = off_part(d.curves.positions[v]) > 2 * s;
      ++vertices, off += far;
      border_off += far && c.kind == CurveKind::border;
    }
  ASSERT_GT(vertices, 500u);
  EXPECT_LT(static_cast<double>(off), 0.05 * static_cast<double>(vertices));
  EXPECT_LT(static_cast<double>(border_off), 0.01 * static_cast<double>(vertices));
}
