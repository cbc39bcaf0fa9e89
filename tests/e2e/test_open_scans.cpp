// Open scans end to end: the border found, chained into loops of kind border and joined to
// the sharp lines, scored per kind against the exact ground truth (T = 4 s: see detect).
#include "cli.hpp"

#include "sharplines/eval.hpp"
#include "sharplines/io.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace sharplines {
namespace {

struct OpenRun {
  SynthShape shape;
  PipelineResult result;
  Report report;
  EvalResult sharp, border;
};

std::size_t curves_of_kind(const Curves& c, CurveKind kind) {
  std::size_t n = 0;
  for (const Curve& curve : c.curves) n += curve.kind == kind;
  return n;
}

// Scored at T = 4 s (tolerance_s), the tolerance these tests were written for (2 x sqrt(area /
// points)): they are about topology and finding each curve. At T = 2 s the border lines,
// which lie 1-2 s inside the outline, score F1 0.89 (uniform) and 0.78 (scanner) on the clean
// plane, 0.76 and 0.79 on the open cube, 0.90 on the brick (measured); that is issue 20's.
OpenRun detect(const std::string& name, Sampling sampling = Sampling::uniform, const Params& params = {},
               double noise = 0.0, double tolerance_s = 4.0) {
  OpenRun r;
  SynthOptions options;
  options.sampling = sampling;
  options.noise = noise;
  r.shape = generate_shape(name, options);
  r.result = run_pipeline(r.shape.cloud, params, r.report);
  EvalOptions eval;
  eval.tolerance = tolerance_s * r.shape.spacing;
  eval.which = CurveKind::sharp;
  r.sharp = evaluate_curves(r.result.curves, r.shape.ground_truth, eval);
  eval.which = CurveKind::border;
  r.border = evaluate_curves(r.result.curves, r.shape.ground_truth, eval);
  std::printf("%-9s %-7s noise %.1f sharp P %.3f R %.3f F1 %.3f | border P %.3f R %.3f F1 %.3f | curves %zu (border %zu) "
              "endpoints %zu\n",
              name.c_str(), sampling == Sampling::scanner ? "scanner" : "uniform", noise, r.sharp.precision,
              r.sharp.recall, r.sharp.f1, r.border.precision, r.border.recall, r.border.f1, r.report.lines.curves,
              r.report.lines.border_curves, r.report.lines.endpoints);
  return r;
}

TEST(OpenScans, PlaneIsOneClosedBorderLoop) {
  for (Sampling sampling : {Sampling::uniform, Sampling::scanner}) {
    const OpenRun r = detect("plane", sampling);
    EXPECT_EQ(r.report.lines.curves, 1u);
    EXPECT_EQ(r.report.lines.border_curves, 1u);
    EXPECT_EQ(r.report.lines.closed_loops, 1u);
    EXPECT_EQ(r.report.lines.endpoints, 0u);
    EXPECT_EQ(curves_of_kind(r.result.curves, CurveKind::sharp), 0u);
    EXPECT_GE(r.border.f1, 0.95);
  }
}

TEST(OpenScans, OpenCubeHasEightSharpEdgesAndTheBorderSquare) {
  for (Sampling sampling : {Sampling::uniform, Sampling::scanner}) {
    const OpenRun r = detect("opencube", sampling);
    EXPECT_EQ(r.report.lines.endpoints, 0u);
    EXPECT_EQ(r.report.lines.junctions, 8u);  // 4 bottom corners, 4 where the edges meet the border
    EXPECT_EQ(curves_of_kind(r.result.curves, CurveKind::sharp), 8u);
    EXPECT_EQ(curves_of_kind(r.result.curves, CurveKind::border), 4u);
    EXPECT_EQ(r.sharp.predicted.endpoints, 4u);  // alone, the vertical edges end at the border
    EXPECT_EQ(r.border.predicted.endpoints, 0u);
    EXPECT_EQ(r.border.predicted.cycles, 1u);  // the square
    EXPECT_GE(r.sharp.f1, 0.95);
    EXPECT_GE(r.border.f1, 0.95);
  }
}

TEST(OpenScans, BrickFindsEveryRimFootAndBorder) {
  const OpenRun r = detect("brick");
  EXPECT_EQ(r.report.lines.endpoints, 0u);
  EXPECT_GE(r.sharp.f1, 0.9);
  EXPECT_GE(r.border.f1, 0.9);
  // Each ground-truth curve found by the lines of its kind: the plate's outer border, the
  // four tube rims, the tube feet, the small cylinder's foot and cap.
  const Curves& gt = r.shape.ground_truth;
  for (std::size_t i = 0; i < gt.curves.size(); ++i) {
    Curves one = gt;
    one.curves = {gt.curves[i]};
    EvalOptions eval;
    eval.which = gt.curves[i].kind;
    eval.tolerance = r.sharp.tolerance;  // 4 s, as detect scores
    const EvalResult e = evaluate_curves(r.result.curves, one, eval);
    EXPECT_GE(e.recall, 0.9) << to_string(gt.curves[i].kind) << " curve " << i << " not found";
  }
}

TEST(OpenScans, NoisyOpenScansStayClosedAndKeepTheirBorder) {
  // At 0.6 s of noise (the test was written for 0.3 x sqrt(area / points), about 0.6 s). The floors are the levels
  // measured when this test was written (docs/QUALITY.md), a guard against losing ground,
  // not a goal: the brick's faces fragment under noise and its lines are far from the
  // noise-free 0.99.
  for (const Sampling sampling : {Sampling::uniform, Sampling::scanner}) {
    const OpenRun cube = detect("opencube", sampling, {}, 0.6);
    EXPECT_EQ(cube.report.lines.endpoints, 0u);
    EXPECT_GE(cube.sharp.f1, 0.95);
    EXPECT_GE(cube.border.f1, 0.95);
    const OpenRun plane = detect("plane", sampling, {}, 0.6);
    EXPECT_EQ(plane.report.lines.endpoints, 0u);
    EXPECT_GE(plane.border.f1, 0.95);
  }
  const OpenRun brick = detect("brick", Sampling::uniform, {}, 0.6);
  EXPECT_GE(brick.sharp.f1, 0.6);
  EXPECT_GE(brick.border.f1, 0.7);
  // Every crease of the brick closes (through the border), yet by default step 6 keeps long
  // open pieces and the sharpness check leaves some open: 5 endpoints measured at 0.6 s
  // (F1 0.87 against 0.83 with --closed-only; docs/REAL_PARTS.md). The paper's strict
  // closing still closes everything.
  EXPECT_LE(brick.report.lines.endpoints, 8u);
  Params strict;
  strict.close.closed_only = true;
  EXPECT_EQ(detect("brick", Sampling::uniform, strict, 0.6).report.lines.endpoints, 0u);
}

TEST(OpenScans, ClosedSolidsHaveNoBorderAndUnchangedLines) {
  Params off;
  off.border.enabled = false;
  for (const char* name : {"cube", "cylinders", "lblock", "cone"}) {
    SynthOptions options;
    options.points = 10000;
    const SynthShape shape = generate_shape(name, options);
    Report with_report, without_report;
    const PipelineResult with = run_pipeline(shape.cloud, Params{}, with_report);
    const PipelineResult without = run_pipeline(shape.cloud, off, without_report);
    ASSERT_EQ(with.labels.border.size(), shape.cloud.size()) << name;
    std::size_t border_points = 0;
    for (std::uint8_t b : with.labels.border) border_points += b;
    EXPECT_EQ(border_points, 0u) << name;
    EXPECT_TRUE(without.labels.border.empty()) << name;
    EXPECT_EQ(with_report.lines.border_curves, 0u) << name;
    EXPECT_EQ(with.curves.positions, without.curves.positions) << name;
    ASSERT_EQ(with.curves.curves.size(), without.curves.curves.size()) << name;
    for (std::size_t i = 0; i < with.curves.curves.size(); ++i) {
      EXPECT_EQ(with.curves.curves[i].vertices, without.curves.curves[i].vertices) << name;
      EXPECT_EQ(with.curves.curves[i].closed, without.curves.curves[i].closed) << name;
      EXPECT_EQ(with.curves.curves[i].kind, without.curves.curves[i].kind) << name;
    }
  }
}

TEST(OpenScans, CommandLineWritesBorderGroupsAndLabelsAndCanTurnItOff) {
  test::TempDir dir;
  SynthOptions options;
  options.points = 8000;
  write_points_ply(dir / "plane.ply", generate_shape("plane", options).cloud);
  test::CliResult r = test::run_cli("detect plane.ply -o lines.obj --labels labels.ply -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Curves lines = read_curves(dir / "lines.obj");
  ASSERT_EQ(lines.curves.size(), 1u);
  EXPECT_EQ(lines.curves[0].kind, CurveKind::border);
  EXPECT_TRUE(lines.curves[0].closed);
  EXPECT_NE(test::slurp(dir / "lines.obj").find("g border"), std::string::npos);
  const PointsWithProperty labels = read_points_with_property(dir / "labels.ply", "border");
  ASSERT_EQ(labels.property.size(), 8000u);
  std::size_t border = 0;
  for (double b : labels.property) border += b != 0;
  EXPECT_GT(border, 200u);  // about one point per spacing along the outline of 4 / 0.011
  EXPECT_LT(border, 1000u);

  r = test::run_cli("detect plane.ply -o off.obj --labels off.ply --no-border -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(read_curves(dir / "off.obj").curves.empty());
  EXPECT_TRUE(read_points_with_property(dir / "off.ply", "border").property.empty());

  r = test::run_cli("detect plane.ply -o angle.obj --border-angle 400", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--border-angle"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sharplines
