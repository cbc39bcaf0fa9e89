// The ambiguous ground-truth group (shallow creases): predicted length on it is neither a
// true nor a false positive, recall is over the scored group only, and the excluded length
// is reported.
#include "sharplines/eval.hpp"

#include "eval/eval_fixtures.hpp"

#include <gtest/gtest.h>

namespace sharplines {
namespace {

using test::add_polyline;
using test::add_square;

// A unit square of sharp GT at z = 0, and an ambiguous crease of length 1 at z = 1 (far
// from it: T = 0.02).
Curves gt_with_ambiguous() {
  Curves gt;
  gt.spacing = 0.01;
  add_square(gt, 1.0, 0.0);
  add_polyline(gt, Vec3(0, 0, 1), Vec3(1, 0, 1), 4, CurveKind::ambiguous);
  return gt;
}

TEST(EvaluateAmbiguous, PredictionOnTheAmbiguousGroupChangesNeitherPrecisionNorRecall) {
  const Curves gt = gt_with_ambiguous();
  Curves pred;
  add_square(pred, 1.0, 0.0);  // the sharp GT, found exactly: length 4
  const EvalResult base = evaluate_curves(pred, gt);
  EXPECT_DOUBLE_EQ(base.precision, 1.0);
  EXPECT_DOUBLE_EQ(base.recall, 1.0);  // the ambiguous length is not to be found
  EXPECT_NEAR(base.gt_length, 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(base.ambiguous_length, 0.0);

  // Half the ambiguous crease predicted too, 5 mm off it (within T): not scored.
  add_polyline(pred, Vec3(0, 0.005, 1), Vec3(0.5, 0.005, 1), 3);
  const EvalResult r = evaluate_curves(pred, gt);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_NEAR(r.predicted_length, 4.5, 1e-12);
  EXPECT_NEAR(r.ambiguous_length, 0.5, 1e-12);
  EXPECT_NEAR(r.ambiguous_share, 0.5 / 4.5, 1e-12);
  EXPECT_NEAR(r.chamfer, base.chamfer, 1e-12);  // its distances are not scored either
  EXPECT_NEAR(r.hausdorff, base.hausdorff, 1e-12);

  // Were the crease sharp GT, it would be scored: the half not predicted is missed.
  Curves plain = gt;
  for (Curve& c : plain.curves) c.kind = CurveKind::sharp;
  const EvalResult as_sharp = evaluate_curves(pred, plain);
  EXPECT_NEAR(as_sharp.precision, 1.0, 1e-12);
  // 4.5 of 5 found, plus the GT within T beyond the line's end (at most T = 0.02 more).
  EXPECT_GT(as_sharp.recall, 4.5 / 5.0);
  EXPECT_LE(as_sharp.recall, 4.52 / 5.0 + 1e-12);
  EXPECT_DOUBLE_EQ(as_sharp.ambiguous_length, 0.0);
}

TEST(EvaluateAmbiguous, LineOffBothGroupsStaysAFalsePositive) {
  const Curves gt = gt_with_ambiguous();
  Curves pred;
  add_square(pred, 1.0, 0.0);
  add_polyline(pred, Vec3(0, 0.5, 1), Vec3(1, 0.5, 1), 4);  // 0.5 from the ambiguous crease
  const EvalResult r = evaluate_curves(pred, gt);
  EXPECT_NEAR(r.precision, 4.0 / 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.ambiguous_length, 0.0);
}

TEST(EvaluateAmbiguous, NearTheScoredGroupCountsAsTruePositiveEvenOnAnAmbiguousCrease) {
  // An ambiguous crease running along a sharp GT edge (within T): the prediction there is a
  // true positive, not excluded.
  Curves gt;
  gt.spacing = 0.01;
  add_polyline(gt, Vec3(0, 0, 0), Vec3(1, 0, 0), 4);
  add_polyline(gt, Vec3(0, 0.01, 0), Vec3(1, 0.01, 0), 4, CurveKind::ambiguous);
  Curves pred;
  add_polyline(pred, Vec3(0, 0.005, 0), Vec3(1, 0.005, 0), 2);
  const EvalResult r = evaluate_curves(pred, gt);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_DOUBLE_EQ(r.ambiguous_length, 0.0);
}

TEST(EvaluateAmbiguous, PointModeLeavesThePointsOnTheAmbiguousGroupOut) {
  const Curves gt = gt_with_ambiguous();
  // 4 points on the sharp square, 2 on the ambiguous crease, 2 far from everything.
  const std::vector<Vec3> pts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.5, 1, 0}, {0.2, 0, 1},
                                 {0.7, 0, 1}, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.6}};
  const EvalResult r = evaluate_points(pts, gt);
  EXPECT_EQ(r.ambiguous_points, 2u);
  EXPECT_NEAR(r.ambiguous_share, 2.0 / 8.0, 1e-12);
  EXPECT_NEAR(r.precision, 4.0 / 6.0, 1e-12);
}

TEST(EvaluateAmbiguous, WhichSelectsAmongTheScoredKindsOnly) {
  Curves gt = gt_with_ambiguous();
  add_polyline(gt, Vec3(0, 0, 2), Vec3(1, 0, 2), 2, CurveKind::border);
  Curves pred = gt;
  for (Curve& c : pred.curves)
    if (c.kind == CurveKind::ambiguous) c.kind = CurveKind::sharp;  // a method finds it as sharp
  EvalOptions sharp;
  sharp.which = CurveKind::sharp;
  const EvalResult r = evaluate_curves(pred, gt, sharp);
  EXPECT_NEAR(r.gt_length, 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_NEAR(r.ambiguous_length, 1.0, 1e-12);
  const EvalResult all = evaluate_curves(pred, gt);
  EXPECT_NEAR(all.gt_length, 5.0, 1e-12);  // sharp + border, not the ambiguous crease
  EXPECT_DOUBLE_EQ(all.precision, 1.0);
}

}  // namespace
}  // namespace sharplines
