// The interactive viewer: one self-contained HTML page (three.js and the data inlined, no
// server, no network) to turn, zoom and inspect a cloud, its lines and the method's stages.
// Written by `sharplines view` and `detect --html`.
#pragma once

#include "sharplines/types.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sharplines {

// One graph of the pipeline (G_all .. G_smooth) as lines, for the page's stage toggles.
struct NamedCurves {
  std::string name;
  Curves curves;
};

// Per-curve facts the page shows on a click (computed by curve_facts).
struct CurveFacts {
  double length = 0;
  std::size_t vertices = 0;
  bool closed = false;
  CurveKind kind = CurveKind::sharp;
  // The two clusters on either side (the most frequent large ones within 4 s of the curve,
  // by their points); -1 when there are not two (a border has one face). face_points: how
  // many points of each were found.
  std::int64_t faces[2] = {-1, -1};
  std::size_t face_points[2] = {0, 0};
  // 180 degrees less the opening angle between the two faces across the curve (90 on a
  // cube's edge, 0 on a flat seam), the median over sampled vertices; NaN without two faces.
  double bend_deg = 0;
};

// Facts of each curve of `lines` from the clusters of the points around it.
// Inputs:  points   the cloud (input coordinates)
//          cluster  per point, its cluster id (empty: faces and bend unknown)
//          small    per point, 1 in a small cluster (left out of the faces), or empty
//          lines    the curves
//          spacing  s, the mean nearest-neighbour distance (0: measured here on a sample)
// Output:  one CurveFacts per curve, in order.
std::vector<CurveFacts> curve_facts(std::span<const Vec3> points, std::span<const std::int32_t> cluster,
                                    std::span<const std::uint8_t> small, const Curves& lines, double spacing);

struct HtmlViewInput {
  std::span<const Vec3> points;            // the cloud, input coordinates
  std::span<const std::int32_t> cluster;   // per point, or empty
  std::span<const std::uint8_t> small;     // per point, or empty
  std::span<const Vec3> normals;           // per point, or empty (colour by normal)
  const Curves* lines = nullptr;           // the final lines, or null
  std::vector<NamedCurves> stages;         // G_all .. G_smooth, or empty
  std::string report_json;                 // detect's report (valid JSON text), or empty
  std::string title;
  double spacing = 0;                      // s when known (the report's measure.s), else 0: measured
  // Above this many points a deterministic subsample of about this many is embedded (the
  // page says how many of how many); 1M points make a page of about 15 MB.
  std::size_t max_shown = 3'000'000;
};

// False (with the reason) when the build could not fetch three.js (npm or the network
// missing at build time, viewer/embed.cmake): html_view then throws.
bool html_view_available(std::string* why = nullptr);

// The page. Coordinates are embedded re-centred on the cloud's bounding-box centre (the page
// shows that origin): points quantised to 16 bits an axis over their bounding box (1/65535 of
// its side), lines in float; clusters in 8, 16 or 32 bits as their count needs, normals in
// 8 bits a component. Throws std::runtime_error when !html_view_available().
std::string html_view(const HtmlViewInput& in);

}  // namespace sharplines
