// Noisy clouds (issue: real scans): the targets that hold reliably, at default parameters.
// Noise is in s (the mean nearest-neighbour distance of the clean cloud); these tests were
// written for noise in sqrt(area / points), about 2 s, and a default tolerance of about 4 s:
// their levels are doubled, and the robustness tests keep T = 4 s explicitly. The full
// table, noise 0 to 1 s at T = 2 s, is docs/QUALITY.md (scripts/quality.sh).
#include "sharplines/eval.hpp"
#include "sharplines/mesh_sample.hpp"
#include "sharplines/noise.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/synth.hpp"

#include "pipeline/cup_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace {

using namespace sharplines;

struct Detection {
  Report report;
  PipelineResult result;
  EvalResult eval;
  double spacing = 0;
};

// tolerance_s: the evaluation tolerance in s (0: eval's default, 2 s).
Detection detect(const std::string& shape, double noise, Sampling sampling = Sampling::uniform, Params params = {},
                 double tolerance_s = 0) {
  SynthOptions o;
  o.noise = noise;
  o.sampling = sampling;
  const SynthShape s = generate_shape(shape, o);
  Detection r;
  r.result = run_pipeline(s.cloud, params, r.report);
  EvalOptions e;
  e.which = CurveKind::sharp;
  e.tolerance = tolerance_s * s.spacing;
  r.eval = evaluate_curves(r.result.curves, s.ground_truth, e);
  r.spacing = s.spacing;
  return r;
}

}  // namespace

TEST(Noise, AtSixTenthsOfSCubeCylindersAndLBlockAreFoundAndClosed) {
  for (const char* shape : {"cube", "cylinders", "lblock"}) {
    SCOPED_TRACE(shape);
    const Detection r = detect(shape, 0.6, Sampling::uniform, {}, 4.0);
    EXPECT_TRUE(r.report.measure.filtered);
    EXPECT_GE(r.eval.f1, 0.9);
    EXPECT_EQ(r.report.lines.endpoints, 0u);
  }
}

// The recipe's strength follows the noise (noise.hpp): the light one (2 rings, 5 passes) at
// 0.25 s, where it keeps what the full one blurs, the full one (3 rings, 20) at 0.6 s, and
// given values as they are.
TEST(Noise, TheRecipeFollowsTheMeasuredNoise) {
  for (const char* shape : {"cube", "cylinders", "lblock"}) {
    SCOPED_TRACE(shape);
    const Detection light = detect(shape, 0.25);
    EXPECT_TRUE(light.report.measure.filtered);
    EXPECT_EQ(light.report.measure.support_rings, 2);
    EXPECT_EQ(light.report.measure.filter_passes, 5);
    EXPECT_GE(light.eval.f1, 0.95);
    EXPECT_EQ(light.report.lines.endpoints, 0u);
    const Detection full = detect(shape, 0.6);
    EXPECT_EQ(full.report.measure.support_rings, 3);
    EXPECT_EQ(full.report.measure.filter_passes, 20);
  }
  Params given;
  given.noise.support_rings = 3;
  given.noise.iterations = 7;
  const Detection r = detect("cube", 0.25, Sampling::uniform, given);
  EXPECT_EQ(r.report.measure.support_rings, 3);
  EXPECT_EQ(r.report.measure.filter_passes, 7);
}

// Where the light recipe leaves the normals scattered (a thin wall within its 2-ring's reach:
// a cup with 4 s walls at 0.25 s, a median 16 degrees between neighbours), the full one runs
// instead (6 degrees).
TEST(Noise, ThinWallsTakeTheFullRecipe) {
  MeshSampleOptions o;
  o.points = 40000;
  o.noise = 0.25;
  const MeshSample cup = sample_mesh(test::thin_walled_cup(10, 12, 0.5), o);
  Report report;
  run_pipeline(cup.cloud, Params{}, report);
  EXPECT_TRUE(report.measure.filtered);
  EXPECT_LT(report.measure.noise_ratio, Params{}.noise.light_below);
  EXPECT_EQ(report.measure.support_rings, 3);
  EXPECT_EQ(report.measure.filter_passes, 20);
  EXPECT_LT(report.measure.fitted_angle_deg, 8.0);
}

TEST(Noise, TheEstimateIsWithinThirtyPercentOfTheTruth) {
  for (double noise : {0.2, 0.6, 2.0}) {
    SCOPED_TRACE(noise);
    const Detection r = detect("cube", noise);
    EXPECT_NEAR(r.report.measure.noise / (noise * r.spacing), 1.0, 0.3);
    EXPECT_NEAR(r.report.measure.noise_s / noise, 1.0, 0.3);  // the same, in the s it measured
  }
}

