#include "sharplines/subset.hpp"

#include "pipeline/ring_mask.hpp"
#include "pipeline/spatial_order.hpp"
#include "pipeline/step1_fixture.hpp"

#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace sharplines;
using V3 = Eigen::Vector3f;

namespace {

using Cloud = test::WithStep1;
using test::with_step1;

PointCloud cube_cloud(std::size_t n) {
  SynthOptions o;
  o.points = n;
  return generate_shape("cube", o).cloud;
}

bool is_symmetric(const Adjacency& a) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::uint32_t j : a[i]) {
      const auto r = a[j];
      if (!std::binary_search(r.begin(), r.end(), static_cast<std::uint32_t>(i))) return false;
    }
  return true;
}

}  // namespace

TEST(Subset, KeepingEveryPointChangesNothing) {
  const Cloud c = with_step1(cube_cloud(3000));
  const Step1Subset s = restrict_step1(c.points, c.step1, std::vector<std::uint8_t>(c.points.size(), 1), false, 8.0);
  EXPECT_EQ(s.points.p, c.points.p);
  EXPECT_EQ(s.step1.rings.offsets, c.step1.rings.offsets);
  EXPECT_EQ(s.step1.rings.indices, c.step1.rings.indices);
  EXPECT_EQ(s.step1.adjacency.indices, c.step1.adjacency.indices);
  EXPECT_EQ(s.step1.clustering.label, c.step1.clustering.label);
  EXPECT_EQ(s.step1.clustering.size, c.step1.clustering.size);
  const Step1Subset regrown = restrict_step1(c.points, c.step1, std::vector<std::uint8_t>(c.points.size(), 1), true, 8.0);
  // Regrown over input order, not step 1's Morton order: ties between equally flat seeds
  // may go another way, but the faces are the same six.
  auto large_sizes = [](const Clustering& cl) {
    std::multiset<std::uint32_t> out;
    for (std::uint32_t size : cl.size)
      if (size * cl.count() >= cl.label.size()) out.insert(size);
    return out;
  };
  EXPECT_EQ(large_sizes(regrown.step1.clustering).size(), 6u);
  EXPECT_EQ(large_sizes(regrown.step1.clustering), large_sizes(c.step1.clustering));
}

// One stray point far out sets the cloud's box; left out (an outlier), the rest are no
// longer in the Morton order of their own box's grid, but still in the whole cloud's, which
// the subset carries: the stages' range searches stay valid (sharp_filter had fallen back to
// scanning every point for every line vertex: 1M cube, G_closed 0.02 -> 5.3 s).
TEST(Subset, AStrayPointLeftOutKeepsTheSubsetInMortonRanges) {
  const PointCloud cube = cube_cloud(3000);
  WorkingPoints w = WorkingPoints::from(cube);
  w.p.push_back(Eigen::Vector3f::Constant(100.0f) * (w.p[0].norm() + 1.0f));
  w.p = detail::gather(w.p, detail::morton_order(w.p));
  Cloud c = with_step1(w);
  ASSERT_TRUE(detail::MortonRanges(c.points).valid());
  std::vector<std::uint8_t> keep(c.points.size(), 1);
  const auto far = std::max_element(c.points.p.begin(), c.points.p.end(),
                                    [](const V3& a, const V3& b) { return a.norm() < b.norm(); });
  keep[static_cast<std::size_t>(far - c.points.p.begin())] = 0;
  Eigen::Vector3f lo = c.points.p[0], hi = c.points.p[0];
  for (const V3& x : c.points.p) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);

  const Step1Subset s = restrict_step1_taking_lists(c.points, c.step1, keep, true, 8.0);
  ASSERT_EQ(s.points.size(), cube.size());
  EXPECT_FALSE(detail::MortonRanges(s.points.p).valid());  // the subset's own grid
  EXPECT_TRUE(s.points.has_whole_box());
  EXPECT_EQ(s.points.whole_lo, lo);
  EXPECT_EQ(s.points.whole_hi, hi);
  const detail::MortonRanges ranges(s.points);
  ASSERT_TRUE(ranges.valid());
  // And its box queries find what a scan finds.
  const V3 h = V3::Constant(0.05f);
  for (std::size_t q = 0; q < s.points.size(); q += 97) {
    std::vector<std::size_t> expected, got;
    const V3 a = s.points.p[q] - h, b = s.points.p[q] + h;
    const auto inside = [&](std::size_t i) {
      return (s.points.p[i].array() >= a.array()).all() && (s.points.p[i].array() <= b.array()).all();
    };
    for (std::size_t i = 0; i < s.points.size(); ++i)
      if (inside(i)) expected.push_back(i);
    ranges.for_each_in_box(a, b, [&](std::size_t i) {
      if (inside(i)) got.push_back(i);
    });
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected);
  }
  // A subset of the subset keeps the whole cloud's box.
  const Step1Subset again = restrict_step1(s.points, s.step1, std::vector<std::uint8_t>(s.points.size(), 1), false, 8.0);
  EXPECT_EQ(again.points.whole_lo, lo);
  EXPECT_EQ(again.points.whole_hi, hi);
}

