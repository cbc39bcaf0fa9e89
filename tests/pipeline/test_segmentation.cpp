#include "sharplines/segmentation.hpp"

#include "sharplines/pipeline.hpp"
#include "sharplines/synth.hpp"

#include "pipeline/thread_count.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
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

// Region growing exactly as ALGORITHM.md states it: seeds by (variation, index), each
// region grown breadth-first from its seed. The reference grow_regions must equal.
Clustering breadth_first_growth(const Adjacency& adj, const std::vector<V3>& normals, const std::vector<float>& variation,
                                double alpha_max_deg) {
  const std::size_t n = adj.size();
  std::vector<std::uint32_t> seeds(n);
  std::iota(seeds.begin(), seeds.end(), 0u);
  std::sort(seeds.begin(), seeds.end(), [&](std::uint32_t a, std::uint32_t b) {
    return variation[a] < variation[b] || (variation[a] == variation[b] && a < b);
  });
  const double min_cos = std::cos(alpha_max_deg * 3.14159265358979323846 / 180.0);
  Clustering c;
  c.label.assign(n, -1);
  for (std::uint32_t seed : seeds) {
    if (c.label[seed] >= 0) continue;
    const auto id = static_cast<std::int32_t>(c.size.size());
    std::deque<std::uint32_t> queue{seed};
    c.label[seed] = id;
    std::uint32_t size = 1;
    while (!queue.empty()) {
      const std::uint32_t p = queue.front();
      queue.pop_front();
      for (std::uint32_t q : adj[p])
        if (c.label[q] < 0 && std::abs(static_cast<double>(normals[p].dot(normals[q]))) >= min_cos) {
          c.label[q] = id;
          queue.push_back(q);
          ++size;
        }
    }
    c.size.push_back(size);
  }
  return c;
}

void expect_same_growth(const Adjacency& adj, const std::vector<V3>& normals, const std::vector<float>& variation,
                        double alpha, const char* what) {
  const Clustering expected = breadth_first_growth(adj, normals, variation, alpha);
  for (int threads : {1, 2, 3, 5}) {
    const detail::ThreadCount count(threads);
    const Clustering c = grow_regions(adj, normals, variation, alpha);
    EXPECT_EQ(c.label, expected.label) << what << ", " << threads << " threads";
    EXPECT_EQ(c.size, expected.size) << what << ", " << threads << " threads";
  }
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

// The union-find's clusters and numbers are the breadth-first growth's: on step 1 of real
// shapes (clean and noisy: many small clusters, long thin ones), with ties in variation.
TEST(GrowRegions, UnionFindEqualsBreadthFirstGrowthOnShapes) {
  for (const char* name : {"cube", "cylinders", "lblock", "sphere"})
    for (double noise : {0.0, 1.0}) {  // in s
      SynthOptions o;
      o.noise = noise;
      const WorkingPoints w = WorkingPoints::from(generate_shape(name, o).cloud);
      const Step1Result r = run_step1(w, Params{});
      for (double alpha : {2.0, 8.0, 30.0}) expect_same_growth(r.adjacency, r.normals, r.variation, alpha, name);
      std::vector<float> coarse(r.variation);  // many equal seeds: ties go by index
      for (float& v : coarse) v = std::round(v * 20.0f) / 20.0f;
      expect_same_growth(r.adjacency, r.normals, coarse, 8.0, name);
    }
}

// Random symmetric graphs with random normals: components of every shape and size.
TEST(GrowRegions, UnionFindEqualsBreadthFirstGrowthOnRandomGraphs) {
  std::mt19937 rng(5);
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (std::uint32_t n : {1u, 2u, 50u, 3000u}) {
    std::vector<std::vector<std::uint32_t>> lists(n);
    for (std::uint32_t i = 0; i < n; ++i)
      for (int t = 0; t < 3; ++t) {
        const std::uint32_t j = rng() % n;
        if (j != i) lists[i].push_back(j);
      }
    for (auto& l : lists) std::sort(l.begin(), l.end());
    const Adjacency adj = symmetrise(csr(lists));
    std::vector<V3> normals(n);
    for (auto& x : normals) x = (V3(0, 0, 4) + V3(g(rng), g(rng), g(rng))).normalized();
    std::vector<float> variation(n);
    for (auto& v : variation) v = static_cast<float>(rng() % 7);
    for (double alpha : {5.0, 20.0, 60.0}) expect_same_growth(adj, normals, variation, alpha, "random");
  }
}

// A chain of 11 points in one small cluster (diameter 10 edges) beside a large cluster of 40:
// cut into the 6 pieces of 2 hops along it, numbered after the last cluster; a chain of 5
// (diameter 4) and the large cluster stay whole.
TEST(SplitLongClusters, CutsCreaseLongSmallClustersIntoShortPieces) {
  std::vector<std::vector<std::uint32_t>> lists(11 + 5 + 40);
  const auto link = [&](std::uint32_t a, std::uint32_t b) { lists[a].push_back(b), lists[b].push_back(a); };
  for (std::uint32_t i = 0; i + 1 < 11; ++i) link(i, i + 1);
  for (std::uint32_t i = 11; i + 1 < 16; ++i) link(i, i + 1);
  for (std::uint32_t i = 16; i + 1 < 56; ++i) link(i, i + 1);  // large: a chain too, but large
  link(0, 16);
  for (auto& l : lists) std::sort(l.begin(), l.end());
  Clustering c;
  for (std::uint32_t i = 0; i < 56; ++i) c.label.push_back(i < 11 ? 0 : i < 16 ? 1 : 2);
  c.size = {11, 5, 40};
  EXPECT_EQ(split_long_clusters(csr(lists), c), 1u);
  ASSERT_EQ(c.count(), 3u + 5u);
  // From the end of the diameter found from point 0: point 10, depth 10 - i.
  for (std::uint32_t i = 0; i < 11; ++i) {
    const int piece = (10 - static_cast<int>(i)) / kClusterPieceHops;
    EXPECT_EQ(c.label[i], piece == 0 ? 0 : 2 + piece) << i;
  }
  for (std::uint32_t i = 11; i < 16; ++i) EXPECT_EQ(c.label[i], 1);
  for (std::uint32_t i = 16; i < 56; ++i) EXPECT_EQ(c.label[i], 2);
  std::vector<std::uint32_t> counted(c.count(), 0);
  for (std::int32_t l : c.label) ++counted[static_cast<std::size_t>(l)];
  EXPECT_EQ(counted, c.size);
}

// Random sampling's small clusters are a point or two: nothing is cut on a generated cube.
TEST(SplitLongClusters, LeavesARandomlySampledCubeAlone) {
  const SynthShape s = generate_shape("cube", {.points = 20000});
  const Step1Result r = run_step1(WorkingPoints::from(s.cloud), Params{});
  Clustering c = grow_regions(r.adjacency, r.normals, r.variation, Params{}.step1.alpha_max_deg);
  EXPECT_GT(c.count(), 100u);
  EXPECT_EQ(split_long_clusters(r.adjacency, c), 0u);
}
