// The pipeline sheet: the segmentation and each graph of the method drawn over the part,
// six panels sharing one camera, as in the paper's Figures 3 and 7.
#include "sharplines/render.hpp"

#include <algorithm>

namespace sharplines {

namespace {

std::string counts(const std::string& name, const ClusterGraph& g) {
  return name + ": " + std::to_string(g.vertex_count()) + " v, " + std::to_string(g.edge_count()) + " e";
}

// Edges as segments; a border edge joins two border vertices. G_all and G_extended keep
// only the edges between small clusters (the spokes to the large ones would hide the part).
std::vector<Segment> graph_segments(const ClusterGraph& g, const Vec3& origin, bool small_only) {
  std::vector<Segment> out;
  for (const auto& [a, b] : g.edges()) {
    if (small_only && (g.large[a] || g.large[b])) continue;
    const bool border = g.kind[a] == CurveKind::border && g.kind[b] == CurveKind::border;
    out.push_back({g.position[a] + origin, g.position[b] + origin, border ? CurveKind::border : CurveKind::sharp});
  }
  return out;
}

}  // namespace

Image pipeline_sheet(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                     const std::vector<Rgb>& colours, const std::vector<ClusterGraph>& stages,
                     const std::vector<std::string>& names, const Vec3& origin,
                     const RenderOptions& options) {
  struct Panel {
    std::string title;
    std::vector<Segment> segments;
    bool segmentation = false;
  };
  std::vector<Panel> panels;
  std::size_t large = 0, small = 0;
  if (!stages.empty())
    for (std::uint8_t l : stages[0].large) (l ? large : small) += 1;
  panels.push_back({"segmentation: " + std::to_string(large) + " large, " + std::to_string(small) + " small", {}, true});
  for (std::size_t i = 0; i < stages.size(); ++i) {
    // Built by appending, not as "G" + std::to_string(..): optimised GCC 12 flags that prepend into
    // a temporary (operator+(const char*, string&&) -> insert) with a bogus 18-line -Wrestrict
    // about a 2^63-byte memcpy, a known false positive (GCC bugs 105329, 105651). Appending
    // avoids the pattern, so -Wrestrict stays on for real overlaps.
    const std::string name = i < names.size() ? names[i] : std::string("G").append(std::to_string(i + 1));
    // G_closed and G_smooth have the same topology: one panel, both counts.
    if (name == "G_closed" && i + 1 < stages.size() && i + 1 < names.size() && names[i + 1] == "G_smooth") {
      const ClusterGraph &closed = stages[i], &smooth = stages[i + 1];
      const bool same = closed.vertex_count() == smooth.vertex_count() && closed.edge_count() == smooth.edge_count();
      panels.push_back({same ? counts("G_closed / G_smooth", smooth) : counts(name, closed) + "; " + counts(names[i + 1], smooth),
                        graph_segments(smooth, origin, false)});
      ++i;
      continue;
    }
    const bool small_only = name == "G_all" || name == "G_extended";
    panels.push_back({counts(name, stages[i]) + (small_only ? " (small-small)" : ""),
                      graph_segments(stages[i], origin, small_only)});
  }

  const int columns = 3, rows = static_cast<int>((panels.size() + columns - 1) / columns);
  const int pw = std::max(options.width / columns, 16), ph = std::max(options.height / rows, 32);
  int widest = 0;
  for (const Panel& p : panels) widest = std::max(widest, text_width(p.title, 2));
  const int scale = widest <= pw - 12 ? 2 : 1;
  const int title_h = 10 * scale + 8;
  RenderOptions po = options;
  po.width = pw;
  po.height = ph - title_h;
  po.shade_levels = 16;  // keeps each sheet PNG small; steps of 1/16 are hardly visible
  po.line_width = std::max(1.5, options.line_width * pw / 1280.0 * 1.5);
  // One camera for all panels, framed on the points (every graph vertex lies among them).
  const Camera camera = Camera::framed(points, po);

  Scene grey;
  grey.points = points;
  grey.normals = normals;
  Scene segmentation = grey;
  segmentation.colours = colours;
  std::vector<Image> images;
  for (const Panel& p : panels) {
    RenderOptions o = po;
    if (!p.segmentation) o.point_colour = {235, 235, 235}, o.ambient = 0.7;  // a pale backdrop
    Image body;
    if (p.segmentation) {
      body = render(segmentation, o, camera);
    } else {
      grey.segments = p.segments;
      body = render(grey, o, camera);
    }
    Image panel(pw, ph, options.background);
    for (int y = 0; y < body.height; ++y)
      std::copy_n(body.rgb.begin() + static_cast<std::ptrdiff_t>(y) * pw * 3, pw * 3,
                  panel.rgb.begin() + static_cast<std::ptrdiff_t>(y + title_h) * pw * 3);
    draw_text(panel, 6, 4, p.title, {0, 0, 0}, scale);
    // A thin frame so the panels read as separate pictures.
    for (int x = 0; x < pw; ++x) panel.set(x, ph - 1, {180, 180, 180});
    for (int y = 0; y < ph; ++y) panel.set(pw - 1, y, {180, 180, 180});
    images.push_back(std::move(panel));
  }
  return tile(images, columns, options.background);
}

}  // namespace sharplines
