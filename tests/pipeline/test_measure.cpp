#include "sharplines/measure.hpp"

#include "sharplines/pipeline.hpp"
#include "sharplines/spacing.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace sharplines;
using V3 = Eigen::Vector3f;

namespace {

// A jittered grid of spacing h in a tilted plane, with Gaussian noise sigma along its normal.
struct Plane {
  WorkingPoints points;
  Step1Result step1;
};

Plane noisy_plane(double h, double sigma, unsigned seed, int n = 120) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(sigma));
  const V3 u = V3(1, 0.2f, 0.1f).normalized();
  const V3 normal = u.cross(V3(0, 1, 0)).normalized();
  const V3 v = normal.cross(u);
  Plane p;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      p.points.p.push_back(static_cast<float>(h) * ((i + jitter(rng)) * u + (j + jitter(rng)) * v) + noise(rng) * normal);
  p.step1 = run_step1(p.points, Params{});
  return p;
}

}  // namespace

TEST(Measure, CleanPlaneHasNoNoiseAndItsSpacing) {
  const Plane p = noisy_plane(0.01, 0.0, 1);
  const CloudMeasure m = measure_cloud(p.points, p.step1.adjacency);
  EXPECT_LT(m.noise, 1e-4 * 0.01);
  // Median Delaunay edge of a jittered unit grid: between the side (1) and the diagonal (1.41).
  EXPECT_GT(m.spacing, 0.95 * 0.01);
  EXPECT_LT(m.spacing, 1.3 * 0.01);
  EXPECT_NEAR(m.spacing, m.edge_median, 1e-9);
  EXPECT_GT(m.samples, 10000u);
}

TEST(Measure, NoiseIsEstimatedWithinTenPercentFromATenthToOneSpacing) {
  const double h = 0.01;
  const CloudMeasure clean = measure_cloud(noisy_plane(h, 0.0, 2).points, noisy_plane(h, 0.0, 2).step1.adjacency);
  for (double ratio : {0.1, 0.3, 0.6, 1.0}) {
    SCOPED_TRACE(ratio);
    const Plane p = noisy_plane(h, ratio * h, 3);
    const CloudMeasure m = measure_cloud(p.points, p.step1.adjacency);
    EXPECT_NEAR(m.noise / (ratio * h), 1.0, 0.1);
    // The spacing does not grow with the noise as the raw edges do.
    EXPECT_NEAR(m.spacing / clean.spacing, 1.0, 0.12);
    EXPECT_GT(m.edge_median, m.spacing);
  }
}

TEST(Measure, ScaleFreeAndDeterministic) {
  Plane p = noisy_plane(0.01, 0.003, 4, 60);
  const CloudMeasure a = measure_cloud(p.points, p.step1.adjacency);
  EXPECT_EQ(a.noise, measure_cloud(p.points, p.step1.adjacency).noise);
  for (V3& x : p.points.p) x *= 1000.0f;
  const CloudMeasure b = measure_cloud(p.points, p.step1.adjacency);
  EXPECT_NEAR(b.noise / a.noise, 1000.0, 1e-3);
  EXPECT_NEAR(b.spacing / a.spacing, 1000.0, 1e-3);
}

TEST(Measure, NoEdgesGiveZeros) {
  WorkingPoints w;
  w.p = {V3(0, 0, 0)};
  Adjacency a;
  a.offsets = {0, 0};
  const CloudMeasure m = measure_cloud(w, a);
  EXPECT_EQ(m.noise, 0.0);
  EXPECT_EQ(m.spacing, 0.0);
  EXPECT_EQ(m.nn_spacing, 0.0);
  EXPECT_EQ(m.s, 0.0);
  EXPECT_EQ(measure_cloud(WorkingPoints{}, Adjacency{}).samples, 0u);
}


