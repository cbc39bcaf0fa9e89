// The whole method on the generated parts, noise-free, default parameters, scored against
// the exact ground truth at the evaluator's default tolerance (2 x spacing).
#include "sharplines/eval.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <random>
#include <set>

namespace sharplines {
namespace {

struct DetectRun {
  SynthShape shape;
  PipelineResult result;
  Report report;
  EvalResult sharp;
};

DetectRun detect(const std::string& name, const SynthOptions& options = {}) {
  DetectRun r;
  r.shape = generate_shape(name, options);
  r.result = run_pipeline(r.shape.cloud, Params{}, r.report);
  EvalOptions eval;
  eval.which = CurveKind::sharp;
  r.sharp = evaluate_curves(r.result.curves, r.shape.ground_truth, eval);
  std::printf("%-10s P %.4f R %.4f F1 %.4f chamfer %.5f endpoints %zu junctions %zu cycles %zu curves %zu\n",
              name.c_str(), r.sharp.precision, r.sharp.recall, r.sharp.f1, r.sharp.chamfer,
              r.sharp.predicted.endpoints, r.sharp.predicted.junctions, r.sharp.predicted.cycles,
              r.report.lines.curves);
  return r;
}

// The ground truth restricted to one curve, to check that each one is found.
Curves single_curve(const Curves& gt, std::size_t i) {
  Curves one = gt;
  one.curves = {gt.curves[i]};
  return one;
}

TEST(DetectShapes, CubeHasTwelveClosedEdgesAndFiveCycles) {
  const DetectRun r = detect("cube");
  EXPECT_EQ(r.report.lines.endpoints, 0u);
  EXPECT_EQ(r.report.lines.cycles, 5u);
  EXPECT_EQ(r.report.lines.junctions, 8u);
  EXPECT_EQ(r.sharp.predicted.endpoints, 0u);
  EXPECT_EQ(r.sharp.predicted.cycles, 5u);
  EXPECT_GE(r.sharp.f1, 0.98);
}

TEST(DetectShapes, CylindersAreClosed) {
  const DetectRun r = detect("cylinders");
  EXPECT_EQ(r.report.lines.endpoints, 0u);
  EXPECT_GE(r.sharp.f1, 0.95);
}

TEST(DetectShapes, LBlockWithItsConcaveEdgeIsClosed) {
  const DetectRun r = detect("lblock");
  EXPECT_EQ(r.report.lines.endpoints, 0u);
  EXPECT_GE(r.sharp.f1, 0.95);
}

TEST(DetectShapes, ConeFindsEveryCircle) {
  const DetectRun r = detect("cone");
  EXPECT_EQ(r.report.lines.endpoints, 0u);
  const Curves& gt = r.shape.ground_truth;
  for (std::size_t i = 0; i < gt.curves.size(); ++i) {
    const EvalResult one = evaluate_curves(r.result.curves, single_curve(gt, i));
    EXPECT_GE(one.recall, 0.9) << "circle " << i << " not found";
  }
}

TEST(DetectShapes, EqualRadiiCylindersLoseTheCreaseWhereItFades) {
  // ALGORITHM.md, step 6: where the crease between the two lateral faces fades to zero the
  // region growing joins them and no line is found there. By default the arcs that fade out
  // are kept open (measured: recall 0.841, precision 0.991, 10 endpoints; 0.622 with
  // --closed-only, which deletes them, as the paper); one arc is not in the graph at all.
  SynthOptions options;
  options.equal_radii = true;
  const DetectRun r = detect("cylinders", options);
  std::printf("equal-radii cylinders: %.1f%% of the true sharp length lost (recall %.3f)\n", 100 * (1 - r.sharp.recall),
              r.sharp.recall);
  EXPECT_GT(r.report.lines.endpoints, 0u);
  EXPECT_EQ(r.report.lines.endpoint_positions.size(), r.report.lines.endpoints);
  EXPECT_GE(r.sharp.precision, 0.95);
  EXPECT_GE(r.sharp.recall, 0.78);
  Params strict;
  strict.close.closed_only = true;
  Report strict_report;
  const PipelineResult closed = run_pipeline(r.shape.cloud, strict, strict_report);
  EvalOptions eval;
  eval.which = CurveKind::sharp;
  const EvalResult e = evaluate_curves(closed.curves, r.shape.ground_truth, eval);
  EXPECT_EQ(strict_report.lines.endpoints, 0u);
  EXPECT_GE(e.precision, 0.95);
  EXPECT_GE(e.recall, 0.55);
  EXPECT_LT(e.recall, r.sharp.recall);
}

TEST(DetectShapes, FeaturelessPartsGiveNoSharpLines) {
  for (const char* name : {"plane", "sphere"}) {
    const DetectRun r = detect(name);
    std::size_t sharp = 0;
    for (const Curve& c : r.result.curves.curves) sharp += c.kind == CurveKind::sharp;
    EXPECT_EQ(sharp, 0u) << name;
  }
}

}  // namespace
}  // namespace sharplines

namespace sharplines {

// Regular sampling (issue 21, item 5): the vertices of a subdivided box, 50 x 50 squares a
// face, as a CAD tessellation exports them, give the lines random sampling does. Every point
// of an edge has the same normal there, so its small cluster ran the edge's whole length
// (F1 0.81, one line across a face) until step 1 cut such clusters (split_long_clusters).
TEST(DetectShapes, TheVerticesOfASubdividedBoxGiveItsTwelveEdges) {
  const int n = 50;
  std::set<std::array<int, 3>> grid;  // integer coordinates 0..n: each shared point once
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {0, n})
      for (int u = 0; u <= n; ++u)
        for (int v = 0; v <= n; ++v) {
          std::array<int, 3> p{};
          p[static_cast<std::size_t>(axis)] = side;
          p[static_cast<std::size_t>((axis + 1) % 3)] = u;
          p[static_cast<std::size_t>((axis + 2) % 3)] = v;
          grid.insert(p);
        }
  PointCloud cloud;
  for (const auto& p : grid) cloud.points.emplace_back(p[0] / double(n), p[1] / double(n), p[2] / double(n));
  std::mt19937 rng(1);
  std::shuffle(cloud.points.begin(), cloud.points.end(), rng);
  Curves truth;
  for (int i = 0; i < 8; ++i) truth.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  for (std::uint32_t i = 0; i < 8; ++i)
    for (std::uint32_t axis = 0; axis < 3; ++axis)
      if (!(i & (1u << axis))) truth.curves.push_back({{i, i | (1u << axis)}, false, CurveKind::sharp});
  truth.spacing = 1.0 / n;
  Report report;
  const PipelineResult r = run_pipeline(cloud, Params{}, report);
  EvalOptions e;
  e.which = CurveKind::sharp;
  const EvalResult ev = evaluate_curves(r.curves, truth, e);
  EXPECT_GE(ev.f1, 0.99);
  EXPECT_EQ(report.lines.junctions, 8u);
  EXPECT_EQ(report.lines.cycles, 5u);
  EXPECT_EQ(report.lines.endpoints, 0u);
}

}  // namespace sharplines
