// Cell-based k nearest neighbours against the KD-tree: the same answer, bit for bit, on
// every kind of cloud step 1 meets; and the cells, not the tree, answer most queries.
#include "pipeline/cell_neighbours.hpp"

#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace sharplines::detail {
namespace {

std::vector<Eigen::Vector3f> sorted(std::vector<Eigen::Vector3f> p) { return gather(p, morton_order(p)); }

std::vector<Eigen::Vector3f> shape(const std::string& name, std::size_t n, Sampling sampling = Sampling::uniform) {
  SynthOptions o;
  o.points = n;
  o.sampling = sampling;
  std::vector<Eigen::Vector3f> p;
  for (const Vec3& x : generate_shape(name, o).cloud.points) p.push_back(x.cast<float>());
  return p;
}

// Every point's answer from the cells equals the tree's; returns the tree's share.
double expect_same_as_tree(const std::vector<Eigen::Vector3f>& p, int k) {
  const CellNeighbours cells(p, k);
  const NeighbourSearch tree(p);
  CellNeighbours::Scratch scratch;
  std::vector<std::uint32_t> a(static_cast<std::size_t>(k)), b(static_cast<std::size_t>(k));
  std::vector<float> da(static_cast<std::size_t>(k)), db(static_cast<std::size_t>(k));
  std::size_t differ = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    const int na = cells.query(i, a.data(), da.data(), scratch);
    const int nb = tree.query(i, k, b.data(), db.data());
    bool same = na == nb;
    for (int j = 0; same && j < na; ++j) same = a[static_cast<std::size_t>(j)] == b[static_cast<std::size_t>(j)] &&
                                                da[static_cast<std::size_t>(j)] == db[static_cast<std::size_t>(j)];
    differ += !same;
  }
  EXPECT_EQ(differ, 0u);
  std::printf("%zu points, k %d: cell level %d, tree answered %zu\n", p.size(), k, cells.level(), cells.tree_queries());
  return p.empty() ? 0.0 : static_cast<double>(cells.tree_queries()) / static_cast<double>(p.size());
}

TEST(CellNeighbours, SameAsTheTreeOnSampledParts) {
  for (const char* name : {"cube", "cylinders", "brick", "plane"}) {
    SCOPED_TRACE(name);
    const double tree_share = expect_same_as_tree(sorted(shape(name, 20000)), 20);
    EXPECT_LT(tree_share, 0.05);  // the cells answer almost every query
  }
}

TEST(CellNeighbours, SameAsTheTreeWithUnevenDensityStrayPointsAndCopies) {
  std::vector<Eigen::Vector3f> p = shape("opencube", 20000, Sampling::scanner);
  for (std::size_t i = 0; i < 30; ++i) p.push_back(p[i * 13] + Eigen::Vector3f(0.3f, -0.2f, 0.5f));  // strays
  p.emplace_back(40.0f, 40.0f, 40.0f);  // one far away: a grid mostly empty
  for (std::size_t i = 0; i < 200; ++i) p.push_back(p[i * 7]);  // exact copies
  const double tree_share = expect_same_as_tree(sorted(p), 20);
  EXPECT_GT(tree_share, 0.0);  // the far point at least needs the tree
}

TEST(CellNeighbours, TiesOnAGridGoByIndex) {
  std::vector<Eigen::Vector3f> p;
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 40; ++y)
      for (int z = 0; z < 2; ++z) p.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  for (int k : {3, 6, 8, 9, 20}) expect_same_as_tree(sorted(p), k);
}

TEST(CellNeighbours, PointsNotInMortonOrderAndTinySetsGoToTheTree) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Eigen::Vector3f> p(3000);
  for (auto& x : p) x = Eigen::Vector3f(u(rng), u(rng), u(rng));
  EXPECT_EQ(CellNeighbours(p, 20).level(), -1);
  EXPECT_DOUBLE_EQ(expect_same_as_tree(p, 20), 1.0);
  EXPECT_GE(CellNeighbours(sorted(p), 20).level(), 0);
  expect_same_as_tree(sorted(p), 20);  // volume points: many more candidates, same answers
  const std::vector<Eigen::Vector3f> five(p.begin(), p.begin() + 5);
  expect_same_as_tree(sorted(five), 20);  // k above N - 1
  expect_same_as_tree({}, 20);
}

}  // namespace
}  // namespace sharplines::detail
