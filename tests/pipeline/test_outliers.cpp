#include "sharplines/outliers.hpp"

#include "pipeline/step1_fixture.hpp"

#include "sharplines/pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

using namespace sharplines;
using V3 = Eigen::Vector3f;

namespace {

// A jittered n x n grid of spacing h in the plane z = 0, corner at `at`.
std::vector<V3> grid(int n, float h, const V3& at, std::mt19937& rng) {
  std::uniform_real_distribution<float> jitter(-0.2f * h, 0.2f * h);
  std::vector<V3> p;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) p.push_back(at + V3(i * h + jitter(rng), j * h + jitter(rng), 0));
  return p;
}

using Cloud = test::WithStep1;
using test::with_step1;

// Noise and spacing 0 unless given: the off-surface test off.
std::vector<std::uint8_t> outliers_of(const Cloud& c, OutlierParams params = {}, double noise = 0, double spacing = 0) {
  return find_outliers(c.points, c.step1.adjacency, c.step1.first_copy, noise, spacing, params);
}

std::size_t count(const std::vector<std::uint8_t>& flags) {
  return static_cast<std::size_t>(std::count(flags.begin(), flags.end(), std::uint8_t{1}));
}

}  // namespace

TEST(Outliers, CleanPlaneHasNone) {
  std::mt19937 rng(1);
  const Cloud c = with_step1(grid(60, 0.01f, V3::Zero(), rng));
  EXPECT_TRUE(outliers_of(c).empty());
}

