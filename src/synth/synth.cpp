// generate_shape: draws the points of a shape by area and builds its ground truth.
#include "detail.hpp"

#include "sharplines/error.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numbers>

namespace sharplines {

using namespace synth_detail;

const std::vector<std::string>& shape_names() {
  static const std::vector<std::string> names{"cube", "cylinders", "brick", "lblock",
                                              "opencube", "cone", "plane", "sphere"};
  return names;
}

namespace {

ShapeSpec make_spec(const std::string& name, bool equal_radii) {
  if (name == "cube") return make_cube(false);
  if (name == "opencube") return make_cube(true);
  if (name == "cylinders") return make_cylinders(equal_radii);
  if (name == "brick") return make_brick();
  if (name == "lblock") return make_lblock();
  if (name == "cone") return make_cone();
  if (name == "plane") return make_plane();
  if (name == "sphere") return make_sphere();
  std::string list;
  for (const std::string& n : shape_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError("", "unknown shape '" + name + "' (valid shapes: " + list + ")");
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::size_t default_point_count(const std::string& name) { return make_spec(name, false).default_points; }

SynthShape generate_shape(const std::string& name, const SynthOptions& options) {
  ShapeSpec spec = make_spec(name, options.equal_radii);
  if (options.points != 0 && options.points < 10)
    throw InputError("", "--points must be at least 10 (got " + std::to_string(options.points) + ")");
  if (!(options.noise >= 0.0) || !std::isfinite(options.noise))
    throw InputError("", "--noise must be a finite number >= 0 (got " + format_number(options.noise) + ")");
  const std::size_t n = options.points != 0 ? options.points : spec.default_points;

  SynthShape out;
  double area = 0.0;
  for (double a : spec.face_area) area += a;
  out.face_area = spec.face_area;
  out.spacing = std::sqrt(area / static_cast<double>(n));

  std::vector<double> cdf;  // over untrimmed patch areas; trimming is by rejection
  double sum = 0.0;
  for (const Patch& p : spec.patches) cdf.push_back(sum += p.area);

  Rng rng(options.seed);
  out.cloud.points.reserve(n);
  out.normals.reserve(n);
  out.face.reserve(n);
  while (out.cloud.size() < n) {
    const double u = rng.uniform() * sum;
    const std::size_t k = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin()), cdf.size() - 1);
    const Surfel s = spec.patches[k].sample(rng);
    const int f = spec.patches[k].face(s.p);
    if (f < 0) continue;
    if (options.sampling == Sampling::scanner && rng.uniform() >= scanner_acceptance(s.p, out.spacing)) continue;
    out.cloud.points.push_back(s.p);
    out.normals.push_back(s.n);
    out.face.push_back(static_cast<std::uint32_t>(f));
  }
  // Noise last, so a seed's noise-free points stay the same with noise.
  if (options.noise > 0.0) {
    const double sigma = options.noise * out.spacing;
    for (std::size_t i = 0; i < n; ++i) out.cloud.points[i] += sigma * rng.normal() * out.normals[i];
  }

  out.ground_truth.spacing = out.spacing;
  GtBuilder gt(out.ground_truth, out.spacing / 4.0);
  spec.ground_truth(gt);
  return out;
}

}  // namespace sharplines
