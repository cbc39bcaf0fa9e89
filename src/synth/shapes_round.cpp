// The shapes with curved faces: cone, sphere, crossing cylinders, brick.
#include "detail.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sharplines::synth_detail {

namespace {
constexpr double kPi = std::numbers::pi;
}

ShapeSpec make_cone() {
  ShapeSpec s;
  const Vec3 z = Vec3::UnitZ();
  s.patches.push_back(disc(Vec3::Zero(), -z, 1.0, 0));
  s.patches.push_back(cylinder_side(Vec3::Zero(), z, 1.0, 0.0, 1.0, 1));
  s.patches.push_back(cone_side(Vec3::Zero(), z, 1.0, 1.0, 0.5, 1.5, 2));
  s.patches.push_back(disc(Vec3(0, 0, 1.5), z, 0.5, 3));
  for (const Patch& p : s.patches) s.face_area.push_back(p.area);
  s.ground_truth = [z](GtBuilder& gt) {
    gt.circle(Vec3::Zero(), z, 1.0, CurveKind::sharp);
    gt.circle(Vec3(0, 0, 1), z, 1.0, CurveKind::sharp);
    gt.circle(Vec3(0, 0, 1.5), z, 0.5, CurveKind::sharp);
  };
  return s;
}

ShapeSpec make_sphere() {
  ShapeSpec s;
  s.patches.push_back(sphere(Vec3::Zero(), 1.0, 0));
  s.face_area = {s.patches[0].area};
  s.ground_truth = [](GtBuilder&) {};
  return s;
}

ShapeSpec make_cylinders(bool equal_radii) {
  // A: radius 1, axis z, |z| <= 1.5. B: radius r, axis x, |x| <= 2. Caps clear the other.
  const double r = equal_radii ? 1.0 : 0.7;
  const double ha = 1.5, hb = 2.0;
  const Vec3 x = Vec3::UnitX(), z = Vec3::UnitZ();
  // Area of A's surface inside B (two holes): with sin(theta) = r sin(t) the hole at
  // theta ~ 0 has area int 2 r^2 cos^2 t / sqrt(1 - r^2 sin^2 t) dt over |t| <= pi/2.
  const double holes = 2.0 * integrate([r](double t) {
    // 1 - r^2 sin^2 written as cos^2 + (1 - r^2) sin^2, which stays exact for r = 1.
    const double c = std::cos(t), sn = std::sin(t);
    const double den = std::sqrt(c * c + (1.0 - r * r) * sn * sn);
    return den > 0.0 ? 2.0 * r * r * c * c / den : 0.0;
  }, -kPi / 2, kPi / 2);
  // Area of B's surface inside A: at angle phi the x-range inside A is 2 sqrt(1 - r^2 cos^2).
  const double inside = integrate([r](double p) {
    const double c = std::cos(p);
    return 2.0 * r * std::sqrt(std::max(0.0, 1.0 - r * r * c * c));
  }, 0.0, 2.0 * kPi);
  const double a_side = 2.0 * kPi * 1.0 * 2.0 * ha - holes;
  const double b_side = 2.0 * kPi * r * 2.0 * hb - inside;

  ShapeSpec s;
  const int fb = equal_radii ? 2 : 1;  // first face of B's lateral surface
  Patch a = cylinder_side(Vec3(0, 0, 0), z, 1.0, -ha, ha, 0);
  a.face = [r, equal_radii](const Vec3& p) {
    if (p.y() * p.y() + p.z() * p.z() <= r * r) return -1;  // inside B
    return equal_radii && p.z() < 0 ? 1 : 0;
  };
  Patch b = cylinder_side(Vec3(0, 0, 0), x, r, -hb, hb, fb);
  b.face = [fb](const Vec3& p) {
    if (p.x() * p.x() + p.y() * p.y() <= 1.0) return -1;  // inside A
    return p.x() > 0 ? fb : fb + 1;
  };
  s.patches = {a, b};
  if (equal_radii)
    s.face_area = {a_side / 2, a_side / 2, b_side / 2, b_side / 2};
  else
    s.face_area = {a_side, b_side / 2, b_side / 2};
  const int fc = fb + 2;
  s.patches.push_back(disc(Vec3(0, 0, ha), z, 1.0, fc));
  s.patches.push_back(disc(Vec3(0, 0, -ha), -z, 1.0, fc + 1));
  s.patches.push_back(disc(Vec3(hb, 0, 0), x, r, fc + 2));
  s.patches.push_back(disc(Vec3(-hb, 0, 0), -x, r, fc + 3));
  for (int i = 2; i < 6; ++i) s.face_area.push_back(s.patches[i].area);
  s.default_points = 26'846;

  s.ground_truth = [=](GtBuilder& gt) {
    gt.circle(Vec3(0, 0, ha), z, 1.0, CurveKind::sharp);
    gt.circle(Vec3(0, 0, -ha), z, 1.0, CurveKind::sharp);
    gt.circle(Vec3(hb, 0, 0), x, r, CurveKind::sharp);
    gt.circle(Vec3(-hb, 0, 0), x, r, CurveKind::sharp);
    if (!equal_radii) {
      for (double side : {1.0, -1.0})
        gt.closed([r, side](double t) {
          const double c = std::cos(t);
          return Vec3(side * std::sqrt(1.0 - r * r * c * c), r * c, r * std::sin(t));
        }, 0.0, 2.0 * kPi, CurveKind::sharp);
      return;
    }
    // The ellipses x = +-z cross at (0, +-1, 0): four half-ellipses between two junctions.
    const std::uint32_t top = gt.vertex(Vec3(0, 1, 0)), bottom = gt.vertex(Vec3(0, -1, 0));
    for (double side : {1.0, -1.0}) {
      const auto f = [side](double t) { return Vec3(side * std::sin(t), std::cos(t), std::sin(t)); };
      gt.open(f, 0.0, kPi, top, bottom, CurveKind::sharp);
      gt.open(f, kPi, 2.0 * kPi, bottom, top, CurveKind::sharp);
    }
  };
  return s;
}