TEST(Noise, CleanCloudsTakeThePapersPathExactly) {
  for (const char* shape : {"cube", "cylinders", "cone"}) {
    SCOPED_TRACE(shape);
    const Detection with = detect(shape, 0.0);
    EXPECT_FALSE(with.report.measure.filtered);
    EXPECT_EQ(with.report.measure.alpha_deg, 8.0);
    Params never;
    never.noise.threshold = -1;
    const Detection without = detect(shape, 0.0, Sampling::uniform, never);
    EXPECT_EQ(with.result.labels.clustering.label, without.result.labels.clustering.label);
    ASSERT_EQ(with.result.curves.positions.size(), without.result.curves.positions.size());
    for (std::size_t i = 0; i < with.result.curves.positions.size(); ++i)
      EXPECT_EQ(with.result.curves.positions[i], without.result.curves.positions[i]);
  }
}

TEST(Noise, ScannerSamplingMatchesUniformOnCleanParts) {
  for (const char* shape : {"cube", "cylinders", "lblock"}) {
    SCOPED_TRACE(shape);
    // At T = 4 s: at 2 s the clean scanner cube scores 0.957 against 0.990 uniform (measured),
    // its lines a little further from the edges where the stripes are sparse.
    EXPECT_NEAR(detect(shape, 0.0, Sampling::scanner, {}, 4.0).eval.f1, detect(shape, 0.0, Sampling::uniform, {}, 4.0).eval.f1,
                0.03);
  }
}

TEST(Noise, AlphaGivenOnTheCommandLineIsUsedAsIs) {
  Params fixed;
  fixed.step1.alpha_max_deg = 8.0;
  fixed.noise.alpha_auto = false;
  const Detection r = detect("cube", 0.6, Sampling::uniform, fixed);
  EXPECT_TRUE(r.report.measure.filtered);
  EXPECT_EQ(r.report.measure.alpha_deg, 8.0);
}

TEST(Noise, OnePercentOfStrayPointsUpToTwentySOffTheSurfaceCreateNoLines) {
  for (const char* shape : {"cube", "lblock"}) {
    SCOPED_TRACE(shape);
    const SynthShape s = generate_shape(shape, {});
    PointCloud stray = s.cloud;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> offset(-20.0, 20.0);
    for (std::size_t i = 0; i < s.cloud.size() / 100; ++i) {
      const std::size_t j = rng() % s.cloud.size();
      stray.points.push_back(s.cloud.points[j] + offset(rng) * s.spacing * s.normals[j]);
    }
    Report report;
    const PipelineResult result = run_pipeline(stray, Params{}, report);
    EXPECT_GT(report.outliers, s.cloud.size() / 200);  // those more than 1.5 x 2.2 s off
    EvalOptions e;
    e.which = CurveKind::sharp;
    e.tolerance = 4 * s.spacing;  // robustness, at the tolerance it was written for (at 2 s: cube 0.941)
    EXPECT_GE(evaluate_curves(result.curves, s.ground_truth, e).f1, 0.95);
    EXPECT_EQ(report.lines.endpoints, 0u);
  }
}

TEST(Noise, HalfTheDensityOnOneSideGivesTheSameLines) {
  for (const char* shape : {"cube", "cylinders", "lblock"}) {
    SCOPED_TRACE(shape);
    const SynthShape s = generate_shape(shape, {});
    double mid = 0;
    for (const Vec3& p : s.cloud.points) mid += p.x();
    mid /= static_cast<double>(s.cloud.size());
    PointCloud thinned;
    for (std::size_t i = 0; i < s.cloud.size(); ++i)
      if (s.cloud.points[i].x() < mid || i % 2 == 0) thinned.points.push_back(s.cloud.points[i]);
    Report report;
    const PipelineResult result = run_pipeline(thinned, Params{}, report);
    EvalOptions e;
    e.which = CurveKind::sharp;
    // At T = 4 s, as written (at 2 s: cube 0.934 against 0.960, lblock 0.943 against 0.960:
    // the lines run a little further from the edges on the thin side).
    e.tolerance = 4 * s.spacing;
    const EvalResult thin = evaluate_curves(result.curves, s.ground_truth, e);
    EXPECT_GE(thin.f1, detect(shape, 0.0, Sampling::uniform, {}, 4.0).eval.f1 - 0.03)
        << "P " << thin.precision << " R " << thin.recall;
    EXPECT_EQ(report.lines.endpoints, 0u);
    EXPECT_EQ(report.outliers, 0u);
  }
}

