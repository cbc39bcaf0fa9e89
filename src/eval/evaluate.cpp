#include "sharplines/eval.hpp"

#include "eval/segment_index.hpp"
#include "sharplines/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace sharplines {

namespace {

using eval_detail::Segment;
using eval_detail::SegmentIndex;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxSamples = 2e7;  // per side (~0.6 GB at most); past it T is absurdly small

void validate(const Curves& curves, const char* what) {
  for (const Vec3& p : curves.positions)
    if (!p.allFinite()) throw InputError("", std::string(what) + " has a non-finite vertex position");
  for (const Curve& c : curves.curves)
    for (std::uint32_t v : c.vertices)
      if (v >= curves.positions.size())
        throw InputError("", std::string(what) + ": curve vertex " + std::to_string(v) + " out of range (" +
                                 std::to_string(curves.positions.size()) + " positions)");
}

// Segments of the curves (closing segments of closed curves of >= 3 vertices included,
// as Curves::length counts them).
std::vector<Segment> segments_of(const Curves& curves) {
  std::vector<Segment> out;
  out.reserve(curves.segment_count());
  auto add = [&](std::uint32_t a, std::uint32_t b) {
    out.push_back({curves.positions[a], curves.positions[b] - curves.positions[a]});
  };
  for (const Curve& c : curves.curves) {
    for (std::size_t i = 1; i < c.vertices.size(); ++i) add(c.vertices[i - 1], c.vertices[i]);
    if (c.closed && c.vertices.size() > 2) add(c.vertices.back(), c.vertices.front());
  }
  return out;
}

std::vector<Segment> points_as_segments(const std::vector<Vec3>& points) {
  std::vector<Segment> out;
  out.reserve(points.size());
  for (const Vec3& p : points) out.push_back({p, Vec3::Zero()});
  return out;
}

// One direction of the comparison: how much of `from` lies within T of `to`.
struct Side {
  double weight = 0;         // total length (or number of points), `excluded` left out
  double within = 0;         // of it, within T
  double excluded = 0;       // length (or points) on an ambiguous crease only: not scored
  double weighted_sum = 0;   // sum of weight x distance
  double max_distance = 0;

  double share() const { return weight > 0 ? within / weight : 1.0; }
  double mean() const { return weight > 0 ? weighted_sum / weight : 0.0; }
};

// A sample's distance to `to`, or nothing when it is not scored: farther than T from `to`
// but within T of an ambiguous crease (`ambiguous` may be null).
std::optional<double> scored_distance(const Vec3& q, SegmentIndex& to, SegmentIndex* ambiguous, double tolerance) {
  const double d = to.distance(q);
  if (d > tolerance && ambiguous && ambiguous->distance(q) <= tolerance) return std::nullopt;
  return d;
}

// Samples `from` at the midpoints of pieces <= step (each weighted by its length, so the
// shares are exact length shares) and at its vertices (weight 0: for the maximum only).
// Samples on an ambiguous crease only count in `excluded`, not in the shares or distances.
Side measure(const std::vector<Segment>& from, SegmentIndex& to, double tolerance, double step,
             SegmentIndex* ambiguous = nullptr) {
  Side side;
  double samples = 0;
  for (const Segment& s : from) samples += std::ceil(s.d.norm() / step) + 1;
  if (samples > kMaxSamples)
    throw InputError("", "tolerance " + std::to_string(tolerance) + " is too small for these lines (more than " +
                             std::to_string(std::int64_t(kMaxSamples)) + " samples)");
  auto visit = [&](const Vec3& q, double w) {
    const std::optional<double> scored = scored_distance(q, to, ambiguous, tolerance);
    if (!scored) {
      side.excluded += w;
      return;
    }
    const double d = *scored;
    side.weight += w;
    if (d <= tolerance) side.within += w;
    if (w > 0) side.weighted_sum += w * d;  // 0 x inf would be NaN
    side.max_distance = std::max(side.max_distance, d);
  };
  for (const Segment& s : from) {
    const double len = s.d.norm();
    visit(s.a, 0.0);
    if (len <= 0) continue;
    const std::uint64_t n = std::max<std::uint64_t>(1, std::uint64_t(std::ceil(len / step)));
    const double w = len / double(n);
    for (std::uint64_t i = 0; i < n; ++i) visit(Vec3(s.a + ((double(i) + 0.5) / double(n)) * s.d), w);
    visit(Vec3(s.a + s.d), 0.0);
  }
  return side;
}

Side measure_points(const std::vector<Vec3>& points, SegmentIndex& to, double tolerance, SegmentIndex* ambiguous) {
  Side side;
  for (const Vec3& q : points) {
    const std::optional<double> scored = scored_distance(q, to, ambiguous, tolerance);
    if (!scored) {
      side.excluded += 1;
      continue;
    }
    const double d = *scored;
    side.weight += 1;
    if (d <= tolerance) side.within += 1;
    side.weighted_sum += d;
    side.max_distance = std::max(side.max_distance, d);
  }
  return side;
}

void finish(EvalResult& r, const Side& pred_to_gt, const Side& gt_to_pred) {
  r.precision = pred_to_gt.share();
  r.recall = gt_to_pred.share();
  r.f1 = r.precision + r.recall > 0 ? 2 * r.precision * r.recall / (r.precision + r.recall) : 0.0;
  r.chamfer = 0.5 * (pred_to_gt.mean() + gt_to_pred.mean());
  r.hausdorff = std::max(pred_to_gt.max_distance, gt_to_pred.max_distance);
  const double all = pred_to_gt.weight + pred_to_gt.excluded;
  r.ambiguous_share = all > 0 ? pred_to_gt.excluded / all : 0.0;
}

// The GT curves scored (of kind `which`, or all but the ambiguous ones) and the ambiguous
// ones that mark where predictions are not scored (none when `which` asks for them).
struct GtGroups {
  Curves scored, ambiguous;
};

GtGroups split_gt(const Curves& gt, const std::optional<CurveKind>& which) {
  GtGroups g;
  g.scored.positions = g.ambiguous.positions = gt.positions;
  g.scored.spacing = g.ambiguous.spacing = gt.spacing;
  for (const Curve& c : gt.curves) {
    if (which ? c.kind == *which : c.kind != CurveKind::ambiguous) g.scored.curves.push_back(c);
    else if (c.kind == CurveKind::ambiguous) g.ambiguous.curves.push_back(c);
  }
  return g;
}

}  // namespace

