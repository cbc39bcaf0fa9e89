// Small hand-built line sets with known answers, shared by the eval tests.
#pragma once

#include "sharplines/types.hpp"

#include <array>
#include <vector>

namespace sharplines::test {

// Appends a straight polyline a -> b cut into `pieces` segments.
inline void add_polyline(Curves& c, const Vec3& a, const Vec3& b, int pieces, CurveKind kind = CurveKind::sharp) {
  Curve curve;
  curve.kind = kind;
  for (int i = 0; i <= pieces; ++i) {
    curve.vertices.push_back(std::uint32_t(c.positions.size()));
    c.positions.push_back(a + (double(i) / pieces) * (b - a));
  }
  c.curves.push_back(curve);
}

// A closed square loop of side `side` at height z, one vertex per corner.
inline void add_square(Curves& c, double side, double z, CurveKind kind = CurveKind::sharp) {
  Curve curve;
  curve.kind = kind;
  curve.closed = true;
  for (const auto& [x, y] : std::array<std::array<double, 2>, 4>{{{0, 0}, {side, 0}, {side, side}, {0, side}}}) {
    curve.vertices.push_back(std::uint32_t(c.positions.size()));
    c.positions.emplace_back(x, y, z);
  }
  c.curves.push_back(curve);
}

// The 12 edges of the unit cube, each a separate polyline of `pieces` segments whose end
// vertices repeat the corner positions (as a file of separate polylines would).
inline Curves cube_edges(int pieces, double spacing = 0.01) {
  Curves c;
  c.spacing = spacing;
  for (int a = 0; a < 8; ++a)
    for (int axis = 0; axis < 3; ++axis) {
      if (a & (1 << axis)) continue;
      const Vec3 p(a & 1, (a >> 1) & 1, (a >> 2) & 1);
      Vec3 q = p;
      q[axis] = 1;
      add_polyline(c, p, q, pieces);
    }
  return c;
}

}  // namespace sharplines::test
