// The unit s: mean nearest-neighbour distance.
#include "sharplines/spacing.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <vector>

namespace sharplines {
namespace {

TEST(MeanNearestNeighbourDistance, FewerThanTwoPointsIsZero) {
  EXPECT_EQ(mean_nearest_neighbour_distance({}), 0.0);
  const std::vector<Vec3> one{Vec3(1, 2, 3)};
  EXPECT_EQ(mean_nearest_neighbour_distance(one), 0.0);
}

TEST(MeanNearestNeighbourDistance, GridIsItsStep) {
  std::vector<Vec3> grid;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 20; ++j) grid.emplace_back(0.25 * i, 0.25 * j, 7.0);
  EXPECT_NEAR(mean_nearest_neighbour_distance(grid), 0.25, 1e-12);
}

TEST(MeanNearestNeighbourDistance, ExactCopiesCountZero) {
  // Two far pairs: one pair 1 apart, one pair of copies: (1 + 1 + 0 + 0) / 4.
  const std::vector<Vec3> pts{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(50, 0, 0), Vec3(50, 0, 0)};
  EXPECT_NEAR(mean_nearest_neighbour_distance(pts), 0.5, 1e-12);
}

TEST(MeanNearestNeighbourDistance, UniformRandomIsHalfTheInverseRootDensity) {
  // Poisson points of density rho in the plane: E[nearest] = 1 / (2 sqrt(rho)); the unit
  // square's edges raise it a little (about 1% at this size).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 40000;
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), 0.0);
  const double expected = 0.5 / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(mean_nearest_neighbour_distance(pts) / expected, 1.0, 0.03);
}

TEST(MeanNearestNeighbourDistance, OneAndTwoThreadsGiveTheSameBits) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g;
  std::vector<Vec3> pts;
  for (int i = 0; i < 5000; ++i) pts.emplace_back(g(rng), g(rng), g(rng));
  omp_set_num_threads(1);
  const double one = mean_nearest_neighbour_distance(pts);
  omp_set_num_threads(2);
  const double two = mean_nearest_neighbour_distance(pts);
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace sharplines
