#include "sharplines/ring.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using sharplines::delaunay_ring_of_origin;
using V2 = Eigen::Vector2d;

namespace {

// Brute force: q_j is a Delaunay neighbour of the origin when some triangle (0, q_j, q_l)
// has a circumcircle with no point strictly inside (general position: every Delaunay edge
// lies in a Delaunay triangle).
std::vector<std::uint32_t> brute_force_ring(const std::vector<V2>& q) {
  std::vector<V2> all = q;
  all.emplace_back(0.0, 0.0);
  std::vector<std::uint8_t> is(q.size(), 0);
  for (std::size_t j = 0; j < q.size(); ++j) {
    for (std::size_t l = 0; l < q.size(); ++l) {
      if (l == j) continue;
      const V2 a = q[j], b = q[l];
      const double det = 2.0 * (a.x() * b.y() - a.y() * b.x());
      if (std::abs(det) < 1e-12) continue;
      // Circumcentre of (0, a, b).
      const V2 c((b.y() * a.squaredNorm() - a.y() * b.squaredNorm()) / det,
                 (a.x() * b.squaredNorm() - b.x() * a.squaredNorm()) / det);
      const double r2 = c.squaredNorm();
      bool empty = true;
      for (std::size_t t = 0; t < q.size() && empty; ++t)
        if (t != j && t != l && (q[t] - c).squaredNorm() < r2 * (1 - 1e-9)) empty = false;
      if (empty) is[j] = is[l] = 1;
    }
  }
  std::vector<std::uint32_t> ring;
  for (std::uint32_t j = 0; j < q.size(); ++j)
    if (is[j]) ring.push_back(j);
  return ring;
}

std::vector<V2> random_points(std::mt19937& rng, int m, double xmin) {
  std::uniform_real_distribution<double> x(xmin, 1.0), y(-1.0, 1.0);
  std::vector<V2> q;
  for (int j = 0; j < m; ++j) q.emplace_back(x(rng), y(rng));
  return q;
}

}  // namespace

TEST(DelaunayRing, MatchesBruteForceOnRandomSets) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 300; ++trial) {
    const auto q = random_points(rng, 3 + trial % 23, -1.0);
    EXPECT_EQ(delaunay_ring_of_origin(q), brute_force_ring(q)) << "trial " << trial;
  }
}

TEST(DelaunayRing, MatchesBruteForceWhenTheOriginIsOnTheBorder) {
  // All points on one side: the origin is a hull vertex of the images.
  std::mt19937 rng(777);
  for (int trial = 0; trial < 300; ++trial) {
    const auto q = random_points(rng, 3 + trial % 23, trial % 2 ? 0.0 : 0.3);
    EXPECT_EQ(delaunay_ring_of_origin(q), brute_force_ring(q)) << "trial " << trial;
  }
}

TEST(DelaunayRing, InteriorGridPointHasItsEightNeighbours) {
  std::vector<V2> q;
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      if (x || y) q.emplace_back(0.01 * x, 0.01 * y);
  std::vector<V2> ring_pts;
  for (std::uint32_t j : delaunay_ring_of_origin(q, 1e-9)) ring_pts.push_back(q[j] * 100.0);
  ASSERT_EQ(ring_pts.size(), 8u);
  for (const V2& r : ring_pts) EXPECT_NEAR(r.cwiseAbs().maxCoeff(), 1.0, 1e-9);
}

TEST(DelaunayRing, BorderGridPointKeepsCoCircularButNotHiddenPoints) {
  // Half grid y >= 0: neighbours (-1,0), (1,0), (-1,1), (0,1), (1,1); (2,0) hides behind (1,0).
  std::vector<V2> q;
  for (int x = -2; x <= 2; ++x)
    for (int y = 0; y <= 2; ++y)
      if (x || y) q.emplace_back(x, y);
  std::vector<std::pair<int, int>> got;
  for (std::uint32_t j : delaunay_ring_of_origin(q))
    got.emplace_back(static_cast<int>(q[j].x()), static_cast<int>(q[j].y()));
  std::sort(got.begin(), got.end());
  const std::vector<std::pair<int, int>> want{{-1, 0}, {-1, 1}, {0, 1}, {1, 0}, {1, 1}};
  EXPECT_EQ(got, want);
}

