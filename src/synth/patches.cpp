// Analytic patches sampled uniformly by area, and the ground-truth curve builder.
#include "detail.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sharplines::synth_detail {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

double Rng::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]: log stays finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

void frame(const Vec3& axis, Vec3& e1, Vec3& e2) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  e1 = axis.cross(helper).normalized();
  e2 = axis.cross(e1);
}

Patch rectangle(const Vec3& origin, const Vec3& a, const Vec3& b, int face) {
  const Vec3 n = a.cross(b).normalized();
  return {a.cross(b).norm(),
          [=](Rng& r) {
            const double u = r.uniform();
            const double v = r.uniform();
            return Surfel{origin + u * a + v * b, n};
          },
          [face](const Vec3&) { return face; }};
}

Patch disc(const Vec3& centre, const Vec3& normal, double radius, int face) {
  Vec3 e1, e2;
  frame(normal, e1, e2);
  return {std::numbers::pi * radius * radius,
          [=](Rng& r) {
            const double rho = radius * std::sqrt(r.uniform());  // inverse CDF of 2 rho / R^2
            const double t = kTwoPi * r.uniform();
            return Surfel{centre + rho * (std::cos(t) * e1 + std::sin(t) * e2), normal};
          },
          [face](const Vec3&) { return face; }};
}

Patch cylinder_side(const Vec3& base, const Vec3& axis, double radius, double h0, double h1, int face) {
  Vec3 e1, e2;
  frame(axis, e1, e2);
  return {kTwoPi * radius * (h1 - h0),
          [=](Rng& r) {
            const double t = kTwoPi * r.uniform();
            const double h = h0 + (h1 - h0) * r.uniform();
            const Vec3 radial = std::cos(t) * e1 + std::sin(t) * e2;
            return Surfel{base + h * axis + radius * radial, radial};
          },
          [face](const Vec3&) { return face; }};
}

Patch cone_side(const Vec3& base, const Vec3& axis, double r0, double h0, double r1, double h1, int face) {
  Vec3 e1, e2;
  frame(axis, e1, e2);
  const double k = (r1 - r0) / (h1 - h0);  // d radius / d height
  const double slant = std::hypot(r1 - r0, h1 - h0);
  return {std::numbers::pi * (r0 + r1) * slant,
          [=](Rng& r) {
            // The area element is proportional to the radius, so radius^2 is uniform.
            const double rho = std::sqrt(r0 * r0 + (r1 * r1 - r0 * r0) * r.uniform());
            const double h = h0 + (rho - r0) / k;
            const double t = kTwoPi * r.uniform();
            const Vec3 radial = std::cos(t) * e1 + std::sin(t) * e2;
            // Gradient of rho - k h: outward for a cone narrowing upwards or downwards.
            return Surfel{base + h * axis + rho * radial, (radial - k * axis).normalized()};
          },
          [face](const Vec3&) { return face; }};
}

Patch sphere(const Vec3& centre, double radius, int face) {
  return {2.0 * kTwoPi * radius * radius,
          [=](Rng& r) {
            // Archimedes: the height is uniform on a sphere.
            const double z = 2.0 * r.uniform() - 1.0;
            const double t = kTwoPi * r.uniform();
            const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
            const Vec3 n(s * std::cos(t), s * std::sin(t), z);
            return Surfel{centre + radius * n, n};
          },
          [face](const Vec3&) { return face; }};
}

double integrate(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

std::uint32_t GtBuilder::vertex(const Vec3& p) {
  out_.positions.push_back(p);
  return static_cast<std::uint32_t>(out_.positions.size() - 1);
}

std::vector<Vec3> GtBuilder::sample(const Param& f, double t0, double t1) const {
  // Uniform in t; refine until every chord is at most step (the speed may vary along f).
  constexpr int kProbe = 1024;
  double length = 0.0;
  for (int i = 0; i < kProbe; ++i)
    length += (f(t0 + (t1 - t0) * (i + 1) / kProbe) - f(t0 + (t1 - t0) * i / kProbe)).norm();
  std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(length / step_)));
  for (;;) {
    std::vector<Vec3> pts(n + 1);
    for (std::size_t i = 0; i <= n; ++i) pts[i] = f(t0 + (t1 - t0) * static_cast<double>(i) / n);
    double longest = 0.0;
    for (std::size_t i = 0; i < n; ++i) longest = std::max(longest, (pts[i + 1] - pts[i]).norm());
    if (longest <= step_) return pts;
    n = n + n / 4 + 1;
  }
}

void GtBuilder::open(const Param& f, double t0, double t1, std::uint32_t a, std::uint32_t b, CurveKind kind) {
  const std::vector<Vec3> pts = sample(f, t0, t1);
  Curve c;
  c.kind = kind;
  c.vertices.push_back(a);
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) c.vertices.push_back(vertex(pts[i]));
  c.vertices.push_back(b);
  out_.curves.push_back(std::move(c));
}

void GtBuilder::line(std::uint32_t a, std::uint32_t b, CurveKind kind) {
  const Vec3 pa = out_.positions[a], pb = out_.positions[b];
  open([=](double t) -> Vec3 { return (1.0 - t) * pa + t * pb; }, 0.0, 1.0, a, b, kind);
}

void GtBuilder::closed(const Param& f, double t0, double t1, CurveKind kind) {
  std::vector<Vec3> pts = sample(f, t0, t1);
  if (pts.size() < 4) {  // a closed curve needs 3 distinct vertices
    const std::size_t n = 3;
    pts.resize(n + 1);
    for (std::size_t i = 0; i <= n; ++i) pts[i] = f(t0 + (t1 - t0) * static_cast<double>(i) / n);
  }
  Curve c;
  c.kind = kind;
  c.closed = true;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) c.vertices.push_back(vertex(pts[i]));
  out_.curves.push_back(std::move(c));
}

void GtBuilder::circle(const Vec3& centre, const Vec3& axis, double radius, CurveKind kind) {
  Vec3 e1, e2;
  frame(axis, e1, e2);
  closed([=](double t) -> Vec3 { return centre + radius * (std::cos(t) * e1 + std::sin(t) * e2); }, 0.0, kTwoPi,
         kind);
}

void GtBuilder::polygon(const std::vector<Vec3>& corners, CurveKind kind) {
  Curve c;
  c.kind = kind;
  c.closed = true;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec3 a = corners[i], b = corners[(i + 1) % corners.size()];
    const std::vector<Vec3> pts = sample([=](double t) -> Vec3 { return (1.0 - t) * a + t * b; }, 0.0, 1.0);
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) c.vertices.push_back(vertex(pts[k]));
  }
  out_.curves.push_back(std::move(c));
}

}  // namespace sharplines::synth_detail
