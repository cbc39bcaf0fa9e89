// What a run measured: counts per stage, timings, the resolved parameters. Written as JSON
// by `--report`; every key is always present. The pipeline alone fills it, from what its
// stages return.
#pragma once

#include "sharplines/params.hpp"
#include "sharplines/types.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sharplines {

struct StageStats {
  std::string name;  // G_all, G_extended, G_pruned_mst, G_pruned_branches, G_closed, G_smooth
  std::size_t vertices = 0;
  std::size_t edges = 0;
  double seconds = 0.0;
};

struct Report {
  std::string input_file;
  std::size_t input_points = 0;
  std::size_t dropped_non_finite = 0;
  std::size_t duplicates = 0;   // points repeating an earlier point's coordinates exactly
  std::size_t outliers = 0;     // points of parts too small to be surface (outliers.hpp)

  Params params;          // as resolved (automatic close.n and close.d filled in)
  bool n_auto = false;    // close.n (close.d) was 0 on input and chosen by the rule of close.hpp
  bool d_auto = false;

  struct Segmentation {
    std::size_t clusters_small = 0;
    std::size_t clusters_large = 0;
    double small_avg_size = 0.0;
    double ring_avg_size = 0.0;   // mean number of Delaunay neighbours per point
  } segmentation;

  struct Measure {               // noise.hpp: the cloud as measured, and what was done about it
    // In input units. edge_spacing: the median Delaunay edge less the noise's share (about
    // 2.2 s), the length every decision of the pipeline is scaled by; noise_ratio = noise /
    // edge_spacing, the quantity params.noise.threshold is compared with.
    double edge_spacing = 0, noise = 0, noise_ratio = 0;
    // The unit s (spacing.hpp), estimated over sampled working points, before outliers are
    // left out (measure.hpp): nn_spacing, their mean nearest-neighbour distance as they are
    // (grows with noise); s, the same within the local fitted plane, the clean cloud's s
    // (within 2% from 0 to 2 s of noise); noise_s = noise / s, the noise in s. Reported
    // only: no decision reads them.
    double nn_spacing = 0, s = 0, noise_s = 0;
    // The share of the noise estimate's samples whose 2-ring held a thin wall's far side that
    // no gap cut off (measure.hpp; 0 when too few of them did to look further). Reported only.
    double wall_share = 0;
    double neighbour_angle_deg = 0;   // median angle between adjacent step-1 normals
    bool filtered = false;            // noise above the threshold: normals refitted and filtered
    int support_rings = 0;            // rings of the wider normal fit (noise.hpp), 0 when clean
    int shift_rings = 0;              // rings searched for shifted fits (noise.hpp)
    int filter_passes = 0;            // bilateral passes over the normals
    double fitted_angle_deg = 0;      // ... after the wider (shifted) fit
    double filtered_angle_deg = 0;    // ... after the bilateral passes
    double alpha_deg = 0;             // the growth threshold of the segmentation the lines use
  } measure;

  std::vector<StageStats> stages;

  struct Timings {              // seconds
    // order: sorting the points along a Morton curve before step 1 and carrying the
    // per-point results back to input order after step 7 (run_pipeline). border: the
    // per-point border test of open scans (detect_border, run on every cloud between steps
    // 5 and 6); graph: steps 2-7, the border lines' chaining and joining included, the
    // per-point test not.
    double read = 0, order = 0, neighbours = 0, rings = 0, normals = 0, region_growing = 0, outliers = 0, noise = 0;
    double border = 0, graph = 0, write = 0, total = 0;
  } timings;

  struct Localise {            // localise.hpp, run inside the G_smooth stage after the smoothing
    std::size_t added = 0;     // vertices the long edges' cut added (subdivide_long_edges)
    std::size_t moved = 0, junctions = 0, quadrics = 0, unfitted = 0;
    std::size_t pulled = 0, rerouted = 0, unrouted = 0;  // on_data.hpp, after the localisation
    double seconds = 0;        // all of it: the next three and the sharpness check's second part
    double fit_seconds = 0;      // the localisation itself (localise_lines)
    double on_data_seconds = 0;  // keep_lines_on_data
    double geometry_seconds = 0; // the curves' description it feeds (curve_geometry.hpp)
  } localise;

  struct Lines {
    std::size_t curves = 0, closed_loops = 0, endpoints = 0, junctions = 0, cycles = 0;
    std::size_t border_curves = 0;
    double length = 0.0;
    // Open lines (params.close.keep_open_lines): the pieces step 6 put back open, and every
    // endpoint of the final lines (degree 1), in input coordinates, in vertex order.
    std::size_t kept_open_pieces = 0;
    // The sharpness check (sharp_filter.hpp): pieces of G_closed dropped, their sides
    // meeting below params.sharp.angle_deg, and their length (input units).
    std::size_t dropped_not_sharp = 0;
    double dropped_not_sharp_length = 0.0;
    // Its second part (drop_unmet_lines), after the localisation: pieces along which the
    // fitted faces meet at fewer than params.sharp.min_met_share of the vertices.
    std::size_t dropped_unmet = 0;
    double dropped_unmet_length = 0.0;
    // Border vertices of G_smooth read as a knife edge and made sharp (sharpen_knife_edges,
    // border.hpp: params.border.fold_share).
    std::size_t knife_edge_vertices = 0;
    // Curves cut where a border line runs on into a sharp one, at a junction the second part
    // left with two lines (sharp_filter.hpp: cuts_with_met_sharp_side).
    std::size_t kind_cuts = 0;
    std::vector<std::array<double, 3>> endpoint_positions;
  } lines;

  // Per curve, in the order of the line files: kind, whether closed, vertices, length (input
  // units) and what the faces beside it are (types.hpp CurveGeometry, curve_geometry.hpp:
  // -1 / NaN / unknown when the localisation did not run), with the outward normals of its
  // two faces at each of its vertices, in its order (zeros where unknown).
  struct CurveEntry {
    CurveKind kind = CurveKind::sharp;
    bool closed = false;
    std::size_t vertices = 0;
    double length = 0.0;
    CurveGeometry geometry;
    std::vector<std::array<double, 6>> side_normals;
  };
  std::vector<CurveEntry> curves;

  std::string to_json(int indent = 2) const;
};

}  // namespace sharplines
