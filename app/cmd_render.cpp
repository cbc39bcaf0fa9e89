// `sharplines render`: a picture of a cloud and its lines, without a GPU or a display.
#include "commands.hpp"
#include "labels.hpp"
#include "output_paths.hpp"

#include "sharplines/error.hpp"
#include "sharplines/io.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/render.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

namespace sharplines::app {
namespace {

struct RenderArgs {
  std::string input, lines, gt, labels, output, view = "iso", size = "1280x960";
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

// The columns of a binary little-endian PLY whose first element is the vertex (what
// `detect --labels` and `segment` write), all in one pass: reading seven properties one by
// one through the general reader takes seven passes (4 s for 1M points instead of 0.5).
// nullopt for any other file; the general reader then reads it (and names what is wrong).
std::optional<std::map<std::string, std::vector<double>>> read_ply_columns(const std::string& file,
                                                                           const std::vector<std::string>& names) {
  if constexpr (std::endian::native != std::endian::little) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line != "ply" || !std::getline(in, line) || line != "format binary_little_endian 1.0")
    return std::nullopt;
  struct Column { std::string name, type; std::size_t offset; };
  std::vector<Column> columns;
  std::size_t count = 0, stride = 0;
  bool in_vertex = false, seen_element = false;
  const std::map<std::string, std::size_t> sizes{{"char", 1}, {"uchar", 1}, {"int8", 1}, {"uint8", 1}, {"short", 2},
                                                 {"ushort", 2}, {"int16", 2}, {"uint16", 2}, {"int", 4}, {"uint", 4},
                                                 {"int32", 4}, {"uint32", 4}, {"float", 4}, {"float32", 4},
                                                 {"double", 8}, {"float64", 8}};
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string word, type, name;
    words >> word;
    if (word == "element") {
      words >> name >> count;
      if (!seen_element && name != "vertex") return std::nullopt;
      in_vertex = !seen_element;
      seen_element = true;
    } else if (word == "property" && in_vertex) {
      words >> type >> name;
      const auto size = sizes.find(type);
      if (size == sizes.end()) return std::nullopt;  // a list, or a type this fast path does not know
      columns.push_back({name, type, stride});
      stride += size->second;
    }
  }
  // A header count larger than the file can hold is left to the general reader's error.
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  const auto pos = in.tellg();
  if (line != "end_header" || stride == 0 || ec || pos < 0 ||
      count > (size - static_cast<std::uintmax_t>(pos)) / stride)
    return std::nullopt;
  std::vector<char> data(count * stride);
  if (!in.read(data.data(), static_cast<std::streamsize>(data.size()))) return std::nullopt;
  std::map<std::string, std::vector<double>> out;
  for (const Column& c : columns) {
    if (std::find(names.begin(), names.end(), c.name) == names.end()) continue;
    std::vector<double>& v = out[c.name];
    v.resize(count);
    auto get = [&]<typename T>(T) {
      for (std::size_t i = 0; i < count; ++i) {
        T x;
        std::memcpy(&x, data.data() + i * stride + c.offset, sizeof x);
        v[i] = static_cast<double>(x);
      }
    };
    const std::string& t = c.type;
    if (t == "char" || t == "int8") get(std::int8_t{});
    else if (t == "uchar" || t == "uint8") get(std::uint8_t{});
    else if (t == "short" || t == "int16") get(std::int16_t{});
    else if (t == "ushort" || t == "uint16") get(std::uint16_t{});
    else if (t == "int" || t == "int32") get(std::int32_t{});
    else if (t == "uint" || t == "uint32") get(std::uint32_t{});
    else if (t == "float" || t == "float32") get(float{});
    else get(double{});
  }
  return out;
}

struct Labels {
  std::vector<Rgb> colours;
  std::vector<Vec3> normals;
};

// Cluster colours: the labels file's red green blue when it has them, otherwise a hue per
// cluster id (golden-ratio steps, so neighbouring ids differ); normals when it has nx ny nz.
Labels read_labels(const std::string& file, std::size_t points) {
  const auto fast = read_ply_columns(file, {"red", "green", "blue", "cluster", "nx", "ny", "nz"});
  auto column = [&](const std::string& name) {
    if (!fast) return labels_property(file, name, points);
    const auto it = fast->find(name);
    if (it == fast->end()) return std::vector<double>{};
    if (it->second.size() != points)
      throw InputError(file, "has " + std::to_string(it->second.size()) + " points, the cloud has " +
                                 std::to_string(points));
    return it->second;
  };
  Labels l;
  l.colours.resize(points);
  const std::vector<double> r = column("red");
  if (!r.empty()) {
    const std::vector<double> g = column("green"), b = column("blue");
    if (g.empty() || b.empty()) throw InputError(file, "has red but not green and blue");
    auto byte = [](double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); };
    for (std::size_t i = 0; i < points; ++i) l.colours[i] = {byte(r[i]), byte(g[i]), byte(b[i])};
  } else {
    const std::vector<double> c = column("cluster");
    if (c.empty()) throw InputError(file, "has neither red green blue nor cluster");
    for (std::size_t i = 0; i < points; ++i) {
      const double t = 6 * std::fmod(0.13 + 0.618033988749895 * std::abs(c[i]), 1.0);
      auto ch = [t](double off) {
        return static_cast<std::uint8_t>(std::lround(255 * std::clamp(std::abs(std::fmod(t + off, 6.0) - 3) - 1, 0.15, 0.95)));
      };
      l.colours[i] = {ch(0), ch(4), ch(2)};
    }
  }
  const std::vector<double> nx = column("nx");
  if (!nx.empty()) {
    const std::vector<double> ny = column("ny"), nz = column("nz");
    if (ny.size() == nx.size() && nz.size() == nx.size()) {
      l.normals.resize(nx.size());
      for (std::size_t i = 0; i < nx.size(); ++i) l.normals[i] = Vec3(nx[i], ny[i], nz[i]);
    }
  }
  return l;
}

