// The Morton order every stage runs in, its box queries, and the way back to input order.
#include "pipeline/points_within.hpp"
#include "pipeline/spatial_order.hpp"
#include "pipeline/thread_count.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

namespace sharplines::detail {
namespace {

std::vector<Eigen::Vector3f> random_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-2.0f, 3.0f);
  std::vector<Eigen::Vector3f> p(n);
  for (auto& x : p) x = Eigen::Vector3f(u(rng), u(rng), 0.25f * u(rng));  // flat: unequal extents
  return p;
}

TEST(SpatialOrder, IsAPermutationFixedByTheCoordinatesAlone) {
  std::vector<Eigen::Vector3f> p = random_points(5000, 1);
  for (std::size_t i = 0; i < 40; ++i) p.push_back(p[i * 11]);  // copies
  for (std::size_t i = 0; i < 40; ++i) p.push_back(p[i * 13] + Eigen::Vector3f(1e-7f, 0, 0));  // one finest cell
  const std::vector<std::uint32_t> order = morton_order(p);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> all(p.size());
  std::iota(all.begin(), all.end(), 0u);
  EXPECT_EQ(sorted, all);
  // By code, then (equal codes: points within one finest cell) by x, y, z, then by index.
  const MortonGrid grid = MortonGrid::of(p);
  for (std::size_t s = 1; s < order.size(); ++s) {
    const Eigen::Vector3f &a = p[order[s - 1]], &b = p[order[s]];
    const std::uint64_t ca = grid.code(a), cb = grid.code(b);
    ASSERT_LE(ca, cb);
    if (ca == cb) {
      EXPECT_TRUE(std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3) ||
                  (a == b && order[s - 1] < order[s]));
    }
  }
  // Copies sit together, lowest index first.
  for (std::size_t s = 1; s < order.size(); ++s)
    if (p[order[s]] == p[order[s - 1]]) {
      EXPECT_LT(order[s - 1], order[s]);
    }
  // Shuffled input: the same sequence of positions.
  std::vector<std::uint32_t> from(p.size());
  std::iota(from.begin(), from.end(), 0u);
  std::mt19937 rng(3);
  std::shuffle(from.begin(), from.end(), rng);
  std::vector<Eigen::Vector3f> q;
  for (std::uint32_t j : from) q.push_back(p[j]);
  const std::vector<std::uint32_t> order_q = morton_order(q);
  for (std::size_t s = 0; s < order.size(); ++s) EXPECT_EQ(q[order_q[s]], p[order[s]]);
  EXPECT_FALSE(is_identity(order));
  EXPECT_TRUE(is_identity(morton_order(gather(p, order))));
}

// The radix sort splits its passes among the threads: any count gives the one order.
TEST(SpatialOrder, SameOrderWhateverTheThreadCount) {
  std::vector<Eigen::Vector3f> p = random_points(20000, 5);
  for (std::size_t i = 0; i < 100; ++i) p.push_back(p[i * 7]);  // copies
  std::vector<std::uint32_t> one;
  {
    const ThreadCount threads(1);
    one = morton_order(p);
  }
  for (int t : {2, 3, 5}) {
    const ThreadCount threads(t);
    EXPECT_EQ(morton_order(p), one) << t << " threads";
  }
}

