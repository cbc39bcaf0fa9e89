// Scores feature lines (or per-point sharp labels) against ground-truth curves.
#pragma once

#include "sharplines/types.hpp"

#include <cstddef>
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

GraphStats graph_stats(const Curves& curves);

struct EvalOptions {
  double tolerance = 0.0;               // 0: 2 x gt.spacing
  std::optional<CurveKind> which;       // GT group scored; nullopt: all
};

struct EvalResult {
  double tolerance = 0.0;
  double precision = 0.0;   // share of predicted length (or points) within T of GT
  double recall = 0.0;      // share of GT length within T of the prediction
  double f1 = 0.0;
  double chamfer = 0.0;     // mean symmetric distance: (mean pred->gt + mean gt->pred) / 2
  double hausdorff = 0.0;   // max symmetric distance
  double predicted_length = 0.0, gt_length = 0.0;
  std::size_t predicted_points = 0;     // point mode only
  GraphStats predicted;     // topology of the prediction (curve mode)
};

// Both sets are sampled densely (step T/4) and compared. Throws InputError("", ...) when no
// tolerance can be chosen (none given and gt.spacing unknown).
EvalResult evaluate_curves(const Curves& predicted, const Curves& gt, const EvalOptions& options = {});

// Point mode: the prediction is a set of points labelled sharp (a per-point detector).
EvalResult evaluate_points(const std::vector<Vec3>& sharp_points, const Curves& gt,
                           const EvalOptions& options = {});

}  // namespace sharplines
