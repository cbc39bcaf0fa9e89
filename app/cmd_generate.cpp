// `sharplines generate SHAPE -o CLOUD.ply --gt GT.obj`: a synthetic test part (bare points)
// and its exact ground-truth curves.
#include "commands.hpp"
#include "output_paths.hpp"

#include "sharplines/error.hpp"
#include "sharplines/io.hpp"
#include "sharplines/synth.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace sharplines::app {

namespace {

struct GenerateArgs {
  std::string shape, output, gt, sampling = "uniform", precision = "auto";
  long long points = -1;  // -1: the shape's default
  double noise = 0.0;
  std::uint64_t seed = 1;
  bool equal_radii = false;
};

void run_generate(const GenerateArgs& a) {
  std::string shapes;
  for (const std::string& n : shape_names()) shapes += (shapes.empty() ? "" : ", ") + n;
  bool known = false;
  for (const std::string& n : shape_names()) known = known || n == a.shape;
  if (!known) throw InputError("", "unknown shape '" + a.shape + "' (valid shapes: " + shapes + ")");

  SynthOptions o;
  if (a.points != -1) {
    if (a.points < 10) throw InputError("", "--points must be at least 10 (got " + std::to_string(a.points) + ")");
    o.points = static_cast<std::size_t>(a.points);
  }
  o.noise = a.noise;
  o.seed = a.seed;
  o.equal_radii = a.equal_radii;
  o.sampling = sampling_from_name(a.sampling);
  // Check the outputs before the work, so a bad path fails fast.
  OutputSet outputs({}, parse_precision(a.precision));
  outputs.add_file(a.output, {".ply"});
  if (!a.gt.empty()) outputs.add_file(a.gt, {".obj", ".ply", ".vtp"});

  const SynthShape s = generate_shape(a.shape, o);
  write_points_ply(a.output, s.cloud, {}, outputs.options());  // x y z only: the method's input is bare points
  if (!a.gt.empty()) write_curves(a.gt, s.ground_truth, outputs.options());
  outputs.commit();

  double length[2] = {0, 0};
  std::size_t count[2] = {0, 0};
  for (const Curve& c : s.ground_truth.curves) {
    const int k = c.kind == CurveKind::border ? 1 : 0;
    ++count[k];
    for (std::size_t i = 1; i < c.vertices.size(); ++i)
      length[k] += (s.ground_truth.positions[c.vertices[i]] - s.ground_truth.positions[c.vertices[i - 1]]).norm();
    if (c.closed && c.vertices.size() > 2)
      length[k] += (s.ground_truth.positions[c.vertices.front()] - s.ground_truth.positions[c.vertices.back()]).norm();
  }
  std::printf("%s%s: %zu points, spacing s %.6g (mean nearest-neighbour distance), ground truth sharp %.4f (%zu curves), border %.4f (%zu curves)\n",
              a.shape.c_str(), a.equal_radii && a.shape == "cylinders" ? " (equal radii)" : "", s.cloud.size(),
              s.spacing, length[0], count[0], length[1], count[1]);
}

}  // namespace

void add_generate(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  std::string names;
  for (const std::string& n : shape_names()) names += (names.empty() ? "" : "|") + n;
  CLI::App* cmd = app.add_subcommand("generate", "Synthetic test part with exact ground-truth feature lines");
  cmd->add_option("shape", args->shape, names)->required();
  cmd->add_option("-o,--output", args->output, "point cloud to write (.ply, x y z only)")->required();
  cmd->add_option("--gt", args->gt, "ground-truth curves to write (.obj, .ply or .vtp; groups sharp and border)");
  cmd->add_option("--points", args->points, "number of points (at least 10; default: the shape's own)");
  cmd->add_option("--noise", args->noise, "Gaussian noise along the normal, sigma in s (mean nearest-neighbour distance of the clean points)");
  cmd->add_option("--seed", args->seed, "random seed (same seed, same cloud)");
  cmd->add_option("--precision", args->precision, "PLY coordinates: auto (float unless it moves a point by 1e-6 of the extent), float or double")
      ->capture_default_str();
  cmd->add_option("--sampling", args->sampling, "uniform, or scanner (density stripes varying 3x)");
  cmd->add_flag("--equal-radii", args->equal_radii, "cylinders: both radii 1 (the crease fades at two points)");
  cmd->callback([args] { run_generate(*args); });
}

}  // namespace sharplines::app
