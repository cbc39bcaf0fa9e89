// `sharplines view`: one self-contained HTML page to turn, zoom and inspect a cloud, its lines,
// the stages of the method and the facts of each curve (html_view.hpp); and the page of
// `detect --html`.
#include "commands.hpp"
#include "labels.hpp"
#include "output_paths.hpp"

#include "sharplines/curves.hpp"
#include "sharplines/error.hpp"
#include "sharplines/html_view.hpp"
#include "sharplines/io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

namespace sharplines::app {

// The page, or InputError naming `option` when this build has no three.js.
void check_html_view_available(const std::string& option) {
  std::string why;
  if (!html_view_available(&why))
    throw InputError(option, "the viewer is not available: this sharplines was built without three.js (" + why +
                                 "); rebuild with npm and the npm registry reachable");
}

// The edges of g between small clusters, each a curve of two vertices.
Curves small_edges(const ClusterGraph& g, const Vec3& origin) {
  Curves c;
  for (const Vec3& p : g.position) c.positions.push_back(p + origin);
  for (const auto& [a, b] : g.edges())
    if (!g.large[a] && !g.large[b]) c.curves.push_back({{a, b}, false, CurveKind::sharp});
  return c;
}

// `detect --html` (declared in cmd_detect.cpp): the cloud with its clusters, normals, lines,
// every stage and the report, from the run itself.
void write_html_view(const std::string& path, const PointCloud& cloud, const PipelineResult& result,
                     const Report& report, StagedFiles& staged) {
  const PointAttributes a = segmentation_attributes(result.labels);
  HtmlViewInput in;
  in.points = cloud.points;
  in.cluster = a.cluster;
  in.small = a.small;
  in.normals = a.normals;
  in.lines = &result.curves;
  for (const GraphStages::Stage& stage : result.stages) {
    const std::string& name = stage.name;
    // As on the --render sheet: G_all and G_extended by their edges between small clusters
    // only (the spokes to the large ones would hide the part).
    if (name == "G_all" || name == "G_extended")
      in.stages.push_back({name + " (small-small)", small_edges(stage.graph(), result.origin)});
    else
      in.stages.push_back({name, to_curves(stage.graph(), result.origin)});
  }
  in.report_json = report.to_json();
  in.spacing = report.measure.s;
  in.title = std::filesystem::path(report.input_file).filename().string();
  write_text_file(path, html_view(in), &staged);
}

namespace {

// G_all or G_extended read from a file, less the spokes to the large clusters, as on the
// --render sheet: the files do not say which vertices are large clusters, but each is a hub
// (the cube's six have degree 211-232 in G_all, the small clusters 11 at most; the hinge's
// 13 large 106-1193, the small 13 at most), so the `large` vertices of highest degree go.
Curves without_hubs(const Curves& graph, std::size_t large) {
  std::vector<std::size_t> degree(graph.positions.size(), 0);
  for (const Curve& c : graph.curves)
    for (std::size_t i = 0; i + 1 < c.vertices.size() + (c.closed ? 1 : 0); ++i)
      ++degree[c.vertices[i]], ++degree[c.vertices[(i + 1) % c.vertices.size()]];
  std::vector<std::uint32_t> order(graph.positions.size());
  for (std::size_t v = 0; v < order.size(); ++v) order[v] = static_cast<std::uint32_t>(v);
  large = std::min(large, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(large), order.end(),
                    [&](std::uint32_t a, std::uint32_t b) { return degree[a] != degree[b] ? degree[a] > degree[b] : a < b; });
  std::vector<std::uint8_t> hub(graph.positions.size(), 0);
  for (std::size_t k = 0; k < large; ++k) hub[order[k]] = 1;
  Curves out;
  out.positions = graph.positions;
  for (const Curve& c : graph.curves)
    for (std::size_t i = 0; i + 1 < c.vertices.size() + (c.closed ? 1 : 0); ++i) {
      const std::uint32_t a = c.vertices[i], b = c.vertices[(i + 1) % c.vertices.size()];
      if (!hub[a] && !hub[b]) out.curves.push_back({{a, b}, false, c.kind});
    }
  return out;
}

struct ViewArgs {
  std::string input, lines, labels, report, stages, output, title;
  std::size_t max_shown = HtmlViewInput{}.max_shown;
};

std::vector<double> property(const std::string& file, const std::string& name, std::size_t points, bool required) {
  PointsWithProperty p = read_points_with_property(file, name);
  if (p.property.empty() && required) throw InputError(file, "has no '" + name + "' property (give detect's or segment's --labels file)");
  if (!p.property.empty() && p.property.size() != points)
    throw InputError(file, "has " + std::to_string(p.property.size()) + " points, the cloud has " + std::to_string(points));
  return std::move(p.property);
}

// The files `detect --stages DIR` writes: <stem>_<i>_<G_name>.<obj|ply>, i = 1..6. Those of
// the lines file's stem when there are several runs in DIR, else the only run's.
std::vector<std::pair<std::string, std::filesystem::path>> stage_files(const std::filesystem::path& dir,
                                                                       const std::string& lines) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir.string(), "is not a folder (--stages)");
  const std::regex name(R"((.*)_([1-9])_(G_[A-Za-z_]+)\.(obj|ply))");
  std::map<std::string, std::map<int, std::pair<std::string, std::filesystem::path>>> runs;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (entry.is_regular_file() && std::regex_match(file, m, name))
      runs[m[1]][std::stoi(m[2])] = {m[3], entry.path()};
  }
  if (runs.empty()) throw InputError(dir.string(), "holds no stage files (<stem>_<1-6>_G_<name>.obj, detect --stages)");
  const std::string stem = std::filesystem::path(lines).stem().string();
  auto run = runs.find(stem);
  if (run == runs.end()) {
    if (runs.size() > 1) {
      std::string stems;
      for (const auto& [s, files] : runs) stems += (stems.empty() ? "" : ", ") + s;
      throw InputError(dir.string(), "holds the stages of several runs (" + stems + "); give --lines of one of them");
    }
    run = runs.begin();
  }
  std::vector<std::pair<std::string, std::filesystem::path>> out;
  for (const auto& [i, file] : run->second) out.push_back(file);
  return out;
}

