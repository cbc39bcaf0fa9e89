// Pictures without a GPU or a display: points splatted into a depth buffer with simple
// shading, feature lines drawn over them (thick, antialiased, hidden parts left out), text
// labels, sheets of panels, PNG output. Orthographic views framed on the data.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/types.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sharplines {

using Rgb = std::array<std::uint8_t, 3>;

// An RGB image, 3 bytes per pixel, rows from the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  Image() = default;
  Image(int w, int h, Rgb fill);
  Rgb at(int x, int y) const;
  void set(int x, int y, Rgb c);
};

// Where the camera looks from, in degrees. Azimuth 0 looks from -Y towards +Y (front),
// 90 from +X (right); elevation 90 looks down from +Z (top). Z is up on screen except in
// the top and bottom views, where +Y is up.
struct View {
  double azimuth = 45.0;
  double elevation = 35.26438968;  // asin(1/sqrt(3)): the camera on the (1,-1,1) diagonal
};

// iso, front, back, left, right, top, bottom, or "AZ,EL" in degrees (EL in [-90, 90]).
// Throws InputError("", ...) for anything else.
View parse_view(const std::string& text);
// "WxH", each 16 .. 8192. Throws InputError("", ...) otherwise.
std::array<int, 2> parse_size(const std::string& text);

// A line segment to draw, with the kind that picks its colour.
struct Segment {
  Vec3 a, b;
  CurveKind kind = CurveKind::sharp;
};

// What to draw. normals and colours are per point, or empty (then: shading by depth, and
// options.point_colour).
struct Scene {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;
  std::vector<Rgb> colours;
  std::vector<Segment> segments;
};

struct RenderOptions {
  int width = 1280;
  int height = 960;
  View view;
  double margin = 0.05;          // empty border around the data, fraction of the smaller side
  double point_radius = 0.0;     // splat radius in pixels; 0: from the projected density
  double line_width = 3.0;       // in pixels
  double ambient = 0.35;         // brightness of a point lit edge-on (1 at face-on)
  int shade_levels = 0;          // brightness rounded to this many steps (smaller PNGs); 0: exact
  Rgb background{255, 255, 255};
  Rgb point_colour{200, 200, 200};
  Rgb sharp_colour{220, 20, 30};
  Rgb border_colour{20, 90, 230};
  Rgb ambiguous_colour{240, 150, 20};  // any other kind: the shallow creases of a mesh's GT
};

// The orthographic projection of a view framed on a box: screen x = (p . right - cx) *
// scale + width/2, screen y = height/2 - (p . up - cy) * scale (pixel i covers [i, i+1)),
// depth = p . toward_camera (larger is nearer).
struct Camera {
  Vec3 right, up, toward;
  double cx = 0, cy = 0, scale = 1;
  int width = 0, height = 0;

  // Framed so that every point fits inside the margin.
  static Camera framed(const std::vector<Vec3>& points, const RenderOptions& options);
  // Screen x, y and depth.
  Vec3 project(const Vec3& p) const;
};

// Renders the scene with the camera framed on its points and segment ends.
Image render(const Scene& scene, const RenderOptions& options);
// The same with a given camera (panels of one sheet share one).
Image render(const Scene& scene, const RenderOptions& options, const Camera& camera);

// Writes text with its top-left corner at (x, y); `scale` multiplies the ~7 px font. Returns
// the width in pixels.
int draw_text(Image& image, int x, int y, const std::string& text, Rgb colour, int scale = 1);
int text_width(const std::string& text, int scale = 1);

// Panels of equal size side by side, `columns` per row, on the background colour.
Image tile(const std::vector<Image>& panels, int columns, Rgb background = {255, 255, 255});

// Binary PNG, written beside the target and renamed into place. Throws InputError for a
// path whose folder is missing or not writable.
void write_png(const std::filesystem::path& path, const Image& image);

// The six panels of the pipeline (the paper's Figures 3 and 7) on one sheet, 3 x 2: the
// segmentation (points in their cluster colours), G_all and G_extended (small-small edges
// only: the edges to the large clusters would cover the part), G_pruned_mst, G_pruned_branches, and G_smooth (with G_closed's counts), each
// over the grey points and titled with its name and vertex / edge counts.
//
// Inputs:  points, normals, colours  the cloud and its step-1 colours (normals may be empty)
//          stages   G_all .. G_smooth, positions in the same frame as points plus `origin`
//          names    the stage names (G_all ...), as many as stages
//          origin   added to every stage position
//          options  size of the whole sheet, view
// Output:  the sheet
Image pipeline_sheet(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                     const std::vector<Rgb>& colours, const std::vector<ClusterGraph>& stages,
                     const std::vector<std::string>& names, const Vec3& origin,
                     const RenderOptions& options);

}  // namespace sharplines
