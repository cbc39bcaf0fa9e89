// Every parameter of the method, each with its one default: a struct per stage (the header
// named beside it uses it), nested in Params. param_table.hpp lists every field once, with
// its report and --config key, its command-line option, its rule and its help: the command
// line, the report, --config and Params::validate() all read that list.
//
// Lengths are never in the input's units (the method has no absolute length) but in a length
// the cloud gives: "edge spacing" is measure.hpp's (the median Delaunay edge less noise, about
// 2.2 s); "mean edges" is the mean Delaunay edge length of the points steps 2-7 see (about 2.2 s too).
#pragma once

#include <cstddef>

namespace sharplines {

// Step 1 (pipeline.hpp: ring.hpp, normals.hpp, segmentation.hpp).
struct Step1Params {
  int k = 20;                  // nearest neighbours the Delaunay 1-ring is built from (paper: 20)
  double alpha_max_deg = 8.0;  // max angle between normals of adjacent points of a cluster (paper: 8)
};

// Noisy clouds (noise.hpp, denoise.hpp): when the estimated noise is above threshold x the edge
// spacing (0.065 is about 0.14 s), normals are refitted to the support_rings-ring, filtered by
// `iterations` bilateral passes, and (alpha_auto) alpha is derived from the normal noise left,
// at most step1.alpha_max_deg. The strength follows the noise: -1 (automatic) takes the light
// recipe (2 rings, 5 passes) below light_below x the edge spacing (0.16: about 0.35 s) and the
// full one (3 rings, 20 passes) above (docs/REAL_PARTS.md, "Noise path strength").
struct NoiseParams {
  // Was 0.05 (0.11 s) until 2026-12-24: corpus clouds at 0.1 s noise measure 0.045-0.055 and
  // took the noise path or not at random, and the paper's path is the better one there
  // (corpus mean F1 at 0.1 s, uniform / scanner: 0.782 / 0.739 -> 0.810 / 0.795; the
  // generated shapes at 0.1-0.3 s unchanged; docs/REAL_PARTS.md, "Noise threshold").
  double threshold = 0.065;  // negative: never (the paper's step 1 on every cloud)
  int support_rings = -1;   // rings of the wider plane fit (-1: 2 below light_below, 3 above)
  int iterations = -1;      // bilateral passes (-1: 5 below light_below, 20 above)
  double light_below = 0.16;  // noise, in edge spacings, below which -1 takes the light recipe
  int shift_rings = -1;     // rings searched for a shifted fit (-1: 1 below a noise of 0.2 edge spacing, about 0.44 s; 2 above)
  bool alpha_auto = true;   // false: step1.alpha_max_deg exactly, noisy or not (--alpha sets it)
};

// Before step 2 (outliers.hpp): points that belong to no surface are left out.
struct OutlierParams {
  // Parts of the cloud (connected over the uncut edges) with fewer points are outliers. 0: none is.
  int min_part = 20;
  // Adjacency edges longer than this many times the median edge length are cut. On a
  // surface the edges are about one spacing long (the longest of a random sample rarely
  // exceed 3 medians); a density ratio of 64 between two regions is needed before an edge
  // between real points is cut (in 2D, spacing grows with the square root of the density).
  double edge_factor = 8.0;
  // Points farther than off_surface_noise x noise + off_surface_spacing x edge spacing from
  // the plane through their neighbours are outliers too: stray points a few spacings off the
  // part that no edge is long enough to cut off.
  double off_surface_noise = 3.0;
  double off_surface_spacing = 1.5;
  // Sparse points: a point whose second shortest adjacency edge is longer than sparse_factor x
  // the cloud's median edge is sparse; sparse points in a connected set (over their edges of
  // at most edge_factor median edges) of fewer than sparse_region points are outliers: a scanner's mixed pixels, strewn thinly
  // behind every silhouette, where a real region sampled sparsely (a far side, grazing
  // views) is large and kept. sparse_factor 0: off.
  double sparse_factor = 2.5;
  int sparse_region = 100;
};

// Step 5 (prune.hpp); d_max also sets the border lines' pruning and the closing's gap rule.
struct PruneParams {
  int d_max = 5;  // branch depth, in edges, below which a side branch is pruned (paper: 5)
};

// Open clouds (border.hpp, border_lines.hpp, join_border.hpp), between steps 5 and 6.
struct BorderParams {
  bool enabled = true;     // extract the border of open scans and join it to the lines
  double angle_deg = 90.0; // angular gap in the ring above which a point is on the border
  int ring_depth = 3;      // the gap is measured over the ring's ring's ring (border.hpp)
  int min_points = 10;     // connected sets of fewer border points are dropped
  // A border vertex of the lines is sharp when more than this share of the points within 3
  // mean edges lie off the plane of its 24 nearest, folding back (sharpen_knife_edges,
  // border.hpp): a knife edge's two faces; 0 keeps every border vertex.
  double fold_share = 0.05;
  double group_radius = 1.5;  // border points within this (mean edges) of a seed form one vertex
  // Border line ends closer than this (mean edges) are joined: the spanning tree's cut of a
  // loop, widened by the spur ends pruning may trim (measured up to 4.4 spacings on the plane).
  double max_gap = 8.0;
  // The small clusters step 1 leaves along the border lie within about 2 spacings of the
  // border points (opencube, brick); 3 and 5 measured no better, worse on the brick.
  double clear = 2.0;  // sharp vertices this close (mean edges) to a border point are removed
  double far = 4.0;    // ... and sharp pieces wholly within this of the border
};

// Step 6 (close.hpp). 0 means automatic (derived from the graph: close.hpp has the rule).
struct CloseParams {
  int n = 0;  // vertices searched around an endpoint (nearest, representative positions)
  int d = 0;  // a join p-q is refused when a path of d or fewer edges already links them
  // The method as published deletes every open line (a crease fading out, where two equal
  // cylinders meet; a shallow rim) in the final pruning. With keep_open_lines (the default), a
  // deleted piece at least min_open_length long (sum of its edge lengths, in mean edges,
  // about 2.2 s each) is put back and stays open; shorter spurs still go. closed_only gives
  // the paper's strict behaviour, every line closed, whatever keep_open_lines says.
  // (30: measured on the corpus and the generated parts, docs/REAL_PARTS.md.)
  bool keep_open_lines = true;
  double min_open_length = 30.0;
  bool closed_only = false;
};

enum class SmoothMethod { none, taubin, snap };

// Step 7 (smooth.hpp).
struct SmoothParams {
  // snap: Chamfer distance to the true edges 0.14-0.26 s on the clean generated parts (uniform
  // sampling), against 0.74-0.93 s with taubin (docs/QUALITY.md), and never worse under noise.
  SmoothMethod method = SmoothMethod::snap;
  int iterations = 20;    // Taubin passes (ALGORITHM.md reference: 20)
  double lambda = 0.5;    // Taubin shrink step
  double mu = -0.53;      // Taubin inflate step (|mu| > lambda: no shrinking)
  // snap only:
  double radius = 3.0;         // radius of the local plane fits, in mean edges
  double max_move = 3.0;       // a vertex moved further than this (mean edges) falls back to Taubin
  double min_angle_deg = 10.0; // planes closer to parallel than this fall back
  int min_points = 6;          // points of a cluster within the radius needed for a fit
  bool second_ring = true;     // also the large clusters beside c's small neighbours in G_all
  int light_iterations = 2;    // Taubin passes over all line vertices after snapping
};

// The sharpness check on G_closed (sharp_filter.hpp): a piece of line whose two fitted sides
// meet below angle_deg (unoriented normals, degrees; 0: no check) is not a sharp line.
struct SharpParams {
  double angle_deg = 30.0;
  // Its second part, after the localisation (sharp_filter.hpp, drop_unmet_lines): a piece of
  // sharp line goes when fewer than this share of its own vertices sit where two fitted faces
  // meet on the data (0: no second part; off with angle_deg 0 too).
  double min_met_share = 0.5;
};

// After step 7 (localise.hpp): line vertices moved onto the fitted faces' intersection.
struct LocaliseParams {
  bool enabled = true;
  // Radius of the local face fits, in mean edges, on clean clouds and on noisy ones (the noise
  // path ran: noise.hpp). Noisy: 4, 6, 8, 10 took the median line-to-edge distance on the cube
  // at noise 0.3 s from 0.48 to 0.20, 0.13, 0.09 s, on the cylinders from 0.93 to 0.58, 0.35,
  // 0.23 s (docs/LOCALISATION.md). Clean: 6 fits no worse than 8 and reaches fewer faces.
  double radius = 6.0;
  double noisy_radius = 10.0;
  // A face's points whose projection onto it lies this close (mean edges) to its crease with
  // another face are left out of its fit (1 measured neutral to slightly better than 0).
  double exclude = 1.0;
  double max_move = 3.0;        // a vertex that would move further (mean edges) stays
  // Before the fits, a line edge longer than this (mean edges) is cut into equal pieces, its
  // new vertices placed like the others: a curved crease is then followed, not cut by chords
  // between vertices a few s apart (a bore's rim of a few s radius as a square; a sparse
  // chain of small clusters). Measured over 3 seeds of the corpus (uniform), mean F1 at 0 /
  // 0.1 / 0.3 / 1.0 s: 0.75: +0.0004 / +0.0008 / +0.0034 / +0.0024; 1: +0.0003 / +0.0012 /
  // +0.0034 / +0.0034 (no seed lower); 1.5: +0.0002 / +0.0007 / +0.0023 / +0.0016; 2: less
  // (docs/LOCALISATION.md, "Long edges"). 0: no cut.
  double max_edge = 1.0;
  // A vertex moves only where both faces come within this (mean edges, clean; noisy) of the
  // point it moves to: two faces that meet through a fillet or a shallow crease intersect
  // where neither is. On creases the distance measured was at most 2.2 (97%) clean, 3.5
  // noisy (0.3 s); on the bearing's fillets 3.9 in the median (docs/LOCALISATION.md).
  double max_gap = 3.0;
  double noisy_max_gap = 5.0;
  // A sharp or junction vertex moves only to a place this close to a point of the cloud, in
  // local mean edges (from the 8th nearest point to the vertex: scanners' density varies),
  // clean and noisy: where two faces meet through a fillet their planes' corner lies off the
  // part. A point drawn evenly on a surface is farther than 1.0 local edge from every sample
  // with probability exp(-pi 1.1^2) = 2%; 0.7 turned 13% of sh1's exact vertices away
  // (scanner sampling). Corpus against no limit: mean F1 +0.002 to +0.009 (0-1.0 s, both
  // samplings), no part lower by 0.01; noisy 2.0 instead of 1.5: hinge, sh2 lower
  // (docs/LOCALISATION.md, "Off the part").
  double max_off = 1.0;
  double noisy_max_off = 1.5;
  // On a noisy cloud a vertex moved to a place farther than this (local mean edges) from every
  // point is placed loosely: it moves, but the sharpness check's second part counts it as no
  // meeting. Noise scatters the points round a true corner too, but less far: corpus at 1.0 s,
  // true creases' vertices a median 0.57-0.62 from the data per part, tessellated fillets'
  // 0.80-0.98 (0.3 s: 0.46 against 0.88). 1.0 (the clean limit, before) -> 0.85 / 0.8 / 0.75:
  // corpus mean F1 at 1.0 s +0.006 / +0.009 / +0.013 (uniform), 0.6 a cliff (-0.116): the
  // true creases' own median (docs/REAL_PARTS.md, "Firmly placed").
  double noisy_met_off = 0.75;
  double min_angle_deg = 10.0;  // faces closer to parallel than this are not intersected
  int min_points = 10;          // points of a face within the radius needed for a fit
  double curved_f = 10.0;       // F statistic above which a face is fitted by a quadric
  int smooth_iterations = 10;   // Taubin passes moving the unfitted vertices only
};

struct Params {
  Step1Params step1;
  NoiseParams noise;
  OutlierParams outliers;
  PruneParams prune;
  BorderParams border;
  CloseParams close;
  SmoothParams smooth;
  SharpParams sharp;
  LocaliseParams localise;
  int threads = 0;  // 0: all cores; every stage. Results do not depend on it.

  // Throws InputError (with an empty file name) naming the first invalid parameter by its
  // command-line option (param_table.hpp).
  void validate() const;
};

}  // namespace sharplines
