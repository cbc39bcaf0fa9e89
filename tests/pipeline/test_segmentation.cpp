#include "sharplines/segmentation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace sharplines;
using V3 = Eigen::Vector3f;

namespace {

Adjacency csr(const std::vector<std::vector<std::uint32_t>>& lists) {
  Adjacency a;
  for (const auto& l : lists) {
    a.indices.insert(a.indices.end(), l.begin(), l.end());
    a.offsets.push_back(a.indices.size());
  }
  return a;
}

std::vector<std::uint32_t> list(const Adjacency& a, std::size_t i) { return {a[i].begin(), a[i].end()}; }

V3 tilted(double deg) {
  const double r = deg * 3.14159265358979323846 / 180.0;
  return V3(0.0f, static_cast<float>(std::sin(r)), static_cast<float>(std::cos(r)));
}

}  // namespace

TEST(Symmetrise, AddsReverseEntriesOnce) {
  const Adjacency rings = csr({{1, 2}, {0}, {3}, {}});
  const Adjacency adj = symmetrise(rings);
  EXPECT_EQ(list(adj, 0), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(list(adj, 1), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(list(adj, 2), (std::vector<std::uint32_t>{0, 3}));
  EXPECT_EQ(list(adj, 3), (std::vector<std::uint32_t>{2}));
}

TEST(Symmetrise, RandomRelationsBecomeSymmetricSupersets) {
  std::mt19937 rng(2);
  const std::uint32_t n = 300;
  std::vector<std::vector<std::uint32_t>> lists(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t t = 0; t < 6; ++t) {
      const std::uint32_t j = rng() % n;
      if (j != i && std::find(lists[i].begin(), lists[i].end(), j) == lists[i].end()) lists[i].push_back(j);
    }
    std::sort(lists[i].begin(), lists[i].end());
  }
  const Adjacency adj = symmetrise(csr(lists));
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto l = list(adj, i);
    EXPECT_TRUE(std::is_sorted(l.begin(), l.end()));
    EXPECT_EQ(std::adjacent_find(l.begin(), l.end()), l.end());
    for (std::uint32_t j : lists[i]) EXPECT_TRUE(std::binary_search(l.begin(), l.end(), j));
    for (std::uint32_t j : l) {
      const auto lj = list(adj, j);
      EXPECT_TRUE(std::binary_search(lj.begin(), lj.end(), i)) << i << " " << j;
      // Every entry comes from one of the two rings.
      EXPECT_TRUE(std::binary_search(lists[i].begin(), lists[i].end(), j) ||
                  std::binary_search(lists[j].begin(), lists[j].end(), i));
    }
  }
}

TEST(GrowRegions, ComparesAdjacentPointsAndSeedsBySmallestVariation) {
  // A path 0-1-2-3-4 whose normals turn by 5, 5, 20, 5 degrees.
  const Adjacency adj = csr({{1}, {0, 2}, {1, 3}, {2, 4}, {3}});
  const std::vector<V3> normals{tilted(0), tilted(5), tilted(10), tilted(30), tilted(35)};
  const std::vector<float> variation{0.5f, 0.1f, 0.3f, 0.2f, 0.0f};
  const Clustering c = grow_regions(adj, normals, variation, 8.0);
  EXPECT_EQ(c.label, (std::vector<std::int32_t>{1, 1, 1, 0, 0}));
  EXPECT_EQ(c.size, (std::vector<std::uint32_t>{2, 3}));
  // Below 5 degrees everything is alone; seeds then go by variation.
  const Clustering single = grow_regions(adj, normals, variation, 4.0);
  EXPECT_EQ(single.label, (std::vector<std::int32_t>{4, 1, 3, 2, 0}));
}

TEST(GrowRegions, TiesGoByIndexAndNormalsAreUnoriented) {
  const Adjacency adj = csr({{1}, {0}, {3}, {2}});
  const std::vector<V3> normals{V3(0, 0, 1), V3(0, 0, -1), V3(1, 0, 0), V3(0, 1, 0)};
  const std::vector<float> variation(4, 0.25f);
  const Clustering c = grow_regions(adj, normals, variation, 8.0);
  EXPECT_EQ(c.label, (std::vector<std::int32_t>{0, 0, 1, 2}));
  EXPECT_EQ(c.size, (std::vector<std::uint32_t>{2, 1, 1}));
}

TEST(GrowRegions, AngleExactlyAtTheLimitIsAccepted) {
  const Adjacency adj = csr({{1}, {0}});
  const std::vector<V3> normals{tilted(0), tilted(8.0)};
  const std::vector<float> variation{0.0f, 0.0f};
  EXPECT_EQ(grow_regions(adj, normals, variation, 8.001).count(), 1u);
  EXPECT_EQ(grow_regions(adj, normals, variation, 7.999).count(), 2u);
}