TEST(DelaunayRing, CornerGridPoint) {
  // Quarter grid: the corner's neighbours are (1,0), (0,1) and the co-circular (1,1).
  std::vector<V2> q;
  for (int x = 0; x <= 3; ++x)
    for (int y = 0; y <= 3; ++y)
      if (x || y) q.emplace_back(x, y);
  std::vector<std::pair<int, int>> got;
  for (std::uint32_t j : delaunay_ring_of_origin(q))
    got.emplace_back(static_cast<int>(q[j].x()), static_cast<int>(q[j].y()));
  std::sort(got.begin(), got.end());
  const std::vector<std::pair<int, int>> want{{0, 1}, {1, 0}, {1, 1}};
  EXPECT_EQ(got, want);
}

TEST(DelaunayRing, CollinearPointsGiveTheNearestOnEachSide) {
  const std::vector<V2> one_side{{3, 0}, {1, 0}, {2, 0}};
  EXPECT_EQ(delaunay_ring_of_origin(one_side), (std::vector<std::uint32_t>{1}));
  const std::vector<V2> both_sides{{2, 0}, {-1, 0}, {1, 0}, {-4, 0}};
  EXPECT_EQ(delaunay_ring_of_origin(both_sides), (std::vector<std::uint32_t>{1, 2}));
}

TEST(DelaunayRing, DuplicatesOfTheOriginAreMembersAndChangeNothingElse) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 50; ++trial) {
    auto q = random_points(rng, 12, -1.0);
    const auto base = delaunay_ring_of_origin(q);
    q.emplace_back(0.0, 0.0);
    q.emplace_back(1e-14, -1e-14);
    auto want = base;
    want.push_back(12);
    want.push_back(13);
    EXPECT_EQ(delaunay_ring_of_origin(q, 1e-9), want);
  }
}

// From a 300k-point generated opencube: neighbour 0 nearly duplicates the point (|q| about
// 1/150 of a spacing), so its image is far out and uncertain (tolerance 111 where the others
// have 0.01). The hull's lower chain once met it between 7 and 4 and dropped the robust
// vertex 7 as "within tolerance" of the line from 5 to it, a decision 0 (not on the lower
// hull at all) should not have taken part in. Each chain now sees only its side's points.
TEST(DelaunayRing, AFarUncertainImageDoesNotHideAVertexOnTheOtherSide) {
  const std::vector<V2> q = {
      {1.05136843e-07, 3.27582711e-05}, {-0.00252841022, -0.000619352868}, {0.00338621215, 0.00081880494},
      {0.00389145611, 0.00136244236},   {0.00345000501, 0.0047482976},     {-0.00318473686, -0.00581909378},
      {-0.005768437, -0.00372412489},   {0.00122719202, -0.00724802376},   {-0.00228518785, -0.00750148308},
      {0.00258786015, 0.00786386146},   {-0.00218292684, -0.00821022056},  {-0.00437844594, -0.00732656021},
      {-0.000811979536, -0.00864728942}, {-0.00664777042, 0.00632147054},  {-0.00725357995, 0.00593077319},
      {-0.00680931657, 0.00670554041},  {-0.0068704447, 0.00679805943},    {-0.0100379466, -0.00141171671},
      {-0.00051916713, -0.0105413358},  {0.00253187186, 0.0104018259}};
  // Every exact neighbour is kept (3 may join them: within 0's tolerance of co-circular).
  const std::vector<std::uint32_t> exact = brute_force_ring(q);
  ASSERT_TRUE(std::find(exact.begin(), exact.end(), 7u) != exact.end());
  const std::vector<std::uint32_t> ring = delaunay_ring_of_origin(q, 1.19209e-07);
  EXPECT_TRUE(std::includes(ring.begin(), ring.end(), exact.begin(), exact.end()));
}

TEST(DelaunayRing, EmptyAndSingleInput) {
  EXPECT_TRUE(delaunay_ring_of_origin(std::vector<V2>{}).empty());
  EXPECT_EQ(delaunay_ring_of_origin(std::vector<V2>{{0.5, 0.2}}), (std::vector<std::uint32_t>{0}));
}

TEST(DelaunayRing, DoesNotDependOnInputOrder) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    auto q = random_points(rng, 20, -1.0);
    std::vector<V2> ring_pts;
    for (auto j : delaunay_ring_of_origin(q)) ring_pts.push_back(q[j]);
    std::shuffle(q.begin(), q.end(), rng);
    std::vector<V2> shuffled;
    for (auto j : delaunay_ring_of_origin(q)) shuffled.push_back(q[j]);
    auto lex = [](const V2& a, const V2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); };
    std::sort(ring_pts.begin(), ring_pts.end(), lex);
    std::sort(shuffled.begin(), shuffled.end(), lex);
    EXPECT_EQ(ring_pts, shuffled);
  }
}