TEST(SpatialOrder, BoxQueriesFindExactlyThePointsInTheBox) {
  const std::vector<Eigen::Vector3f> raw = random_points(20000, 2);
  const std::vector<Eigen::Vector3f> p = gather(raw, morton_order(raw));
  const MortonRanges ranges(p);
  ASSERT_TRUE(ranges.valid());
  EXPECT_FALSE(MortonRanges(raw).valid());
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-2.5f, 3.5f), side(0.0f, 1.5f);
  for (int t = 0; t < 300; ++t) {
    const Eigen::Vector3f c(u(rng), u(rng), 0.25f * u(rng));
    const Eigen::Vector3f h = Eigen::Vector3f::Constant(t % 10 == 0 ? 10.0f : side(rng) * side(rng));
    const Eigen::Vector3f lo = c - h, hi = c + h;
    std::set<std::size_t> expected, got;
    std::size_t calls = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if ((p[i].array() >= lo.array()).all() && (p[i].array() <= hi.array()).all()) expected.insert(i);
    ranges.for_each_in_box(lo, hi, [&](std::size_t i) {
      ++calls;
      if ((p[i].array() >= lo.array()).all() && (p[i].array() <= hi.array()).all()) got.insert(i);
    });
    EXPECT_EQ(got, expected);
    std::set<std::size_t> distinct;
    ranges.for_each_in_box(lo, hi, [&](std::size_t i) { distinct.insert(i); });
    EXPECT_EQ(distinct.size(), calls);  // each point once
  }
  // A box on a single point (zero size) and an empty set.
  std::size_t hits = 0;
  ranges.for_each_in_box(p[123], p[123], [&](std::size_t i) { hits += i == 123; });
  EXPECT_EQ(hits, 1u);
  const std::vector<Eigen::Vector3f> none;
  MortonRanges(none).for_each_in_box(p[0], p[0], [](std::size_t) { FAIL(); });
}

// The radius search of the later stages finds exactly the points within the radius, by
// ranges on points in Morton order (and on a subset of them given the whole cloud's box),
// through its tree on others.
TEST(SpatialOrder, PointsWithinFindTheSamePointsEitherWay) {
  const std::vector<Eigen::Vector3f> raw = random_points(20000, 3);
  const std::vector<std::uint32_t> order = morton_order(raw);
  WorkingPoints sorted, unsorted, subset;
  sorted.p = gather(raw, order);
  unsorted.p = raw;
  // The subset without the points of the outer rim in x: its own box is smaller.
  std::vector<std::uint32_t> subset_of;  // subset point -> sorted point
  for (std::size_t s = 0; s < sorted.p.size(); ++s)
    if (std::abs(sorted.p[s].x() - 0.5f) < 2.0f) {
      subset.p.push_back(sorted.p[s]);
      subset_of.push_back(static_cast<std::uint32_t>(s));
    }
  ASSERT_LT(subset.p.size(), sorted.p.size());
  const float radius = 0.15f;
  const PointsWithin by_sorted(sorted, radius), by_unsorted(unsorted, radius);
  EXPECT_TRUE(by_sorted.by_ranges());
  EXPECT_FALSE(by_unsorted.by_ranges());
  EXPECT_FALSE(PointsWithin(subset, radius).by_ranges());
  subset.whole_lo = subset.whole_hi = sorted.p[0];
  for (const Eigen::Vector3f& x : sorted.p) {
    subset.whole_lo = subset.whole_lo.cwiseMin(x);
    subset.whole_hi = subset.whole_hi.cwiseMax(x);
  }
  const PointsWithin by_subset(subset, radius);
  EXPECT_TRUE(by_subset.by_ranges());
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-2.2f, 3.2f);
  std::vector<std::pair<std::uint32_t, float>> found;
  const auto indices = [&](const PointsWithin& near, const Eigen::Vector3f& q, auto&& to_sorted) {
    near.find(q, found);
    std::vector<std::uint32_t> out;
    for (const auto& [i, d2] : found) out.push_back(to_sorted(i));
    std::sort(out.begin(), out.end());
    return out;
  };
  std::vector<std::uint32_t> sorted_of(raw.size());  // input point -> sorted point
  for (std::size_t s = 0; s < order.size(); ++s) sorted_of[order[s]] = static_cast<std::uint32_t>(s);
  std::size_t hits = 0;
  for (int t = 0; t < 200; ++t) {
    const Eigen::Vector3f q(u(rng), u(rng), 0.25f * u(rng));
    std::vector<std::uint32_t> expected, in_subset;
    for (std::size_t s = 0; s < sorted.p.size(); ++s)
      if ((sorted.p[s] - q).squaredNorm() < radius * radius) expected.push_back(static_cast<std::uint32_t>(s));
    for (std::uint32_t s : expected)
      if (std::abs(sorted.p[s].x() - 0.5f) < 2.0f) in_subset.push_back(s);
    hits += expected.size();
    EXPECT_EQ(indices(by_sorted, q, [](std::uint32_t i) { return i; }), expected);
    EXPECT_EQ(indices(by_unsorted, q, [&](std::uint32_t i) { return sorted_of[i]; }), expected);
    EXPECT_EQ(indices(by_subset, q, [&](std::uint32_t i) { return subset_of[i]; }), in_subset);
  }
  EXPECT_GT(hits, 200u);
}