TEST(Subset, DroppedPointsLeaveNoTraceAndTheRestIsRenumbered) {
  const Cloud c = with_step1(cube_cloud(3000));
  std::vector<std::uint8_t> keep(c.points.size(), 1);
  std::mt19937 rng(1);
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = rng() % 4 != 0;
  const Step1Subset s = restrict_step1(c.points, c.step1, keep, false, 8.0);
  const std::size_t m = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), std::uint8_t{1}));
  ASSERT_EQ(s.points.size(), m);
  ASSERT_EQ(s.original.size(), m);
  EXPECT_TRUE(std::is_sorted(s.original.begin(), s.original.end()));
  EXPECT_TRUE(is_symmetric(s.step1.adjacency));
  std::size_t total = 0;
  for (std::uint32_t size : s.step1.clustering.size) {
    EXPECT_GT(size, 0u);  // clusters left empty are gone
    total += size;
  }
  EXPECT_EQ(total, m);
  for (std::size_t a = 0; a < m; ++a) {
    EXPECT_EQ(s.points.p[a], c.points.p[s.original[a]]);
    EXPECT_EQ(s.step1.normals[a], c.step1.normals[s.original[a]]);
    // Each kept neighbour of the original point, and only those, renumbered.
    std::vector<std::uint32_t> expected;
    for (std::uint32_t j : c.step1.adjacency[s.original[a]])
      if (keep[j]) expected.push_back(static_cast<std::uint32_t>(std::lower_bound(s.original.begin(), s.original.end(), j) - s.original.begin()));
    const auto got = s.step1.adjacency[a];
    EXPECT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), expected);
    // Same cluster before and after, in both directions.
    for (std::size_t b : {std::size_t{0}, m / 2, m - 1})
      EXPECT_EQ(s.step1.clustering.label[a] == s.step1.clustering.label[b],
                c.step1.clustering.label[s.original[a]] == c.step1.clustering.label[s.original[b]]);
  }
}

TEST(Subset, TakingThePositionsAndListsGivesTheSameSubsetAndEmptiesThem) {
  const Cloud c = with_step1(cube_cloud(3000));
  std::vector<std::uint8_t> keep(c.points.size(), 1);
  std::mt19937 rng(2);
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = rng() % 50 != 0;
  for (bool regrow : {false, true}) {
    const Step1Subset copied = restrict_step1(c.points, c.step1, keep, regrow, 8.0);
    WorkingPoints points = c.points;
    Step1Result step1 = c.step1;
    const Step1Subset taken = restrict_step1_taking_lists(points, step1, keep, regrow, 8.0);
    EXPECT_EQ(taken.original, copied.original);
    EXPECT_EQ(taken.points.p, copied.points.p);
    EXPECT_EQ(taken.step1.rings.offsets, copied.step1.rings.offsets);
    EXPECT_EQ(taken.step1.rings.indices, copied.step1.rings.indices);
    EXPECT_EQ(taken.step1.adjacency.offsets, copied.step1.adjacency.offsets);
    EXPECT_EQ(taken.step1.adjacency.indices, copied.step1.adjacency.indices);
    EXPECT_EQ(taken.step1.normals, copied.step1.normals);
    EXPECT_EQ(taken.step1.variation, copied.step1.variation);
    EXPECT_EQ(taken.step1.clustering.label, copied.step1.clustering.label);
    EXPECT_EQ(taken.step1.clustering.size, copied.step1.clustering.size);
    EXPECT_TRUE(points.p.empty());
    EXPECT_EQ(step1.rings.size(), 0u);
    EXPECT_EQ(step1.adjacency.size(), 0u);
    EXPECT_EQ(step1.normals, c.step1.normals);  // the rest is left as it was
  }
}

