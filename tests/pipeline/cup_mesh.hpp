// A test shape: an open box with walls t thick, its outer surface (half-width L, height H),
// its inner one (half-width L - t, floor at t) and the rim between them at z = H, as a
// thin-walled part's are. Each face two triangles of its own (not welded: sample_mesh
// samples it the same).
#pragma once

#include "sharplines/mesh.hpp"

#include <cmath>

namespace sharplines::test {

inline TriangleMesh thin_walled_cup(double L, double H, double t) {
  TriangleMesh mesh;
  const auto quad = [&](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const auto at = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {a, b, c, d});
    mesh.triangles.push_back({at, at + 1, at + 2});
    mesh.triangles.push_back({at, at + 2, at + 3});
  };
  // A box's four walls and its bottom, from half-width w, z from z0 to H.
  const auto box = [&](double w, double z0) {
    for (int k = 0; k < 4; ++k) {
      const double a = k * 3.141592653589793 / 2, b = (k + 1) * 3.141592653589793 / 2;
      const auto corner = [&](double angle, double z) {
        return Vec3(w * std::sqrt(2.0) * std::cos(angle + 3.141592653589793 / 4),
                    w * std::sqrt(2.0) * std::sin(angle + 3.141592653589793 / 4), z);
      };
      quad(corner(a, z0), corner(b, z0), corner(b, H), corner(a, H));
    }
    quad(Vec3(-w, -w, z0), Vec3(w, -w, z0), Vec3(w, w, z0), Vec3(-w, w, z0));
  };
  box(L, 0);
  box(L - t, t);
  const double m = L - t;  // the rim: four strips between the two squares at z = H
  quad(Vec3(-L, -L, H), Vec3(L, -L, H), Vec3(L, -m, H), Vec3(-L, -m, H));
  quad(Vec3(-L, m, H), Vec3(L, m, H), Vec3(L, L, H), Vec3(-L, L, H));
  quad(Vec3(-L, -m, H), Vec3(-m, -m, H), Vec3(-m, m, H), Vec3(-L, m, H));
  quad(Vec3(m, -m, H), Vec3(L, -m, H), Vec3(L, m, H), Vec3(m, m, H));
  return mesh;
}

}  // namespace sharplines::test
