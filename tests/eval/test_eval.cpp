#include "sharplines/eval.hpp"

#include "eval/eval_fixtures.hpp"
#include "sharplines/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sharplines {
namespace {

using test::add_polyline;
using test::add_square;
using test::cube_edges;

Curves shifted(Curves c, const Vec3& by) {
  for (Vec3& p : c.positions) p += by;
  return c;
}

TEST(EvaluateCurves, GroundTruthAgainstItselfIsPerfect) {
  const Curves gt = cube_edges(5);
  const EvalResult r = evaluate_curves(gt, gt);
  EXPECT_DOUBLE_EQ(r.tolerance, 0.02);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_DOUBLE_EQ(r.f1, 1.0);
  EXPECT_NEAR(r.chamfer, 0.0, 1e-12);
  EXPECT_NEAR(r.hausdorff, 0.0, 1e-12);
  EXPECT_NEAR(r.predicted_length, 12.0, 1e-12);
  EXPECT_NEAR(r.gt_length, 12.0, 1e-12);
  EXPECT_EQ(r.predicted.junctions, 8u);
  EXPECT_EQ(r.predicted.cycles, 5u);
  EXPECT_EQ(r.ground_truth.junctions, 8u);
  EXPECT_FALSE(r.point_mode);
}

// Distances are to segments, not to sample points: a differently cut copy is still exact.
TEST(EvaluateCurves, DifferentSubdivisionOfTheSameLinesIsPerfect) {
  const EvalResult r = evaluate_curves(cube_edges(3), cube_edges(7));
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_NEAR(r.chamfer, 0.0, 1e-12);
  EXPECT_NEAR(r.hausdorff, 0.0, 1e-12);
}

TEST(EvaluateCurves, ShiftedByThreeTolerancesScoresZero) {
  Curves gt;
  gt.spacing = 0.01;
  add_square(gt, 1.0, 0.0);
  const Curves pred = shifted(gt, Vec3(0, 0, 0.06));
  const EvalResult r = evaluate_curves(pred, gt);
  EXPECT_DOUBLE_EQ(r.precision, 0.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
  EXPECT_DOUBLE_EQ(r.f1, 0.0);
  EXPECT_NEAR(r.chamfer, 0.06, 1e-12);
  EXPECT_NEAR(r.hausdorff, 0.06, 1e-12);
}

TEST(EvaluateCurves, CubeShiftedDiagonallyByThreeTolerancesScoresZero) {
  const Curves gt = cube_edges(10);
  const double t = 0.02, s = 3 * t / std::sqrt(3.0);
  const EvalResult r = evaluate_curves(shifted(gt, Vec3(s, s, s)), gt);
  EXPECT_DOUBLE_EQ(r.precision, 0.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
  // Mid-edge points are s * sqrt(2) from the nearest original edge; an original corner
  // the shift moved away from is s * sqrt(3) = 3T from the shifted corner, the farthest.
  EXPECT_NEAR(r.hausdorff, 3 * t, 1e-12);
  EXPECT_GT(r.chamfer, s);
  EXPECT_LT(r.chamfer, s * std::sqrt(2.0) + 1e-12);
}

TEST(EvaluateCurves, HalfOfTheGroundTruthHasFullPrecisionAndHalfRecall) {
  Curves gt, half;
  gt.spacing = half.spacing = 0.01;
  add_polyline(gt, Vec3(0, 0, 0), Vec3(1, 0, 0), 100);
  add_polyline(half, Vec3(0, 0, 0), Vec3(0.5, 0, 0), 7);
  const EvalResult r = evaluate_curves(half, gt);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  // GT within T of the half: [0, 0.5 + T], up to one sampling step.
  EXPECT_NEAR(r.recall, 0.5 + r.tolerance, r.tolerance / 4);
  EXPECT_NEAR(r.hausdorff, 0.5, 1e-12);
  // pred->gt 0; gt->pred: mean of max(0, x - 0.5) over [0, 1] = 1/8 (midpoints: exact).
  EXPECT_NEAR(r.chamfer, 0.0625, 1e-12);
  EXPECT_NEAR(r.predicted_length, 0.5, 1e-12);
  EXPECT_EQ(r.predicted.endpoints, 2u);
}

TEST(EvaluateCurves, PrecisionOfOneDirectionIsRecallOfTheOther) {
  Curves a = cube_edges(4), b;
  b.spacing = a.spacing;
  add_polyline(b, Vec3(0, 0, 0), Vec3(1, 1, 1), 9);
  add_polyline(b, Vec3(0, 0.01, 0), Vec3(1, 0.01, 0), 3);
  const EvalResult ab = evaluate_curves(a, b), ba = evaluate_curves(b, a);
  EXPECT_DOUBLE_EQ(ab.precision, ba.recall);
  EXPECT_DOUBLE_EQ(ab.recall, ba.precision);
  EXPECT_DOUBLE_EQ(ab.chamfer, ba.chamfer);
  EXPECT_DOUBLE_EQ(ab.hausdorff, ba.hausdorff);
  // b's second line lies 0.01 < T from a's edge y=0,z=0: length 1 of b's 1 + sqrt(3).
  EXPECT_GT(ba.precision, 1 / (1 + std::sqrt(3.0)));
  EXPECT_LT(ba.precision, 1.2 / (1 + std::sqrt(3.0)));
}

TEST(EvaluateCurves, WhichSelectsTheKindOnBothSides) {
  Curves gt, pred;
  gt.spacing = pred.spacing = 0.01;
  add_square(gt, 1.0, 0.0, CurveKind::sharp);
  add_square(gt, 1.0, 1.0, CurveKind::border);
  add_square(pred, 1.0, 0.0);
  EvalOptions options;
  options.which = CurveKind::sharp;
  EvalResult r = evaluate_curves(pred, gt, options);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_NEAR(r.gt_length, 4.0, 1e-12);
  // The prediction has no border curve: nothing predicted (precision 1), nothing found.
  options.which = CurveKind::border;
  r = evaluate_curves(pred, gt, options);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
  EXPECT_DOUBLE_EQ(r.predicted_length, 0.0);
  EXPECT_NEAR(r.gt_length, 4.0, 1e-12);
  // A border curve in the prediction, on the sharp square: a border false positive, and
  // no longer counted against the sharp score.
  add_square(pred, 1.0, 0.0, CurveKind::border);
  r = evaluate_curves(pred, gt, options);
  EXPECT_DOUBLE_EQ(r.precision, 0.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
  EXPECT_NEAR(r.chamfer, 1.0, 1e-12);
  options.which = CurveKind::sharp;
  r = evaluate_curves(pred, gt, options);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_NEAR(r.predicted_length, 4.0, 1e-12);
  pred.curves.pop_back();
  options.which.reset();
  r = evaluate_curves(pred, gt, options);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_NEAR(r.recall, 0.5, 1e-12);
  EXPECT_NEAR(r.gt_length, 8.0, 1e-12);
  EXPECT_EQ(r.ground_truth.components, 2u);
}

TEST(EvaluateCurves, ToleranceDefaultsToTwiceTheSpacingAndCanBeGiven) {
  Curves gt;
  add_square(gt, 1.0, 0.0);
  EXPECT_THROW(evaluate_curves(gt, gt), InputError);
  EvalOptions options;
  options.tolerance = 0.3;
  EXPECT_DOUBLE_EQ(evaluate_curves(gt, gt, options).tolerance, 0.3);
  gt.spacing = 0.05;
  EXPECT_DOUBLE_EQ(evaluate_curves(gt, gt).tolerance, 0.1);
  EXPECT_DOUBLE_EQ(evaluate_curves(gt, gt, options).tolerance, 0.3);
  // A shift of 0.2 is within the given 0.3, not within the default 0.1.
  EXPECT_DOUBLE_EQ(evaluate_curves(shifted(gt, Vec3(0, 0, 0.2)), gt, options).f1, 1.0);
  EXPECT_DOUBLE_EQ(evaluate_curves(shifted(gt, Vec3(0, 0, 0.2)), gt).f1, 0.0);
  options.tolerance = -1;
  EXPECT_THROW(evaluate_curves(gt, gt, options), InputError);
  options.tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(evaluate_curves(gt, gt, options), InputError);
}

TEST(EvaluateCurves, EmptyPredictionHasZeroRecallAndInfiniteDistance) {
  const Curves gt = cube_edges(2);
  Curves empty;
  const EvalResult r = evaluate_curves(empty, gt);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
  EXPECT_DOUBLE_EQ(r.f1, 0.0);
  EXPECT_TRUE(std::isinf(r.chamfer));
  EXPECT_TRUE(std::isinf(r.hausdorff));
  const EvalResult nothing = evaluate_curves(empty, select_kind(gt, CurveKind::border), EvalOptions{0.1, {}});
  EXPECT_DOUBLE_EQ(nothing.f1, 1.0);
  EXPECT_DOUBLE_EQ(nothing.chamfer, 0.0);
}

TEST(EvaluateCurves, BadInputIsAnInputError) {
  Curves gt = cube_edges(2), bad = gt;
  bad.curves[0].vertices[1] = std::uint32_t(bad.positions.size());
  EXPECT_THROW(evaluate_curves(bad, gt), InputError);
  bad = gt;
  bad.positions[3].x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(evaluate_curves(bad, gt), InputError);
  // T so small the sampling would not fit in memory.
  EXPECT_THROW(evaluate_curves(gt, gt, EvalOptions{1e-9, {}}), InputError);
}

// Points at every half tolerance along the lines.
std::vector<Vec3> points_along(const Curves& c, double step) {
  std::vector<Vec3> out;
  for (const Curve& curve : c.curves)
    for (std::size_t i = 1; i < curve.vertices.size(); ++i) {
      const Vec3 a = c.positions[curve.vertices[i - 1]], b = c.positions[curve.vertices[i]];
      const int n = int(std::ceil((b - a).norm() / step));
      for (int k = 0; k <= n; ++k) out.push_back(a + (double(k) / n) * (b - a));
    }
  return out;
}

TEST(EvaluatePoints, GroundTruthSamplesArePerfect) {
  const Curves gt = cube_edges(3);
  const std::vector<Vec3> points = points_along(gt, 0.01);
  const EvalResult r = evaluate_points(points, gt);
  EXPECT_TRUE(r.point_mode);
  EXPECT_EQ(r.predicted_points, points.size());
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  // GT samples fall at most mid-way between two points 0.01 apart.
  EXPECT_LE(r.hausdorff, 0.005 + 1e-12);
  EXPECT_GT(r.hausdorff, 0.004);
}

TEST(EvaluatePoints, FarPointsScoreZero) {
  const Curves gt = cube_edges(3);
  const std::vector<Vec3> points = {{10, 10, 10}, {-5, 0, 0}};
  const EvalResult r = evaluate_points(points, gt);
  EXPECT_DOUBLE_EQ(r.precision, 0.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
  EXPECT_DOUBLE_EQ(r.f1, 0.0);
  EXPECT_NEAR(r.hausdorff, std::sqrt(243.0), 1e-9);  // (10,10,10) to the corner (1,1,1)
}

TEST(EvaluatePoints, HalfThePointsGiveHalfRecall) {
  Curves gt;
  gt.spacing = 0.01;
  add_polyline(gt, Vec3(0, 0, 0), Vec3(0, 0, 1), 10);
  std::vector<Vec3> points;
  for (int i = 0; i <= 50; ++i) points.emplace_back(0, 0, i * 0.01);
  points.emplace_back(3, 0, 0);
  const EvalResult r = evaluate_points(points, gt);
  EXPECT_DOUBLE_EQ(r.precision, 51.0 / 52.0);
  EXPECT_NEAR(r.recall, 0.5 + r.tolerance, r.tolerance / 4);
}

}  // namespace
}  // namespace sharplines