// The unit s on generated parts (measured over all eight shapes, both samplings, noise 0 to
// 2 s: nn_spacing 0.992-1.003 of the exact mean over all points; s 0.98-1.012 of the clean
// cloud's s; noise / s 0.97-1.02 of the truth at 1 s of noise, 1.08 on the 12,000-point
// brick below).
TEST(Measure, NearestNeighbourSpacingIsTheExactOneAndSIgnoresTheNoise) {
  for (const char* shape : {"cube", "cylinders", "brick"})
    for (double noise : {0.0, 1.0, 2.0}) {
      SCOPED_TRACE(std::string(shape) + " noise " + std::to_string(noise));
      const SynthShape s = generate_shape(shape, {.points = 12'000, .noise = noise});
      const WorkingPoints w = WorkingPoints::from(s.cloud);
      const Step1Result r = run_step1(w, Params{});
      const CloudMeasure m = measure_cloud(w, r.adjacency);
      EXPECT_NEAR(m.nn_spacing / mean_nearest_neighbour_distance(s.cloud.points), 1.0, 0.01);
      EXPECT_NEAR(m.s / s.spacing, 1.0, 0.03);
      if (noise == 1.0) {
        EXPECT_NEAR(m.noise / m.s, 1.0, 0.12);
      }
      if (noise > 0) {
        EXPECT_GT(m.nn_spacing, 1.3 * s.spacing);  // noise lengthens the raw distances
      }
    }
}

namespace {

// A jittered grid of spacing h bent onto a cylinder of radius `radius` (around the y axis,
// n rows long; the grid's columns go all the way round, or n of them where that is less),
// plus, when `wall` > 0, a second sheet `wall` inside it (a thin wall); Gaussian noise sigma
// along the normal on both.
WorkingPoints bent_sheets(double h, double radius, double wall, double sigma, unsigned seed, int n = 100) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::normal_distribution<double> noise(0.0, sigma);
  WorkingPoints w;
  for (int sheet = 0; sheet < (wall > 0 ? 2 : 1); ++sheet) {
    const double r = radius - sheet * wall;
    const int columns = std::min(n, static_cast<int>(2.0 * 3.141592653589793 * r / h));
    for (int i = 0; i < columns; ++i)
      for (int j = 0; j < n; ++j) {
        const double a = h * (i + jitter(rng)) / r, y = h * (j + jitter(rng));
        const double rr = r + noise(rng);
        w.p.emplace_back(static_cast<float>(rr * std::cos(a)), static_cast<float>(y), static_cast<float>(rr * std::sin(a)));
      }
  }
  return w;
}

}  // namespace

// Curvature is not noise: a clean cylinder of radius 4 spacings measured 0.21 h with the
// 2-ring plane fit; the quadric leaves nothing.
TEST(Measure, CurvatureIsNotNoise) {
  const double h = 0.01;
  const WorkingPoints w = bent_sheets(h, 4 * h, 0.0, 0.0, 5, 300);
  ASSERT_GT(w.size(), 5000u);
  const CloudMeasure m = measure_cloud(w, run_step1(w, Params{}).adjacency);
  EXPECT_LT(m.noise, 0.01 * h);
  const WorkingPoints noisy = bent_sheets(h, 4 * h, 0.0, 0.3 * h, 6, 300);
  EXPECT_NEAR(measure_cloud(noisy, run_step1(noisy, Params{}).adjacency).noise / (0.3 * h), 1.0, 0.1);
}

// A thin wall is not noise: two sheets 2 spacings apart (the 20 nearest neighbours reach
// both), clean and noisy; the other sheet is left out of each point's fit (the 2-ring plane
// fit measured 0.98 h on the clean wall).
TEST(Measure, ThinWallIsNotNoise) {
  const double h = 0.01;
  for (double sigma : {0.0, 0.05, 0.2}) {
    SCOPED_TRACE(sigma);
    const WorkingPoints w = bent_sheets(h, 40 * h, 2 * h, sigma * h, 7);
    const CloudMeasure m = measure_cloud(w, run_step1(w, Params{}).adjacency);
    if (sigma == 0.0) {
      EXPECT_LT(m.noise, 0.01 * h);
    } else {
      EXPECT_NEAR(m.noise / (sigma * h), 1.0, 0.15);
    }
  }
}

// A thin wall under noise that fills its gap: two sheets 3.5 spacings apart with noise of
// 0.8 and 1 spacing (t13_data and TR12J_OCC at 1 s: walls 3-5 s). No gap cuts the 2-ring
// there; the wider ring's quadric residuals split in two (measure.cpp, WallSplit). Measured
// 1.30 and 1.24 sigma without the split, 1.08 and 0.96 with it; the one-sheet cylinder
// beside it 0.96 / 0.94 either way (the generated sheets' own bias at that noise).
TEST(Measure, ThinWallUnderNoiseThatFillsItsGapIsNotNoise) {
  const double h = 0.01;
  for (double sigma : {0.8, 1.0}) {
    SCOPED_TRACE(sigma);
    const WorkingPoints wall = bent_sheets(h, 40 * h, 3.5 * h, sigma * h, 8, 140);
    const CloudMeasure walled = measure_cloud(wall, run_step1(wall, Params{}).adjacency);
    EXPECT_NEAR(walled.noise / (sigma * h), 1.0, 0.1);
    EXPECT_GT(walled.wall_share, 0.3);
    const WorkingPoints one = bent_sheets(h, 40 * h, 0.0, sigma * h, 9, 140);
    const CloudMeasure single = measure_cloud(one, run_step1(one, Params{}).adjacency);
    EXPECT_NEAR(single.noise / (sigma * h), 1.0, 0.08);
    EXPECT_EQ(single.wall_share, 0.0);  // too few splits: none kept
  }
}

// The samples are measured in parallel and summed in sample order: the same bits on one
// thread and on two (a noisy thin wall, where the wall split runs at most samples).
TEST(Measure, SameBitsWhateverTheThreadCount) {
  const double h = 0.01;
  const WorkingPoints w = bent_sheets(h, 40 * h, 3.5 * h, h, 10, 60);
  const Adjacency adjacency = run_step1(w, Params{}).adjacency;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const CloudMeasure one = measure_cloud(w, adjacency);
  omp_set_num_threads(2);
  const CloudMeasure two = measure_cloud(w, adjacency);
  omp_set_num_threads(saved);
  EXPECT_EQ(one.noise, two.noise);
  EXPECT_EQ(one.s, two.s);
  EXPECT_EQ(one.nn_spacing, two.nn_spacing);
  EXPECT_EQ(one.edge_median, two.edge_median);
  EXPECT_EQ(one.samples, two.samples);
}