double resolve_tolerance(const Curves& gt, const EvalOptions& options) {
  if (!std::isfinite(options.tolerance) || options.tolerance < 0)
    throw InputError("", "tolerance must be a positive number, not " + std::to_string(options.tolerance));
  if (options.tolerance > 0) return options.tolerance;
  if (!(gt.spacing > 0) || !std::isfinite(gt.spacing))
    throw InputError("", "no tolerance: the ground truth records no point spacing; give one (--tol)");
  return 2.0 * gt.spacing;
}

Curves select_kind(const Curves& curves, CurveKind kind) {
  Curves out;
  out.positions = curves.positions;
  out.spacing = curves.spacing;
  for (const Curve& c : curves.curves)
    if (c.kind == kind) out.curves.push_back(c);
  return out;
}

EvalResult evaluate_curves(const Curves& predicted_all, const Curves& gt_all, const EvalOptions& options) {
  EvalResult r;
  r.tolerance = resolve_tolerance(gt_all, options);
  validate(predicted_all, "prediction");
  validate(gt_all, "ground truth");
  const GtGroups groups = split_gt(gt_all, options.which);
  const Curves& gt = groups.scored;
  // A per-kind score takes the prediction's curves of that kind only (else border lines
  // would count as false positives against the sharp ground truth).
  const Curves pred_selected = options.which ? select_kind(predicted_all, *options.which) : Curves{};
  const Curves& predicted = options.which ? pred_selected : predicted_all;
  const double step = r.tolerance / 4;

  SegmentIndex gt_index(segments_of(gt), r.tolerance, step, kMaxSamples);
  SegmentIndex ambiguous_index(segments_of(groups.ambiguous), r.tolerance, step, kMaxSamples);
  SegmentIndex pred_index(segments_of(predicted), r.tolerance, step, kMaxSamples);
  const Side pred_to_gt = measure(pred_index.segments(), gt_index, r.tolerance, step,
                                  ambiguous_index.empty() ? nullptr : &ambiguous_index);
  const Side gt_to_pred = measure(gt_index.segments(), pred_index, r.tolerance, step);
  finish(r, pred_to_gt, gt_to_pred);
  r.predicted_length = pred_to_gt.weight + pred_to_gt.excluded;
  r.ambiguous_length = pred_to_gt.excluded;
  r.gt_length = gt_to_pred.weight;
  r.predicted = graph_stats(predicted);
  r.ground_truth = graph_stats(gt);
  return r;
}

EvalResult evaluate_points(const std::vector<Vec3>& sharp_points, const Curves& gt_all,
                           const EvalOptions& options) {
  EvalResult r;
  r.point_mode = true;
  r.tolerance = resolve_tolerance(gt_all, options);
  validate(gt_all, "ground truth");
  for (const Vec3& p : sharp_points)
    if (!p.allFinite()) throw InputError("", "prediction has a non-finite point");
  const GtGroups groups = split_gt(gt_all, options.which);
  const Curves& gt = groups.scored;
  const double step = r.tolerance / 4;

  SegmentIndex gt_index(segments_of(gt), r.tolerance, step, kMaxSamples);
  SegmentIndex ambiguous_index(segments_of(groups.ambiguous), r.tolerance, step, kMaxSamples);
  SegmentIndex point_index(points_as_segments(sharp_points), r.tolerance, step, kMaxSamples);
  const Side pred_to_gt = measure_points(sharp_points, gt_index, r.tolerance,
                                         ambiguous_index.empty() ? nullptr : &ambiguous_index);
  const Side gt_to_pred = measure(gt_index.segments(), point_index, r.tolerance, step);
  finish(r, pred_to_gt, gt_to_pred);
  r.predicted_points = sharp_points.size();
  r.ambiguous_points = static_cast<std::size_t>(pred_to_gt.excluded);
  r.gt_length = gt_to_pred.weight;
  r.ground_truth = graph_stats(gt);
  return r;
}

}  // namespace sharplines
