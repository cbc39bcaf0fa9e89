#include "sharplines/denoise.hpp"

#include "sharplines/normals.hpp"
#include "sharplines/pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using namespace sharplines;
using V3 = Eigen::Vector3f;

namespace {

// Two faces meeting at a 90-degree crease along the y axis (x <= 0: z = 0; x >= 0: x = 0
// going down), spacing h, Gaussian noise sigma along each face's normal.
struct Dihedral {
  WorkingPoints points;
  std::vector<V3> true_normal;
  std::vector<float> crease_distance;
  Step1Result step1;
};

Dihedral dihedral(float h, float sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
  std::normal_distribution<float> noise(0.0f, sigma);
  Dihedral d;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 80; ++j) {
      const float a = (static_cast<float>(i) + 0.5f + jitter(rng)) * h, y = (static_cast<float>(j) + jitter(rng)) * h;
      d.points.p.push_back(V3(-a, y, noise(rng)));  // top face, normal z
      d.true_normal.push_back(V3(0, 0, 1));
      d.crease_distance.push_back(a);
      d.points.p.push_back(V3(noise(rng), y, -a));  // side face, normal x
      d.true_normal.push_back(V3(1, 0, 0));
      d.crease_distance.push_back(a);
    }
  d.step1 = run_step1(d.points, Params{});
  return d;
}

// The fraction of points at least `from` away from the crease whose normal is within
// `degrees` of the true one.
double fraction_within(const Dihedral& d, const std::vector<V3>& normals, float from, double degrees) {
  std::size_t in = 0, all = 0;
  for (std::size_t i = 0; i < normals.size(); ++i)
    if (d.crease_distance[i] >= from) {
      ++all;
      in += normal_angle_deg(normals[i], d.true_normal[i]) <= degrees;
    }
  return static_cast<double>(in) / static_cast<double>(all);
}

// The normals of planes fitted to the 3-ring of each point (shifted over shift_rings).
std::vector<V3> wide_normals(const Dihedral& d, int shift_rings = 0, double shift_distance = 0) {
  std::vector<V3> normals;
  std::vector<float> variation;
  const WideFit fit{.support_rings = 3, .shift_rings = shift_rings, .shift_distance = shift_distance};
  fit_wide_normals(d.points, d.step1.adjacency, fit, normals, variation);
  return normals;
}

// 20 bilateral passes over `normals` with the given width.
std::vector<V3> bilateral(const Dihedral& d, std::vector<V3> normals, double range_deg) {
  bilateral_filter_normals(d.step1.adjacency, 20, range_deg, normals);
  return normals;
}

}  // namespace

TEST(Denoise, WiderFitThenBilateralPassesCutTheNormalNoiseOnFaces) {
  const float h = 0.01f;
  const Dihedral d = dihedral(h, 0.3f * h, 1);
  const double before = median_neighbour_angle_deg(d.step1.normals, d.step1.adjacency);
  EXPECT_GT(before, 10.0);  // 1-ring normals at 0.3 spacing: far above the 8-degree growth
  const std::vector<V3> fitted_normals = wide_normals(d);
  const double fitted = median_neighbour_angle_deg(fitted_normals, d.step1.adjacency);
  EXPECT_LT(fitted, before / 2);
  const std::vector<V3> normals = bilateral(d, fitted_normals, fitted);
  const double filtered = median_neighbour_angle_deg(normals, d.step1.adjacency);
  EXPECT_LT(filtered, fitted / 2);
  EXPECT_LT(filtered, 1.5);
  // Faces: within 5 degrees of the truth from 3 spacings off the crease on.
  EXPECT_GT(fraction_within(d, normals, 3 * h, 5.0), 0.97);
  EXPECT_LT(fraction_within(d, d.step1.normals, 3 * h, 5.0), 0.5);
}

TEST(Denoise, TheCreaseStaysSharp) {
  // Without the range weight (a plain average) the normals within a few spacings of the
  // crease would turn towards 45 degrees; with it they keep to their face.
  const float h = 0.01f;
  const Dihedral d = dihedral(h, 0.3f * h, 2);
  const std::vector<V3> fitted = wide_normals(d);
  const double fitted_near = fraction_within(d, fitted, 1.5f * h, 10.0);
  const std::vector<V3> normals = bilateral(d, fitted, median_neighbour_angle_deg(fitted, d.step1.adjacency));
  EXPECT_GT(fraction_within(d, normals, 1.5f * h, 10.0), fitted_near);
  EXPECT_GT(fraction_within(d, normals, 1.5f * h, 10.0), 0.9);
}

TEST(Denoise, ACleanPlaneKeepsItsNormals) {
  WorkingPoints w;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) w.p.push_back(V3(static_cast<float>(i) * 0.1f + 0.01f * static_cast<float>(j % 3), static_cast<float>(j) * 0.1f, 0));
  const Step1Result s = run_step1(w, Params{});
  std::vector<V3> normals;
  std::vector<float> variation;
  fit_wide_normals(w, s.adjacency, WideFit{.support_rings = 3}, normals, variation);
  bilateral_filter_normals(s.adjacency, 20, 20.0, normals);
  for (const V3& n : normals) EXPECT_NEAR(std::abs(n.z()), 1.0f, 1e-5f);
}

TEST(Denoise, MismatchedSizesThrow) {
  WorkingPoints w;
  w.p = {V3(0, 0, 0)};
  std::vector<V3> normals;
  std::vector<float> variation;
  EXPECT_THROW(fit_wide_normals(w, Adjacency{}, WideFit{}, normals, variation), std::invalid_argument);
  normals.resize(1);
  EXPECT_THROW(bilateral_filter_normals(Adjacency{}, 20, 20.0, normals), std::invalid_argument);
}

TEST(Denoise, ShiftedFitsKeepPointsNearACreaseOnTheirOwnFace) {
  const float h = 0.01f;
  const Dihedral d = dihedral(h, 0.3f * h, 3);
  // Within 1 to 3 spacings of the crease the 3-ring straddles it; a neighbour's fit need not.
  std::size_t own = 0, shifted = 0, all = 0;
  const std::vector<V3> a = wide_normals(d), b = wide_normals(d, 2, 0.3 * h);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (d.crease_distance[i] >= 1.0f * h && d.crease_distance[i] <= 3.0f * h) {
      ++all;
      own += normal_angle_deg(a[i], d.true_normal[i]) <= 10.0;
      shifted += normal_angle_deg(b[i], d.true_normal[i]) <= 10.0;
    }
  EXPECT_GT(shifted, own + all / 10) << own << " " << shifted << " of " << all;
  // Far from the crease nothing changes for the worse.
  EXPECT_GT(fraction_within(d, b, 5 * h, 5.0), 0.95);
}