namespace {

void expect_same_lists(const Adjacency& a, const Adjacency& b) {
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.indices, b.indices);
}

WorkingPoints in_morton_order(const PointCloud& cloud) {
  WorkingPoints w = WorkingPoints::from(cloud);
  w.p = detail::gather(w.p, detail::morton_order(w.p));
  return w;
}

}  // namespace

// The pipeline's rings as bits over the adjacency (ring_mask.hpp): the same rings again, and
// step 1's other products unchanged, in Morton order (the bits from step 1's own lists) and
// in any order (from the lists in the points' order).
TEST(RingMask, GivesTheRingsBackAndStepOneTheSameProducts) {
  for (const WorkingPoints& points : {in_morton_order(cube_cloud(3000)), WorkingPoints::from(cube_cloud(3000))}) {
    const Step1Result plain = run_step1(points, Params{});
    const detail::RingMask bits = detail::mask_rings(plain.rings, plain.adjacency);
    EXPECT_EQ(bits.entries, plain.rings.indices.size());
    expect_same_lists(detail::rings_of(plain.adjacency, bits), plain.rings);
    detail::RingMask mask;
    const Step1Result masked = detail::run_step1_masking_rings(points, Params{}, {}, &mask);
    EXPECT_EQ(masked.rings.indices.size(), 0u);
    expect_same_lists(detail::rings_of(masked.adjacency, mask), plain.rings);
    EXPECT_EQ(mask.entries, plain.rings.indices.size());
    expect_same_lists(masked.adjacency, plain.adjacency);
    EXPECT_EQ(masked.normals, plain.normals);
    EXPECT_EQ(masked.variation, plain.variation);
    EXPECT_EQ(masked.clustering.label, plain.clustering.label);
    EXPECT_EQ(masked.clustering.size, plain.clustering.size);
  }
}

// The border test reading the rings from the bits flags what it flags with the lists, on an
// open part (its border found) and a closed one.
TEST(RingMask, BorderTestOfTheBitsIsTheTestOfTheLists) {
  for (const char* shape : {"opencube", "cube"}) {
    const WorkingPoints points = in_morton_order(generate_shape(shape, {.points = 4000}).cloud);
    detail::RingMask mask;
    const Step1Result step1 = detail::run_step1_masking_rings(points, Params{}, {}, &mask);
    const Adjacency rings = detail::rings_of(step1.adjacency, mask);
    const std::vector<std::uint8_t> lists = detect_border(points, rings, step1.adjacency, step1.normals, step1.clustering);
    const std::vector<std::uint8_t> bits =
        detail::detect_border_masked(points, step1.adjacency, mask, step1.normals, step1.clustering, BorderParams{});
    EXPECT_EQ(bits, lists) << shape;
    EXPECT_EQ(std::count(lists.begin(), lists.end(), std::uint8_t{1}) > 0, std::string(shape) == "opencube");
  }
}