TEST(SpatialOrder, PerPointResultsGoBackToInputOrder) {
  const std::vector<Eigen::Vector3f> raw = random_points(100, 4);
  const std::vector<std::uint32_t> order = morton_order(raw);
  PointLabels sorted;
  sorted.normals = gather(raw, order);  // any per-point value: the point itself
  sorted.variation.resize(100);
  sorted.clustering.label.resize(100);
  sorted.border.resize(100);
  sorted.outlier.resize(100);
  sorted.first_copy.resize(100);
  for (std::size_t s = 0; s < 100; ++s) {
    sorted.variation[s] = static_cast<float>(order[s]);
    sorted.clustering.label[s] = static_cast<std::int32_t>(s % 7);
    sorted.border[s] = s % 2;
    sorted.outlier[s] = s % 3 == 0;
    sorted.first_copy[s] = static_cast<std::uint32_t>(s - s % 2);  // pairs of "copies"
  }
  sorted.clustering.size.assign(7, 1);
  const PointLabels r = per_point_to_input_order(sorted, order);
  EXPECT_EQ(r.normals, raw);
  for (std::size_t s = 0; s < 100; ++s) {
    const std::uint32_t i = order[s];
    EXPECT_EQ(r.variation[i], static_cast<float>(i));
    EXPECT_EQ(r.clustering.label[i], sorted.clustering.label[s]);
    EXPECT_EQ(r.border[i], sorted.border[s]);
    EXPECT_EQ(r.outlier[i], sorted.outlier[s]);
    EXPECT_EQ(r.first_copy[i], order[sorted.first_copy[s]]);
  }
  EXPECT_EQ(r.clustering.size, sorted.clustering.size);
}

// A grid of unit spacing folded or stacked, its 4-neighbour (and, across a fold, the same)
// edges as the adjacency: the sheet the ball's nearest point is on, through short edges only.
struct Sheets {
  WorkingPoints points;
  Adjacency adjacency;
  std::vector<std::pair<std::uint32_t, float>> ball(const Eigen::Vector3f& q, float radius) const {
    std::vector<std::pair<std::uint32_t, float>> found;
    PointsWithin(points, radius).find(q, found);
    return found;
  }
};

Sheets grid_sheets(bool second_sheet, bool fold, const std::vector<std::uint32_t>& bridged) {
  Sheets s;
  const int n = 11;  // x, y in -5 .. 5
  const auto at = [&](int sheet, int x, int y) {
    return static_cast<std::uint32_t>((sheet * n + (y + 5)) * n + (x + 5));
  };
  const int sheets = second_sheet ? 2 : 1;
  for (int sheet = 0; sheet < sheets; ++sheet)
    for (int y = -5; y <= 5; ++y)
      for (int x = -5; x <= 5; ++x)  // the fold: z = x for x > 0, a crease of 45 degrees
        s.points.p.emplace_back(static_cast<float>(x), static_cast<float>(y),
                                2.0f * static_cast<float>(sheet) + (fold && x > 0 ? static_cast<float>(x) : 0.0f));
  std::vector<std::vector<std::uint32_t>> nb(s.points.size());
  const auto link = [&](std::uint32_t a, std::uint32_t b) { nb[a].push_back(b), nb[b].push_back(a); };
  for (int sheet = 0; sheet < sheets; ++sheet)
    for (int y = -5; y <= 5; ++y)
      for (int x = -5; x <= 5; ++x) {
        if (x < 5) link(at(sheet, x, y), at(sheet, x + 1, y));
        if (y < 5) link(at(sheet, x, y), at(sheet, x, y + 1));
      }
  for (std::uint32_t i : bridged) link(i, i + static_cast<std::uint32_t>(n * n));  // 2 long, across the wall
  for (auto& list : nb) {
    std::sort(list.begin(), list.end());
    s.adjacency.indices.insert(s.adjacency.indices.end(), list.begin(), list.end());
    s.adjacency.offsets.push_back(static_cast<std::uint32_t>(s.adjacency.indices.size()));
  }
  return s;
}

