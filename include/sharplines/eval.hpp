// Scores feature lines (or per-point sharp labels) against ground-truth curves.
//
// Both sides are sampled every T/4 along their segments (T: the tolerance); every sample is
// measured to the other side's SEGMENTS (exact point-to-segment distance, through a uniform
// grid with a k-d tree fall-back for far samples), so a line lying on the ground truth
// scores exactly 1 whatever the two samplings. Conventions for empty sides: a share of
// nothing is 1 (an empty prediction has precision 1, recall 0, F1 0); a distance to nothing
// is infinite.
//
// Ambiguous ground truth (CurveKind::ambiguous: shallow creases, `sharplines sample`) is
// never scored: it is left out of recall, and predicted length within T of it but not within
// T of the scored ground truth counts as neither a true nor a false positive (out of
// precision's denominator and of the pred -> GT distances), reported as ambiguous_length.
#pragma once

#include "sharplines/types.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

namespace sharplines {

// Topology of a line set, vertices identified by position (coincident vertices merged).
struct GraphStats {
  std::size_t vertices = 0, edges = 0;
  std::size_t endpoints = 0;    // degree 1
  std::size_t junctions = 0;    // degree >= 3
  std::size_t components = 0;   // connected components (isolated vertices included)
  std::size_t cycles = 0;       // independent cycles: E - V + C
};

// Vertices are the positions the curves use, merged when exactly equal; edges are the
// curves' segments (closing segment of a closed curve of >= 3 vertices included), each
// once, zero-length ones (both ends merged) dropped. Positions no curve uses do not count.
//
// Inputs:  curves  any line set (indices must be valid)
// Output:  its vertex, edge, endpoint, junction, component and cycle counts
GraphStats graph_stats(const Curves& curves);

struct EvalOptions {
  double tolerance = 0.0;               // 0: 2 x gt.spacing
  // Kind scored: only the curves of that kind, on both sides (curve mode; in point mode the
  // prediction has no kinds and only the GT is filtered); nullopt: everything but the
  // ambiguous curves.
  std::optional<CurveKind> which;
};

struct EvalResult {
  double tolerance = 0.0;
  double precision = 0.0;   // share of predicted length (or points) within T of GT
  double recall = 0.0;      // share of GT length within T of the prediction
  double f1 = 0.0;
  double chamfer = 0.0;     // mean symmetric distance: (mean pred->gt + mean gt->pred) / 2
  double hausdorff = 0.0;   // max symmetric distance
  double predicted_length = 0.0, gt_length = 0.0;  // predicted: all of it, ambiguous included
  double ambiguous_length = 0.0;  // predicted length on ambiguous GT only, not scored
  double ambiguous_share = 0.0;   // of the predicted length (or points) not scored
  std::size_t predicted_points = 0;     // point mode only
  std::size_t ambiguous_points = 0;     // point mode: points on ambiguous GT only, not scored
  GraphStats predicted;     // topology of the prediction (curve mode)
  GraphStats ground_truth;  // topology of the scored GT group
  bool point_mode = false;  // the prediction was a set of points
};

// The tolerance `options` asks for: options.tolerance, else 2 x gt.spacing. Throws
// InputError("", ...) when it is not a positive finite number or none can be chosen.
double resolve_tolerance(const Curves& gt, const EvalOptions& options);

// Both sets are sampled densely (step T/4) and compared. Throws InputError("", ...) when no
// tolerance can be chosen (none given and gt.spacing unknown), for a vertex index out of
// range or a non-finite position, and when T is so small the sampling would not fit.
//
// Inputs:  predicted  lines found; options.which keeps only its curves of that kind
//          gt         ground-truth lines; options.which selects the group scored likewise
// Output:  scores; precision and chamfer are length-weighted
EvalResult evaluate_curves(const Curves& predicted, const Curves& gt, const EvalOptions& options = {});

// Point mode: the prediction is a set of points labelled sharp (a per-point detector).
// Precision is the share of points within T of GT; recall the share of GT length within T
// of some point; chamfer's pred->gt half is the mean over points.
EvalResult evaluate_points(const std::vector<Vec3>& sharp_points, const Curves& gt,
                           const EvalOptions& options = {});

// The curves of one kind (positions kept as they are; spacing kept).
Curves select_kind(const Curves& curves, CurveKind kind);

// True when `path` holds lines rather than points: a .ply with an `edge` element, a .obj
// with `l` lines. Other extensions: false. Throws InputError when it cannot be read.
bool is_line_file(const std::filesystem::path& path);

// `sharplines eval` on files: GT is read with read_curves; PRED with read_curves when
// is_line_file(PRED), else with read_points_with_property(PRED, "sharp") and scored in
// point mode (only points with sharp != 0 when the property exists). Errors name the file
// (InputError(gt, ...) when no tolerance is given and GT records no spacing).
EvalResult evaluate_files(const std::filesystem::path& predicted, const std::filesystem::path& gt,
                          const EvalOptions& options = {});

}  // namespace sharplines