ShapeSpec make_brick() {
  const std::vector<Eigen::Vector2d> rect{{-2, -1}, {2, -1}, {2, 1}, {-2, 1}};
  ShapeSpec s = make_prism(rect, {Eigen::Vector4d(-2, -1, 2, 1)}, -0.5, 0.0, false, true);
  const std::vector<Vec3> feet{{-1.3, -0.5, 0}, {1.3, -0.5, 0}, {1.3, 0.5, 0}, {-1.3, 0.5, 0}, {0, 0, 0}};
  const double radius = 0.3, tube = 0.8, small = 0.4;
  // ALGORITHM.md: four open tubes standing out of the plate on one side, one small capped
  // cylinder on the other. The top face has a hole inside each tube's foot (patch 0 is the
  // top face); the small cylinder hangs below it, inside the open box, where the plate
  // covers its foot (a crease where three sheets meet: the face on either side and the
  // cylinder).
  s.patches[0].face = [feet, radius](const Vec3& p) {
    for (std::size_t i = 0; i < 4; ++i)
      if ((p - feet[i]).squaredNorm() < radius * radius) return -1;
    return 0;
  };
  s.face_area[0] -= 4.0 * kPi * radius * radius;
  const Vec3 z = Vec3::UnitZ();
  for (std::size_t i = 0; i < 4; ++i) s.patches.push_back(cylinder_side(feet[i], z, radius, 0.0, tube, 5 + int(i)));
  s.patches.push_back(cylinder_side(feet[4], z, radius, -small, 0.0, 9));
  s.patches.push_back(disc(feet[4] - small * z, -z, radius, 10));
  for (std::size_t i = s.patches.size() - 6; i < s.patches.size(); ++i) s.face_area.push_back(s.patches[i].area);
  s.default_points = 41'432;

  const auto plate = s.ground_truth;
  s.ground_truth = [=](GtBuilder& gt) {
    plate(gt);
    for (std::size_t i = 0; i < 4; ++i) {
      gt.circle(feet[i], z, radius, CurveKind::sharp);
      gt.circle(feet[i] + tube * z, z, radius, CurveKind::border);
    }
    gt.circle(feet[4], z, radius, CurveKind::sharp);
    gt.circle(feet[4] - small * z, z, radius, CurveKind::sharp);
  };
  return s;
}

}  // namespace sharplines::synth_detail
