// Internals of the synthetic shapes: a portable random generator, analytic surface patches
// that can be sampled uniformly by area, and a builder for ground-truth curves.
#pragma once

#include "sharplines/mesh_sample.hpp"
#include "sharplines/synth.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace sharplines::synth_detail {

// An undirected mesh edge as one key (the smaller vertex index in the high half).
inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

// The repaired mesh sample_mesh and scan_mesh draw from (kept in `repaired`), with its counts
// in `out`; InputError when no triangle is left.
const TriangleMesh& repair_for_sampling(const TriangleMesh& input, RepairedMesh& repaired, MeshSample& out);

// mt19937_64's output sequence is fixed by the standard; the std distributions are not, so
// the transforms are our own.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal();  // standard normal (Box-Muller, one value per call)

 private:
  std::mt19937_64 g_;
};

struct Surfel {
  Vec3 p, n;  // position and outward unit normal
};

// An analytic patch sampled uniformly by area, before trimming. `face` maps a sample to its
// face id, or -1 when it lies in a trimmed-away part (so trimming is by rejection).
struct Patch {
  double area = 0.0;
  std::function<Surfel(Rng&)> sample;
  std::function<int(const Vec3&)> face;
};

// Constructors; `face` is the id every sample gets (set Patch::face afterwards to trim).
// Rectangle origin + u a + v b (u, v in [0,1]), normal along a x b.
Patch rectangle(const Vec3& origin, const Vec3& a, const Vec3& b, int face);
// Disc of `radius` around `centre` in the plane of normal `normal` (the outward side).
Patch disc(const Vec3& centre, const Vec3& normal, double radius, int face);
// Lateral surface of the cylinder base + h axis + radius (cos t e1 + sin t e2), h in
// [h0, h1], normal pointing away from the axis.
Patch cylinder_side(const Vec3& base, const Vec3& axis, double radius, double h0, double h1, int face);
// Lateral surface of a truncated cone: radius r0 at height h0 to r1 at h1, outward normal.
Patch cone_side(const Vec3& base, const Vec3& axis, double r0, double h0, double r1, double h1, int face);
Patch sphere(const Vec3& centre, double radius, int face);

// Two unit vectors completing the unit vector `axis` to a right-handed orthonormal frame.
void frame(const Vec3& axis, Vec3& e1, Vec3& e2);

// Collects ground-truth curves, each sampled at exact curve points at most `step` apart.
class GtBuilder {
 public:
  using Param = std::function<Vec3(double)>;
  GtBuilder(Curves& out, double step) : out_(out), step_(step) {}

  std::uint32_t vertex(const Vec3& p);
  // Open curve f(t), t0..t1, whose ends are the existing vertices a = f(t0) and b = f(t1).
  void open(const Param& f, double t0, double t1, std::uint32_t a, std::uint32_t b, CurveKind kind);
  void line(std::uint32_t a, std::uint32_t b, CurveKind kind);
  // Closed curve f(t), t0..t1 with f(t1) = f(t0).
  void closed(const Param& f, double t0, double t1, CurveKind kind);
  void circle(const Vec3& centre, const Vec3& axis, double radius, CurveKind kind);
  // Closed polygon through the new vertices `corners`, straight sides.
  void polygon(const std::vector<Vec3>& corners, CurveKind kind);

 private:
  std::vector<Vec3> sample(const Param& f, double t0, double t1) const;
  Curves& out_;
  double step_;
};

// A shape: its patches, the exact area of each face, and its ground truth.
struct ShapeSpec {
  std::vector<Patch> patches;
  std::vector<double> face_area;
  std::size_t default_points = 20'000;
  std::function<void(GtBuilder&)> ground_truth;
};

// A prism: the counter-clockwise polygon `profile` (in xy, covered exactly by the
// rectangles `cap` = {x0, y0, x1, y1}) extruded over z in [z0, z1]. Faces: top (if any),
// bottom (if any), then one side per profile edge. Edges next to a missing cap are border.
ShapeSpec make_prism(const std::vector<Eigen::Vector2d>& profile, const std::vector<Eigen::Vector4d>& cap,
                     double z0, double z1, bool bottom, bool top);
ShapeSpec make_cube(bool open);
ShapeSpec make_lblock();
ShapeSpec make_cone();
ShapeSpec make_plane();
ShapeSpec make_sphere();
ShapeSpec make_cylinders(bool equal_radii);
ShapeSpec make_brick();

// Composite Simpson rule with n (even) intervals; the integrands here are smooth.
double integrate(const std::function<double(double)>& f, double a, double b, int n = 4096);

}  // namespace sharplines::synth_detail
