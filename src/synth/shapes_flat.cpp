// The shapes made of flat faces: prisms (cube, open cube, L-block) and the plane.
#include "detail.hpp"

namespace sharplines::synth_detail {

ShapeSpec make_prism(const std::vector<Eigen::Vector2d>& profile, const std::vector<Eigen::Vector4d>& cap,
                     double z0, double z1, bool bottom, bool top) {
  ShapeSpec s;
  double cap_area = 0.0;
  for (const Eigen::Vector4d& r : cap) cap_area += (r[2] - r[0]) * (r[3] - r[1]);
  const double h = z1 - z0;
  int face = 0;
  if (top) {
    for (const Eigen::Vector4d& r : cap)
      s.patches.push_back(rectangle(Vec3(r[0], r[1], z1), Vec3(r[2] - r[0], 0, 0), Vec3(0, r[3] - r[1], 0), face));
    s.face_area.push_back(cap_area);
    ++face;
  }
  if (bottom) {
    for (const Eigen::Vector4d& r : cap)  // b x a points down
      s.patches.push_back(rectangle(Vec3(r[0], r[1], z0), Vec3(0, r[3] - r[1], 0), Vec3(r[2] - r[0], 0, 0), face));
    s.face_area.push_back(cap_area);
    ++face;
  }
  const std::size_t n = profile.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = profile[i], d = profile[(i + 1) % n] - profile[i];
    // (d, 0) x (0, 0, h) = h (d.y, -d.x, 0): outward for a counter-clockwise profile.
    s.patches.push_back(rectangle(Vec3(a.x(), a.y(), z0), Vec3(d.x(), d.y(), 0), Vec3(0, 0, h), face++));
    s.face_area.push_back(d.norm() * h);
  }
  s.ground_truth = [=](GtBuilder& gt) {
    std::vector<std::uint32_t> lo(n), hi(n);
    for (std::size_t i = 0; i < n; ++i) {
      lo[i] = gt.vertex(Vec3(profile[i].x(), profile[i].y(), z0));
      hi[i] = gt.vertex(Vec3(profile[i].x(), profile[i].y(), z1));
    }
    for (std::size_t i = 0; i < n; ++i) {
      gt.line(hi[i], hi[(i + 1) % n], top ? CurveKind::sharp : CurveKind::border);
      gt.line(lo[i], lo[(i + 1) % n], bottom ? CurveKind::sharp : CurveKind::border);
      gt.line(lo[i], hi[i], CurveKind::sharp);
    }
  };
  return s;
}

ShapeSpec make_cube(bool open) {
  const std::vector<Eigen::Vector2d> square{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  ShapeSpec s = make_prism(square, {Eigen::Vector4d(-0.5, -0.5, 0.5, 0.5)}, -0.5, 0.5, true, !open);
  s.default_points = open ? 20'000 : 15'206;
  return s;
}

ShapeSpec make_lblock() {
  const std::vector<Eigen::Vector2d> l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  return make_prism(l, {Eigen::Vector4d(0, 0, 2, 1), Eigen::Vector4d(0, 1, 1, 2)}, 0.0, 1.0, true, true);
}

ShapeSpec make_plane() {
  ShapeSpec s;
  s.patches.push_back(rectangle(Vec3(-0.5, -0.5, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), 0));
  s.face_area = {1.0};
  s.ground_truth = [](GtBuilder& gt) {
    gt.polygon({Vec3(-0.5, -0.5, 0), Vec3(0.5, -0.5, 0), Vec3(0.5, 0.5, 0), Vec3(-0.5, 0.5, 0)}, CurveKind::border);
  };
  return s;
}

}  // namespace sharplines::synth_detail