// Every segment of the curves (closing segments included), with its curve's kind.
std::vector<Segment> segments_of(const Curves& curves) {
  std::vector<Segment> out;
  for (const Curve& c : curves.curves) {
    const std::size_t m = c.vertices.size();
    for (std::size_t i = 0; i + 1 < m + (c.closed && m > 2 ? 1 : 0); ++i)
      out.push_back({curves.positions[c.vertices[i]], curves.positions[c.vertices[(i + 1) % m]], c.kind});
  }
  return out;
}

void run(const RenderArgs& a) {
  std::vector<std::filesystem::path> inputs = {a.input};
  if (!a.labels.empty()) inputs.push_back(a.labels);
  if (!a.lines.empty()) inputs.push_back(a.lines);
  if (!a.gt.empty()) inputs.push_back(a.gt);
  OutputSet outputs(inputs);
  outputs.add_file(a.output, {".png"});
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
    Labels l = read_labels(a.labels, scene.points.size());
    scene.colours = std::move(l.colours);
    scene.normals = std::move(l.normals);
  }
  if (!a.lines.empty()) scene.segments = segments_of(read_curves(a.lines));
  if (a.gt.empty()) {
    write_png(a.output, render(scene, options), &outputs.staged());
    outputs.commit();
    return;
  }
  // Two panels of half the width, one camera framed on the points: what was found beside
  // the ground truth, so both show the same part of the same place.
  Scene truth{scene.points, scene.normals, scene.colours, segments_of(read_curves(a.gt))};
  options.width = std::max(16, w / 2);
  const Camera camera = Camera::framed(scene.points, options);
  Image found = render(scene, options, camera), expected = render(truth, options, camera);
  draw_text(found, 6, 4, "found", {0, 0, 0});
  draw_text(expected, 6, 4, "ground truth", {0, 0, 0});
  write_png(a.output, tile({found, expected}, 2, options.background), &outputs.staged());
  outputs.commit();
}

}  // namespace

// `detect --render`: the six panels of the pipeline on one sheet (declared in cmd_detect.cpp).
void write_pipeline_sheet(const std::string& path, const PointCloud& cloud, const PipelineResult& result,
                          StagedFiles& staged) {
  const PointAttributes a = segmentation_attributes(result.labels);
  std::vector<std::string> names;
  std::vector<ClusterGraph> graphs;  // the sheet's own copy (a few thousand vertices each)
  for (const GraphStages::Stage& s : result.stages) names.push_back(s.name), graphs.push_back(s.graph());
  RenderOptions options;
  options.width = 1440;
  options.height = 810;
  write_png(path, pipeline_sheet(cloud.points, a.normals, a.rgb, graphs, names, result.origin, options),
            &staged);
}

void add_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Draw a cloud and its feature lines into a PNG (software renderer)");
  cmd->add_option("input", a->input, "Point file (.ply .xyz .txt .csv .pcd .obj .las .off .stl)")->required();
  cmd->add_option("--lines", a->lines, "Lines to draw over the points (.obj or .ply); sharp red, border blue, ambiguous orange");
  cmd->add_option("--gt", a->gt,
                  "Ground-truth lines (.obj or .ply): a second panel beside the first, same view; "
                  "sharp red, border blue, ambiguous orange. --size is the whole picture");
  cmd->add_option("--labels", a->labels, "Segmented points from detect/segment --labels (.ply): colour by cluster, shade by normal");
  cmd->add_option("-o,--output", a->output, "PNG to write")->required();
  cmd->add_option("--view", a->view, "iso, front, back, left, right, top, bottom, or AZ,EL in degrees (default iso)");
  cmd->add_option("--size", a->size, "Image size WxH in pixels (default 1280x960)");
  cmd->add_option("--point-size", a->point_size, "Splat diameter in pixels (default: from the point density)");
  cmd->add_option("--line-width", a->line_width, "Line width in pixels (default 3)");
  cmd->callback([a] { run(*a); });
}

}  // namespace sharplines::app