TEST(Noise, TheSegmentationFindsTheSixFacesOfANoisyCube) {
  SynthOptions o;
  o.noise = 0.6;
  const SynthShape s = generate_shape("cube", o);
  const WorkingPoints points = WorkingPoints::from(s.cloud);
  Step1Result step1 = run_step1(points, Params{});
  std::vector<std::uint32_t> sizes = step1.clustering.size;
  std::sort(sizes.rbegin(), sizes.rend());
  EXPECT_LT(sizes[0], s.cloud.size() / 20);  // the paper's step 1 alone: no face survives
  const CloudMeasure measured = measure_cloud(points, step1.adjacency);
  step1 = adapt_step1_to_noise(points, std::move(step1), measured, Params{}).step1;
  sizes = step1.clustering.size;
  std::sort(sizes.rbegin(), sizes.rend());
  std::size_t six = 0;
  for (int f = 0; f < 6; ++f) six += sizes[static_cast<std::size_t>(f)];
  EXPECT_GT(six, s.cloud.size() * 3 / 4);  // six faces hold most points; small clusters line the edges
  EXPECT_LT(sizes[6], sizes[5] / 10);      // and nothing else comes close
}

namespace {

// A noisy open cube with stray points and copies: every stage past step 1 runs on it.
PointCloud noisy_opencube_with_strays_and_copies() {
  SynthOptions o;
  o.noise = 0.6;
  o.points = 6000;
  const SynthShape s = generate_shape("opencube", o);
  PointCloud cloud = s.cloud;
  for (std::size_t i = 0; i < 50; ++i) cloud.points.push_back(s.cloud.points[i * 7] + 12.0 * s.spacing * s.normals[i * 7]);
  for (std::size_t i = 0; i < 100; ++i) cloud.points.push_back(s.cloud.points[i * 3]);
  return cloud;
}

void expect_same_curves(const Curves& a, const Curves& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]);
  ASSERT_EQ(a.curves.size(), b.curves.size());
  for (std::size_t i = 0; i < a.curves.size(); ++i) {
    EXPECT_EQ(a.curves[i].vertices, b.curves[i].vertices);
    EXPECT_EQ(a.curves[i].kind, b.curves[i].kind);  // the border test and the knife edges' relabelling
  }
}

}  // namespace

TEST(Noise, OneThreadAndTwoGiveTheSameBits) {
  const PointCloud cloud = noisy_opencube_with_strays_and_copies();
  Params one, two;
  one.threads = 1;
  two.threads = 2;
  Report ra, rb;
  const PipelineResult a = run_pipeline(cloud, one, ra), b = run_pipeline(cloud, two, rb);
  EXPECT_TRUE(ra.measure.filtered);
  EXPECT_GT(ra.outliers, 0u);
  EXPECT_GT(ra.duplicates, 0u);
  EXPECT_EQ(a.labels.clustering.label, b.labels.clustering.label);
  EXPECT_EQ(a.labels.border, b.labels.border);
  EXPECT_EQ(ra.lines.knife_edge_vertices, rb.lines.knife_edge_vertices);
  expect_same_curves(a.curves, b.curves);
}

TEST(Noise, ShuffledInputGivesTheSameLinesAndLabels) {
  // The pipeline runs on the points in Morton order, fixed by the coordinates alone: the
  // order of the file changes nothing but the order of the per-point results.
  const PointCloud cloud = noisy_opencube_with_strays_and_copies();
  std::vector<std::size_t> from(cloud.size());  // shuffled point j is cloud point from[j]
  std::iota(from.begin(), from.end(), std::size_t{0});
  std::mt19937 rng(7);
  std::shuffle(from.begin(), from.end(), rng);
  PointCloud shuffled;
  for (std::size_t j : from) shuffled.points.push_back(cloud.points[j]);
  Report ra, rb;
  const PipelineResult a = run_pipeline(cloud, Params{}, ra), b = run_pipeline(shuffled, Params{}, rb);
  EXPECT_GT(ra.outliers, 0u);
  EXPECT_GT(ra.duplicates, 0u);
  EXPECT_EQ(ra.outliers, rb.outliers);
  expect_same_curves(a.curves, b.curves);
  ASSERT_EQ(b.labels.clustering.label.size(), shuffled.size());
  std::size_t differ = 0;
  for (std::size_t j = 0; j < from.size(); ++j)
    differ += b.labels.clustering.label[j] != a.labels.clustering.label[from[j]] ||
              b.labels.border[j] != a.labels.border[from[j]] || b.labels.outlier[j] != a.labels.outlier[from[j]] ||
              b.labels.normals[j] != a.labels.normals[from[j]];
  EXPECT_EQ(differ, 0u);
}

TEST(Noise, AtTwoSTheLinesAreStillMostlyThere) {
  for (const char* shape : {"cube", "cylinders", "lblock"}) {
    SCOPED_TRACE(shape);
    const Detection r = detect(shape, 2.0, Sampling::uniform, {}, 4.0);
    EXPECT_GE(r.eval.f1, 0.7);
    EXPECT_EQ(r.report.lines.endpoints, 0u);
  }
}
