// `sharplines render`: a picture of a cloud and its lines, without a GPU or a display.
#include "commands.hpp"
#include "labels.hpp"
#include "output_paths.hpp"

#include "sharplines/error.hpp"
#include "sharplines/io.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/render.hpp"

#include <cmath>
#include <memory>
#include <string>

namespace sharplines::app {
namespace {

struct RenderArgs {
  std::string input, lines, labels, output, view = "iso", size = "1280x960";
  double point_size = 0, line_width = 3;
};

// One scalar property of the labels file, checked to match the cloud point for point.
std::vector<double> labels_property(const std::string& file, const std::string& name, std::size_t points) {
  PointsWithProperty p = read_points_with_property(file, name);
  if (!p.property.empty() && p.property.size() != points)
    throw InputError(file, "has " + std::to_string(p.property.size()) + " points, the cloud has " +
                               std::to_string(points));
  return std::move(p.property);
}

// Cluster colours: the labels file's red green blue when it has them, otherwise a hue per
// cluster id (golden-ratio steps, so neighbouring ids differ).
std::vector<Rgb> label_colours(const std::string& file, std::size_t points) {
  std::vector<double> r = labels_property(file, "red", points);
  std::vector<Rgb> out(points);
  if (!r.empty()) {
    const std::vector<double> g = labels_property(file, "green", points), b = labels_property(file, "blue", points);
    if (g.empty() || b.empty()) throw InputError(file, "has red but not green and blue");
    auto byte = [](double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); };
    for (std::size_t i = 0; i < points; ++i) out[i] = {byte(r[i]), byte(g[i]), byte(b[i])};
    return out;
  }
  const std::vector<double> c = labels_property(file, "cluster", points);
  if (c.empty()) throw InputError(file, "has neither red green blue nor cluster");
  for (std::size_t i = 0; i < points; ++i) {
    const double h = std::fmod(0.13 + 0.618033988749895 * std::abs(c[i]), 1.0);
    const double t = 6 * h;
    auto ch = [t](double off) { return static_cast<std::uint8_t>(std::lround(255 * std::clamp(std::abs(std::fmod(t + off, 6.0) - 3) - 1, 0.15, 0.95))); };
    out[i] = {ch(0), ch(4), ch(2)};
  }
  return out;
}

void run(const RenderArgs& a) {
  check_output_file(a.output, {".png"});
  RenderOptions options;
  options.view = parse_view(a.view);
  const auto [w, h] = parse_size(a.size);
  options.width = w;
  options.height = h;
  if (!(a.point_size >= 0) || !(a.line_width > 0) || !std::isfinite(a.point_size) || !std::isfinite(a.line_width))
    throw InputError("", "--point-size must be >= 0 and --line-width > 0");
  options.point_radius = 0.5 * a.point_size;
  options.line_width = a.line_width;

  Scene scene;
  scene.points = read_points(a.input).points;
  if (!a.labels.empty()) {
    scene.colours = label_colours(a.labels, scene.points.size());
    const std::vector<double> nx = labels_property(a.labels, "nx", scene.points.size());
    if (!nx.empty()) {
      const std::vector<double> ny = labels_property(a.labels, "ny", scene.points.size());
      const std::vector<double> nz = labels_property(a.labels, "nz", scene.points.size());
      if (ny.size() == nx.size() && nz.size() == nx.size()) {
        scene.normals.resize(nx.size());
        for (std::size_t i = 0; i < nx.size(); ++i) scene.normals[i] = Vec3(nx[i], ny[i], nz[i]);
      }
    }
  }
  if (!a.lines.empty()) {
    const Curves curves = read_curves(a.lines);
    for (const Curve& c : curves.curves) {
      const std::size_t m = c.vertices.size();
      for (std::size_t i = 0; i + 1 < m + (c.closed && m > 2 ? 1 : 0); ++i)
        scene.segments.push_back({curves.positions[c.vertices[i]], curves.positions[c.vertices[(i + 1) % m]], c.kind});
    }
  }
  write_png(a.output, render(scene, options));
}

}  // namespace

// `detect --render`: the six panels of the pipeline on one sheet (declared in cmd_detect.cpp).
void write_pipeline_sheet(const std::string& path, const PointCloud& cloud, const PipelineResult& result,
                          const Report& report) {
  const PointAttributes a = segmentation_attributes(result.step1);
  std::vector<std::string> names;
  for (const StageStats& s : report.stages) names.push_back(s.name);
  RenderOptions options;
  options.width = 1440;
  options.height = 810;
  write_png(path, pipeline_sheet(cloud.points, a.normals, a.rgb, result.stages, names, result.origin, options));
}

void add_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Draw a cloud and its feature lines into a PNG (software renderer)");
  cmd->add_option("input", a->input, "Point file (.ply .xyz .txt .csv .pcd .obj)")->required();
  cmd->add_option("--lines", a->lines, "Lines to draw over the points (.obj or .ply); sharp red, border blue");
  cmd->add_option("--labels", a->labels, "Segmented points from detect/segment --labels (.ply): colour by cluster, shade by normal");
  cmd->add_option("-o,--output", a->output, "PNG to write")->required();
  cmd->add_option("--view", a->view, "iso, front, back, left, right, top, bottom, or AZ,EL in degrees (default iso)");
  cmd->add_option("--size", a->size, "Image size WxH in pixels (default 1280x960)");
  cmd->add_option("--point-size", a->point_size, "Splat diameter in pixels (default: from the point density)");
  cmd->add_option("--line-width", a->line_width, "Line width in pixels (default 3)");
  cmd->callback([a] { run(*a); });
}

}  // namespace sharplines::app
