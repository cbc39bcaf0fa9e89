// Sampling behaviour of generate_shape: determinism, exact counts, option checks, noise,
// scanner stripes.
#include "sharplines/spacing.hpp"
#include "sharplines/synth.hpp"

#include "sharplines/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace sharplines;

namespace {

bool same_points(const PointCloud& a, const PointCloud& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.points[i] != b.points[i]) return false;
  return true;
}

std::string error_of(const std::string& shape, const SynthOptions& o) {
  try {
    generate_shape(shape, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Synth, SameSeedGivesTheSameCloudAndAnotherSeedAnother) {
  for (const std::string& shape : shape_names()) {
    SCOPED_TRACE(shape);
    const SynthShape a = generate_shape(shape, {.points = 3000, .noise = 0.1, .seed = 7});
    const SynthShape b = generate_shape(shape, {.points = 3000, .noise = 0.1, .seed = 7});
    const SynthShape c = generate_shape(shape, {.points = 3000, .noise = 0.1, .seed = 8});
    EXPECT_TRUE(same_points(a.cloud, b.cloud));
    EXPECT_EQ(a.face, b.face);
    EXPECT_EQ(a.ground_truth.positions, b.ground_truth.positions);
    EXPECT_FALSE(same_points(a.cloud, c.cloud));
    std::size_t equal = 0;
    for (std::size_t i = 0; i < a.cloud.size(); ++i) equal += a.cloud.points[i] == c.cloud.points[i];
    EXPECT_EQ(equal, 0u);
  }
}

TEST(Synth, FirstPointComesFromPortableDraws) {
  // The cloud depends only on mt19937_64's standard output sequence and our own transforms,
  // so it is the same with any standard library.
  const SynthShape s = generate_shape("plane", {.points = 10});
  // Recompute the first point by hand: patch choice draws one uniform, then u, v.
  std::mt19937_64 g(1);
  const auto uniform = [&g] { return static_cast<double>(g() >> 11) * 0x1.0p-53; };
  uniform();
  const double u = uniform(), v = uniform();
  EXPECT_EQ(s.cloud.points[0], Vec3(-0.5 + u, -0.5 + v, 0.0));
}

TEST(Synth, GivesExactlyTheRequestedNumberOfPoints) {
  const std::vector<std::pair<std::string, std::size_t>> defaults{
      {"cube", 15'206}, {"cylinders", 26'846}, {"brick", 41'432}, {"lblock", 20'000},
      {"opencube", 20'000}, {"cone", 20'000}, {"plane", 20'000}, {"sphere", 20'000}};
  for (const auto& [shape, n] : defaults) {
    SCOPED_TRACE(shape);
    EXPECT_EQ(default_point_count(shape), n);
    const SynthShape d = generate_shape(shape);
    EXPECT_EQ(d.cloud.size(), n);
    EXPECT_EQ(d.normals.size(), n);
    EXPECT_EQ(d.face.size(), n);
    for (std::size_t points : {10u, 1234u}) {
      for (Sampling sampling : {Sampling::uniform, Sampling::scanner})
        EXPECT_EQ(generate_shape(shape, {.points = points, .sampling = sampling}).cloud.size(), points);
    }
  }
}

TEST(Synth, SpacingIsTheMeanNearestNeighbourDistanceOfTheCleanPoints) {
  for (Sampling sampling : {Sampling::uniform, Sampling::scanner}) {
    const SynthShape clean = generate_shape("cube", {.sampling = sampling});
    EXPECT_EQ(clean.spacing, mean_nearest_neighbour_distance(clean.cloud.points));
    EXPECT_EQ(clean.ground_truth.spacing, clean.spacing);
    // Measured before the noise: the same s with noise, on the same clean points.
    EXPECT_EQ(generate_shape("cube", {.noise = 1.0, .sampling = sampling}).spacing, clean.spacing);
  }
  // Uniform random points on a surface of area A: s is about 0.5 sqrt(A / N) (measured 0.4999
  // on the cube: its edges and corners are a small share of the points).
  EXPECT_NEAR(generate_shape("cube").spacing / std::sqrt(6.0 / 15'206), 0.5, 0.01);
  EXPECT_NEAR(generate_shape("sphere", {.points = 5000}).spacing / std::sqrt(4 * std::numbers::pi / 5000), 0.5, 0.015);
}

TEST(Synth, RejectsUnknownShapesAndBadOptions) {
  const std::string unknown = error_of("teapot", {});
  EXPECT_NE(unknown.find("teapot"), std::string::npos);
  for (const std::string& shape : shape_names()) EXPECT_NE(unknown.find(shape), std::string::npos);
  EXPECT_THROW(default_point_count("teapot"), InputError);
  EXPECT_NE(error_of("cube", {.points = 9}), "");
  EXPECT_NE(error_of("cube", {.noise = -0.1}), "");
  EXPECT_NE(error_of("cube", {.noise = std::nan("")}), "");
  EXPECT_NE(error_of("cube", {.noise = INFINITY}), "");
  EXPECT_EQ(error_of("cube", {.points = 10}), "");
}

TEST(Synth, NoiseMovesPointsAlongTheNormalWithTheRequestedSigma) {
  const SynthShape clean = generate_shape("cube", {.points = 40'000});
  const SynthShape noisy = generate_shape("cube", {.points = 40'000, .noise = 0.3});
  const double sigma = 0.3 * clean.spacing;
  double sum = 0, sum2 = 0, across = 0;
  for (std::size_t i = 0; i < clean.cloud.size(); ++i) {
    const Vec3 d = noisy.cloud.points[i] - clean.cloud.points[i];
    const double along = d.dot(clean.normals[i]);
    across = std::max(across, (d - along * clean.normals[i]).norm());
    sum += along;
    sum2 += along * along;
  }
  const double n = static_cast<double>(clean.cloud.size());
  EXPECT_LT(across, 1e-15);
  EXPECT_NEAR(sum / n, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, 0.02 * sigma);

  // On the sphere, independently: the radial offsets' spread.
  const SynthShape ball = generate_shape("sphere", {.points = 40'000, .noise = 0.5});
  double s2 = 0, s4 = 0;
  for (const Vec3& p : ball.cloud.points) {
    const double e = p.norm() - 1.0;
    s2 += e * e;
    s4 += e * e * e * e;
  }
  const double var = s2 / 40'000;
  EXPECT_NEAR(std::sqrt(var), 0.5 * ball.spacing, 0.02 * 0.5 * ball.spacing);
  EXPECT_NEAR(s4 / 40'000 / (var * var), 3.0, 0.15);  // Gaussian kurtosis
}

TEST(Synth, ScannerStripesVaryTheDensityByAFactorOfThree) {
  // Density on the plane in the stripe phases where the acceptance is highest and lowest,
  // over the area those phases cover (measured on a fine grid, not from the points).
  const auto ratio = [](Sampling sampling) {
    const SynthShape s = generate_shape("plane", {.points = 100'000, .sampling = sampling});
    const double period = kScannerPeriodAreaSpacings * std::sqrt(1.0 / 100'000);  // the plane's area is 1
    const auto phase = [period](double x, double y) {
      return std::cos(2 * std::numbers::pi * (x + y) / std::sqrt(3.0) / period);
    };
    double hi = 0, lo = 0, hi_area = 0, lo_area = 0;
    for (const Vec3& p : s.cloud.points) {
      const double c = phase(p.x(), p.y());
      hi += c > 0.95;
      lo += c < -0.95;
    }
    const int g = 2000;
    for (int i = 0; i < g; ++i)
      for (int j = 0; j < g; ++j) {
        const double c = phase(-0.5 + (i + 0.5) / g, -0.5 + (j + 0.5) / g);
        hi_area += c > 0.95;
        lo_area += c < -0.95;
      }
    return (hi / hi_area) / (lo / lo_area);
  };
  EXPECT_NEAR(ratio(Sampling::uniform), 1.0, 0.1);
  // Mean acceptance over cos > 0.95 against cos < -0.95: (2 + 0.983) / (2 - 0.983) = 2.93.
  EXPECT_NEAR(ratio(Sampling::scanner), 2.93, 0.25);
}
