#include "sharplines/cluster_graph.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

using namespace sharplines;

namespace {

Adjacency make_adjacency(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
  std::vector<std::vector<std::uint32_t>> lists(n);
  for (auto [a, b] : pairs) lists[a].push_back(b), lists[b].push_back(a);
  Adjacency adj;
  for (auto& l : lists) {
    adj.indices.insert(adj.indices.end(), l.begin(), l.end());
    adj.offsets.push_back(adj.indices.size());
  }
  return adj;
}

WorkingPoints line_points(std::size_t n) {
  WorkingPoints pts;
  for (std::size_t i = 0; i < n; ++i) pts.p.emplace_back(static_cast<float>(i), 0.0f, 1.0f);
  return pts;
}

}  // namespace

TEST(BuildClusterGraph, SizesCentroidsLargeFlagsAndEdges) {
  // Six points in four clusters: {0,1,2} {3} {4} {5}; mean size 1.5, so only cluster 0 is large.
  const WorkingPoints pts = line_points(6);
  Clustering cl;
  cl.label = {0, 0, 0, 1, 2, 3};
  cl.size = {3, 1, 1, 1};
  const Adjacency adj = make_adjacency(6, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 4}, {4, 5}});
  const ClusterGraph g = build_cluster_graph(pts, adj, cl);

  ASSERT_EQ(g.vertex_count(), 4u);
  EXPECT_EQ(g.size, (std::vector<std::uint32_t>{3, 1, 1, 1}));
  EXPECT_EQ(g.large, (std::vector<std::uint8_t>{1, 0, 0, 0}));
  EXPECT_EQ(g.cluster, (std::vector<std::int32_t>{0, 1, 2, 3}));
  EXPECT_EQ(g.position[0], Vec3(1, 0, 1));
  EXPECT_EQ(g.position[3], Vec3(5, 0, 1));
  EXPECT_EQ(g.edge_count(), 4u);
  EXPECT_EQ(g.edges(), (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 1}, {0, 2}, {1, 2}, {2, 3}}));
}

TEST(BuildClusterGraph, SizeEqualToMeanIsLarge) {
  const WorkingPoints pts = line_points(6);
  Clustering cl;
  cl.label = {0, 0, 1, 1, 1, 2};  // sizes 2, 3, 1: mean exactly 2
  cl.size = {2, 3, 1};
  const ClusterGraph g = build_cluster_graph(pts, make_adjacency(6, {}), cl);
  EXPECT_EQ(g.large, (std::vector<std::uint8_t>{1, 1, 0}));
  EXPECT_EQ(g.edge_count(), 0u);
  EXPECT_EQ(g.position[1], Vec3(3, 0, 1));
}

TEST(BuildClusterGraph, RejectsMismatchedInputs) {
  const WorkingPoints pts = line_points(3);
  Clustering cl;
  cl.label = {0, 0, 1};
  cl.size = {1, 2};  // wrong: cluster 0 has 2 points
  EXPECT_THROW(build_cluster_graph(pts, make_adjacency(3, {}), cl), std::invalid_argument);
  cl.size = {2, 1};
  cl.label = {0, 0, 2};
  EXPECT_THROW(build_cluster_graph(pts, make_adjacency(3, {}), cl), std::invalid_argument);
  cl.label = {0, 0};
  EXPECT_THROW(build_cluster_graph(pts, make_adjacency(3, {}), cl), std::invalid_argument);
}

TEST(BuildClusterGraph, RandomEdgesMatchBruteForceAndAreSymmetric) {
  std::mt19937 rng(7);
  const std::size_t n = 400, clusters = 37;
  const WorkingPoints pts = line_points(n);
  Clustering cl;
  cl.size.assign(clusters, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cl.label.push_back(static_cast<std::int32_t>(rng() % clusters));
    ++cl.size[static_cast<std::size_t>(cl.label.back())];
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (int k = 0; k < 300; ++k) {
    const auto a = static_cast<std::uint32_t>(rng() % n), b = static_cast<std::uint32_t>(rng() % n);
    if (a != b) pairs.emplace_back(a, b);
  }
  const ClusterGraph g = build_cluster_graph(pts, make_adjacency(n, pairs), cl);
  std::vector<std::vector<std::uint8_t>> expect(clusters, std::vector<std::uint8_t>(clusters, 0));
  for (auto [a, b] : pairs) {
    const auto ca = static_cast<std::size_t>(cl.label[a]), cb = static_cast<std::size_t>(cl.label[b]);
    if (ca != cb) expect[ca][cb] = expect[cb][ca] = 1;
  }
  for (std::uint32_t a = 0; a < clusters; ++a) {
    EXPECT_TRUE(std::is_sorted(g.neighbours[a].begin(), g.neighbours[a].end()));
    for (std::uint32_t b = 0; b < clusters; ++b) EXPECT_EQ(g.has_edge(a, b), expect[a][b] != 0);
  }
}