// The restriction of the pipeline (the rings as bits, the normals taken) gives the subset
// restrict_step1_taking_lists gives, and with what it set aside, step 1's normal and
// variation of every point: what labels_of rebuilds the full arrays from.
TEST(RingMask, MaskedRestrictionGivesTheSameSubsetAndSetsStepOnesValuesAside) {
  PointCloud cloud = cube_cloud(3000);
  for (std::size_t i = 0; i < 3000; i += 7) cloud.points.push_back(cloud.points[i]);  // copies
  const WorkingPoints points = in_morton_order(cloud);
  detail::RingMask full_mask;
  const Step1Result step1 = detail::run_step1_masking_rings(points, Params{}, {}, &full_mask);
  const Step1Result plain = run_step1(points, Params{});
  ASSERT_FALSE(step1.first_copy.empty());
  std::vector<std::uint8_t> keep(points.size(), 1);
  std::mt19937 rng(4);
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = step1.first_copy[i] == i && rng() % 40 != 0;
  for (bool regrow : {false, true}) {
    WorkingPoints p1 = points, p2 = points;
    Step1Result s1 = plain, s2 = step1;
    detail::RingMask mask = full_mask;
    detail::SetAside aside;
    const Step1Subset taken = restrict_step1_taking_lists(p1, s1, keep, regrow, 8.0);
    const Step1Subset masked =
        detail::restrict_step1_masked(p2, s2, mask, keep, step1.first_copy, regrow, 8.0, aside);
    EXPECT_EQ(masked.original, taken.original);
    EXPECT_EQ(masked.points.p, taken.points.p);
    expect_same_lists(masked.step1.adjacency, taken.step1.adjacency);
    expect_same_lists(detail::rings_of(masked.step1.adjacency, mask), taken.step1.rings);
    EXPECT_EQ(mask.entries, taken.step1.rings.indices.size());
    EXPECT_EQ(masked.step1.normals, taken.step1.normals);
    EXPECT_EQ(masked.step1.variation, taken.step1.variation);
    EXPECT_EQ(masked.step1.clustering.label, taken.step1.clustering.label);
    EXPECT_EQ(masked.step1.clustering.size, taken.step1.clustering.size);
    EXPECT_TRUE(s2.normals.empty());
    EXPECT_TRUE(s2.clustering.label.empty());
    // Step 1's values of every point that is no copy: set aside, or the subset's.
    std::map<std::uint32_t, std::size_t> dropped, refitted;
    for (std::size_t j = 0; j < aside.dropped.index.size(); ++j) dropped[aside.dropped.index[j]] = j;
    for (std::size_t j = 0; j < aside.refitted.index.size(); ++j) refitted[aside.refitted.index[j]] = j;
    EXPECT_EQ(refitted.empty(), !regrow);
    std::size_t k = 0;
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      if (step1.first_copy[i] != i) {
        EXPECT_EQ(dropped.count(i), 0u);  // a copy's are its first's
        continue;
      }
      Eigen::Vector3f normal;
      float variation = 0;
      if (keep[i]) {
        ASSERT_EQ(masked.original[k], i);
        const auto r = refitted.find(i);
        normal = r != refitted.end() ? aside.refitted.normals[r->second] : masked.step1.normals[k];
        variation = r != refitted.end() ? aside.refitted.variation[r->second] : masked.step1.variation[k];
        ++k;
      } else {
        ASSERT_EQ(dropped.count(i), 1u);
        normal = aside.dropped.normals[dropped[i]];
        variation = aside.dropped.variation[dropped[i]];
      }
      EXPECT_EQ(normal, plain.normals[i]) << i;
      EXPECT_EQ(variation, plain.variation[i]) << i;
    }
  }
}

TEST(Subset, FirstCopiesGiveTheStepOneProductsOfTheCloudWithoutCopies) {
  const PointCloud clean = cube_cloud(4000);
  PointCloud doubled = clean;
  for (std::size_t i = 0; i < clean.size(); i += 2) doubled.points.push_back(clean.points[i]);
  std::mt19937_64 rng(3);
  std::shuffle(doubled.points.begin(), doubled.points.end(), rng);
  const Cloud a = with_step1(clean);
  const Cloud b = with_step1(doubled);
  ASSERT_EQ(b.step1.first_copy.size(), doubled.size());
  std::vector<std::uint8_t> keep(doubled.size());
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = b.step1.first_copy[i] == i;
  const Step1Subset s = restrict_step1(b.points, b.step1, keep, false, 8.0);
  ASSERT_EQ(s.points.size(), clean.size());
  // Match points by position, then compare rings and cluster sizes point by point.
  std::map<std::array<float, 3>, std::uint32_t> index_in_a;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    index_in_a[{a.points.p[i].x(), a.points.p[i].y(), a.points.p[i].z()}] = static_cast<std::uint32_t>(i);
  auto to_a = [&](const Step1Subset& sub, std::uint32_t v) {
    const V3& q = sub.points.p[v];
    return index_in_a.at({q.x(), q.y(), q.z()});
  };
  ASSERT_EQ(s.step1.clustering.count(), a.step1.clustering.count());
  for (std::uint32_t v = 0; v < s.points.size(); ++v) {
    const std::uint32_t u = to_a(s, v);
    std::set<std::uint32_t> ring_s, ring_a(a.step1.rings[u].begin(), a.step1.rings[u].end());
    for (std::uint32_t w : s.step1.rings[v]) ring_s.insert(to_a(s, w));
    EXPECT_EQ(ring_s, ring_a) << v;
    EXPECT_EQ(s.step1.clustering.size[static_cast<std::size_t>(s.step1.clustering.label[v])],
              a.step1.clustering.size[static_cast<std::size_t>(a.step1.clustering.label[u])]);
  }
}

TEST(Subset, MismatchedSizesThrow) {
  const Cloud c = with_step1(cube_cloud(500));
  EXPECT_THROW(restrict_step1(c.points, c.step1, std::vector<std::uint8_t>(3, 1), false, 8.0), std::invalid_argument);
}