TEST(Outliers, IsolatedPointsAndSmallClumpsAreFlaggedAndNothingElse) {
  std::mt19937 rng(2);
  std::vector<V3> p = grid(60, 0.01f, V3::Zero(), rng);
  const std::size_t surface = p.size();
  // Three lone points and a clump of 12 points 3 spacings apart, far from the plane.
  p.push_back(V3(0.3f, 0.3f, 2.0f));
  p.push_back(V3(-1.0f, 0.5f, 0.0f));  // in the plane of the grid, but 1 unit beyond its edge
  p.push_back(V3(0.2f, 3.0f, -1.0f));
  for (int i = 0; i < 12; ++i) p.push_back(V3(2.0f + 0.03f * static_cast<float>(i % 4), 2.0f + 0.03f * static_cast<float>(i / 4), 1.0f));
  const Cloud c = with_step1(p);
  const auto flags = outliers_of(c);
  ASSERT_EQ(flags.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(flags[i], i >= surface ? 1 : 0) << i;
}

TEST(Outliers, APartOfAtLeastMinPartPointsStays) {
  std::mt19937 rng(3);
  std::vector<V3> p = grid(60, 0.01f, V3::Zero(), rng);
  const std::vector<V3> patch = grid(5, 0.01f, V3(3, 3, 3), rng);  // 25 points, far away
  p.insert(p.end(), patch.begin(), patch.end());
  const Cloud c = with_step1(p);
  EXPECT_TRUE(outliers_of(c).empty());
  OutlierParams strict;
  strict.min_part = 26;
  EXPECT_EQ(count(outliers_of(c, strict)), 25u);
  OutlierParams off;
  off.min_part = 0;
  EXPECT_TRUE(outliers_of(c, off).empty());
}

TEST(Outliers, ASparseRegionBesideADenseOneIsNotAnOutlier) {
  // Density ratio 16 (spacing 4x): a scanner's far side, not outliers.
  std::mt19937 rng(4);
  std::vector<V3> p = grid(60, 0.01f, V3::Zero(), rng);
  const std::vector<V3> sparse = grid(15, 0.04f, V3(0.6f, 0, 0), rng);
  p.insert(p.end(), sparse.begin(), sparse.end());
  const Cloud c = with_step1(p);
  EXPECT_TRUE(outliers_of(c).empty());
}

TEST(Outliers, CopiesCountOnceTowardsAPart) {
  std::mt19937 rng(5);
  std::vector<V3> p = grid(60, 0.01f, V3::Zero(), rng);
  const std::size_t surface = p.size();
  // 10 distinct points, each three times: 30 points, but a part of 10.
  for (int i = 0; i < 10; ++i)
    for (int copy = 0; copy < 3; ++copy) p.push_back(V3(2.0f + 0.01f * static_cast<float>(i), 2.0f, 2.0f));
  const Cloud c = with_step1(p);
  ASSERT_FALSE(c.step1.first_copy.empty());
  const auto flags = outliers_of(c);
  ASSERT_EQ(flags.size(), p.size());
  EXPECT_EQ(count(flags), 30u);
  for (std::size_t i = surface; i < p.size(); ++i) EXPECT_EQ(flags[i], 1) << i;
}

TEST(Outliers, TheLargestPartIsKeptEvenWhenSmallerThanMinPart) {
  const Cloud c = with_step1({V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(1, 1, 0.1f), V3(0.5f, 0.5f, 0), V3(100, 100, 100)});
  const auto flags = outliers_of(c);
  ASSERT_EQ(flags.size(), 6u);
  EXPECT_EQ(count(flags), 1u);
  EXPECT_EQ(flags[5], 1);
  // All points equal: no edge has a length; nothing to decide.
  const Cloud same = with_step1(std::vector<V3>(10, V3(1, 2, 3)));
  EXPECT_TRUE(outliers_of(same).empty());
}

TEST(Outliers, DoNotDependOnThePointOrder) {
  std::mt19937 rng(6);
  std::vector<V3> p = grid(40, 0.01f, V3::Zero(), rng);
  for (int i = 0; i < 7; ++i) p.push_back(V3(1.0f + static_cast<float>(i), 5, 5));
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<V3> shuffled(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) shuffled[i] = p[order[i]];
  const auto a = outliers_of(with_step1(p));
  const auto b = outliers_of(with_step1(shuffled));
  ASSERT_EQ(a.size(), p.size());
  ASSERT_EQ(b.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(b[i], a[order[i]]) << i;
  EXPECT_EQ(count(a), 7u);
}

TEST(Outliers, MismatchedSizesThrow) {
  WorkingPoints w;
  w.p = {V3(0, 0, 0), V3(1, 0, 0)};
  EXPECT_THROW(find_outliers(w, Adjacency{}, {}, 0, 0), std::invalid_argument);
}

TEST(Outliers, PointsAFewSpacingsOffTheSurfaceAreFlaggedWhenTheSpacingIsKnown) {
  std::mt19937 rng(7);
  std::vector<V3> p = grid(60, 0.01f, V3::Zero(), rng);
  const std::size_t surface = p.size();
  for (int i = 0; i < 5; ++i) p.push_back(V3(0.1f + 0.08f * static_cast<float>(i), 0.3f, 0.03f + 0.01f * static_cast<float>(i)));
  const Cloud c = with_step1(p);
  OutlierParams plane_test;  // this rule alone: the five are sparse points too
  plane_test.sparse_factor = 0;
  EXPECT_TRUE(outliers_of(c, plane_test).empty());  // connected by edges of 3 to 7 spacings: no cut
  const auto flags = outliers_of(c, plane_test, 0.0, 0.01);  // the spacing known
  ASSERT_EQ(flags.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(flags[i], i >= surface ? 1 : 0) << i;
  // 3 x noise + 1.5 x spacing = 7.5 spacings: within the noise's reach
  EXPECT_TRUE(outliers_of(c, plane_test, 0.02, 0.01).empty());
  EXPECT_EQ(count(outliers_of(c)), 5u);  // and sparse, in a set of 5: outliers whatever the noise
}

// A scanner's mixed pixels: a few points strewn thinly in a sheet standing on the plate's edge,
// each a few spacings from the next, are outliers; the plate keeps every point.
TEST(Outliers, ThinlyStrewnPointsBehindAnEdgeAreFlaggedAndTheSurfaceKept) {
  std::mt19937 rng(8);
  std::vector<V3> p = grid(60, 0.01f, V3::Zero(), rng);
  const std::size_t plate = p.size();
  std::uniform_real_distribution<float> along(0.0f, 0.59f), depth(0.01f, 0.2f);
  for (int i = 0; i < 40; ++i) p.push_back(V3(along(rng), 0.595f, -depth(rng)));  // behind the edge y = 0.59
  const Cloud c = with_step1(p);
  const std::vector<std::uint8_t> flags = outliers_of(c);
  ASSERT_FALSE(flags.empty());
  EXPECT_EQ(count(std::vector<std::uint8_t>(flags.begin(), flags.begin() + static_cast<std::ptrdiff_t>(plate))), 0u);
  OutlierParams off;
  off.sparse_factor = 0;
  EXPECT_GE(count(flags), 24u);  // most of the 40 (27 measured; the others lie close to the plate)
  EXPECT_LT(count(outliers_of(c, off)), 10u);  // the rule is what finds them
}
