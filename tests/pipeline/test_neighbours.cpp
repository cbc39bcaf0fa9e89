#include "sharplines/neighbours.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using sharplines::k_nearest_neighbours;
using V3 = Eigen::Vector3f;

namespace {

// The k smallest (squared distance, index) pairs, i excluded.
std::vector<std::uint32_t> brute_force(const std::vector<V3>& p, std::uint32_t i, int k) {
  std::vector<std::pair<float, std::uint32_t>> all;
  for (std::uint32_t j = 0; j < p.size(); ++j)
    if (j != i) {
      // Same float arithmetic as nanoflann's L2_Simple_Adaptor.
      float d = 0.0f;
      for (int c = 0; c < 3; ++c) {
        const float diff = p[i][c] - p[j][c];
        d += diff * diff;
      }
      all.emplace_back(d, j);
    }
  std::sort(all.begin(), all.end());
  std::vector<std::uint32_t> out;
  for (int t = 0; t < k && t < static_cast<int>(all.size()); ++t) out.push_back(all[static_cast<std::size_t>(t)].second);
  return out;
}

void expect_brute_force(const std::vector<V3>& p, int k) {
  const auto knn = k_nearest_neighbours(p, k);
  ASSERT_EQ(knn.size(), p.size());
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    const auto got = knn[i];
    EXPECT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), brute_force(p, i, k)) << "point " << i;
  }
}

}  // namespace

TEST(Neighbours, MatchBruteForceOnRandomPoints) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<V3> p(600);
  for (auto& x : p) x = V3(u(rng), u(rng), u(rng));
  expect_brute_force(p, 20);
}

TEST(Neighbours, TiesOnAGridGoByIndex) {
  // Integer grid: many exactly equal distances; k = 6 cuts through the ring of 8.
  std::vector<V3> p;
  for (int x = 0; x < 12; ++x)
    for (int y = 0; y < 12; ++y)
      for (int z = 0; z < 2; ++z) p.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  std::mt19937 rng(8);
  std::shuffle(p.begin(), p.end(), rng);
  for (int k : {3, 6, 9, 20}) expect_brute_force(p, k);
}

TEST(Neighbours, ExcludeThePointAndStopAtNMinusOne) {
  const std::vector<V3> p{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
  const auto knn = k_nearest_neighbours(p, 20);
  EXPECT_EQ(std::vector<std::uint32_t>(knn[0].begin(), knn[0].end()), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(std::vector<std::uint32_t>(knn[1].begin(), knn[1].end()), (std::vector<std::uint32_t>{0, 2}));
  EXPECT_EQ(std::vector<std::uint32_t>(knn[2].begin(), knn[2].end()), (std::vector<std::uint32_t>{0, 1}));
}

TEST(Neighbours, QueryAtAPosition) {
  const std::vector<V3> p{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {5, 5, 5}};
  const sharplines::NeighbourSearch search(p);
  std::uint32_t idx[2];
  float d2[2];
  ASSERT_EQ(search.query(V3(0.9f, 0.0f, 0.0f), 2, idx, d2), 2);
  EXPECT_EQ(idx[0], 1u);
  EXPECT_EQ(idx[1], 0u);
  EXPECT_FLOAT_EQ(d2[1], 0.81f);
}

// k_nearest_neighbours bounds each search by the previous point's answer (query_near, private):
// the lists must be exactly those of one unbounded query per point, ties on the grid included.
TEST(Neighbours, BoundedSearchesOfAllPointsGiveTheAnswerOfOneQueryEach) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<V3> p(3000);
  for (auto& x : p) x = V3(u(rng), u(rng), 0.01f * u(rng));
  for (int i = 0; i < 200; ++i) p.push_back(V3(0.1f * static_cast<float>(i % 20), 0.1f * static_cast<float>(i / 20), 0.5f));
  const sharplines::NeighbourSearch search(p);
  const sharplines::Adjacency knn = sharplines::k_nearest_neighbours(p, 20);
  std::uint32_t a[20];
  float da[20];
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(search.query(i, 20, a, da), 20);
    ASSERT_EQ(knn[i].size(), 20u);
    for (int j = 0; j < 20; ++j) ASSERT_EQ(a[j], knn[i][static_cast<std::size_t>(j)]) << i;
  }
}