void run(const ViewArgs& a) {
  std::vector<std::filesystem::path> inputs = {a.input};
  for (const std::string* f : {&a.lines, &a.labels, &a.report})
    if (!f->empty()) inputs.push_back(*f);
  OutputSet outputs(inputs);
  outputs.add_file(a.output, {".html", ".htm"});
  check_html_view_available("");
  if (a.max_shown < 1) throw InputError("", "--max-shown must be at least 1");

  const PointCloud cloud = read_points(a.input);
  HtmlViewInput in;
  in.points = cloud.points;
  in.max_shown = a.max_shown;
  in.title = a.title.empty() ? std::filesystem::path(a.input).filename().string() : a.title;
  std::vector<std::int32_t> cluster;
  std::vector<std::uint8_t> small;
  std::vector<Vec3> normals;
  if (!a.labels.empty()) {
    for (double c : property(a.labels, "cluster", cloud.size(), true)) cluster.push_back(static_cast<std::int32_t>(c));
    for (double s : property(a.labels, "small", cloud.size(), false)) small.push_back(s != 0);
    const std::vector<double> nx = property(a.labels, "nx", cloud.size(), false);
    if (!nx.empty()) {
      const std::vector<double> ny = property(a.labels, "ny", cloud.size(), true), nz = property(a.labels, "nz", cloud.size(), true);
      normals.resize(nx.size());
      for (std::size_t i = 0; i < nx.size(); ++i) normals[i] = Vec3(nx[i], ny[i], nz[i]);
    }
    in.cluster = cluster;
    in.small = small;
    in.normals = normals;
  }
  Curves lines;
  if (!a.lines.empty()) {
    lines = read_curves(a.lines);
    in.lines = &lines;
  }
  // Large clusters: those with points none of which is small (--labels).
  std::size_t large = 0;
  if (small.size() == cluster.size() && !cluster.empty()) {
    std::map<std::int32_t, bool> is_large;
    for (std::size_t i = 0; i < cluster.size(); ++i) is_large.try_emplace(cluster[i], !small[i]);
    for (const auto& [id, l] : is_large) large += l;
  }
  if (!a.stages.empty())
    for (const auto& [name, file] : stage_files(a.stages, a.lines)) {
      if ((name == "G_all" || name == "G_extended") && large > 0)
        in.stages.push_back({name + " (small-small)", without_hubs(read_curves(file), large)});
      else
        in.stages.push_back({name, read_curves(file)});
    }
  if (!a.report.empty()) {
    std::ifstream f(a.report, std::ios::binary);
    if (!f) throw InputError(a.report, "cannot be read");
    std::stringstream text;
    text << f.rdbuf();
    try {
      const nlohmann::json report = nlohmann::json::parse(text.str());
      in.report_json = report.dump();
      const nlohmann::json* s = report.is_object() && report.contains("measure") && report["measure"].is_object() &&
                                        report["measure"].contains("s") ? &report["measure"]["s"] : nullptr;
      if (s && s->is_number()) in.spacing = s->get<double>();
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(a.report, std::string("is not JSON (") + e.what() + ")");
    }
  }
  write_text_file(a.output, html_view(in), &outputs.staged());
  outputs.commit();
}

}  // namespace

void add_view(CLI::App& app) {
  auto a = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "Write one self-contained HTML page to turn, zoom and inspect a cloud and its lines");
  cmd->add_option("input", a->input, "Point file (.ply .xyz .txt .csv .pcd .obj .las)")->required();
  cmd->add_option("--lines", a->lines, "Lines to show (.obj or .ply, as detect writes); click one for its facts");
  cmd->add_option("--labels", a->labels, "Segmented points from detect/segment --labels (.ply): clusters, normals, a curve's faces");
  cmd->add_option("--report", a->report, "detect's --report JSON: its summary in the side panel");
  cmd->add_option("--stages", a->stages, "Folder of detect --stages: a toggle per graph (G_all .. G_smooth, keys 1-6)");
  cmd->add_option("-o,--output", a->output, "HTML page to write (.html)")->required();
  cmd->add_option("--title", a->title, "Title of the page (default: the input's file name)");
  cmd->add_option("--max-shown", a->max_shown, "Embed a deterministic subsample of about this many points above it")
      ->capture_default_str();
  cmd->callback([a] { run(*a); });
}

}  // namespace sharplines::app
