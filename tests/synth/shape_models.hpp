// Independent descriptions of the synthetic shapes' faces, written from their documentation
// (synth.hpp), for checking the generator: for each face, the distance of a point to its
// analytic surface when the point projects inside the face, and its outward normal.
#pragma once

#include "sharplines/synth.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace synth_test {

using sharplines::Vec3;

constexpr double kEps = 1e-9;
constexpr double kFar = std::numeric_limits<double>::infinity();

struct Face {
  std::function<double(const Vec3&)> dist;  // kFar when the point is not over the face
  std::function<Vec3(const Vec3&)> normal;  // outward unit normal
};

inline bool within(double v, double lo, double hi) { return v >= lo - kEps && v <= hi + kEps; }

// Plane coordinate k == c over the box lo..hi of the other two coordinates (unused: any).
inline Face plane_face(int k, double c, Vec3 lo, Vec3 hi, double sign,
                       std::function<bool(const Vec3&)> keep = nullptr) {
  return {[=](const Vec3& p) {
            for (int j = 0; j < 3; ++j)
              if (j != k && !within(p[j], lo[j], hi[j])) return kFar;
            if (keep && !keep(p)) return kFar;
            return std::abs(p[k] - c);
          },
          [=](const Vec3&) { return Vec3(sign * Vec3::Unit(k)); }};
}

// Cylinder of axis coordinate k through `centre` with the given radius, axial range lo..hi.
inline Face cylinder_face(int k, Vec3 centre, double radius, double lo, double hi,
                          std::function<bool(const Vec3&)> keep = nullptr) {
  return {[=](const Vec3& p) {
            Vec3 d = p - centre;
            if (!within(d[k], lo, hi)) return kFar;
            if (keep && !keep(p)) return kFar;
            d[k] = 0;
            return std::abs(d.norm() - radius);
          },
          [=](const Vec3& p) {
            Vec3 d = p - centre;
            d[k] = 0;
            return Vec3(d.normalized());
          }};
}

// Disc of axis coordinate k at `centre`, outward along sign * e_k.
inline Face disc_face(int k, Vec3 centre, double radius, double sign) {
  return {[=](const Vec3& p) {
            Vec3 d = p - centre;
            const double h = d[k];
            d[k] = 0;
            if (d.norm() > radius + kEps) return kFar;
            return std::abs(h);
          },
          [=](const Vec3&) { return Vec3(sign * Vec3::Unit(k)); }};
}