std::set<float> heights(const Sheets& s, const std::vector<std::pair<std::uint32_t, float>>& found) {
  std::set<float> z;
  for (const auto& hit : found) z.insert(s.points.p[hit.first].z());
  return z;
}

TEST(PointsWithin, KeepOneSheetLeavesAThinWallsOtherSideOut) {
  // Two sheets 2 apart, joined by five edges across (points whose rings reached over).
  const Sheets s = grid_sheets(true, false, {60, 61, 49, 72, 0});
  SheetScratch scratch;
  std::vector<std::pair<std::uint32_t, float>> found = s.ball({0.1f, 0.2f, 0.3f}, 3.5f);
  const std::size_t ball = found.size();
  keep_one_sheet(found, s.points, s.adjacency, 1.0, scratch);
  EXPECT_EQ(heights(s, found), (std::set<float>{0.0f}));
  EXPECT_LT(found.size(), ball);
  EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));
  std::size_t lower = 0;
  for (const auto& p : s.points.p)
    lower += p.z() == 0.0f && (p - Eigen::Vector3f(0.1f, 0.2f, 0.3f)).squaredNorm() < 3.5f * 3.5f;
  EXPECT_EQ(found.size(), lower);
  // From nearer the upper sheet: that one.
  found = s.ball({0.1f, 0.2f, 1.8f}, 3.5f);
  keep_one_sheet(found, s.points, s.adjacency, 1.0, scratch);
  EXPECT_EQ(heights(s, found), (std::set<float>{2.0f}));
  // A mean edge of 1.5 allows edges as long as the wall is thick: both sheets; 0 cuts nothing.
  for (double spacing : {1.5, 0.0}) {
    found = s.ball({0.1f, 0.2f, 0.3f}, 3.5f);
    keep_one_sheet(found, s.points, s.adjacency, spacing, scratch);
    EXPECT_EQ(found.size(), ball) << spacing;
  }
}

TEST(PointsWithin, KeepOneSheetKeepsBothFacesOfACrease) {
  // A crease of 45 degrees: the edges over it are sqrt 2 long (under 1.5 mean edges of 1), the
  // other face stays.
  const Sheets s = grid_sheets(false, true, {});
  SheetScratch scratch;
  std::vector<std::pair<std::uint32_t, float>> found = s.ball({-0.4f, 0.1f, 0.0f}, 3.5f);
  const std::size_t ball = found.size();
  keep_one_sheet(found, s.points, s.adjacency, 1.0, scratch);
  EXPECT_EQ(found.size(), ball);
  EXPECT_TRUE(heights(s, found).count(2.0f));
  // Sampled twice as coarsely as the mean edge says (a scanner's grazing face): the local mean
  // edge at the centre sets the limit, and the sheet is whole.
  Sheets sparse = s;
  for (auto& p : sparse.points.p) p *= 2.0f;
  found = sparse.ball({-5.2f, 0.2f, 0.0f}, 4.5f);  // its flat part: edges of 2 against 1.5
  const std::size_t sparse_ball = found.size();
  keep_one_sheet(found, sparse.points, sparse.adjacency, 1.0, scratch);
  EXPECT_EQ(found.size(), sparse_ball);
}

}  // namespace
}  // namespace sharplines::detail