inline std::vector<Face> faces_of(const std::string& shape, bool equal_radii = false) {
  std::vector<Face> f;
  const Vec3 any(-1e9, -1e9, -1e9), all(1e9, 1e9, 1e9);
  if (shape == "cube" || shape == "opencube") {
    const Vec3 lo(-0.5, -0.5, -0.5), hi(0.5, 0.5, 0.5);
    for (int k = 0; k < 3; ++k)
      for (double s : {1.0, -1.0})
        if (!(shape == "opencube" && k == 2 && s > 0)) f.push_back(plane_face(k, 0.5 * s, lo, hi, s));
  } else if (shape == "lblock") {
    const auto in_l = [](const Vec3& p) {
      return (within(p.x(), 0, 2) && within(p.y(), 0, 1)) || (within(p.x(), 0, 1) && within(p.y(), 0, 2));
    };
    f.push_back(plane_face(2, 1.0, any, all, 1.0, in_l));
    f.push_back(plane_face(2, 0.0, any, all, -1.0, in_l));
    f.push_back(plane_face(1, 0.0, Vec3(0, 0, 0), Vec3(2, 0, 1), -1.0));
    f.push_back(plane_face(0, 2.0, Vec3(0, 0, 0), Vec3(0, 1, 1), 1.0));
    f.push_back(plane_face(1, 1.0, Vec3(1, 0, 0), Vec3(2, 0, 1), 1.0));   // concave corner side
    f.push_back(plane_face(0, 1.0, Vec3(0, 1, 0), Vec3(0, 2, 1), 1.0));
    f.push_back(plane_face(1, 2.0, Vec3(0, 0, 0), Vec3(1, 0, 1), 1.0));
    f.push_back(plane_face(0, 0.0, Vec3(0, 0, 0), Vec3(0, 2, 1), -1.0));
  } else if (shape == "cone") {
    f.push_back(disc_face(2, Vec3(0, 0, 0), 1.0, -1.0));
    f.push_back(cylinder_face(2, Vec3(0, 0, 0), 1.0, 0.0, 1.0));
    // rho = 1 - (z - 1) for z in [1, 1.5]; the distance is |rho - R(z)| cos(45 deg).
    f.push_back({[](const Vec3& p) {
                   if (!within(p.z(), 1, 1.5)) return kFar;
                   return std::abs(std::hypot(p.x(), p.y()) - (2.0 - p.z())) / std::sqrt(2.0);
                 },
                 [](const Vec3& p) {
                   const Vec3 radial = Vec3(p.x(), p.y(), 0).normalized();
                   return Vec3((radial + Vec3(0, 0, 1)).normalized());
                 }});
    f.push_back(disc_face(2, Vec3(0, 0, 1.5), 0.5, 1.0));
  } else if (shape == "plane") {
    f.push_back(plane_face(2, 0.0, Vec3(-0.5, -0.5, 0), Vec3(0.5, 0.5, 0), 1.0));
  } else if (shape == "sphere") {
    f.push_back({[](const Vec3& p) { return std::abs(p.norm() - 1.0); },
                 [](const Vec3& p) { return Vec3(p.normalized()); }});
  } else if (shape == "cylinders") {
    const double r = equal_radii ? 1.0 : 0.7;
    const auto outside_b = [r](const Vec3& p) { return p.y() * p.y() + p.z() * p.z() >= r * r - kEps; };
    const auto outside_a = [](const Vec3& p) { return p.x() * p.x() + p.y() * p.y() >= 1.0 - kEps; };
    f.push_back(cylinder_face(2, Vec3::Zero(), 1.0, -1.5, 1.5, outside_b));
    f.push_back(cylinder_face(0, Vec3::Zero(), r, -2.0, 2.0, outside_a));
    f.push_back(disc_face(2, Vec3(0, 0, 1.5), 1.0, 1.0));
    f.push_back(disc_face(2, Vec3(0, 0, -1.5), 1.0, -1.0));
    f.push_back(disc_face(0, Vec3(2, 0, 0), r, 1.0));
    f.push_back(disc_face(0, Vec3(-2, 0, 0), r, -1.0));
  } else if (shape == "brick") {
    const std::vector<Vec3> feet{{-1.3, -0.5, 0}, {1.3, -0.5, 0}, {1.3, 0.5, 0}, {-1.3, 0.5, 0}, {0, 0, 0}};
    const auto off_feet = [feet](const Vec3& p) {  // holes under the four tubes only
      for (int i = 0; i < 4; ++i)
        if (std::hypot(p.x() - feet[i].x(), p.y() - feet[i].y()) < 0.3 - kEps) return false;
      return true;
    };
    const Vec3 lo(-2, -1, -0.5), hi(2, 1, 0);
    f.push_back(plane_face(2, 0.0, lo, hi, 1.0, off_feet));
    for (int k = 0; k < 2; ++k)
      for (double s : {1.0, -1.0}) f.push_back(plane_face(k, s * hi[k], lo, hi, s));
    for (int i = 0; i < 4; ++i) f.push_back(cylinder_face(2, feet[i], 0.3, 0.0, 0.8));
    f.push_back(cylinder_face(2, feet[4], 0.3, -0.4, 0.0));  // the small one hangs below
    f.push_back(disc_face(2, Vec3(0, 0, -0.4), 0.3, -1.0));
  }
  return f;
}

// Indices of the faces a point lies on (within tol).
inline std::vector<int> faces_at(const std::vector<Face>& faces, const Vec3& p, double tol = 1e-9) {
  std::vector<int> on;
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (faces[i].dist(p) <= tol) on.push_back(static_cast<int>(i));
  return on;
}

}  // namespace synth_test
